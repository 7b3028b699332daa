#include <algorithm>
#include <set>

#include "grammar.h"
#include "grammar_clause.h"
#include "grammar_detail.h"

// Questions to the agent ("where is the ball?") and answers to the agent's own
// clarification question ("the red one").
namespace vh::parser {

using namespace detail;

bool Grammar::question(std::size_t b, std::size_t e, const std::vector<std::string>& agents, bool question_mark) {
  std::size_t i = b;
  auto at = [&](std::size_t k, std::initializer_list<const char*> alts) {
    if (k >= e) return false;
    for (const char* a : alts)
      if (words_[k] == a) return true;
    return false;
  };
  // "do you know where …", "tell me where …", "can you tell me what …"
  if (at(i, {"do", "can", "could"}) && at(i + 1, {"you"}) && at(i + 2, {"know", "tell"})) {
    i += 3;
    if (at(i, {"me"})) ++i;
  } else if (at(i, {"tell"}) && at(i + 1, {"me"}) && at(i + 2, {"where", "what", "who"})) {
    i += 2;
  }
  std::string kind;
  std::optional<NounPhrase> theme;
  std::size_t k = i;
  auto subject = [&](std::size_t s, std::string& who) -> std::size_t {
    if (at(s, {"you"})) return s + 1;
    if (s < e && !find_agent(words_[s]).empty()) {
      who = find_agent(words_[s]);
      return s + 1;
    }
    return s;
  };
  std::string about_agent;
  if (at(k, {"where"})) {
    ++k;
    if (at(k, {"is", "are"})) ++k;
    NounPhrase np;
    const std::size_t m = noun_phrase(k, e, true, np, 0);
    if (m > k && (!np.head.empty() || !np.pronoun.empty())) {
      theme = np;
      kind = "where";
    } else if (at(k, {"am"}) || at(k, {"i"})) {
      kind.clear();
    }
    if (kind.empty() && question_mark) {
      diag(Severity::Error, DiagnosticCode::Syntax, "Where is what? Ask, for example, 'where is the cup?'.", b, e);
      return true;
    }
  } else if (at(k, {"what"})) {
    ++k;
    if (at(k, {"are", "is"})) {
      const std::size_t s = subject(k + 1, about_agent);
      if (s > k + 1) {
        if (at(s, {"doing"}))
          kind = "what_doing";
        else if (at(s, {"looking"}) || at(s, {"watching"}) || at(s, {"staring"}))
          kind = "what_looking_at";
        else if (at(s, {"holding", "carrying"}))
          kind = "what_holding";
        else if (at(s, {"seeing"}))
          kind = "what_see";
      } else if (at(k + 1, {"in"}) && at(k + 2, {"your", "his", "her"}) && at(k + 3, {"hand", "hands"})) {
        kind = "what_holding";
      } else if (at(k + 1, {"around", "there"}) || (at(k + 1, {"in"}) && at(k + 2, {"front"}))) {
        kind = "what_see";
      }
    } else if (at(k, {"do", "does", "can", "could"})) {
      const std::size_t s = subject(k + 1, about_agent);
      if (s > k + 1) {
        if (at(s, {"see"}))
          kind = "what_see";
        else if (at(s, {"have", "hold", "carry"}))
          kind = "what_holding";
        else if (at(s, {"look", "watch"}))
          kind = "what_looking_at";
        else if (at(s, {"do"}))
          kind = "what_doing";
      }
    } else if (at(k, {"have"}) && at(k + 1, {"you"}) && at(k + 2, {"got"})) {
      kind = "what_holding";
    }
  } else if (at(k, {"who"})) {
    if (at(k + 1, {"is", "are", "else"}) || at(k + 1, {"do"}) || at(k + 1, {"can"})) kind = "who_is_there";
  } else if (at(k, {"is", "are"}) && at(k + 1, {"anyone", "anybody", "someone", "somebody"})) {
    kind = "who_is_there";
  } else if (at(k, {"can", "could"}) && (at(k + 1, {"you"}) || (k + 1 < e && !find_agent(words_[k + 1]).empty())) &&
             at(k + 2, {"reach"})) {
    NounPhrase np;
    const std::size_t m = noun_phrase(k + 3, e, true, np, 0);
    if (m > k + 3) theme = np;
    kind = "can_reach";
    if (k + 1 < e && !find_agent(words_[k + 1]).empty()) about_agent = find_agent(words_[k + 1]);
  } else if (at(k, {"is", "are"})) {
    NounPhrase np;
    const std::size_t m = noun_phrase(k + 1, e, false, np, 0);
    if (m > k + 1 && ((at(m, {"within", "in"}) && at(m + 1, {"reach"})) || at(m, {"reachable"}))) {
      theme = np;
      kind = "can_reach";
    }
  }
  if (kind.empty()) {
    const bool wh = at(b, {"where", "what", "who", "which", "why", "how"}) || (question_mark && at(b, {"when"}));
    const bool yes_no = question_mark && at(b, {"is", "are", "do", "does", "did", "can", "could", "will", "would"});
    const bool polite_request = at(b, {"can", "could", "would", "will"}) && starts_clause(b + 2, e);
    if ((wh || yes_no) && !polite_request) {
      diag(Severity::Error, DiagnosticCode::Unsupported,
           "I can't answer that. I can answer: where is …?, what are you doing?, what are you looking at?, "
           "what are you holding?, what do you see?, can you reach …?, who is there?",
           b, e);
      return true;
    }
    return false;
  }
  Clause c;
  c.par.action = "answer";
  c.par.purpose = kind;
  c.par.mapping = "question";
  c.par.text = span_text(b, e);
  const std::string agent = !agents.empty() && !agents.front().empty() ? agents.front() : ctx_.addressee;
  if (theme) {
    Resolution r = resolve(*theme, agent);
    par::ObjectRef ref;
    ref.text = span_text(theme->first, theme->last);
    ref.category = r.category;
    ref.adjectives = theme->adjectives;
    if (!r.mapping.empty()) c.par.mapping += "; " + r.mapping;
    if (r.kind == Resolution::Kind::Resolved) {
      ref.resolved = r.name;
      remember({r.name, r.category, true});
    } else if (r.kind == Resolution::Kind::Missing) {
      diag(Severity::Error, DiagnosticCode::Reference, r.message, theme->first, theme->last);
    } else if (r.kind == Resolution::Kind::Ambiguous && kind == "where") {
      // "where is the cup?" with two cups: tell where each one is.
      for (const std::string& a : agents) {
        for (world::ObjectId id : r.candidates) {
          par::Par p = c.par;
          par::ObjectRef one = ref;
          one.resolved = ctx_.world->get(id)->desc.name;
          p.objects.push_back({par::Role::Theme, one});
          p.agent = a;
          p.manner.effort = base_effort(a);
          out_.pars.push_back(std::move(p));
        }
      }
      return true;
    } else if (r.kind == Resolution::Kind::Ambiguous) {
      std::vector<std::string> names;
      for (world::ObjectId id : r.candidates) names.push_back(ctx_.world->get(id)->desc.name);
      c.ambiguities.push_back(
          {0, names, which_question(r.category, r.candidates), toks_[theme->first].begin, toks_[theme->last - 1].end});
    }
    c.par.objects.push_back({par::Role::Theme, ref});
  } else if (!about_agent.empty()) {
    par::ObjectRef ref;
    ref.text = about_agent;
    ref.category = "agent";
    ref.resolved = about_agent;
    c.par.objects.push_back({par::Role::Theme, ref});
  }
  for (const std::string& a : agents) {
    par::Par p = c.par;
    p.agent = a;
    p.manner.effort = base_effort(a);
    for (const Clause::Ambiguity& amb : c.ambiguities)
      slots_.push_back({out_.pars.size(), amb.binding, amb.candidates, amb.question, amb.begin, amb.end});
    out_.pars.push_back(std::move(p));
  }
  return true;
}

bool Grammar::answer_pending(std::size_t b, std::size_t e) {
  PendingInstruction& pend = *state_.pending;
  if (lex_.cancel.match(words_, b)) {
    state_.pending.reset();
    out_.diagnostics.push_back(
        {Severity::Warning, "Okay, never mind.", toks_[b].begin, toks_[e - 1].end, DiagnosticCode::Cancelled});
    return true;
  }
  // A new instruction, not an answer.
  if (starts_clause(b, e) || !find_agent(words_[b]).empty()) return false;
  {
    // "both", "all of them": the instruction once per candidate, in turn;
    // "either", "any", "whichever": the first candidate.
    const std::string& w = words_[b];
    const bool all = w == "both" || w == "all" || w == "each";
    const bool any = w == "either" || w == "any" || w == "whichever";
    std::size_t k = b + 1;
    if (k + 1 < e && words_[k] == "of" && (words_[k + 1] == "them" || words_[k + 1] == "those"))
      k += 2;
    else if (k < e && words_[k] == "one")
      ++k;
    while (k < e && (toks_[k].kind == Token::Kind::Punct || words_[k] == "please")) ++k;
    const PendingSlot first = pend.slots.front();
    const bool single_question = std::all_of(pend.slots.begin(), pend.slots.end(), [&](const PendingSlot& sl) {
      return sl.question == first.question && sl.candidates == first.candidates;
    });
    if ((all || any) && k == e && single_question && ctx_.world) {
      std::vector<par::Par> pars;
      for (std::size_t pi = 0; pi < pend.pars.size(); ++pi) {
        const auto slot =
            std::find_if(pend.slots.begin(), pend.slots.end(), [&](const PendingSlot& sl) { return sl.par == pi; });
        if (slot == pend.slots.end()) {
          pars.push_back(pend.pars[pi]);
          continue;
        }
        const std::size_t n = all ? slot->candidates.size() : 1;
        for (std::size_t ci = 0; ci < n; ++ci) {
          par::Par p = pend.pars[pi];
          par::ObjectRef& ref = p.objects[slot->binding].object;
          ref.resolved = slot->candidates[ci];
          if (auto id = ctx_.world->find_by_name(ref.resolved)) ref.category = ctx_.world->get(*id)->desc.category;
          if (ci > 0) p.queued = true;
          remember({ref.resolved, ref.category, p.objects[slot->binding].role == par::Role::Theme});
          pars.push_back(std::move(p));
        }
      }
      out_.pars = std::move(pars);
      state_.pending.reset();
      return true;
    }
  }
  std::size_t i = b;
  // "I mean the red one", "the red one, please", "it's the blue cup"
  if (i + 1 < e && words_[i] == "i" && (words_[i + 1] == "mean" || words_[i + 1] == "meant")) i += 2;
  if (i + 1 < e && words_[i] == "it" && words_[i + 1] == "is") i += 2;
  if (i + 1 < e && words_[i] == "the" && words_[i + 1] == "one" && i + 2 < e) ++i;
  NounPhrase np;
  std::size_t k = noun_phrase(i, e, true, np, 0);
  // A bare colour ("red") is read as "the red one".
  if (np.adjectives.empty() && !np.head.empty() && np.pronoun.empty()) {
    bool is_adj = false;
    for (const std::string& name : pend.slots.front().candidates)
      if (auto id = ctx_.world ? ctx_.world->find_by_name(name) : std::nullopt)
        is_adj = is_adj || contains(ctx_.world->get(*id)->desc.adjectives, np.head);
    if (is_adj) {
      np.adjectives.push_back(np.head);
      np.head = "one";
    }
  }
  while (k < e && (toks_[k].kind == Token::Kind::Punct || words_[k] == "please")) ++k;
  if (k != e || (np.head.empty() && np.selector.empty())) return false;
  if (!ctx_.world) return false;
  const world::World& w = *ctx_.world;
  PendingSlot slot = pend.slots.front();
  std::vector<world::ObjectId> ids;
  for (const std::string& name : slot.candidates)
    if (auto id = w.find_by_name(name)) ids.push_back(*id);
  std::vector<world::ObjectId> kept;
  for (world::ObjectId id : ids) {
    const world::ObjectDesc& d = w.get(id)->desc;
    bool ok = np.head == "one" || np.head.empty() || d.category == np.head || d.name == np.head ||
              contains(d.synonyms, np.head) || singular(np.head) == d.category;
    for (const std::string& adj : np.adjectives) {
      const bool name_part = ("_" + d.name + "_").find("_" + adj + "_") != std::string::npos;
      ok = ok && (contains(d.adjectives, adj) || name_part || (d.state && d.state->value == adj));
    }
    for (const NounPhrase::Modifier& m : np.modifiers) {
      if (m.np.empty()) continue;
      Resolution ir;
      std::vector<world::ObjectId> inner = candidates_for(m.np.front(), pend.pars[slot.par].agent, ir, 1);
      bool any = false;
      for (world::ObjectId o : inner) {
        if (m.relation == "on")
          any = any || w.is_on(id, o);
        else if (m.relation == "in")
          any = any || w.is_in(id, o);
        else
          any = any || w.distance(id, o) <= kNearM;
      }
      ok = ok && any;
    }
    if (ok) kept.push_back(id);
  }
  if (!np.selector.empty() && kept.size() > 1) kept = filter_by_selector(kept, np, pend.pars[slot.par].agent);
  if (kept.size() != 1) {
    out_.diagnostics.push_back(
        {Severity::Question,
         (kept.empty() ? "That is none of them. " : "That is still more than one. ") + slot.question, toks_[b].begin,
         toks_[e - 1].end, DiagnosticCode::Ambiguous});
    return true;
  }
  const world::ObjectDesc& chosen = w.get(kept.front())->desc;
  // Fill every slot asked with the same question (one per addressed agent).
  const std::string question_text = slot.question;
  std::vector<PendingSlot> rest;
  for (const PendingSlot& s : pend.slots) {
    if (s.question == question_text && s.candidates == slot.candidates) {
      par::ObjectRef& ref = pend.pars[s.par].objects[s.binding].object;
      ref.resolved = chosen.name;
      ref.category = chosen.category;
    } else {
      rest.push_back(s);
    }
  }
  remember({chosen.name, chosen.category, pend.pars[slot.par].objects[slot.binding].role == par::Role::Theme});
  pend.slots = std::move(rest);
  if (!pend.slots.empty()) {
    const PendingSlot& next = pend.slots.front();
    out_.diagnostics.push_back({Severity::Question, next.question, next.begin, next.end, DiagnosticCode::Ambiguous});
    return true;
  }
  out_.pars = std::move(pend.pars);
  state_.pending.reset();
  return true;
}

}  // namespace vh::parser
