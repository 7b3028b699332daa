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
  PhraseTable<MannerEntry> manner;

  // The embedded data/lexicon.json, loaded once.
  static const Lexicon& builtin();
  static Lexicon from_json(std::string_view text, const std::string& filename);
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
