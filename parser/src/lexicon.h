#pragma once
// The parser's word knowledge from data/lexicon.json: function words,
// prepositions and the roles they introduce, directions, numbers, units, the
// manner table (words → Effort shift and speed), intensifiers and irregular
// verb forms.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "vh/par/par.h"

namespace vh::parser {

struct MannerEntry {
  std::vector<std::string> words;  // "with a light touch" → 4 words
  par::Effort shift;               // added to the agent's default Effort
  float speed = 1.0f;              // multiplier, > 0
};

// A verb that is not in the Actionary but names one of its actions with a
// fixed role for its object ("exit the room": go, source) or a direction
// ("back up": walk, back).
struct VerbFrame {
  std::string action;     // Actionary name
  std::optional<par::Role> role;  // the role a bare noun phrase after it fills
  std::string relation;   // that role's relation ("in" for "enter")
  std::string direction;  // a direction the verb itself carries
};

// "take a sharp left", "make a right", "hang a U-turn": a turn named as a noun.
struct TurnIdioms {
  std::set<std::string, std::less<>> verbs, determiners, modifiers, heads;
};

enum class UnitKind { Distance, Duration, Angle };
struct Unit {
  UnitKind kind = UnitKind::Distance;
  float scale = 1.0f;  // to metres, seconds or radians
};

// Phrases are stored as word vectors; the longest phrase wins where several start
// at the same word.
template <typename T>
class PhraseTable {
 public:
  void add(const std::string& phrase, T value);
  // The longest phrase at words[i…], as (value, words used), or nullopt.
  std::optional<std::pair<const T*, std::size_t>> match(const std::vector<std::string>& words,
                                                        std::size_t i) const;
  bool contains(std::string_view phrase) const;
  std::vector<std::string> phrases() const;

 private:
  std::map<std::string, std::vector<std::pair<std::vector<std::string>, T>>, std::less<>> by_first_;
};

struct Lexicon {
  std::set<std::string, std::less<>> determiners;
  PhraseTable<std::string> pronouns;       // → "thing", "agent", "place", "speaker", "self"
  PhraseTable<int> politeness;
  PhraseTable<par::Role> prepositions;
  PhraseTable<std::string> relations;      // preposition → relation name ("next to" → "near")
  std::map<std::string, float, std::less<>> directions;  // → turn angle, radians (left positive)
  PhraseTable<float> numbers;
  std::map<std::string, Unit, std::less<>> units;
  std::map<std::string, std::string, std::less<>> irregular_verbs;
  std::set<std::string, std::less<>> places;
  PhraseTable<float> intensifiers;
  std::map<std::string, std::pair<int, float>, std::less<>> effort_words;  // → factor index, value
  std::set<std::string, std::less<>> effort_nouns;
  std::map<std::string, std::vector<std::string>, std::less<>> verb_manner;
  PhraseTable<int> vocative_groups;
  PhraseTable<std::string> conjunctions;   // → "and", "then", "before", "after", "while", "until", "when", "or", "but"
  PhraseTable<int> cancel;
  PhraseTable<MannerEntry> manner;     // with data/manner_templates.json's "like a …" phrases
  PhraseTable<int> fillers;            // "um", "thank you": skipped wherever they stand
  std::map<std::string, std::vector<std::string>, std::less<>> compounds;  // "pickup" → pick up
  std::set<std::string, std::less<>> part_nouns;       // "edge" in "the edge of the tub"
  std::set<std::string, std::less<>> unsupported_verbs;  // known verbs the runtime cannot act out
  std::set<std::string, std::less<>> subject_nouns;    // "a person walks …"
  std::set<std::string, std::less<>> subject_pronouns; // "he walks …"
  PhraseTable<int> prompt_wrappers;    // "generate", "a video of": text-to-motion prompts
  PhraseTable<int> purpose;            // "to", "in order to": a purpose clause follows
  std::set<std::string, std::less<>> body_parts;       // "his right hand"
  TurnIdioms turn_idioms;
  // Function words the grammar tests for (possessives, copulas, verb
  // particles, selectors → their canonical name, greetings before a
  // vocative, words a clause skips; the verbs of "the mug that ben is holding").
  std::set<std::string, std::less<>> possessives, copulas, particles, greetings, skip_words, holding_verbs;
  std::map<std::string, std::string, std::less<>> selectors;
  bool is_possessive(std::string_view w) const { return possessives.count(w) > 0; }
  bool is_copula(std::string_view w) const { return copulas.count(w) > 0; }
  bool is_particle(std::string_view w) const { return particles.count(w) > 0; }
  bool is_selector(std::string_view w) const { return selectors.count(w) > 0; }
  PhraseTable<VerbFrame> verb_frames;
  // Action group (Actionary parent) → WordNet lexicographer files a verb sense
  // must come from to map to an action of that group.
  std::map<std::string, std::set<std::string, std::less<>>, std::less<>> wordnet_domains;

  // The embedded data/lexicon.json, loaded once.
  static const Lexicon& builtin();
  static Lexicon from_json(std::string_view text, const std::string& filename);
  // Adds the manner templates of data/manner_templates.json ("like an old man").
  void add_manner_templates(std::string_view text, const std::string& filename);
};

// Manner phrases and intensifiers found in words[i…]; returns words used (0: none).
// Adds their words to `used_words` and their combined shift/speed to `shift`/`speed`.
struct MannerMatch {
  std::size_t length = 0;
  std::string phrase;  // as it will be recorded in Manner::words ("very slowly")
  par::Effort shift;
  float speed = 1.0f;
};
MannerMatch match_manner(const Lexicon& lex, const std::vector<std::string>& words, std::size_t i);

}  // namespace vh::parser
