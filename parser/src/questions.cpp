#include <algorithm>
#include <set>

#include "grammar.h"
#include "grammar_clause.h"
#include "grammar_detail.h"

// Questions to the agent ("where is the ball?") and answers to the agent's own
// clarification question ("the red one").
namespace vh::parser {

using namespace detail;

// The question being read: what it asks and about what.
struct Grammar::Question {
  std::string kind;  // "where", "what_doing", "can_reach", …; empty: none I answer
  std::optional<NounPhrase> theme;  // "where is the ball?": the ball
  std::string about_agent;          // "what is ben doing?": ben
};

bool Grammar::word_at(std::size_t k, std::size_t e, std::initializer_list<const char*> alts) const {
  if (k >= e) return false;
  for (const char* a : alts)
    if (words_[k] == a) return true;
  return false;
}

bool Grammar::question(std::size_t b, std::size_t e, const std::vector<std::string>& agents, bool question_mark) {
  const std::size_t k = question_opening(b, e);
  Question q;
  if (word_at(k, e, {"where"})) {
    question_where(k + 1, e, q);
    if (q.kind.empty() && question_mark) {
      diag(Severity::Error, DiagnosticCode::Syntax, "Where is what? Ask, for example, 'where is the cup?'.", b, e);
      return true;
    }
  } else if (word_at(k, e, {"what"})) {
    question_what(k + 1, e, q);
  } else {
    question_other(k, e, q);
  }
  if (q.kind.empty()) return question_unanswerable(b, e, question_mark);
  answer_question(b, e, agents, q);
  return true;
}

std::size_t Grammar::question_opening(std::size_t i, std::size_t e) const {
  // "do you know where …", "tell me where …", "can you tell me what …"
  if (word_at(i, e, {"do", "can", "could"}) && word_at(i + 1, e, {"you"}) && word_at(i + 2, e, {"know", "tell"})) {
    i += 3;
    if (word_at(i, e, {"me"})) ++i;
  } else if (word_at(i, e, {"tell"}) && word_at(i + 1, e, {"me"}) && word_at(i + 2, e, {"where", "what", "who"})) {
    i += 2;
  }
  return i;
}

std::size_t Grammar::question_subject(std::size_t s, std::size_t e, std::string& who) const {
  if (word_at(s, e, {"you"})) return s + 1;
  if (s < e && !find_agent(words_[s]).empty()) {
    who = find_agent(words_[s]);
    return s + 1;
  }
  return s;
}

void Grammar::question_where(std::size_t k, std::size_t e, Question& q) const {
  if (word_at(k, e, {"is", "are"})) ++k;
  NounPhrase np;
  const std::size_t m = noun_phrase(k, e, true, np, 0);
  if (m > k && (!np.head.empty() || !np.pronoun.empty())) {
    q.theme = np;
    q.kind = "where";
  }
}

void Grammar::question_what(std::size_t k, std::size_t e, Question& q) const {
  if (word_at(k, e, {"are", "is"})) {
    const std::size_t s = question_subject(k + 1, e, q.about_agent);
    if (s > k + 1) {
      if (word_at(s, e, {"doing"}))
        q.kind = "what_doing";
      else if (word_at(s, e, {"looking"}) || word_at(s, e, {"watching"}) || word_at(s, e, {"staring"}))
        q.kind = "what_looking_at";
      else if (word_at(s, e, {"holding", "carrying"}))
        q.kind = "what_holding";
      else if (word_at(s, e, {"seeing"}))
        q.kind = "what_see";
    } else if (word_at(k + 1, e, {"in"}) && word_at(k + 2, e, {"your", "his", "her"}) &&
               word_at(k + 3, e, {"hand", "hands"})) {
      q.kind = "what_holding";
    } else if (word_at(k + 1, e, {"around", "there"}) || (word_at(k + 1, e, {"in"}) && word_at(k + 2, e, {"front"}))) {
      q.kind = "what_see";
    }
  } else if (word_at(k, e, {"do", "does", "can", "could"})) {
    const std::size_t s = question_subject(k + 1, e, q.about_agent);
    if (s > k + 1) {
      if (word_at(s, e, {"see"}))
        q.kind = "what_see";
      else if (word_at(s, e, {"have", "hold", "carry"}))
        q.kind = "what_holding";
      else if (word_at(s, e, {"look", "watch"}))
        q.kind = "what_looking_at";
      else if (word_at(s, e, {"do"}))
        q.kind = "what_doing";
    }
  } else if (word_at(k, e, {"have"}) && word_at(k + 1, e, {"you"}) && word_at(k + 2, e, {"got"})) {
    q.kind = "what_holding";
  }
}

void Grammar::question_other(std::size_t k, std::size_t e, Question& q) const {
  if (word_at(k, e, {"who"})) {
    if (word_at(k + 1, e, {"is", "are", "else"}) || word_at(k + 1, e, {"do"}) || word_at(k + 1, e, {"can"}))
      q.kind = "who_is_there";
  } else if (word_at(k, e, {"is", "are"}) && word_at(k + 1, e, {"anyone", "anybody", "someone", "somebody"})) {
    q.kind = "who_is_there";
  } else if (word_at(k, e, {"can", "could"}) &&
             (word_at(k + 1, e, {"you"}) || (k + 1 < e && !find_agent(words_[k + 1]).empty())) &&
             word_at(k + 2, e, {"reach"})) {
    NounPhrase np;
    const std::size_t m = noun_phrase(k + 3, e, true, np, 0);
    if (m > k + 3) q.theme = np;
    q.kind = "can_reach";
    if (k + 1 < e && !find_agent(words_[k + 1]).empty()) q.about_agent = find_agent(words_[k + 1]);
  } else if (word_at(k, e, {"is", "are"})) {
    NounPhrase np;
    const std::size_t m = noun_phrase(k + 1, e, false, np, 0);
    if (m > k + 1 && ((word_at(m, e, {"within", "in"}) && word_at(m + 1, e, {"reach"})) || word_at(m, e, {"reachable"}))) {
      q.theme = np;
      q.kind = "can_reach";
    }
  }
}

bool Grammar::question_unanswerable(std::size_t b, std::size_t e, bool question_mark) {
  const bool wh = word_at(b, e, {"where", "what", "who", "which", "why", "how"}) || (question_mark && word_at(b, e, {"when"}));
  const bool yes_no =
      question_mark && word_at(b, e, {"is", "are", "do", "does", "did", "can", "could", "will", "would"});
  const bool polite_request = word_at(b, e, {"can", "could", "would", "will"}) && starts_clause(b + 2, e);
  if ((wh || yes_no) && !polite_request) {
    diag(Severity::Error, DiagnosticCode::Unsupported,
         "I can't answer that. I can answer: where is …?, what are you doing?, what are you looking at?, "
         "what are you holding?, what do you see?, can you reach …?, who is there?",
         b, e);
    return true;
  }
  return false;
}

void Grammar::answer_question(std::size_t b, std::size_t e, const std::vector<std::string>& agents, const Question& q) {
  Clause c;
  c.par.action = "answer";
  c.par.purpose = q.kind;
  c.par.mapping = "question";
  c.par.text = span_text(b, e);
  if (q.theme) {
    if (question_theme(c, q, agents)) return;
  } else if (!q.about_agent.empty()) {
    par::ObjectRef ref;
    ref.text = q.about_agent;
    ref.category = "agent";
    ref.resolved = q.about_agent;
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
}

bool Grammar::question_theme(Clause& c, const Question& q, const std::vector<std::string>& agents) {
  const NounPhrase& theme = *q.theme;
  const std::string agent = !agents.empty() && !agents.front().empty() ? agents.front() : ctx_.addressee;
  Resolution r = resolve(theme, agent);
  par::ObjectRef ref;
  ref.text = span_text(theme.first, theme.last);
  ref.category = r.category;
  ref.adjectives = theme.adjectives;
  if (!r.mapping.empty()) c.par.mapping += "; " + r.mapping;
  if (r.kind == Resolution::Kind::Resolved) {
    ref.resolved = r.name;
    remember({r.name, r.category, true});
  } else if (r.kind == Resolution::Kind::Missing) {
    diag(Severity::Error, DiagnosticCode::Reference, r.message, theme.first, theme.last);
  } else if (r.kind == Resolution::Kind::Ambiguous && q.kind == "where") {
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
        {0, names, which_question(r.category, r.candidates), toks_[theme.first].begin, toks_[theme.last - 1].end});
  }
  c.par.objects.push_back({par::Role::Theme, ref});
  return false;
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
