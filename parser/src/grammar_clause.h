#pragma once
// What the clause stages share (grammar.cpp, clause.cpp, clause_roles.cpp):
// a clause being read and the state of its argument loop.
#include <optional>
#include <string>
#include <vector>

#include "grammar.h"

namespace vh::parser {

struct Grammar::Clause {
  par::Par par;
  std::vector<std::string> agents;  // a subject named inside the clause ("… and ben waves")
  bool negated = false;
  bool ok = true;
  int repeat = 1;  // "wave twice", "nod three times": that many Pars in sequence
  par::Effort shift;
  float speed = 1.0f;
  std::vector<par::Effort> manner_shifts;   // each typed phrase's shift, to spot contradictions
  std::vector<std::string> manner_phrases;  // the same phrases
  std::vector<float> manner_speeds;         // and their speed factors
  struct Ambiguity {
    std::size_t binding;
    std::vector<std::string> candidates;
    std::string question;
    std::size_t begin, end;
  };
  std::vector<Ambiguity> ambiguities;
  std::vector<par::Par> coordinated;  // "pick up the cup and the ball": the same action on the ball
  struct Conjunct {
    std::string replaces;  // the text of the binding it stands in for
    par::ObjectRef object;
    std::string text;      // its words
  };
  std::vector<Conjunct> conjuncts;  // made into coordinated Pars when the clause ends
  std::optional<NounPhrase> last_np;  // for a modifier that comes after an argument
  std::optional<std::size_t> last_binding;
  std::string verb_lemma;
  std::optional<VerbMatch> verb;  // for a verbless continuation ("… and down the hall")
  std::size_t bind_diag_begin = 0, bind_diag_end = 0;  // diagnostics of the last argument bound
};

// The clause being read past its verb: what each arg_* step reads and changes.
struct Grammar::ClauseScope {
  ClauseScope(Clause& clause, std::size_t end) : c(clause), e(end) {}
  Clause& c;
  std::size_t e;                 // end of the clause's tokens
  std::size_t text_begin = 0;    // first token of the clause's text (after politeness, negation)
  std::size_t verb_begin = 0;
  std::optional<VerbMatch> verb;
  const par::UPar* u = nullptr;  // the action being filled (a particle or a preposition may change it)
  std::string agent;             // who the clause is for, to resolve "nearest" and "you"
  float angle_sign = 1.0f;       // −1 once "right" is read
  bool staying = false;          // stop / wait / stand: a place phrase means going there first
  bool turn_around = false;      // "turn around": π unless an angle is given
  bool relayed = false;          // "tell ben to …": c is now ben's clause, finished
  bool bound(par::Role r) const { return c.par.object(r) != nullptr; }
};

}  // namespace vh::parser
