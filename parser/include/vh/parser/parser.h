#pragma once
// English instructions → PARs.
//
// One Parser per conversation: it keeps the dialogue state (a pending
// clarification question, the discourse referents that "it" and "the other one"
// refer to). parse() never throws on user text: problems come back as
// diagnostics with the byte span of the words at fault and, where one exists, a
// suggestion ("did you mean 'table'?").
//
// Conventions of the PARs it produces (the planner and runtime rely on these):
//  * Actions are Actionary names ("walk", "look_at", "pick_up", …).
//  * Questions become a Par with action "answer" whose `purpose` names the
//    question kind and whose Role::Theme object (if any) is what is asked about:
//      "where"            where is the cup?                (Theme: the cup; with
//                         several cups, one Par per cup instead of a question)
//      "what_doing"       what are you doing?
//      "what_looking_at"  what are you looking at?
//      "what_holding"     what are you holding? / what do you have?
//      "what_see"         what do you see? / what can you see?
//      "can_reach"        can you reach the cup?           (Theme: the cup)
//      "who_is_there"     who is there? / who is here?
//    A question about another agent ("what is ben doing?") puts that agent in
//    Role::Theme (category "agent"); Par::agent is who answers.
//  * say/tell: Role::Theme holds the words (category "utterance", the words in
//    `text`, nothing resolved), Role::Recipient the listener.
//  * Objects that need no scene object have category "place" ("the street",
//    "the room") or "speaker" ("me"), and an empty `resolved`.
//  * Par::mapping records how the words were understood: "lexicon",
//    "question", "wordnet:stroll→walk", plus "; wordnet:desk→table" for a noun.
//  * "stop" (and "stop walking", "never mind", "don't …") become a Par with
//    action "stop". Its subactions list the actions to stop (empty: all of the
//    agent's tasks). purpose is "cancel" for "never mind"/"cancel that" (drop the
//    last instruction), "avoid" for a negated instruction ("don't look at the
//    ball": the subaction must not be started).
//  * Par::queued is true when the instruction waits for what comes before it
//    ("then", "after that", "… before …"), and for a plain "and" between two
//    actions that both claim body resources ("walk to the shelf and put it
//    there") or both direct the eyes; a plain "and" joining a bodily action and
//    one that claims no resource ("walk to the door and watch the ball", "walk
//    and nod") starts both at once.
//  * Par::instead is true for "… instead": the instruction replaces the
//    agent's current one.
//  * Conditions ("when the light turns green", "until ben arrives") keep their
//    words in Par::conditions, with `subject` (the scene object or agent named,
//    "crossing_light", "ben") and `value` (a state value of that object named,
//    "green") when the parser can tell; "before X" is Until X. "A while B" with
//    B an action starts both, with a While condition on A naming B's words.
//  * A group vocative ("Ava and Ben, …", "everyone, …", "both of you, …")
//    produces one Par per agent.
//  * Repetition ("wave twice", "nod three times", at most 10) becomes that many
//    Pars, each after the one before (queued).
//  * Par::priority is 1 for urgent instructions ("immediately", "right away",
//    "at once", "urgently", "in a hurry"), else 0.
//  * Par::manner.effort is the agent's default Effort (Context::agent_effort)
//    shifted by the manner words; speed multiplies the action's neutral speed.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "vh/base/diagnostic.h"
#include "vh/par/effort.h"
#include "vh/par/par.h"
#include "vh/world/world.h"

namespace vh::parser {

// A finding about the instruction, with its byte span and kind (base/diagnostic.h).
using vh::Diagnostic;
using vh::DiagnosticCode;

struct Context {
  const world::World* world = nullptr;  // null: parse without a scene (--no-world)
  std::vector<std::string> agents;      // agent names in the scene
  std::string addressee;                // who an instruction without a vocative is for
  // Default Effort (personality) by agent name; a missing agent is neutral.
  std::map<std::string, par::Effort, std::less<>> agent_effort;
};

struct ParseResult {
  std::vector<par::Par> pars;
  std::vector<Diagnostic> diagnostics;
  // Indices into `diagnostics` of the Reference errors whose noun names
  // nothing in the scene at all (no object's name, category or synonym, nor
  // a WordNet relative of one): "walk to the tabel". Unlike an object that is
  // elsewhere or gone, no later state of the same objects can resolve it.
  std::vector<std::size_t> absent;
  bool ok() const;  // no Error and no Question
};

// Limits that keep work bounded on arbitrary input.
inline constexpr std::size_t kMaxInputBytes = 16 * 1024;  // longer input: Error, not parsed
inline constexpr std::size_t kMaxDiagnostics = 16;        // further ones are summarised

class Parser {
 public:
  Parser();
  ~Parser();
  Parser(Parser&&) noexcept;
  Parser& operator=(Parser&&) noexcept;

  // Parses one line of input (one or more sentences). A Question diagnostic
  // means the parser holds the instruction until the next parse() answers it
  // ("the red one"); any other instruction drops the pending one.
  ParseResult parse(std::string_view text, const Context& ctx);

  // True while a clarification question is waiting for its answer.
  bool pending() const;

  // Words that complete `prefix` (lower case): verbs, agents and scene objects,
  // sorted and unique, for the REPL's tab completion.
  std::vector<std::string> completions(std::string_view prefix, const Context& ctx) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Loads the lexicon (the embedded one, or its `vhuman --data` replacement) now
// instead of at the first parse; throws InputError naming file:line:column if it
// is malformed, so a bad replacement is refused before anything runs.
void load_lexicon();

// The manner of a phrase ("very slowly and carefully"): its Effort shift added
// to `base`, and the speed factor; unknown words are ignored.
par::Manner parse_manner(std::string_view phrase, const par::Effort& base = {});

// {"input", "pars", "diagnostics": [{"severity", "message", "span": [begin, end]}]},
// as `vhuman parse --json` prints per input line.
nlohmann::json to_json(const ParseResult& result, std::string_view input);

}  // namespace vh::parser
