#include <algorithm>
#include <cmath>

#include "grammar.h"
#include "grammar_clause.h"
#include "grammar_detail.h"
#include "tokenizer.h"

#include "vh/base/angles.h"

// A clause: its subject and opening words, its verb, then its arguments one
// step at a time (each arg_* reads what starts at i or says NotMine), then the
// roles it must have. Grammar::clause ties them together.
namespace vh::parser {

using namespace detail;

std::size_t Grammar::clause(std::size_t b, std::size_t e, Clause& c, const VerbMatch* implicit) {
  std::size_t i = clause_subject(b, e, c, implicit);
  ClauseScope s{c, e};
  if (const std::optional<std::size_t> done = clause_opening(s, i, implicit != nullptr)) return *done;
  if (!clause_verb(s, i, implicit)) return i;
  i = clause_arguments(s, i);
  if (s.relayed) return i;
  clause_finish(s, i);
  return i;
}

// Subject: "ben waves", "you walk", and the third person of motion
// descriptions ("a person walks forward", "the old man sits down", "she
// waves"), which is how text-to-motion users address the agent.
std::size_t Grammar::clause_subject(std::size_t i, std::size_t e, Clause& c, const VerbMatch* implicit) {
  c.par.action.clear();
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
  return i;
}

// Cancel words, negation, manner words before the verb. A value when the
// clause ends here (what clause() returns).
std::optional<std::size_t> Grammar::clause_opening(ClauseScope& s, std::size_t& i, bool verbless) {
  Clause& c = s.c;
  const std::size_t e = s.e;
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
  s.text_begin = i;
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
    add_manner(c, mm);
    i += mm.length;
  }
  if (i < e && toks_[i].kind != Token::Kind::Word && !verbless) {
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected an action (a verb such as 'walk' or 'look at') before '" + toks_[i].text + "'.", i,
         i + 1);
    c.ok = false;
    return s.e;
  }
  return std::nullopt;
}

void Grammar::add_manner(Clause& c, const MannerMatch& mm) {
  c.par.manner.words.push_back(mm.phrase);
  c.shift = {c.shift.space + mm.shift.space, c.shift.weight + mm.shift.weight, c.shift.time + mm.shift.time,
             c.shift.flow + mm.shift.flow};
  c.speed *= mm.speed;
  c.manner_shifts.push_back(mm.shift);
  c.manner_phrases.push_back(mm.phrase);
  c.manner_speeds.push_back(mm.speed);
}

// The verb at i (or, in a verbless continuation, the previous one); false
// when there is none (reported, i at the next clause boundary).
bool Grammar::clause_verb(ClauseScope& s, std::size_t& i, const VerbMatch* implicit) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  // "keep looking at the ball", "start walking": the gerund is the action.
  if (i + 1 < e &&
      (words_[i] == "keep" || words_[i] == "continue" || words_[i] == "start" || words_[i] == "begin" ||
       words_[i] == "go" || words_[i] == "try") &&
      words_[i + 1].size() > 4 && words_[i + 1].compare(words_[i + 1].size() - 3, 3, "ing") == 0) {
    std::optional<VerbMatch> here = match_verb(i, e, false);
    if ((!here || here->length == 1) && match_verb(i + 1, e, false)) ++i;
  }
  s.verb = motion_idiom(i, e);
  if (!s.verb && implicit && !match_verb(i, e, false) && !unsupported_verb(i, e)) {
    s.verb = *implicit;
    s.verb->length = 0;
  }
  if (!s.verb) s.verb = match_verb(i, e, true);
  if (!s.verb) {
    c.ok = false;
    // Skip to the next clause boundary.
    while (i < e &&
           !(lex_.conjunctions.match(words_, i) && starts_clause(i + lex_.conjunctions.match(words_, i)->second, e)))
      ++i;
    return false;
  }
  s.verb_begin = i;
  c.par.action = s.verb->action->name;
  current_action_ = c.par.action;
  c.par.mapping = s.verb->mapping;
  c.verb_lemma = s.verb->lemma;
  c.verb = s.verb;
  if (!s.verb->frame_direction.empty()) {
    c.par.direction = s.verb->frame_direction;
    if (c.par.action == "turn") c.par.angle_rad = std::fabs(lex_.directions.count(s.verb->frame_direction)
                                                                ? lex_.directions.at(s.verb->frame_direction)
                                                                : 0.0f);
  }
  if (s.verb->frame_distance) c.par.distance_m = *s.verb->frame_distance;
  for (const std::string& phrase : s.verb->manner) {
    std::vector<std::string> pw;
    for (const Token& t : tokenize(phrase).tokens) pw.push_back(t.text);
    MannerMatch mm = match_manner(lex_, pw, 0);
    if (!mm.length) continue;
    // A verb's manner is a tendency, not an emphasis: half weight, so that
    // "dash" is Sudden without every gloss adverb stacking to the limits.
    mm.shift = {mm.shift.space * kVerbMannerWeight, mm.shift.weight * kVerbMannerWeight,
                mm.shift.time * kVerbMannerWeight, mm.shift.flow * kVerbMannerWeight};
    mm.speed = std::pow(mm.speed, kVerbMannerWeight);
    add_manner(c, mm);
    c.manner_shifts.pop_back();
    c.manner_phrases.pop_back();
    c.manner_speeds.pop_back();
  }
  i += s.verb->length;
  s.turn_around = c.par.action == "turn" && s.verb->length > 0 &&
                  span_text(i - s.verb->length, i).find("around") != std::string::npos;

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

  s.u = s.verb->action;
  s.agent = !c.agents.empty()         ? c.agents.front()
            : !current_agent_.empty() ? current_agent_
            : !ctx_.addressee.empty() ? ctx_.addressee
            : ctx_.agents.size() == 1 ? ctx_.agents.front()
                                      : std::string();
  s.angle_sign = c.par.direction == "right" ? -1.0f : 1.0f;
  // "stop by the fridge", "wait next to the sofa", "stand in front of the tv":
  // a place phrase after a verb of staying means going there first.
  s.staying = c.par.action == "stop" || c.par.action == "wait" || c.par.action == "stand_up";
  return true;
}

// A modifier after an argument ("pick up the cup on the table") refines that argument.
bool Grammar::refine_last(ClauseScope& s, const std::string& relation, const NounPhrase& inner) {
  Clause& c = s.c;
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
  bind(s, role, np, rel);
  return true;
}

std::optional<par::Role> Grammar::first_open_role(const ClauseScope& s) const {
  for (par::Role r : {par::Role::Theme, par::Role::Path, par::Role::Recipient, par::Role::Destination})
    if (s.u->takes(r) && !s.bound(r)) return r;
  return std::nullopt;
}

void Grammar::bind(ClauseScope& s, par::Role role, const NounPhrase& np, const std::string& relation) {
  bind(s.c, role, np, relation, s.agent);
}

void Grammar::go_there_first(ClauseScope& s) {
  Clause& c = s.c;
  const par::UPar* go = actionary_.find("go");
  if (!go) return;
  if (c.par.action == "wait") {
    par::Par wait = c.par;
    wait.text = span_text(s.text_begin, s.verb_begin + s.verb->length);
    wait.objects.clear();
    c.coordinated.push_back(std::move(wait));
  }
  c.par.action = "go";
  s.u = go;
}

std::size_t Grammar::clause_arguments(ClauseScope& s, std::size_t i) {
  static constexpr Step (Grammar::*kSteps[])(ClauseScope&, std::size_t&) = {
      &Grammar::arg_boundary, &Grammar::arg_conjunction, &Grammar::arg_word,        &Grammar::arg_quantity,
      &Grammar::arg_relay,    &Grammar::arg_preposition, &Grammar::arg_utterance, &Grammar::arg_noun_phrase};
  int guard = 0;
  while (i < s.e && ++guard < 256) {
    Step st = Step::NotMine;
    for (auto step : kSteps)
      if ((st = (this->*step)(s, i)) != Step::NotMine) break;
    if (st == Step::Next) continue;
    if (st != Step::NotMine) break;
    diag(Severity::Error, DiagnosticCode::UnknownWord,
         "I understood '" + span_text(s.text_begin, i) + "' but not '" + toks_[i].text + "'." + word_suggestion(i), i,
         i + 1);
    s.c.ok = false;
    ++i;
  }
  return i;
}

// Where the clause ends, and words that only colour it ("here", "once", "a little").
Grammar::Step Grammar::arg_boundary(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const Token& t = toks_[i];
  const std::string& w = words_[i];
  // Clause boundaries.
  if (t.kind == Token::Kind::Punct) {
    if (t.text == "," && (starts_clause(i + 1, e) || (i + 1 < e && lex_.conjunctions.match(words_, i + 1)))) return Step::Break;
    ++i;
    return Step::Next;
  }
  // "walk to the table to pick up the cup": a purpose clause is the next step.
  if (purpose_at(i, e) && !(c.par.action == "say" && s.bound(par::Role::Recipient))) return Step::Break;
  // "come here": the speaker's place; "wait here", "stop there": where the agent is.
  if ((w == "here" || w == "closer") && (i + 1 >= e || is_np_stop(i + 1, e))) {
    if (s.u->takes(par::Role::Destination) && !s.bound(par::Role::Destination) && s.u->parent == "locomote") {
      par::ObjectRef ref;
      ref.text = t.text;
      ref.category = "speaker";
      c.par.objects.push_back({par::Role::Destination, ref});
    }
    ++i;
    return Step::Next;
  }
  if (w == "there" && s.staying && c.par.objects.empty() && (i + 1 >= e || is_np_stop(i + 1, e))) {
    ++i;
    return Step::Next;
  }
  // "turn slightly to the left", "move forward a little": a degree word on its own.
  if (auto in = lex_.intensifiers.match(words_, i); in && !match_manner(lex_, words_, i).length) {
    const std::size_t k = i + in->second;
    if (k >= e || toks_[k].kind == Token::Kind::Punct || lex_.directions.count(words_[k]) ||
        lex_.prepositions.match(words_, k)) {
      i = k;
      return Step::Next;
    }
  }
  // "walk to the door turn left": a new verb after a complete phrase starts the next step.
  if (t.kind == Token::Kind::Word && (c.last_binding || !c.par.direction.empty()) && i > s.verb_begin + s.verb->length &&
      !lex_.prepositions.match(words_, i) && !lex_.is_particle(w) && !lex_.directions.count(w) &&
      !std::binary_search(state_.nouns.begin(), state_.nouns.end(), w) && actionary_.verbs().count(w) &&
      starts_clause(i, e))
    return Step::Break;
  // A final "once" is one time, not "as soon as".
  if (w == "once" && (i + 1 >= e || toks_[i + 1].kind == Token::Kind::Punct)) {
    ++i;
    return Step::Next;
  }
  return Step::NotMine;
}

// "and"/"but": coordinated manner or noun phrases; any other connective ends the clause.
Grammar::Step Grammar::arg_conjunction(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  auto cj = lex_.conjunctions.match(words_, i);
  if (auto pp = lex_.prepositions.match(words_, i); cj && pp && pp->second > cj->second) cj.reset();
  if (cj) {
    const std::string& kind = *cj->first;
    // "slowly and carefully": coordinated manner words.
    if ((kind == "and" || kind == "but") && match_manner(lex_, words_, i + cj->second).length &&
        !starts_clause(i + cj->second, e)) {
      i += cj->second;
      return Step::Next;
    }
    if (kind == "and" && !starts_clause(i + cj->second, e) && c.last_binding && i + cj->second < e &&
        !lex_.conjunctions.match(words_, i + cj->second)) {
      // Coordinated noun phrases: the same action on each.
      NounPhrase np;
      const std::size_t k = noun_phrase(i + cj->second, e, true, np, 0);
      if (k > i + cj->second && (!np.head.empty() || !np.pronoun.empty())) {
        // "put the pot on the stove and the pan in the sink": a new object and a
        // new place, the same verb — the next clause, which takes this verb.
        NounPhrase bare;
        const std::size_t kb = noun_phrase(i + cj->second, e, false, bare, 0);
        if (c.par.objects.size() >= 2 && kb < e && lex_.prepositions.match(words_, kb) && kb < k)
          return Step::Break;
        const par::RoleBinding& last = c.par.objects[*c.last_binding];
        Resolution r = resolve(np, s.agent);
        par::ObjectRef ref;
        ref.text = span_text(np.first, np.last);
        ref.category = r.category;
        ref.adjectives = np.adjectives;
        ref.relation = last.object.relation;
        if (r.kind == Resolution::Kind::Resolved) {
          ref.resolved = r.name;
          remember({r.name, r.category, last.role == par::Role::Theme});
        } else if (r.kind == Resolution::Kind::Missing) {
          diag(Severity::Error, DiagnosticCode::Reference, r.message, np.first, np.last);
        } else if (r.kind == Resolution::Kind::Ambiguous) {
          diag(Severity::Error, DiagnosticCode::Ambiguous, which_question(r.category, r.candidates) + " Name each object on its own.", np.first,
               np.last);
        }
        // The copy is made when the clause ends, so that what follows ("… to
        // the counter") applies to each object.
        c.conjuncts.push_back({last.object.text, std::move(ref), span_text(i + cj->second, k)});
        i = k;
        return Step::Next;
      }
    }
    return Step::Break;
  }
  return Step::NotMine;
}

// Particles, manner words, "instead", skipped words, quotations, repetition.
Grammar::Step Grammar::arg_word(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const Token& t = toks_[i];
  const std::string& w = words_[i];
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
          s.u = up;
        }
        ++i;
        return Step::Next;
      }
    }
  }
  if (MannerMatch mm = match_manner(lex_, words_, i); mm.length) {
    add_manner(c, mm);
    i += mm.length;
    return Step::Next;
  }
  if (w == "instead") {
    c.par.instead = true;
    ++i;
    // "instead of the door": the alternative given up names nothing to do.
    if (i < e && words_[i] == "of") {
      NounPhrase dropped;
      i = noun_phrase(i + 1, e, true, dropped, 0);
    }
    return Step::Next;
  }
  if (lex_.skip_words.count(w) ||
      (w == "too" && (i + 1 >= e || toks_[i + 1].kind == Token::Kind::Punct))) {
    ++i;
    return Step::Next;
  }
  if (t.kind == Token::Kind::Quote) {
    par::ObjectRef ref;
    ref.text = t.text;
    ref.category = "utterance";
    c.par.objects.push_back({par::Role::Theme, ref});
    ++i;
    return Step::Next;
  }
  // Repetition: "twice", "three times".
  if (w == "twice" || w == "thrice") {
    c.repeat = w == "twice" ? 2 : 3;
    ++i;
    return Step::Next;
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
    return Step::Next;
  }
  return Step::NotMine;
}

// Quantities ("3 meters", "for 5 seconds", "90 degrees") and directions.
Grammar::Step Grammar::arg_quantity(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const Token& t = toks_[i];
  const std::string& w = words_[i];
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
      } else if (s.u->resources & par::kLegs) {
        c.par.distance_m = v;
        diag(Severity::Warning, DiagnosticCode::Assumed, "No unit given: taking " + t.text + " as metres.", i, k);
      } else {
        diag(Severity::Warning, DiagnosticCode::Ignored, "Ignored the number '" + t.text + "': it fits nothing here.", i, k);
      }
      i = k;
      return Step::Next;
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
    return Step::Next;
  }
  if (auto d = lex_.directions.find(w);
      d != lex_.directions.end() && (i + 1 >= e || is_np_stop(i + 1, e) || lex_.directions.count(words_[i + 1]))) {
    std::string dir = w;
    if (dir == "backward" || dir == "backwards") dir = "back";
    if (dir == "forwards" || dir == "ahead" || dir == "straight") dir = "forward";
    c.par.direction = dir;
    if (dir == "right") s.angle_sign = -1.0f;
    if (c.par.action == "turn" && !c.par.angle_rad) c.par.angle_rad = std::fabs(d->second);
    ++i;
    return Step::Next;
  }
  return Step::NotMine;
}

// "tell ben to walk to the table": the instruction is for ben.
Grammar::Step Grammar::arg_relay(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const std::string& w = words_[i];
  if (c.par.action == "say" && w == "to" && s.bound(par::Role::Recipient) &&
      c.par.object(par::Role::Recipient)->category == "agent" && starts_clause(i + 1, e)) {
    Clause relayed;
    relayed.agents = {c.par.object(par::Role::Recipient)->resolved};
    const std::size_t k = clause(i + 1, e, relayed);
    c = std::move(relayed);
    i = k;
    s.relayed = true;
    return Step::Break;
  }
  return Step::NotMine;
}

// Angle sign, the clause's text, the roles the action must have.
void Grammar::clause_finish(ClauseScope& s, std::size_t i) {
  Clause& c = s.c;
  if (c.par.angle_rad) {
    c.par.angle_rad = std::fabs(*c.par.angle_rad) * s.angle_sign;
  } else if (s.turn_around) {
    c.par.angle_rad = kPi;
  }
  c.par.text = span_text(s.text_begin, i);
  // Required roles; a verb ending in a preposition ("look at") needs its object too.
  std::vector<par::Role> required = s.u->required_roles;
  if (required.empty() && c.par.objects.empty() && c.par.direction.empty() && s.verb->length > 1 &&
      lex_.prepositions.contains(words_[s.verb_begin + s.verb->length - 1]) &&
      !lex_.is_particle(words_[s.verb_begin + s.verb->length - 1]) && !s.u->roles.empty())
    required.push_back(s.u->roles.front());
  for (par::Role r : required) {
    // "point to the left", "reach forward": a direction is what is aimed at.
    if (!s.bound(r) && r == par::Role::Theme && !c.par.direction.empty() &&
        (s.u->parent == "gesture" || s.u->parent == "attend" || c.par.action == "reach_for"))
      continue;
    if (!s.bound(r)) {
      std::string words = span_text(s.verb_begin, s.verb_begin + s.verb->length);
      if (s.verb->length > 0 && !c.verb_lemma.empty())
        words = c.verb_lemma + words.substr(std::min(words.size(), toks_[s.verb_begin].end - toks_[s.verb_begin].begin));
      diag(Severity::Error, DiagnosticCode::Syntax,
           "What should I " + words + "? Say, for example, '" + words + " the " +
               (r == par::Role::Recipient ? std::string("ben") : std::string("table")) + "'.",
           s.text_begin, i);
      c.ok = false;
    }
  }
  // "pick up the cup and the ball": the same action on each object.
  for (const Clause::Conjunct& cj : c.conjuncts) {
    par::Par copy = c.par;
    for (par::RoleBinding& rb : copy.objects) {
      if (rb.object.text.rfind(cj.replaces, 0) != 0) continue;  // the refined one begins with it
      rb.object = cj.object;
      break;
    }
    copy.text = cj.text;
    c.coordinated.push_back(std::move(copy));
  }
  manner_clash(c, s.text_begin, i);
}

// Contradictory manner words pull one factor both ways.
void Grammar::manner_clash(const Clause& c, std::size_t b, std::size_t i) {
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
               b, i);
          f = 4;
          a = bb = c.manner_shifts.size();
        }
      }
    }
  }
}

}  // namespace vh::parser
