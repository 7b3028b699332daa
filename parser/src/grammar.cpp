#include "grammar.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "grammar_detail.h"
#include "normalize.h"
#include "wordnet_lookup.h"

#include "vh/base/angles.h"
#include "vh/base/spelling.h"

namespace vh::parser {

using namespace detail;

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
  std::optional<NounPhrase> last_np;  // for a modifier that comes after an argument
  std::optional<std::size_t> last_binding;
  std::string verb_lemma;
  std::optional<VerbMatch> verb;  // for a verbless continuation ("… and down the hall")
  std::size_t bind_diag_begin = 0, bind_diag_end = 0;  // diagnostics of the last argument bound
};

Grammar::Grammar(const Lexicon& lex, const par::Actionary& actionary, const Context& ctx, DialogueState& state,
                 std::string_view input, ParseResult& out)
    : lex_(lex),
      actionary_(actionary),
      ctx_(ctx),
      state_(state),
      input_(input),
      out_(out),
      scene_words_(state.vocabulary) {}

// ---------------------------------------------------------------- utilities

void Grammar::diag(Severity s, DiagnosticCode code, std::string msg, std::size_t first_tok, std::size_t last_tok) {
  if (out_.diagnostics.size() > kMaxDiagnostics) return;
  std::size_t b = 0, e = input_.size();
  if (first_tok < toks_.size()) b = toks_[first_tok].begin;
  if (last_tok > first_tok && last_tok - 1 < toks_.size())
    e = toks_[last_tok - 1].end;
  else if (first_tok < toks_.size())
    e = toks_[first_tok].end;
  out_.diagnostics.push_back({s, std::move(msg), b, e, code});
}

std::string Grammar::span_text(std::size_t first_tok, std::size_t last_tok) const {
  if (first_tok >= toks_.size() || last_tok <= first_tok) return {};
  const std::size_t b = toks_[first_tok].begin;
  const std::size_t e = toks_[std::min(last_tok, toks_.size()) - 1].end;
  return valid_utf8(input_.substr(b, e - b));
}

std::string Grammar::suggestion_for(const std::string& word) const {
  if (speculative_) return {};
  std::string s = nearest_word(word, scene_words_);
  return s.empty() ? std::string() : " Did you mean '" + s + "'?";
}

std::string Grammar::noun_suggestion_for(const std::string& word) const {
  if (speculative_) return {};
  auto it = state_.noun_suggestions.find(word);
  if (it == state_.noun_suggestions.end()) {
    // A word where a noun may stand may be a misspelt manner word or direction ("slowwly").
    it = state_.noun_suggestions.emplace(word, closest(word, {&state_.nouns, &modifier_words()})).first;
  }
  return it->second.empty() ? std::string() : " Did you mean '" + it->second + "'?";
}

const std::vector<std::string>& Grammar::modifier_words() const {
  static const std::vector<std::string> kWords = [&] {
    std::set<std::string> w;
    for (const std::string& m : lex_.manner.phrases())
      if (m.find(' ') == std::string::npos) w.insert(m);
    for (const auto& [d, angle] : lex_.directions) w.insert(d);
    for (const char* p : {"up", "down", "on", "off", "away", "out"}) w.insert(p);
    return std::vector<std::string>(w.begin(), w.end());
  }();
  return kWords;
}

std::string Grammar::word_suggestion(std::size_t i) const {
  if (speculative_ || i >= words_.size()) return {};
  const std::string s = closest(words_[i], {&modifier_words(), &state_.nouns});
  return s.empty() ? std::string() : " Did you mean '" + s + "'?";
}

void Grammar::remember(Referent r) {
  if (r.name.empty() && r.category.empty()) return;
  r.turn = state_.turn;
  auto& refs = state_.referents;
  refs.erase(std::remove_if(refs.begin(), refs.end(),
                            [&](const Referent& x) { return x.name == r.name && x.category == r.category; }),
             refs.end());
  refs.push_back(r);
  if (refs.size() > kMaxReferents) refs.erase(refs.begin());
}

par::Effort Grammar::base_effort(const std::string& agent) const {
  auto it = ctx_.agent_effort.find(agent);
  return it == ctx_.agent_effort.end() ? par::Effort{} : it->second;
}

bool Grammar::overlaps(const std::string& a, const std::string& b) const {
  const par::UPar* ua = actionary_.find(a);
  const par::UPar* ub = actionary_.find(b);
  if (!ua || !ub) return true;
  // Two attention actions aimed at different things compete for the eyes.
  if (ua->parent == "attend" && ub->parent == "attend") return true;
  // "walk to the door and watch the ball": an action that claims no body
  // resource runs beside one that does. Two bodily actions joined by "and" are
  // steps ("walk to the shelf and put it there"), even on different limbs: the
  // second usually needs where the first ends.
  return ua->resources != par::kNoResource && ub->resources != par::kNoResource;
}

std::string Grammar::find_agent(std::string_view word) const {
  for (const std::string& a : ctx_.agents)
    if (lower_equal(a, word)) return a;
  return {};
}

std::string Grammar::singular(const std::string& n) const {
  auto ends = [&](const char* s) {
    const std::size_t k = std::char_traits<char>::length(s);
    return n.size() > k && n.compare(n.size() - k, k, s) == 0;
  };
  if (ends("ies")) return n.substr(0, n.size() - 3) + "y";
  if (ends("ches") || ends("shes") || ends("xes") || ends("sses")) return n.substr(0, n.size() - 2);
  if (ends("s") && !ends("ss")) return n.substr(0, n.size() - 1);
  return n;
}

std::optional<std::pair<float, std::size_t>> Grammar::number_at(std::size_t i, std::size_t e) const {
  if (i >= e) return std::nullopt;
  if (toks_[i].kind == Token::Kind::Number) return std::make_pair(static_cast<float>(toks_[i].number), std::size_t{1});
  if (toks_[i].kind != Token::Kind::Word) return std::nullopt;
  auto m = lex_.numbers.match(words_, i);
  if (!m || i + m->second >= e) return std::nullopt;
  // A number word counts only before a unit: "one" alone is the anaphor ("the red one").
  if (!lex_.units.count(words_[i + m->second])) return std::nullopt;
  return std::make_pair(*m->first, m->second);
}

// ---------------------------------------------------------------- clauses

par::Condition Grammar::make_condition(par::ConditionKind kind, std::size_t b, std::size_t e) const {
  par::Condition c{kind, span_text(b, e), {}, {}};
  // The first noun phrase that names an agent or a scene object is the subject;
  // a word among that object's state values is the value ("turns green").
  // The words after a determiner are tried longest first, since a condition's
  // verb follows its noun phrase directly ("the crossing light turns green").
  for (std::size_t j = b; j < e && c.subject.empty(); ++j) {
    if (toks_[j].kind != Token::Kind::Word) continue;
    if (const std::string a = find_agent(words_[j]); !a.empty()) {
      c.subject = a;
      break;
    }
    if (!lex_.determiners.count(words_[j])) continue;
    for (std::size_t len = std::min<std::size_t>(kMaxNpWords, e - j - 1); len >= 1 && c.subject.empty(); --len) {
      NounPhrase np;
      np.first = j;
      np.last = j + 1 + len;
      bool words_only = true;
      for (std::size_t q = j + 1; q < j + 1 + len; ++q) words_only = words_only && toks_[q].kind == Token::Kind::Word;
      if (!words_only) continue;
      np.head = words_[j + len];
      for (std::size_t q = j + 1; q < j + len; ++q) np.adjectives.push_back(words_[q]);
      // Guesses: not worth a WordNet search or a suggestion each.
      const int budget = wordnet_budget_;
      wordnet_budget_ = 0;
      speculative_ = true;
      const Resolution r = resolve(np, current_agent_);
      speculative_ = false;
      wordnet_budget_ = budget;
      if (r.kind == Resolution::Kind::Resolved) c.subject = r.name;
      // "the light turns green": of the lights, the one that can be green.
      if (r.kind == Resolution::Kind::Ambiguous) {
        std::vector<std::string> fitting;
        for (world::ObjectId id : r.candidates) {
          const world::ObjectDesc& d = ctx_.world->get(id)->desc;
          bool fits = false;
          for (std::size_t q = b; q < e && d.state; ++q) fits = fits || contains(d.state->values, words_[q]);
          if (fits) fitting.push_back(d.name);
        }
        if (fitting.size() == 1) c.subject = fitting.front();
      }
    }
  }
  if (!c.subject.empty() && ctx_.world) {
    if (auto id = ctx_.world->find_by_name(c.subject)) {
      const world::ObjectDesc& d = ctx_.world->get(*id)->desc;
      for (std::size_t j = b; j < e && d.state && c.value.empty(); ++j)
        if (contains(d.state->values, words_[j])) c.value = words_[j];
    }
  }
  return c;
}

std::size_t Grammar::condition_text(std::size_t b, std::size_t e, std::string& text) const {
  std::size_t i = b;
  while (i < e) {
    if (toks_[i].kind == Token::Kind::Punct && toks_[i].text == ",") break;
    if (auto c = lex_.conjunctions.match(words_, i)) {
      if (*c->first == "then") break;
      if (*c->first == "and" && starts_clause(i + c->second, e)) break;
    }
    ++i;
  }
  text = span_text(b, i);
  return i;
}

void Grammar::remember_subject(const par::Condition& c) {
  if (c.subject.empty() || !ctx_.world) return;
  if (auto id = ctx_.world->find_by_name(c.subject)) remember({c.subject, ctx_.world->get(*id)->desc.category, true});
}

bool Grammar::comparative(std::size_t b, std::size_t e, const std::vector<std::string>& agents) {
  std::size_t i = b;
  std::vector<MannerMatch> said;
  while (i < e) {
    if (toks_[i].kind == Token::Kind::Punct || words_[i] == "and") {
      ++i;
      continue;
    }
    if (auto p = lex_.politeness.match(words_, i)) {
      i += p->second;
      continue;
    }
    MannerMatch mm = match_manner(lex_, words_, i);
    if (!mm.length) return false;
    said.push_back(mm);
    i += mm.length;
  }
  if (said.empty()) return false;
  // "faster", "a bit slower", "more gently": the last instruction again, so.
  std::vector<par::Par> again;
  for (const par::Par& p : state_.last)
    if (std::find(agents.begin(), agents.end(), p.agent) != agents.end() && p.action != "answer" &&
        p.action != "stop")
      again.push_back(p);
  if (again.empty()) {
    diag(Severity::Error, DiagnosticCode::Syntax,
         "'" + span_text(b, e) + "' than what? Nothing I was asked to do is under way; say, for example, 'walk " +
             said.front().phrase + "'.",
         b, e);
    return true;
  }
  for (par::Par p : again) {
    for (const MannerMatch& mm : said) {
      p.manner.words.push_back(mm.phrase);
      p.manner.effort = par::shifted(p.manner.effort, mm.shift);
      p.manner.speed = std::clamp(p.manner.speed * mm.speed, 0.2f, 3.0f);
    }
    p.instead = true;
    p.queued = false;
    p.text = span_text(b, e);
    out_.pars.push_back(std::move(p));
  }
  return true;
}

void Grammar::bind(Clause& c, par::Role role, const NounPhrase& np, const std::string& relation,
                   const std::string& agent) {
  c.bind_diag_begin = out_.diagnostics.size();
  Resolution r = resolve(np, agent);
  par::ObjectRef ref;
  ref.text = span_text(np.first, np.last);
  ref.category = r.category;
  ref.adjectives = np.adjectives;
  ref.relation = relation;
  if (!r.mapping.empty()) c.par.mapping += (c.par.mapping.empty() ? "" : "; ") + r.mapping;
  switch (r.kind) {
    case Resolution::Kind::Resolved:
      ref.resolved = r.name;
      remember({r.name, r.category, role == par::Role::Theme});
      break;
    case Resolution::Kind::Missing:
      if (r.absent) out_.absent.push_back(out_.diagnostics.size());
      diag(Severity::Error, DiagnosticCode::Reference, r.message, np.first, np.last);
      break;
    case Resolution::Kind::Ambiguous: {
      std::vector<std::string> names;
      for (world::ObjectId id : r.candidates) names.push_back(ctx_.world->get(id)->desc.name);
      bool same = true;
      for (world::ObjectId id : r.candidates) same = same && ctx_.world->get(id)->desc.category == r.category;
      const std::string noun = (r.category.empty() || !same) ? singular(np.head) : r.category;
      const std::size_t bb = np.first < toks_.size() ? toks_[np.first].begin : 0;
      const std::size_t ee = np.last > np.first ? toks_[np.last - 1].end : bb;
      c.ambiguities.push_back({c.par.objects.size(), names, which_question(noun, r.candidates), bb, ee});
      break;
    }
    case Resolution::Kind::Unchecked:
      // Without a world, "it" can still carry the category along.
      if (!ctx_.world && np.pronoun.empty() && !r.category.empty() && r.category != "place")
        remember({"", r.category, role == par::Role::Theme});
      break;
  }
  c.bind_diag_end = out_.diagnostics.size();
  c.par.objects.push_back({role, ref});
  c.last_np = np;
  c.last_binding = c.par.objects.size() - 1;
}

bool Grammar::elliptic(const Clause& prev, std::size_t& i, std::size_t e, Clause& out) {
  if (prev.par.objects.empty() || !prev.last_binding || !prev.ok) return false;
  NounPhrase np;
  const std::size_t k = noun_phrase(i, e, true, np, 0);
  if (k == i || (np.head.empty() && np.pronoun.empty())) return false;
  // "look at the ball, then the lamp": the same action on the new object.
  out = Clause{};
  out.par = prev.par;
  out.agents = prev.agents;
  out.shift = prev.shift;
  out.speed = prev.speed;
  out.verb_lemma = prev.verb_lemma;
  const par::RoleBinding old = out.par.objects[*prev.last_binding];
  out.par.objects.erase(out.par.objects.begin() + static_cast<long>(*prev.last_binding));
  const std::string agent = !out.agents.empty() ? out.agents.front() : current_agent_;
  bind(out, old.role, np, old.object.relation, agent);
  out.par.text = span_text(i, k);
  i = k;
  return true;
}

std::size_t Grammar::clause(std::size_t b, std::size_t e, Clause& c, const VerbMatch* implicit) {
  std::size_t i = b;
  c.par.action.clear();
  // Subject: "ben waves", "you walk", and the third person of motion
  // descriptions ("a person walks forward", "the old man sits down", "she
  // waves"), which is how text-to-motion users address the agent.
  for (int guard = 0; guard < 4 && i < e; ++guard) {
    // "… and right": in a verbless continuation a direction is not "right, …".
    if (implicit && lex_.directions.count(words_[i])) break;
    if (const std::size_t n = third_person_subject(i, e)) {
      std::size_t k = i + n;
      while (k > i && !(lex_.subject_nouns.count(words_[k - 1]) || lex_.subject_pronouns.count(words_[k - 1]))) --k;
      i = k;
      continue;
    }
    if (auto p = lex_.politeness.match(words_, i)) {
      i += p->second;
      continue;
    }
    if (const std::string a = find_agent(words_[i]);
        !a.empty() &&
        (match_verb(i + 1, e, false) || (i + 2 < e && lex_.is_copula(words_[i + 1]) && match_verb(i + 2, e, false)))) {
      c.agents = {a};
      ++i;
      continue;
    }
    if (words_[i] == "you" && i + 1 < e) {
      ++i;
      continue;
    }
    // "ava is walking to the table", "you are looking at the ball"
    if (lex_.is_copula(words_[i]) && i + 1 < e && (match_verb(i + 1, e, false) || unsupported_verb(i + 1, e))) {
      ++i;
      continue;
    }
    break;
  }
  if (auto m = lex_.cancel.match(words_, i)) {
    c.par.action = "stop";
    c.par.purpose = "cancel";
    c.par.mapping = "lexicon";
    c.par.text = span_text(i, i + m->second);
    return i + m->second;
  }
  if (i < e && ((words_[i] == "do" && i + 1 < e && words_[i + 1] == "not") || words_[i] == "never")) {
    c.negated = true;
    i += words_[i] == "never" ? 1 : 2;
  }
  const std::size_t text_begin = i;
  auto add_manner = [&](const MannerMatch& mm) {
    c.par.manner.words.push_back(mm.phrase);
    c.shift = {c.shift.space + mm.shift.space, c.shift.weight + mm.shift.weight, c.shift.time + mm.shift.time,
               c.shift.flow + mm.shift.flow};
    c.speed *= mm.speed;
    c.manner_shifts.push_back(mm.shift);
    c.manner_phrases.push_back(mm.phrase);
    c.manner_speeds.push_back(mm.speed);
  };
  for (int guard = 0; guard < 6 && i < e; ++guard) {
    if (words_[i] == "instead") {
      c.par.instead = true;
      ++i;
      continue;
    }
    if (toks_[i].kind == Token::Kind::Punct && toks_[i].text == ",") {
      ++i;
      continue;
    }
    // "slowly and carefully walk …": coordinated manner before the verb.
    if (!c.par.manner.words.empty() && (words_[i] == "and" || words_[i] == "but") &&
        match_manner(lex_, words_, i + 1).length) {
      ++i;
      continue;
    }
    MannerMatch mm = match_manner(lex_, words_, i);
    if (!mm.length) break;
    add_manner(mm);
    i += mm.length;
  }
  if (i < e && toks_[i].kind != Token::Kind::Word && !implicit) {
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected an action (a verb such as 'walk' or 'look at') before '" + toks_[i].text + "'.", i,
         i + 1);
    c.ok = false;
    return e;
  }
  // "keep looking at the ball", "start walking": the gerund is the action.
  if (i + 1 < e &&
      (words_[i] == "keep" || words_[i] == "continue" || words_[i] == "start" || words_[i] == "begin" ||
       words_[i] == "go" || words_[i] == "try") &&
      words_[i + 1].size() > 4 && words_[i + 1].compare(words_[i + 1].size() - 3, 3, "ing") == 0) {
    std::optional<VerbMatch> here = match_verb(i, e, false);
    if ((!here || here->length == 1) && match_verb(i + 1, e, false)) ++i;
  }
  std::optional<VerbMatch> verb = motion_idiom(i, e);
  if (!verb && implicit && !match_verb(i, e, false) && !unsupported_verb(i, e)) {
    verb = *implicit;
    verb->length = 0;
  }
  if (!verb) verb = match_verb(i, e, true);
  if (!verb) {
    c.ok = false;
    // Skip to the next clause boundary.
    while (i < e &&
           !(lex_.conjunctions.match(words_, i) && starts_clause(i + lex_.conjunctions.match(words_, i)->second, e)))
      ++i;
    return i;
  }
  const std::size_t verb_begin = i;
  c.par.action = verb->action->name;
  current_action_ = c.par.action;
  c.par.mapping = verb->mapping;
  c.verb_lemma = verb->lemma;
  c.verb = verb;
  if (!verb->frame_direction.empty()) {
    c.par.direction = verb->frame_direction;
    if (c.par.action == "turn") c.par.angle_rad = std::fabs(lex_.directions.count(verb->frame_direction)
                                                                ? lex_.directions.at(verb->frame_direction)
                                                                : 0.0f);
  }
  if (verb->frame_distance) c.par.distance_m = *verb->frame_distance;
  for (const std::string& phrase : verb->manner) {
    std::vector<std::string> pw;
    for (const Token& t : tokenize(phrase).tokens) pw.push_back(t.text);
    MannerMatch mm = match_manner(lex_, pw, 0);
    if (!mm.length) continue;
    // A verb's manner is a tendency, not an emphasis: half weight, so that
    // "dash" is Sudden without every gloss adverb stacking to the limits.
    mm.shift = {mm.shift.space * kVerbMannerWeight, mm.shift.weight * kVerbMannerWeight,
                mm.shift.time * kVerbMannerWeight, mm.shift.flow * kVerbMannerWeight};
    mm.speed = std::pow(mm.speed, kVerbMannerWeight);
    add_manner(mm);
    c.manner_shifts.pop_back();
    c.manner_phrases.pop_back();
    c.manner_speeds.pop_back();
  }
  i += verb->length;
  const bool turn_around = c.par.action == "turn" && verb->length > 0 &&
                           span_text(i - verb->length, i).find("around") != std::string::npos;

  // "stop walking", "stop looking at the ball": what to stop.
  if (c.par.action == "stop" && i < e && words_[i].size() > 4 &&
      words_[i].compare(words_[i].size() - 3, 3, "ing") == 0) {
    Clause sub;
    sub.agents = c.agents;
    const std::size_t k = clause(i, e, sub);
    if (sub.ok && !sub.par.action.empty()) {
      c.par.subactions.push_back(sub.par);
      i = k;
    }
  }

  const par::UPar* u_ptr = verb->action;
  auto bound = [&](par::Role r) { return c.par.object(r) != nullptr; };
  const std::string agent = !c.agents.empty()         ? c.agents.front()
                            : !current_agent_.empty() ? current_agent_
                            : !ctx_.addressee.empty() ? ctx_.addressee
                            : ctx_.agents.size() == 1 ? ctx_.agents.front()
                                                      : std::string();
  auto bind = [&](par::Role role, const NounPhrase& np, const std::string& relation) {
    this->bind(c, role, np, relation, agent);
  };
  // A modifier after an argument ("pick up the cup on the table") refines that argument.
  auto refine_last = [&](const std::string& relation, const NounPhrase& inner) {
    if (!c.last_np || !c.last_binding) return false;
    NounPhrase np = *c.last_np;
    if (np.modifiers.size() >= static_cast<std::size_t>(kMaxNpDepth)) {
      diag(Severity::Warning, DiagnosticCode::Ignored, "Too many place phrases on one object; ignored the rest.", inner.first, inner.last);
      return true;
    }
    np.modifiers.push_back({relation, {inner}});
    np.last = inner.last;
    const std::size_t at = *c.last_binding;
    const par::Role role = c.par.objects[at].role;
    const std::string rel = c.par.objects[at].object.relation;
    c.par.objects.erase(c.par.objects.begin() + static_cast<long>(at));
    c.ambiguities.erase(std::remove_if(c.ambiguities.begin(), c.ambiguities.end(),
                                       [&](const Clause::Ambiguity& a) { return a.binding == at; }),
                        c.ambiguities.end());
    for (Clause::Ambiguity& a : c.ambiguities)
      if (a.binding > at) --a.binding;
    // The unrefined argument's diagnostics are superseded by the refined one's.
    if (c.bind_diag_end == out_.diagnostics.size() && c.bind_diag_begin <= c.bind_diag_end)
      out_.diagnostics.resize(c.bind_diag_begin);
    bind(role, np, rel);
    return true;
  };
  auto first_open_role = [&]() -> std::optional<par::Role> {
    for (par::Role r : {par::Role::Theme, par::Role::Path, par::Role::Recipient, par::Role::Destination})
      if (u_ptr->takes(r) && !bound(r)) return r;
    return std::nullopt;
  };
  float angle_sign = c.par.direction == "right" ? -1.0f : 1.0f;
  // "stop by the fridge", "wait next to the sofa", "stand in front of the tv":
  // a place phrase after a verb of staying means going there first.
  const bool staying = c.par.action == "stop" || c.par.action == "wait" || c.par.action == "stand_up";
  auto go_there_first = [&]() {
    const par::UPar* go = actionary_.find("go");
    if (!go) return;
    if (c.par.action == "wait") {
      par::Par wait = c.par;
      wait.text = span_text(text_begin, verb_begin + verb->length);
      wait.objects.clear();
      c.coordinated.push_back(std::move(wait));
    }
    c.par.action = "go";
    u_ptr = go;
  };

  int guard = 0;
  while (i < e && ++guard < 256) {
    const Token& t = toks_[i];
    const std::string& w = words_[i];
    // Clause boundaries.
    if (t.kind == Token::Kind::Punct) {
      if (t.text == "," && (starts_clause(i + 1, e) || (i + 1 < e && lex_.conjunctions.match(words_, i + 1)))) break;
      ++i;
      continue;
    }
    // "walk to the table to pick up the cup": a purpose clause is the next step.
    if (purpose_at(i, e) && !(c.par.action == "say" && bound(par::Role::Recipient))) break;
    // "come here": the speaker's place; "wait here", "stop there": where the agent is.
    if ((w == "here" || w == "closer") && (i + 1 >= e || is_np_stop(i + 1, e))) {
      if (u_ptr->takes(par::Role::Destination) && !bound(par::Role::Destination) && u_ptr->parent == "locomote") {
        par::ObjectRef ref;
        ref.text = t.text;
        ref.category = "speaker";
        c.par.objects.push_back({par::Role::Destination, ref});
      }
      ++i;
      continue;
    }
    if (w == "there" && staying && c.par.objects.empty() && (i + 1 >= e || is_np_stop(i + 1, e))) {
      ++i;
      continue;
    }
    // "turn slightly to the left", "move forward a little": a degree word on its own.
    if (auto in = lex_.intensifiers.match(words_, i); in && !match_manner(lex_, words_, i).length) {
      const std::size_t k = i + in->second;
      if (k >= e || toks_[k].kind == Token::Kind::Punct || lex_.directions.count(words_[k]) ||
          lex_.prepositions.match(words_, k)) {
        i = k;
        continue;
      }
    }
    // "walk to the door turn left": a new verb after a complete phrase starts the next step.
    if (t.kind == Token::Kind::Word && (c.last_binding || !c.par.direction.empty()) && i > verb_begin + verb->length &&
        !lex_.prepositions.match(words_, i) && !lex_.is_particle(w) && !lex_.directions.count(w) &&
        !std::binary_search(state_.nouns.begin(), state_.nouns.end(), w) && actionary_.verbs().count(w) &&
        starts_clause(i, e))
      break;
    // A final "once" is one time, not "as soon as".
    if (w == "once" && (i + 1 >= e || toks_[i + 1].kind == Token::Kind::Punct)) {
      ++i;
      continue;
    }
    auto cj = lex_.conjunctions.match(words_, i);
    if (auto pp = lex_.prepositions.match(words_, i); cj && pp && pp->second > cj->second) cj.reset();
    if (cj) {
      const std::string& kind = *cj->first;
      // "slowly and carefully": coordinated manner words.
      if ((kind == "and" || kind == "but") && match_manner(lex_, words_, i + cj->second).length &&
          !starts_clause(i + cj->second, e)) {
        i += cj->second;
        continue;
      }
      if (kind == "and" && !starts_clause(i + cj->second, e) && c.last_binding && i + cj->second < e &&
          !lex_.conjunctions.match(words_, i + cj->second)) {
        // Coordinated noun phrases: the same action on each.
        NounPhrase np;
        const std::size_t k = noun_phrase(i + cj->second, e, true, np, 0);
        if (k > i + cj->second && (!np.head.empty() || !np.pronoun.empty())) {
          Clause copy;
          copy.par = c.par;
          const par::Role role = c.par.objects[*c.last_binding].role;
          const std::string rel = c.par.objects[*c.last_binding].object.relation;
          copy.par.objects.erase(copy.par.objects.begin() + static_cast<long>(*c.last_binding));
          Resolution r = resolve(np, agent);
          par::ObjectRef ref;
          ref.text = span_text(np.first, np.last);
          ref.category = r.category;
          ref.adjectives = np.adjectives;
          ref.relation = rel;
          if (r.kind == Resolution::Kind::Resolved) {
            ref.resolved = r.name;
            remember({r.name, r.category, role == par::Role::Theme});
          } else if (r.kind == Resolution::Kind::Missing) {
            diag(Severity::Error, DiagnosticCode::Reference, r.message, np.first, np.last);
          } else if (r.kind == Resolution::Kind::Ambiguous) {
            diag(Severity::Error, DiagnosticCode::Ambiguous, which_question(r.category, r.candidates) + " Name each object on its own.", np.first,
                 np.last);
          }
          copy.par.objects.push_back({role, ref});
          copy.par.text = span_text(i + cj->second, k);
          c.coordinated.push_back(copy.par);
          i = k;
          continue;
        }
      }
      break;
    }
    // A separated particle completes the verb: "pick the cup up", "turn the lamp on".
    if (t.kind == Token::Kind::Word && lex_.is_particle(w) && c.last_binding) {
      if (const par::UPar* up = actionary_.find_verb(c.verb_lemma + " " + w)) {
        if (i + 1 >= e || is_np_stop(i + 1, e)) {
          if (up->name != c.par.action) {
            c.par.action = up->name;
            // "turn the lamp off": the object taken as turn's destination is turn_off's theme.
            for (par::RoleBinding& rb : c.par.objects)
              if (!up->takes(rb.role) && up->takes(par::Role::Theme) && !c.par.object(par::Role::Theme)) {
                rb.role = par::Role::Theme;
                rb.object.relation.clear();
              }
            u_ptr = up;
          }
          ++i;
          continue;
        }
      }
    }
    if (MannerMatch mm = match_manner(lex_, words_, i); mm.length) {
      add_manner(mm);
      i += mm.length;
      continue;
    }
    if (w == "instead") {
      c.par.instead = true;
      ++i;
      // "instead of the door": the alternative given up names nothing to do.
      if (i < e && words_[i] == "of") {
        NounPhrase dropped;
        i = noun_phrase(i + 1, e, true, dropped, 0);
      }
      continue;
    }
    if (lex_.skip_words.count(w) ||
        (w == "too" && (i + 1 >= e || toks_[i + 1].kind == Token::Kind::Punct))) {
      ++i;
      continue;
    }
    if (t.kind == Token::Kind::Quote) {
      par::ObjectRef ref;
      ref.text = t.text;
      ref.category = "utterance";
      c.par.objects.push_back({par::Role::Theme, ref});
      ++i;
      continue;
    }
    // Repetition: "twice", "three times".
    if (w == "twice" || w == "thrice") {
      c.repeat = w == "twice" ? 2 : 3;
      ++i;
      continue;
    }
    if (i + 1 < e && (words_[i + 1] == "times" || words_[i + 1] == "time") &&
        (toks_[i].kind == Token::Kind::Number || lex_.numbers.match(words_, i))) {
      const float n = toks_[i].kind == Token::Kind::Number ? static_cast<float>(toks_[i].number)
                                                           : *lex_.numbers.match(words_, i)->first;
      if (n >= 1.0f && n <= static_cast<float>(kMaxRepeat) && n == std::floor(n)) {
        c.repeat = static_cast<int>(n);
      } else {
        diag(Severity::Error, DiagnosticCode::Range,
             "Expected between 1 and " + std::to_string(kMaxRepeat) + " times, not '" + span_text(i, i + 2) + "'.", i,
             i + 2);
      }
      i += 2;
      continue;
    }
    // Quantities: "3 meters", "for 5 seconds", "90 degrees".
    if (auto num = number_at(i, e)) {
      std::size_t k = i + num->second;
      const float v = num->first;
      auto unit = k < e ? lex_.units.find(words_[k]) : lex_.units.end();
      if (unit == lex_.units.end()) {
        const bool angle_like = c.par.action == "turn";
        if (angle_like) {
          c.par.angle_rad = v * kPi / 180.0f;
          diag(Severity::Warning, DiagnosticCode::Assumed, "No unit given: taking " + t.text + " as degrees.", i, k);
        } else if (u_ptr->resources & par::kLegs) {
          c.par.distance_m = v;
          diag(Severity::Warning, DiagnosticCode::Assumed, "No unit given: taking " + t.text + " as metres.", i, k);
        } else {
          diag(Severity::Warning, DiagnosticCode::Ignored, "Ignored the number '" + t.text + "': it fits nothing here.", i, k);
        }
        i = k;
        continue;
      }
      const float value = v * unit->second.scale;
      ++k;
      if (!(value >= 0.0f)) {
        diag(Severity::Error, DiagnosticCode::Range, "Expected a positive quantity, not '" + span_text(i, k) + "'.", i, k);
      } else if (unit->second.kind == UnitKind::Distance) {
        if (value > kMaxDistanceM)
          diag(Severity::Error, DiagnosticCode::Range, "The distance '" + span_text(i, k) + "' is out of range (at most 1000 m).", i, k);
        else
          c.par.distance_m = value;
      } else if (unit->second.kind == UnitKind::Duration) {
        if (value > kMaxDurationS)
          diag(Severity::Error, DiagnosticCode::Range, "The duration '" + span_text(i, k) + "' is out of range (at most 1 hour).", i, k);
        else
          c.par.duration_s = value;
      } else {
        if (value > kMaxAngleRad)
          diag(Severity::Error, DiagnosticCode::Range, "The angle '" + span_text(i, k) + "' is out of range (at most ten turns).", i, k);
        else
          c.par.angle_rad = value;
      }
      i = k;
      continue;
    }
    if (auto d = lex_.directions.find(w);
        d != lex_.directions.end() && (i + 1 >= e || is_np_stop(i + 1, e) || lex_.directions.count(words_[i + 1]))) {
      std::string dir = w;
      if (dir == "backward" || dir == "backwards") dir = "back";
      if (dir == "forwards" || dir == "ahead" || dir == "straight") dir = "forward";
      c.par.direction = dir;
      if (dir == "right") angle_sign = -1.0f;
      if (c.par.action == "turn" && !c.par.angle_rad) c.par.angle_rad = std::fabs(d->second);
      ++i;
      continue;
    }
    // "tell ben to walk to the table": the instruction is for ben.
    if (c.par.action == "say" && w == "to" && bound(par::Role::Recipient) &&
        c.par.object(par::Role::Recipient)->category == "agent" && starts_clause(i + 1, e)) {
      Clause relayed;
      relayed.agents = {c.par.object(par::Role::Recipient)->resolved};
      const std::size_t k = clause(i + 1, e, relayed);
      c = std::move(relayed);
      return k;
    }
    // Prepositional phrases.
    if (auto prep = lex_.prepositions.match(words_, i)) {
      std::size_t j = i + prep->second;
      const std::string pw = span_text(i, j);
      std::string p;
      for (std::size_t q = i; q < j; ++q) p += (q > i ? " " : "") + words_[q];
      // "to 2 0 3": a location in metres.
      if ((p == "to" || p == "toward" || p == "towards") && j < e && toks_[j].kind == Token::Kind::Number) {
        std::vector<float> xs;
        std::size_t k = j;
        while (k < e && xs.size() < 3) {
          if (toks_[k].kind == Token::Kind::Number)
            xs.push_back(static_cast<float>(toks_[k].number));
          else if (!(toks_[k].kind == Token::Kind::Punct &&
                     (toks_[k].text == "," || toks_[k].text == "(" || toks_[k].text == ")")))
            break;
          ++k;
        }
        if (k < e && toks_[k].kind == Token::Kind::Punct && toks_[k].text == ")") ++k;
        if (xs.size() == 3)
          c.par.location = std::array<float, 3>{xs[0], xs[1], xs[2]};
        else if (xs.size() == 2)
          c.par.location = std::array<float, 3>{xs[0], 0.0f, xs[1]};
        if (xs.size() >= 2) {
          bool bad = false;
          for (float x : xs) bad = bad || !(std::fabs(x) <= kMaxDistanceM);
          if (bad) {
            c.par.location.reset();
            diag(Severity::Error, DiagnosticCode::Range, "The location is out of range (each coordinate at most 1000 m).", j, k);
          }
          i = k;
          continue;
        }
      }
      if ((p == "for" || p == "by") && number_at(j, e)) {
        i = j;
        continue;
      }
      // "come over here": the preposition only colours "here".
      if (j < e && (words_[j] == "here" || words_[j] == "there") && (p == "over" || p == "around" || p == "in")) {
        i = j;
        continue;
      }
      // "to the left", "to your right"
      {
        std::size_t k = j;
        if (k < e && (words_[k] == "the" || lex_.is_possessive(words_[k]))) ++k;
        if (k < e && lex_.directions.count(words_[k]) && (k + 1 >= e || is_np_stop(k + 1, e))) {
          i = k;
          continue;
        }
      }
      par::Role role = *prep->first;
      std::string relation;
      if (auto rel = lex_.relations.match(words_, i); rel && rel->second == prep->second) relation = *rel->first;
      const std::string& a = c.par.action;
      if (p == "at")
        role = at_is_theme(a) ? par::Role::Theme : (to_is_recipient(a) ? par::Role::Recipient : par::Role::Destination);
      if (p == "to" || p == "toward" || p == "towards") {
        if (to_is_recipient(a))
          role = par::Role::Recipient;
        else if (at_is_theme(a))
          role = par::Role::Theme;
      }
      if (p == "for" && !(a == "look_for" || a == "wait")) {
        diag(Severity::Error, DiagnosticCode::Syntax,
             "I understood '" + span_text(text_begin, i) + "' but not '" + pw +
                 " …': I only understand 'for' with a duration here ('for 5 seconds').",
             i, j);
        c.ok = false;
        role = par::Role::Theme;
      }
      // "look in the fridge", "look under the bed": what is looked at.
      if (u_ptr->parent == "attend" && u_ptr->takes(par::Role::Theme) && !bound(par::Role::Theme) &&
          (p == "in" || p == "into" || p == "inside" || p == "under" || p == "behind" || p == "through"))
        role = par::Role::Theme;
      if (staying && role == par::Role::Destination && !relation.empty() && c.par.objects.empty()) {
        go_there_first();
      }
      // "drop the sponge in the bin": dropping somewhere is putting it there.
      if (role == par::Role::Destination && c.par.action == "drop" && c.par.object(par::Role::Theme)) {
        if (const par::UPar* put = actionary_.find("put")) {
          u_ptr = put;
          c.par.action = "put";
        }
      }
      // "bring the cup to the table": given to a thing, not a person, it is carried there.
      if (role == par::Role::Recipient && c.par.action == "give" && (p == "to" || p == "into" || p == "onto")) {
        NounPhrase peek;
        noun_phrase(j, e, true, peek, 0);
        const auto pro = lex_.pronouns.match(words_, j);
        const bool person = !find_agent(peek.head).empty() || (pro && (*pro->first == "speaker" || *pro->first == "agent"));
        if (!person && peek.pronoun.empty() && !peek.head.empty()) {
          if (const par::UPar* carry = actionary_.find("carry")) {
            u_ptr = carry;
            c.par.action = "carry";
            role = par::Role::Destination;
            if (auto rel = lex_.relations.match(words_, i); rel && rel->second == prep->second) relation = *rel->first;
          }
        }
      }
      if (role == par::Role::Theme || role == par::Role::Recipient) relation.clear();
      NounPhrase np;
      const bool open_dest = u_ptr->takes(par::Role::Destination) && !bound(par::Role::Destination);
      const std::size_t k = noun_phrase(j, e, !open_dest || role == par::Role::Destination, np, 0);
      if ((k == j || (np.head.empty() && np.pronoun.empty())) && j < e && lex_.prepositions.match(words_, j) &&
          j + lex_.prepositions.match(words_, j)->second < e) {
        // "walk over to the chair": the first preposition only colours the second.
        i = j;
        continue;
      }
      if (k == j || (np.head.empty() && np.pronoun.empty())) {
        diag(Severity::Error, DiagnosticCode::Syntax, "Expected an object after '" + pw + "'.", i, j);
        i = j;
        continue;
      }
      // A place phrase the action has no slot for, or a second one, refines the
      // argument before it ("look at the cup on the table").
      // "take the ball to the table", "move the chair to the door": an object
      // taken somewhere is carried (graspable) or pushed.
      if (role == par::Role::Destination && !u_ptr->takes(role) && c.par.object(par::Role::Theme) &&
          (c.par.action == "pick_up" || c.par.action == "reach_for") && (p == "to" || p == "into" || p == "onto")) {
        u_ptr = actionary_.find("carry");
        c.par.action = "carry";
      }
      if (role == par::Role::Destination && c.par.action == "go" && c.verb_lemma == "move" &&
          c.par.object(par::Role::Path) && !c.par.object(par::Role::Path)->resolved.empty() && ctx_.world) {
        for (par::RoleBinding& rb : c.par.objects) {
          if (rb.role != par::Role::Path) continue;
          const auto id = ctx_.world->find_by_name(rb.object.resolved);
          const bool graspable = id && (ctx_.world->get(*id)->desc.flags & world::kGraspable);
          c.par.action = graspable ? "carry" : "push";
          u_ptr = actionary_.find(c.par.action);
          rb.role = par::Role::Theme;
        }
      }
      // "stand up from the chair": a posture names what it leaves.
      const bool fits = (u_ptr->takes(role) || (role == par::Role::Source && u_ptr->parent == "posture")) && !bound(role);
      // "with his right hand": the body part that does it, not a scene object.
      if (role == par::Role::Instrument && lex_.body_parts.count(np.head)) {
        par::ObjectRef ref;
        ref.text = span_text(np.first, np.last);
        ref.category = "body_part";
        c.par.objects.push_back({par::Role::Instrument, ref});
        i = k;
        continue;
      }
      if (!fits && !relation.empty() && refine_last(relation, np)) {
        i = k;
        continue;
      }
      if (!fits) {
        if (role == par::Role::Instrument) {
          bind(role, np, relation);
        } else if (u_ptr->takes(role)) {
          diag(Severity::Error, DiagnosticCode::Syntax,
               "I understood '" + span_text(text_begin, i) + "' but not '" + span_text(i, k) + "': it already has a " +
                   par::to_string(role) + "; one at a time.",
               i, k);
          c.ok = false;
        } else {
          // Never act on a misreading: the words name something the action has no place for.
          diag(Severity::Error, DiagnosticCode::Syntax,
               "I understood '" + span_text(text_begin, i) + "' but not '" + span_text(i, k) + "': '" +
                   spaced(c.par.action) + "' has no place for it.",
               i, k);
          c.ok = false;
        }
        i = k;
        continue;
      }
      bind(role, np, relation);
      i = k;
      continue;
    }
    // say/tell: the words are the message.
    if ((c.par.action == "say" || c.par.action == "answer") && !c.par.object(par::Role::Theme)) {
      if (!find_agent(w).empty() && !bound(par::Role::Recipient)) {
        NounPhrase np;
        i = noun_phrase(i, e, false, np, 0);
        bind(par::Role::Recipient, np, "");
        continue;
      }
      std::size_t k = i;
      while (k < e && !(words_[k] == "to" && k + 1 < e && !find_agent(words_[k + 1]).empty()) &&
             !(lex_.conjunctions.match(words_, k) && starts_clause(k + lex_.conjunctions.match(words_, k)->second, e)))
        ++k;
      par::ObjectRef ref;
      ref.text = span_text(i, k);
      ref.category = "utterance";
      c.par.objects.push_back({par::Role::Theme, ref});
      i = k;
      continue;
    }
    // "waves her left hand", "nods his head": the body part that moves.
    if (lex_.is_possessive(w)) {
      std::size_t k = i + 1;
      while (k < e && k < i + 4 && toks_[k].kind == Token::Kind::Word && !lex_.body_parts.count(words_[k])) ++k;
      if (k < e && lex_.body_parts.count(words_[k])) {
        par::ObjectRef ref;
        ref.text = span_text(i, k + 1);
        ref.category = "body_part";
        c.par.objects.push_back({par::Role::Instrument, ref});
        i = k + 1;
        continue;
      }
    }
    // A bare noun phrase fills the action's next open role.
    if (!is_np_stop(i, e) || lex_.pronouns.match(words_, i) || lex_.determiners.count(w)) {
      NounPhrase np;
      // "drop the lettuce on the counter" puts it there (see the prepositions).
      const bool open_dest =
          (u_ptr->takes(par::Role::Destination) || c.par.action == "drop") && !bound(par::Role::Destination);
      std::optional<par::Role> role = first_open_role();
      if (auto pr = lex_.pronouns.match(words_, i);
          pr && *pr->first == "place" && u_ptr->takes(par::Role::Destination) && !bound(par::Role::Destination))
        role = par::Role::Destination;
      // "give ben the cup": an agent before another noun phrase is the recipient.
      // So is "me", "him", "her" there: "bring me the ball".
      const auto pro = lex_.pronouns.match(words_, i);
      const bool person =
          !find_agent(w).empty() || (pro && (*pro->first == "speaker" || *pro->first == "agent") && pro->second == 1);
      if (u_ptr->takes(par::Role::Recipient) && !bound(par::Role::Recipient) && person && i + 1 < e &&
          !is_np_stop(i + 1, e) && !lex_.conjunctions.match(words_, i + 1))
        role = par::Role::Recipient;
      else if (u_ptr->takes(par::Role::Recipient) && !bound(par::Role::Recipient) && person && i + 1 < e &&
               lex_.determiners.count(words_[i + 1]))
        role = par::Role::Recipient;
      std::string frame_relation;
      if (verb->frame_role && u_ptr == verb->action && !bound(*verb->frame_role) && !person) {
        role = verb->frame_role;
        frame_relation = verb->frame_relation;
      }
      const std::size_t k = noun_phrase(i, e, !open_dest || role == par::Role::Destination, np, 0);
      if (k == i) {
        diag(Severity::Error, DiagnosticCode::UnknownWord,
             "I understood '" + span_text(text_begin, i) + "' but not '" + t.text + "'." + suggestion_for(w), i, i + 1);
        c.ok = false;
        ++i;
        continue;
      }
      // "waves his right hand", "nods his head": the body part that moves.
      if (lex_.body_parts.count(np.head) && np.first < np.last && lex_.is_possessive(words_[np.first])) {
        par::ObjectRef ref;
        ref.text = span_text(np.first, np.last);
        ref.category = "body_part";
        c.par.objects.push_back({par::Role::Instrument, ref});
        i = k;
        continue;
      }
      if (!role) {
        diag(Severity::Error, DiagnosticCode::Syntax,
             "I understood '" + span_text(text_begin, i) + "' but not '" + span_text(i, k) + "': '" +
                 spaced(c.par.action) + "' takes no more objects.",
             i, k);
        c.ok = false;
        i = k;
        continue;
      }
      bind(*role, np, frame_relation);
      i = k;
      continue;
    }
    diag(Severity::Error, DiagnosticCode::UnknownWord,
         "I understood '" + span_text(text_begin, i) + "' but not '" + t.text + "'." + word_suggestion(i), i, i + 1);
    c.ok = false;
    ++i;
  }
  if (c.par.angle_rad) {
    c.par.angle_rad = std::fabs(*c.par.angle_rad) * angle_sign;
  } else if (turn_around) {
    c.par.angle_rad = kPi;
  }
  c.par.text = span_text(text_begin, i);
  // Required roles; a verb ending in a preposition ("look at") needs its object too.
  std::vector<par::Role> required = u_ptr->required_roles;
  if (required.empty() && c.par.objects.empty() && c.par.direction.empty() && verb->length > 1 &&
      lex_.prepositions.contains(words_[verb_begin + verb->length - 1]) &&
      !lex_.is_particle(words_[verb_begin + verb->length - 1]) && !u_ptr->roles.empty())
    required.push_back(u_ptr->roles.front());
  for (par::Role r : required) {
    // "point to the left", "reach forward": a direction is what is aimed at.
    if (!bound(r) && r == par::Role::Theme && !c.par.direction.empty() &&
        (u_ptr->parent == "gesture" || u_ptr->parent == "attend" || c.par.action == "reach_for"))
      continue;
    if (!bound(r)) {
      std::string words = span_text(verb_begin, verb_begin + verb->length);
      if (verb->length > 0 && !c.verb_lemma.empty())
        words = c.verb_lemma + words.substr(std::min(words.size(), toks_[verb_begin].end - toks_[verb_begin].begin));
      diag(Severity::Error, DiagnosticCode::Syntax,
           "What should I " + words + "? Say, for example, '" + words + " the " +
               (r == par::Role::Recipient ? std::string("ben") : std::string("table")) + "'.",
           text_begin, i);
      c.ok = false;
    }
  }
  // Contradictory manner words pull one factor both ways.
  for (std::size_t a = 0; a < c.manner_shifts.size(); ++a) {
    for (std::size_t bb = a + 1; bb < c.manner_shifts.size(); ++bb) {
      const par::Effort& x = c.manner_shifts[a];
      const par::Effort& y = c.manner_shifts[bb];
      const float fx[4] = {x.space, x.weight, x.time, x.flow};
      const float fy[4] = {y.space, y.weight, y.time, y.flow};
      const float sx = c.manner_speeds[a], sy = c.manner_speeds[bb];
      const bool speeds_clash = (sx <= 0.7f && sy >= 1.3f) || (sy <= 0.7f && sx >= 1.3f);
      for (int f = 0; f < 4; ++f) {
        if (speeds_clash || (fx[f] * fy[f] < 0.0f && std::fabs(fx[f]) >= 0.4f && std::fabs(fy[f]) >= 0.4f)) {
          diag(Severity::Warning, DiagnosticCode::Other,
               "'" + c.manner_phrases[a] + "' and '" + c.manner_phrases[bb] +
                   "' pull against each other; their effects partly cancel.",
               text_begin, i);
          f = 4;
          a = bb = c.manner_shifts.size();
        }
      }
    }
  }
  return i;
}

// ---------------------------------------------------------------- sentences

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

void Grammar::body(std::size_t b, std::size_t e, const std::vector<std::string>& agents) {
  current_agent_ = agents.empty() ? std::string() : agents.front();
  const std::size_t diagnostics_before = out_.diagnostics.size();
  std::vector<Clause> clauses;
  std::optional<par::Condition> carried;  // "when the light turns green, …"
  bool next_queued = false;
  bool link_and = false;
  std::size_t i = b;
  auto comma = [&](std::size_t k) { return k < e && toks_[k].kind == Token::Kind::Punct && toks_[k].text == ","; };
  if (comparative(b, e, agents)) return;
  // "At the bottom, turn right": a place phrase before the clause it locates.
  struct LeadingPlace {
    NounPhrase np;
    std::string relation;
  };
  std::optional<LeadingPlace> leading;
  while (i < e && clauses_ < kMaxClauses) {
    // "… to pick up the keys", "in order to …": the purpose is the next step.
    if (const std::size_t n = purpose_at(i, e); n && !clauses.empty()) {
      next_queued = true;
      i += n;
      continue;
    }
    if (auto prep = lex_.prepositions.match(words_, i); prep && clauses.empty() && !leading) {
      auto rel = lex_.relations.match(words_, i);
      NounPhrase np;
      const std::size_t k = noun_phrase(i + prep->second, e, true, np, 0);
      if (rel && rel->second == prep->second && k > i + prep->second && !np.head.empty() &&
          (comma(k) || (k < e && starts_clause(k, e)))) {
        leading = LeadingPlace{np, *rel->first};
        i = comma(k) ? k + 1 : k;
        continue;
      }
    }
    // Leading subordinate clause.
    if (auto cj = lex_.conjunctions.match(words_, i)) {
      const std::string& kind = *cj->first;
      if (kind == "then" || kind == "and" || kind == "but") {
        next_queued = next_queued || kind == "then";
        link_and = link_and || kind != "then";
        i += cj->second;
        continue;
      }
      if (kind == "when" || kind == "until" || kind == "while" ||
          (kind == "after" && !starts_clause(i + cj->second, e)) || kind == "before") {
        std::string text;
        const std::size_t k = condition_text(i + cj->second, e, text);
        // "before the light turns red" is a deadline: until it does.
        par::ConditionKind ck = kind == "when"                        ? par::ConditionKind::When
                                : kind == "until" || kind == "before" ? par::ConditionKind::Until
                                : kind == "while"                     ? par::ConditionKind::While
                                                                      : par::ConditionKind::After;
        if (text.empty()) {
          diag(Severity::Error, DiagnosticCode::Syntax, "Expected a condition after '" + span_text(i, i + cj->second) + "'.", i,
               i + cj->second);
        } else if (clauses.empty()) {
          carried = make_condition(ck, i + cj->second, k);
          remember_subject(*carried);
        } else {
          clauses.back().par.conditions.push_back(make_condition(ck, i + cj->second, k));
        }
        i = comma(k) ? k + 1 : k;
        continue;
      }
      if (kind == "after") {
        // "after you pick up the cup, walk to the door": that clause comes first.
        Clause first;
        ++clauses_;
        i = clause(i + cj->second, e, first);
        if (comma(i)) ++i;
        first.par.queued = next_queued;
        clauses.push_back(std::move(first));
        next_queued = true;
        continue;
      }
      if (kind == "or") {
        diag(Severity::Error, DiagnosticCode::Syntax, "Tell me one thing to do, not alternatives joined by 'or'.", i, i + cj->second);
        return;
      }
      i += cj->second;
      continue;
    }
    if (comma(i)) {
      // "walk to the door, open it": a comma joins steps like "and".
      link_and = true;
      ++i;
      continue;
    }
    // Two steps run together without a connective are steps all the same.
    if (!clauses.empty() && !next_queued) link_and = true;
    Clause c;
    ++clauses_;
    std::size_t k = i;
    const bool continuation = !clauses.empty() && !starts_clause(i, e);
    // "go around the corner and down the hallway", "step forward and then back":
    // a phrase without a verb reuses the one before.
    const bool verbless = continuation && clauses.back().ok && clauses.back().verb &&
                          toks_[i].kind == Token::Kind::Word &&
                          (lex_.prepositions.match(words_, i) || lex_.directions.count(words_[i]) ||
                           words_[i] == "down" || words_[i] == "up");
    if (verbless) {
      const VerbMatch prev = *clauses.back().verb;
      c.agents = clauses.back().agents;
      k = clause(i, e, c, &prev);
    } else if (continuation && elliptic(clauses.back(), k, e, c)) {
      // c is the previous action on a new object.
    } else if (clauses.empty() && (next_queued || link_and) && !starts_clause(i, e) && [&] {
                 // "then the sofa" after "walk to the table": the last instruction's action.
                 for (auto it = state_.last.rbegin(); it != state_.last.rend(); ++it) {
                   if (std::find(agents.begin(), agents.end(), it->agent) == agents.end()) continue;
                   Clause prev;
                   prev.par = *it;
                   prev.par.conditions.clear();
                   prev.agents = {it->agent};
                   for (std::size_t o = 0; o < prev.par.objects.size(); ++o)
                     if (prev.par.objects[o].role != par::Role::Instrument) prev.last_binding = o;
                   return prev.last_binding.has_value() && elliptic(prev, k, e, c);
                 }
                 return false;
               }()) {
      c.par.queued = true;
    } else {
      k = clause(i, e, c);
    }
    if (leading) {
      // It names where the action happens when the action has a place for
      // one ("turn right at the bottom"); otherwise it only sets the scene.
      const par::UPar* u = actionary_.find(c.par.action);
      if (c.ok && u && u->takes(par::Role::Destination) && !c.par.object(par::Role::Destination)) {
        bind(c, par::Role::Destination, leading->np, leading->relation,
             !c.agents.empty() ? c.agents.front() : current_agent_);
      }
      leading.reset();
    }
    if (k == i) {
      ++i;
      continue;
    }
    i = k;
    if (carried) {
      c.par.conditions.push_back(*carried);
      carried.reset();
    }
    if (next_queued)
      c.par.queued = true;
    else if (link_and && !clauses.empty())
      c.par.queued = overlaps(clauses.back().par.action, c.par.action);
    next_queued = false;
    link_and = false;
    // Trailing connective decides how the following clause relates.
    if (i < e) {
      std::size_t j = comma(i) ? i + 1 : i;
      if (auto cj = lex_.conjunctions.match(words_, j)) {
        const std::string& kind = *cj->first;
        if (kind == "after" && starts_clause(j + cj->second, e)) {
          // "walk to the door after you pick up the cup": the second runs first.
          Clause before;
          ++clauses_;
          i = clause(j + cj->second, e, before);
          before.par.queued = c.par.queued;
          c.par.queued = true;
          clauses.push_back(std::move(before));
          clauses.push_back(std::move(c));
          continue;
        }
        if (kind == "while" && starts_clause(j + cj->second, e)) {
          Clause during;
          ++clauses_;
          i = clause(j + cj->second, e, during);
          c.par.conditions.push_back({par::ConditionKind::While, during.par.text, {}, {}});
          during.par.queued = c.par.queued;
          clauses.push_back(std::move(c));
          clauses.push_back(std::move(during));
          continue;
        }
        if (kind == "before" && starts_clause(j + cj->second, e)) {
          next_queued = true;
          i = j + cj->second;
        }
      }
    }
    clauses.push_back(std::move(c));
  }
  if (clauses.empty() && out_.diagnostics.size() == diagnostics_before)
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected an instruction, such as 'walk to the table'.", b, e);
  // Emit one Par per clause (and coordinated object) per agent.
  for (Clause& c : clauses) {
    if (!c.ok || c.par.action.empty()) continue;
    // Urgency words raise the priority: the scheduler may interrupt for it.
    for (const std::string& w : c.par.manner.words)
      if (w == "immediately" || w == "right away" || w == "at once" || w == "urgently" || w == "in a hurry")
        c.par.priority = 1;
    std::vector<par::Par> group{c.par};
    for (par::Par& p : c.coordinated) {
      p.queued = true;
      group.push_back(p);
    }
    for (int k = 1; k < c.repeat; ++k) {
      group.push_back(c.par);
      group.back().queued = true;
    }
    const std::vector<std::string>& who = !c.agents.empty() ? c.agents : agents;
    for (std::size_t g = 0; g < group.size(); ++g) {
      for (const std::string& a : who) {
        par::Par p = group[g];
        p.agent = a;
        p.manner.effort = par::shifted(base_effort(a), c.shift);
        p.manner.speed = std::clamp(c.speed, 0.2f, 3.0f);
        if (c.negated) {
          par::Par inner = p;
          p = par::Par{};
          p.action = "stop";
          p.agent = a;
          p.purpose = "avoid";
          p.text = inner.text;
          p.mapping = "lexicon";
          p.manner.effort = base_effort(a);
          p.subactions.push_back(std::move(inner));
        } else if (g == 0) {
          for (const Clause::Ambiguity& amb : c.ambiguities)
            slots_.push_back({out_.pars.size(), amb.binding, amb.candidates, amb.question, amb.begin, amb.end});
        }
        out_.pars.push_back(std::move(p));
      }
    }
  }
}

void Grammar::sentence(std::size_t b, std::size_t e, bool question_mark) {
  std::size_t i = b;
  // Greetings and fillers before the vocative: "hey ava, …", "ok ben: …".
  while (i < e && lex_.greetings.count(words_[i])) ++i;
  std::vector<std::string> agents;
  auto punct = [&](std::size_t k) {
    return k < e && toks_[k].kind == Token::Kind::Punct && (toks_[k].text == "," || toks_[k].text == ":");
  };
  // "Generate a motion of …", "a video of …": a text-to-motion prompt, not an instruction.
  if (auto pw = lex_.prompt_wrappers.match(words_, i); pw && find_agent(words_[i]).empty()) {
    diag(Severity::Error, DiagnosticCode::Unsupported,
         "'" + span_text(i, i + pw->second) +
             "' reads like a prompt for a motion generator. I act out instructions: say what to do, for example "
             "'walk forward and wave'.",
         i, i + pw->second);
    return;
  }
  // Vocatives: "ava,", "ava and ben:", "both of you,", "everyone,".
  if (auto g = lex_.vocative_groups.match(words_, i); g && (punct(i + g->second) || starts_clause(i + g->second, e))) {
    agents = ctx_.agents;
    if (agents.empty()) diag(Severity::Error, DiagnosticCode::UnknownAgent, "There is no one here to address.", i, i + g->second);
    i += g->second;
    if (punct(i)) ++i;
  } else if (i < e && !find_agent(words_[i]).empty()) {
    std::size_t k = i;
    std::vector<std::string> names;
    while (k < e && !find_agent(words_[k]).empty()) {
      names.push_back(find_agent(words_[k]));
      ++k;
      if (k < e && (words_[k] == "and" || (toks_[k].text == "," && k + 1 < e && !find_agent(words_[k + 1]).empty())))
        ++k;
      else
        break;
    }
    if (punct(k) || starts_clause(k, e)) {
      agents = names;
      i = punct(k) ? k + 1 : k;
    }
  } else if (i + 1 < e && punct(i + 1) && toks_[i].kind == Token::Kind::Word && !ctx_.agents.empty() &&
             !is_known_word(i) && !match_verb(i, e, false)) {
    // "carl, walk …" with no carl here.
    const std::string near = nearest_word(words_[i], [&] {
      std::vector<std::string> v;
      for (const std::string& a : ctx_.agents) {
        std::string l = a;
        for (char& ch : l)
          if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
        v.push_back(l);
      }
      return v;
    }());
    diag(Severity::Error, DiagnosticCode::UnknownAgent,
         "There is no one called '" + toks_[i].text + "' here." +
             (near.empty() ? " I can talk to: " + join(ctx_.agents, ", ") + "." : " Did you mean '" + near + "'?"),
         i, i + 1);
    return;
  }
  // Trailing vocative: "walk to the table, ava", and without the comma after a
  // noun ("walk to the table ava"), where a name cannot be an object.
  if (agents.empty() && e >= i + 2 && punct(e - 2) && !find_agent(words_[e - 1]).empty()) {
    agents = {find_agent(words_[e - 1])};
    e -= 2;
  } else if (agents.empty() && e >= i + 3 && !find_agent(words_[e - 1]).empty() &&
             toks_[e - 2].kind == Token::Kind::Word &&
             std::binary_search(state_.nouns.begin(), state_.nouns.end(), words_[e - 2]) &&
             find_agent(words_[e - 2]).empty() && !match_verb(e - 2, e - 1, false) &&
             !lex_.determiners.count(words_[e - 2]) && !lex_.prepositions.match(words_, e - 2)) {
    agents = {find_agent(words_[e - 1])};
    e -= 1;
  } else if (agents.empty() && e >= i + 2 && punct(e - 2) && lex_.vocative_groups.match(words_, e - 1)) {
    agents = ctx_.agents;
    e -= 2;
  }
  while (e > i && words_[e - 1] == "please") --e;
  if (agents.empty()) {
    if (!ctx_.addressee.empty())
      agents = {ctx_.addressee};
    else if (ctx_.agents.size() == 1)
      agents = {ctx_.agents.front()};
    else
      agents = {std::string()};
  }
  if (i >= e) {
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected an instruction after the name.", b, e);
    return;
  }
  if (question(i, e, agents, question_mark)) return;
  body(i, e, agents);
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

void Grammar::run(const std::vector<Token>& tokens) {
  ++state_.turn;
  toks_ = normalize(tokens, lex_);
  words_.clear();
  for (const Token& t : toks_) words_.push_back(t.kind == Token::Kind::Word ? t.text : std::string());
  // Words for "did you mean": verbs, manner words, scene names and agents.
  const std::uint64_t layout = ctx_.world ? ctx_.world->layout_version() : 0;
  if (state_.vocabulary_world != ctx_.world || state_.vocabulary_layout != layout ||
      state_.vocabulary_agents != ctx_.agents) {
    static const std::set<std::string> kBase = [&] {
      std::set<std::string> vocab;
      for (const auto& [verb, idx] : actionary_.verbs())
        for (std::size_t p = 0; p < verb.size();) {
          const std::size_t q = verb.find(' ', p);
          vocab.insert(verb.substr(p, q == std::string::npos ? std::string::npos : q - p));
          if (q == std::string::npos) break;
          p = q + 1;
        }
      for (const std::string& m : lex_.manner.phrases())
        if (m.find(' ') == std::string::npos) vocab.insert(m);
      return vocab;
    }();
    std::set<std::string> vocab = kBase;
    for (const std::string& a : ctx_.agents) {
      std::string l = a;
      for (char& ch : l)
        if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
      vocab.insert(l);
    }
    if (ctx_.world) {
      ctx_.world->for_each([&](const world::Object& o) {
        const std::string& n = o.desc.name;
        for (std::size_t p = 0; p < n.size();) {
          const std::size_t q = n.find('_', p);
          vocab.insert(n.substr(p, q == std::string::npos ? std::string::npos : q - p));
          if (q == std::string::npos) break;
          p = q + 1;
        }
        vocab.insert(o.desc.category);
        for (const std::string& syn : o.desc.synonyms) vocab.insert(syn);
        for (const std::string& adj : o.desc.adjectives) vocab.insert(adj);
      });
    }
    state_.vocabulary.assign(vocab.begin(), vocab.end());
    std::set<std::string> nouns(lex_.places.begin(), lex_.places.end()), adjectives;
    for (const std::string& a : ctx_.agents) {
      std::string l = a;
      for (char& ch : l)
        if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
      nouns.insert(l);
    }
    if (ctx_.world) {
      ctx_.world->for_each([&](const world::Object& o) {
        for (const std::string& n : {o.desc.name, o.desc.category}) {
          for (std::size_t p = 0; p < n.size();) {
            const std::size_t q = n.find_first_of("_ ", p);
            nouns.insert(n.substr(p, q == std::string::npos ? std::string::npos : q - p));
            if (q == std::string::npos) break;
            p = q + 1;
          }
        }
        for (const std::string& syn : o.desc.synonyms) nouns.insert(syn);
        for (const std::string& adj : o.desc.adjectives) adjectives.insert(adj);
      });
    }
    state_.nouns.assign(nouns.begin(), nouns.end());
    state_.noun_suggestions.clear();
    state_.noun_categories.clear();
    state_.adjectives.assign(adjectives.begin(), adjectives.end());
    state_.vocabulary_world = ctx_.world;
    state_.vocabulary_layout = layout;
    state_.vocabulary_agents = ctx_.agents;
  }
  std::size_t words = 0;
  for (const Token& t : toks_) words += t.kind != Token::Kind::Punct;
  if (words == 0) {
    if (out_.diagnostics.empty())
      out_.diagnostics.push_back(
          {Severity::Error, "Nothing to do: the instruction is empty.", 0, input_.size(), DiagnosticCode::Syntax});
    return;
  }
  if (state_.pending) {
    if (answer_pending(0, toks_.size())) return;
    state_.pending.reset();
  }
  std::size_t b = 0;
  for (std::size_t i = 0; i <= toks_.size() && clauses_ < kMaxClauses; ++i) {
    const bool end = i == toks_.size();
    const bool stop = !end && toks_[i].kind == Token::Kind::Punct &&
                      (toks_[i].text == "." || toks_[i].text == "!" || toks_[i].text == "?" || toks_[i].text == ";");
    if (!end && !stop) continue;
    if (i > b) sentence(b, i, !end && toks_[i].text == "?");
    b = i + 1;
  }
  if (clauses_ >= kMaxClauses)
    diag(Severity::Error, DiagnosticCode::Limit, "Too many steps in one instruction (at most 64); the rest was not read.", 0, toks_.size());
  if (slots_.empty()) return;
  const bool errors = std::any_of(out_.diagnostics.begin(), out_.diagnostics.end(),
                                  [](const Diagnostic& d) { return d.severity == Severity::Error; });
  const PendingSlot& first = slots_.front();
  out_.diagnostics.push_back({Severity::Question, first.question, first.begin, first.end, DiagnosticCode::Ambiguous});
  if (!errors) state_.pending = PendingInstruction{std::move(out_.pars), slots_};
  out_.pars.clear();
}

}  // namespace vh::parser
