#pragma once
// The grammar: sentences → clauses → PARs, with reference resolution against
// the world and the dialogue state that carries across parse() calls.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lexicon.h"
#include "tokenizer.h"
#include "vh/par/actionary.h"
#include "vh/parser/parser.h"

namespace vh::parser {

// Something an earlier phrase named, for "it", "the other one", "the red one".
struct Referent {
  std::string name;      // scene object or agent name
  std::string category;  // its category ("cup"), "agent" for agents
  bool theme = false;    // it was what an action acted on ("it" prefers these)
  std::uint64_t turn = 0;  // the parse() call that mentioned it
};

// An instruction held until a clarification question is answered.
struct PendingSlot {
  std::size_t par = 0;      // index into PendingInstruction::pars
  std::size_t binding = 0;  // index into that Par's objects
  std::vector<std::string> candidates;  // scene object names, in the order asked
  std::string question;
  std::size_t begin = 0, end = 0;       // byte span of the noun phrase asked about
};
struct PendingInstruction {
  std::vector<par::Par> pars;
  std::vector<PendingSlot> slots;  // the first is the one asked
};

struct DialogueState {
  std::vector<Referent> referents;  // most recent last, at most kMaxReferents
  std::optional<PendingInstruction> pending;
  std::uint64_t turn = 0;  // parse() calls so far
  // Sorted words for suggestions and "is this a known word", rebuilt only when
  // the world's layout or the agents change.
  std::vector<std::string> vocabulary;
  const world::World* vocabulary_world = nullptr;
  std::uint64_t vocabulary_layout = UINT64_MAX;
  std::vector<std::string> vocabulary_agents;
  // The scene's nouns (names' words, categories, synonyms) and places, sorted:
  // suggestions for a noun come from these only, never from verbs.
  std::vector<std::string> nouns;
  std::vector<std::string> adjectives;  // the scene's adjectives, sorted
  // Per word, for as long as the vocabulary stands: the noun suggested for an
  // unknown noun, and the scene category WordNet reaches from it. A line of
  // typos costs the edit distances and the WordNet walk once.
  std::map<std::string, std::string, std::less<>> noun_suggestions;
  std::map<std::string, std::optional<std::string>, std::less<>> noun_categories;
  // The Pars of the last instruction carried out, for "faster", "a bit slower".
  std::vector<par::Par> last;
};
inline constexpr std::size_t kMaxReferents = 16;

// A noun phrase before resolution.
struct NounPhrase {
  std::size_t first = 0, last = 0;  // token indices, last exclusive
  std::string pronoun;              // "it", "him", "there", … or empty
  std::vector<std::string> adjectives;
  std::string head;                 // "cup", "one" (anaphoric), an agent name
  std::string selector;             // "other", "nearest", "farthest", "first", … or empty
  // "closest to the edge", "nearest the door": what nearest/farthest measure
  // from (one element); empty: from the agent.
  std::vector<NounPhrase> anchor;
  bool plural = false;
  struct Modifier {
    // "on", "in", "near", "under", …; "held_by" for "the mug that ben is
    // holding" (np: the holder, an agent's name or "you").
    std::string relation;
    std::vector<NounPhrase> np;  // one element: the related noun phrase
  };
  std::vector<Modifier> modifiers;
};

struct Resolution {
  enum class Kind { Resolved, Ambiguous, Missing, Unchecked } kind = Kind::Unchecked;
  std::string name;      // resolved scene object or agent name
  std::string category;  // the scene category the head noun reached
  std::vector<world::ObjectId> candidates;  // Ambiguous: the matching objects
  std::string message;   // Missing: what is wrong, with a suggestion
  std::string mapping;   // "wordnet:beaker→cup" when WordNet found the category
  bool absent = false;   // Missing because the head noun names nothing in the scene
};

class Grammar {
 public:
  Grammar(const Lexicon& lex, const par::Actionary& actionary, const Context& ctx, DialogueState& state,
          std::string_view input, ParseResult& out);
  void run(const std::vector<Token>& tokens);

 private:
  struct Clause;
  struct VerbMatch {
    const par::UPar* action = nullptr;
    std::size_t length = 0;     // tokens used
    std::string mapping;        // "lexicon" or "wordnet:…"
    std::vector<std::string> manner;  // manner phrases the verb itself carries
    std::string lemma;          // the verb's base form, for a particle after the object ("pick … up")
    std::optional<par::Role> frame_role;  // "exit the room": the bare object's role (data/lexicon.json verb_frames)
    std::string frame_relation;
    std::string frame_direction;          // "back up": the direction the verb carries
    std::optional<float> frame_distance;  // "take three steps": metres
  };

  // Sentences and clauses.
  void sentence(std::size_t b, std::size_t e, bool question_mark);
  bool answer_pending(std::size_t b, std::size_t e);
  bool question(std::size_t b, std::size_t e, const std::vector<std::string>& agents, bool question_mark);
  // Its steps (questions.cpp): the opening ("do you know …"), what is asked
  // (where / what / who, reach), a refusal for a question no step knows, and
  // the answer Pars.
  struct Question;
  bool word_at(std::size_t k, std::size_t e, std::initializer_list<const char*> alts) const;
  std::size_t question_opening(std::size_t i, std::size_t e) const;
  // "you" or an agent's name at s (who: the agent); the index after it, or s.
  std::size_t question_subject(std::size_t s, std::size_t e, std::string& who) const;
  void question_where(std::size_t k, std::size_t e, Question& q) const;
  void question_what(std::size_t k, std::size_t e, Question& q) const;
  void question_other(std::size_t k, std::size_t e, Question& q) const;
  bool question_unanswerable(std::size_t b, std::size_t e, bool question_mark);
  void answer_question(std::size_t b, std::size_t e, const std::vector<std::string>& agents, const Question& q);
  // Resolves what the question is about into c; true when it answered for
  // each of several candidates itself.
  bool question_theme(Clause& c, const Question& q, const std::vector<std::string>& agents);
  // What a step did with the words at i: not its kind, read them (i moved
  // on), or the clause (the body, for body_lead) ends at i.
  enum class Step { NotMine, Next, Break };
  void body(std::size_t b, std::size_t e, const std::vector<std::string>& agents);
  // Its steps (body.cpp): what comes before a clause (purpose, leading place,
  // connective, condition, comma), the clause itself, how it links to the one
  // before, and a connective after it that orders the next.
  struct BodyScope;
  Step body_lead(BodyScope& s, std::size_t& i);
  bool body_leading_place(BodyScope& s, std::size_t& i);
  Step body_conjunction(BodyScope& s, std::size_t& i);
  void body_condition(BodyScope& s, std::size_t& i, const std::string& kind, std::size_t length);
  std::size_t body_clause(BodyScope& s, std::size_t i, Clause& c);
  // "then the sofa" after "walk to the table": the last instruction's action on k's object.
  bool last_action_again(const BodyScope& s, std::size_t& k, Clause& c);
  void body_place(BodyScope& s, Clause& c);
  void body_link(BodyScope& s, Clause& c);
  // A connective after the clause just read ("… after you pick up the cup"):
  // true when it read the next clause and stored both.
  bool body_trailing(BodyScope& s, Clause& c, std::size_t& i);
  bool comma_at(std::size_t k, std::size_t e) const;
  void emit(std::vector<Clause>& clauses, const std::vector<std::string>& agents);
  // One clause from b; with `implicit`, a clause without a verb of its own
  // ("… and down the hallway") takes that one. Its stages (clause.cpp,
  // clause_roles.cpp) follow.
  std::size_t clause(std::size_t b, std::size_t e, Clause& c, const VerbMatch* implicit = nullptr);
  struct ClauseScope;  // grammar_clause.h
  std::size_t clause_subject(std::size_t i, std::size_t e, Clause& c, const VerbMatch* implicit);
  std::optional<std::size_t> clause_opening(ClauseScope& s, std::size_t& i, bool verbless);
  bool clause_verb(ClauseScope& s, std::size_t& i, const VerbMatch* implicit);
  std::size_t clause_arguments(ClauseScope& s, std::size_t i);
  Step arg_boundary(ClauseScope& s, std::size_t& i);
  Step arg_conjunction(ClauseScope& s, std::size_t& i);
  Step arg_word(ClauseScope& s, std::size_t& i);
  Step arg_quantity(ClauseScope& s, std::size_t& i);
  Step arg_relay(ClauseScope& s, std::size_t& i);
  Step arg_preposition(ClauseScope& s, std::size_t& i);
  Step prep_special(ClauseScope& s, std::size_t& i, std::size_t j, const std::string& p);
  par::Role prep_role(ClauseScope& s, std::size_t i, std::size_t j, const std::string& p, par::Role role,
                      std::string& relation);
  Step prep_object(ClauseScope& s, std::size_t& i, std::size_t j, const std::string& p, par::Role role,
                   const std::string& relation);
  Step arg_utterance(ClauseScope& s, std::size_t& i);
  Step arg_noun_phrase(ClauseScope& s, std::size_t& i);
  void clause_finish(ClauseScope& s, std::size_t i);
  void manner_clash(const Clause& c, std::size_t b, std::size_t i);
  void add_manner(Clause& c, const MannerMatch& mm);
  bool refine_last(ClauseScope& s, const std::string& relation, const NounPhrase& inner);
  std::optional<par::Role> first_open_role(const ClauseScope& s) const;
  void go_there_first(ClauseScope& s);
  void bind(ClauseScope& s, par::Role role, const NounPhrase& np, const std::string& relation);
  // "take a sharp left", "make a right", "take three steps back": a verb
  // phrase whose noun names the motion.
  std::optional<VerbMatch> motion_idiom(std::size_t i, std::size_t e) const;
  // A known verb the runtime cannot act out ("slice"), at i.
  bool unsupported_verb(std::size_t i, std::size_t e) const;
  // "a person", "the old man", "she": a third-person subject before a verb; its length.
  std::size_t third_person_subject(std::size_t i, std::size_t e) const;
  // A purpose connective ("to", "in order to") at i that starts a clause; its length.
  std::size_t purpose_at(std::size_t i, std::size_t e) const;
  // An input of manner words only ("faster", "a bit slower"): the last instruction again, so.
  bool comparative(std::size_t b, std::size_t e, const std::vector<std::string>& agents);
  std::size_t condition_text(std::size_t b, std::size_t e, std::string& text) const;
  // The condition over tokens [b, e) with its subject and state value, if found.
  par::Condition make_condition(par::ConditionKind kind, std::size_t b, std::size_t e) const;
  bool starts_clause(std::size_t i, std::size_t e) const;
  // "ben sits down" after "after"/"before": another agent's doing, a
  // condition to wait for, not an instruction to that agent.
  bool third_party_event(std::size_t i, std::size_t e) const;
  std::optional<VerbMatch> match_verb(std::size_t i, std::size_t e, bool report) const;
  std::optional<VerbMatch> verb_from_wordnet(const std::string& lemma) const;
  std::vector<std::string> verb_lemmas(const std::string& word) const;
  // verb_lemmas of the word at token i, computed once per input: every clause
  // boundary test asks for them again.
  const std::vector<std::string>& lemmas_at(std::size_t i) const;

  // Noun phrases and resolution.
  std::size_t noun_phrase(std::size_t b, std::size_t e, bool attach_relations, NounPhrase& np, int depth) const;
  bool is_np_stop(std::size_t i, std::size_t e) const;
  // A relative clause or superlative after the head at j ("that is closest to
  // the edge", "that ben is holding"), added to np; the index after it, or j.
  std::size_t relative_clause(std::size_t j, std::size_t e, bool relative, NounPhrase& np, int depth) const;
  Resolution resolve(const NounPhrase& np, const std::string& agent) const;
  std::vector<world::ObjectId> candidates_for(const NounPhrase& np, const std::string& agent, Resolution& r,
                                              int depth) const;
  std::vector<world::ObjectId> filter_by_selector(std::vector<world::ObjectId> ids, const NounPhrase& np,
                                                  const std::string& agent) const;
  // Keeps the ids the holder ("ben", "you", "he") holds; false with r Missing when none.
  bool held_by(std::vector<world::ObjectId>& ids, const NounPhrase& holder, const std::string& noun,
               const std::string& agent, Resolution& r) const;
  // Where an anchor object is (its bounds' centre), when it resolves to one.
  std::optional<glm::vec3> anchor_point(const NounPhrase& anchor, const std::string& agent) const;
  std::string describe_candidate(world::ObjectId id, const std::vector<world::ObjectId>& all) const;
  std::string which_question(const std::string& noun, const std::vector<world::ObjectId>& ids) const;
  std::optional<std::string> noun_category_wordnet(const std::string& noun) const;  // cached
  std::optional<std::string> noun_category_search(const std::string& noun) const;
  std::string find_agent(std::string_view word) const;
  std::string singular(const std::string& noun) const;

  // Numbers and quantities.
  std::optional<std::pair<float, std::size_t>> number_at(std::size_t i, std::size_t e) const;

  void diag(Diagnostic::Severity s, DiagnosticCode code, std::string msg, std::size_t first_tok,
            std::size_t last_tok);
  std::string span_text(std::size_t first_tok, std::size_t last_tok) const;
  std::string suggestion_for(const std::string& word) const;
  // A suggestion among the scene's nouns only ("tabel" → table).
  std::string noun_suggestion_for(const std::string& word) const;
  // A suggestion for the word at i where a manner word, a direction or a noun may stand.
  std::string word_suggestion(std::size_t i) const;
  const std::vector<std::string>& modifier_words() const;
  void remember(Referent r);
  par::Effort base_effort(const std::string& agent) const;
  bool overlaps(const std::string& a, const std::string& b) const;

  const Lexicon& lex_;
  const par::Actionary& actionary_;
  const Context& ctx_;
  DialogueState& state_;
  std::string_view input_;
  ParseResult& out_;
  std::vector<Token> toks_;
  std::vector<std::string> words_;  // toks_[i].text, for phrase tables
  std::vector<PendingSlot> slots_;  // ambiguities found in this input
  const std::vector<std::string>& scene_words_;
  int clauses_ = 0;
  // WordNet lookups left for this input: a line of unknown words costs at most
  // this many database searches (each up to a few milliseconds).
  mutable int wordnet_budget_ = 48;
  mutable bool speculative_ = false;  // resolving a guess: skip suggestions
  mutable std::vector<std::optional<std::vector<std::string>>> lemmas_;  // by token, see lemmas_at
  std::string current_agent_;  // the addressed agent of the sentence being parsed
  std::string current_action_;  // the action of the clause being bound ("open it" prefers a container)
  bool is_known_word(std::size_t i) const;
  bool elliptic(const Clause& prev, std::size_t& i, std::size_t e, Clause& out);
  // Makes a condition's subject the latest referent: "if the lamp is off, turn it on".
  void remember_subject(const par::Condition& c);
  void bind(Clause& c, par::Role role, const NounPhrase& np, const std::string& relation, const std::string& agent);
};

}  // namespace vh::parser
