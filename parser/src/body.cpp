#include <algorithm>

#include "grammar.h"
#include "grammar_clause.h"
#include "grammar_detail.h"

// The body of a sentence: the clauses after the vocative, how connectives,
// commas, conditions and a leading place phrase tie them together, and which
// clause runs after which.
namespace vh::parser {

using namespace detail;

// The sentence body being read: what each body_* step reads and changes.
struct Grammar::BodyScope {
  BodyScope(std::size_t end, const std::vector<std::string>& addressed) : e(end), agents(addressed) {}
  std::size_t e;                            // end of the body's tokens
  const std::vector<std::string>& agents;  // the addressed agents
  std::vector<Clause> clauses;
  std::optional<par::Condition> carried;  // "when the light turns green, …": for the next clause
  bool next_queued = false;               // the next clause waits for the one before ("then")
  bool link_and = false;                  // the next clause was joined by "and" or a comma
  // "At the bottom, turn right": a place phrase before the clause it locates.
  struct LeadingPlace {
    NounPhrase np;
    std::string relation;
  };
  std::optional<LeadingPlace> leading;
};

bool Grammar::comma_at(std::size_t k, std::size_t e) const {
  return k < e && toks_[k].kind == Token::Kind::Punct && toks_[k].text == ",";
}

void Grammar::body(std::size_t b, std::size_t e, const std::vector<std::string>& agents) {
  current_agent_ = agents.empty() ? std::string() : agents.front();
  const std::size_t diagnostics_before = out_.diagnostics.size();
  if (comparative(b, e, agents)) return;
  BodyScope s(e, agents);
  std::size_t i = b;
  while (i < e && clauses_ < kMaxClauses) {
    const Step lead = body_lead(s, i);
    if (lead == Step::Break) return;
    if (lead == Step::Next) continue;
    // Two steps run together without a connective are steps all the same.
    if (!s.clauses.empty() && !s.next_queued) s.link_and = true;
    Clause c;
    ++clauses_;
    const std::size_t k = body_clause(s, i, c);
    if (s.leading) body_place(s, c);
    if (k == i) {
      ++i;
      continue;
    }
    i = k;
    body_link(s, c);
    if (body_trailing(s, c, i)) continue;
    s.clauses.push_back(std::move(c));
  }
  if (s.clauses.empty() && out_.diagnostics.size() == diagnostics_before)
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected an instruction, such as 'walk to the table'.", b, e);
  emit(s.clauses, agents);
}

Grammar::Step Grammar::body_lead(BodyScope& s, std::size_t& i) {
  // "… to pick up the keys", "in order to …": the purpose is the next step.
  if (const std::size_t n = purpose_at(i, s.e); n && !s.clauses.empty()) {
    s.next_queued = true;
    i += n;
    return Step::Next;
  }
  if (s.clauses.empty() && !s.leading && body_leading_place(s, i)) return Step::Next;
  if (const Step st = body_conjunction(s, i); st != Step::NotMine) return st;
  if (comma_at(i, s.e)) {
    // "walk to the door, open it": a comma joins steps like "and".
    s.link_and = true;
    ++i;
    return Step::Next;
  }
  return Step::NotMine;
}

bool Grammar::body_leading_place(BodyScope& s, std::size_t& i) {
  auto prep = lex_.prepositions.match(words_, i);
  if (!prep) return false;
  auto rel = lex_.relations.match(words_, i);
  NounPhrase np;
  const std::size_t k = noun_phrase(i + prep->second, s.e, true, np, 0);
  if (!rel || rel->second != prep->second || k <= i + prep->second || np.head.empty() ||
      !(comma_at(k, s.e) || (k < s.e && starts_clause(k, s.e))))
    return false;
  s.leading = BodyScope::LeadingPlace{np, *rel->first};
  i = comma_at(k, s.e) ? k + 1 : k;
  return true;
}

Grammar::Step Grammar::body_conjunction(BodyScope& s, std::size_t& i) {
  auto cj = lex_.conjunctions.match(words_, i);
  if (!cj) return Step::NotMine;
  const std::string& kind = *cj->first;
  const std::size_t after = i + cj->second;
  if (kind == "then" || kind == "and" || kind == "but") {
    s.next_queued = s.next_queued || kind == "then";
    s.link_and = s.link_and || kind != "then";
    i = after;
    return Step::Next;
  }
  if (kind == "when" || kind == "until" || kind == "while" ||
      (kind == "after" && (!starts_clause(after, s.e) || third_party_event(after, s.e))) || kind == "before") {
    body_condition(s, i, kind, cj->second);
    return Step::Next;
  }
  if (kind == "after") {
    // "after you pick up the cup, walk to the door": that clause comes first.
    Clause first;
    ++clauses_;
    i = clause(after, s.e, first);
    if (comma_at(i, s.e)) ++i;
    first.par.queued = s.next_queued;
    s.clauses.push_back(std::move(first));
    s.next_queued = true;
    return Step::Next;
  }
  if (kind == "or") {
    diag(Severity::Error, DiagnosticCode::Syntax, "Tell me one thing to do, not alternatives joined by 'or'.", i, after);
    return Step::Break;
  }
  i = after;
  return Step::Next;
}

void Grammar::body_condition(BodyScope& s, std::size_t& i, const std::string& kind, std::size_t length) {
  const std::size_t after = i + length;
  std::string text;
  const std::size_t k = condition_text(after, s.e, text);
  // "before the light turns red" is a deadline: until it does.
  const par::ConditionKind ck = kind == "when"                        ? par::ConditionKind::When
                                : kind == "until" || kind == "before" ? par::ConditionKind::Until
                                : kind == "while"                     ? par::ConditionKind::While
                                                                      : par::ConditionKind::After;
  if (text.empty()) {
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected a condition after '" + span_text(i, after) + "'.", i, after);
  } else if (s.clauses.empty()) {
    s.carried = make_condition(ck, after, k);
    remember_subject(*s.carried);
  } else {
    s.clauses.back().par.conditions.push_back(make_condition(ck, after, k));
  }
  i = comma_at(k, s.e) ? k + 1 : k;
}

std::size_t Grammar::body_clause(BodyScope& s, std::size_t i, Clause& c) {
  const std::size_t e = s.e;
  std::size_t k = i;
  const bool continuation = !s.clauses.empty() && !starts_clause(i, e);
  const Clause* prev = continuation ? &s.clauses.back() : nullptr;
  const bool prev_verb = prev && prev->ok && prev->verb;
  // "go around the corner and down the hallway", "step forward and then back":
  // a phrase without a verb reuses the one before.
  const bool verbless = prev_verb && toks_[i].kind == Token::Kind::Word &&
                        (lex_.prepositions.match(words_, i) || lex_.directions.count(words_[i]) ||
                         words_[i] == "down" || words_[i] == "up");
  // "put the pot on the stove and the pan in the sink": an object and a place
  // again, the verb left out.
  const bool gapped = prev_verb && !verbless && prev->par.objects.size() >= 2 && [&] {
    NounPhrase np;
    const std::size_t kb = noun_phrase(i, e, false, np, 0);
    return kb > i && !np.head.empty() && kb < e && lex_.prepositions.match(words_, kb);
  }();
  if (verbless || gapped) {
    const VerbMatch verb = *prev->verb;
    c.agents = prev->agents;
    return clause(i, e, c, &verb);
  }
  if (continuation && elliptic(*prev, k, e, c)) return k;  // the previous action on a new object
  if (s.clauses.empty() && (s.next_queued || s.link_and) && !starts_clause(i, e) && last_action_again(s, k, c)) {
    c.par.queued = true;
    return k;
  }
  return clause(i, e, c);
}

bool Grammar::last_action_again(const BodyScope& s, std::size_t& k, Clause& c) {
  // "then the sofa" after "walk to the table": the last instruction's action.
  for (auto it = state_.last.rbegin(); it != state_.last.rend(); ++it) {
    if (std::find(s.agents.begin(), s.agents.end(), it->agent) == s.agents.end()) continue;
    Clause prev;
    prev.par = *it;
    prev.par.conditions.clear();
    prev.agents = {it->agent};
    for (std::size_t o = 0; o < prev.par.objects.size(); ++o)
      if (prev.par.objects[o].role != par::Role::Instrument) prev.last_binding = o;
    return prev.last_binding.has_value() && elliptic(prev, k, s.e, c);
  }
  return false;
}

void Grammar::body_place(BodyScope& s, Clause& c) {
  // It names where the action happens when the action has a place for
  // one ("turn right at the bottom"); otherwise it only sets the scene.
  const par::UPar* u = actionary_.find(c.par.action);
  if (c.ok && u && u->takes(par::Role::Destination) && !c.par.object(par::Role::Destination)) {
    bind(c, par::Role::Destination, s.leading->np, s.leading->relation,
         !c.agents.empty() ? c.agents.front() : current_agent_);
  }
  s.leading.reset();
}

void Grammar::body_link(BodyScope& s, Clause& c) {
  if (s.carried) {
    c.par.conditions.push_back(*s.carried);
    s.carried.reset();
  }
  if (s.next_queued)
    c.par.queued = true;
  else if (s.link_and && !s.clauses.empty())
    c.par.queued = overlaps(s.clauses.back().par.action, c.par.action);
  s.next_queued = false;
  s.link_and = false;
}

bool Grammar::body_trailing(BodyScope& s, Clause& c, std::size_t& i) {
  // The connective after a clause decides how the following one relates.
  if (i >= s.e) return false;
  const std::size_t j = comma_at(i, s.e) ? i + 1 : i;
  auto cj = lex_.conjunctions.match(words_, j);
  if (!cj) return false;
  const std::string& kind = *cj->first;
  const std::size_t after = j + cj->second;
  if (kind == "after" && starts_clause(after, s.e) && !third_party_event(after, s.e)) {
    // "walk to the door after you pick up the cup": the second runs first.
    Clause before;
    ++clauses_;
    i = clause(after, s.e, before);
    before.par.queued = c.par.queued;
    c.par.queued = true;
    s.clauses.push_back(std::move(before));
    s.clauses.push_back(std::move(c));
    return true;
  }
  if (kind == "while" && starts_clause(after, s.e)) {
    Clause during;
    ++clauses_;
    i = clause(after, s.e, during);
    c.par.conditions.push_back({par::ConditionKind::While, during.par.text, {}, {}});
    during.par.queued = c.par.queued;
    s.clauses.push_back(std::move(c));
    s.clauses.push_back(std::move(during));
    return true;
  }
  if (kind == "before" && starts_clause(after, s.e) && !third_party_event(after, s.e)) {
    s.next_queued = true;
    i = after;
  }
  return false;
}

}  // namespace vh::parser
