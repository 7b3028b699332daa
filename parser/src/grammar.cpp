#include "grammar.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "grammar_clause.h"
#include "grammar_detail.h"
#include "normalize.h"
#include "wordnet_lookup.h"

#include "vh/base/angles.h"
#include "vh/base/spelling.h"

namespace vh::parser {

using namespace detail;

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

// ---------------------------------------------------------------- sentences

// One Par per clause (and coordinated object) per agent.
void Grammar::emit(std::vector<Clause>& clauses, const std::vector<std::string>& agents) {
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

bool Grammar::third_party_event(std::size_t i, std::size_t e) const {
  if (i + 1 >= e) return false;
  const std::string who = find_agent(words_[i]);
  if (who.empty() || lower_equal(who, current_agent_)) return false;
  // "ben sits down", "ben gets there", "ben has left": an inflected verb, not an instruction.
  const std::string& v = words_[i + 1];
  return lex_.is_copula(v) || v == "has" || v == "gets" ||
         (v.size() > 2 && v.back() == 's' && match_verb(i + 1, e, false)) ||
         (v.size() > 3 && v.compare(v.size() - 2, 2, "ed") == 0 && match_verb(i + 1, e, false));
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
    // Places, but not the part nouns among them ("center"): a part alone names nothing to go to.
    std::set<std::string> nouns, adjectives;
    for (const auto& pl : lex_.places)
      if (!lex_.part_nouns.count(pl)) nouns.insert(pl);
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
