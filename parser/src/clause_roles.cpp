#include <cmath>

#include "grammar.h"
#include "grammar_clause.h"
#include "grammar_detail.h"

// A clause's arguments that bind roles: prepositional phrases (their role for
// the action, which may change the action), utterances and bare noun phrases.
namespace vh::parser {

using namespace detail;

Grammar::Step Grammar::arg_preposition(ClauseScope& s, std::size_t& i) {
  const auto prep = lex_.prepositions.match(words_, i);
  if (!prep) return Step::NotMine;
  const std::size_t j = i + prep->second;
  std::string p;
  for (std::size_t q = i; q < j; ++q) p += (q > i ? " " : "") + words_[q];
  if (const Step st = prep_special(s, i, j, p); st != Step::NotMine) return st;
  std::string relation;
  const par::Role role = prep_role(s, i, j, p, *prep->first, relation);
  return prep_object(s, i, j, p, role, relation);
}

// Prepositions before a location, a number, "here" or a direction.
Grammar::Step Grammar::prep_special(ClauseScope& s, std::size_t& i, std::size_t j, const std::string& p) {
  Clause& c = s.c;
  const std::size_t e = s.e;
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
      return Step::Next;
    }
  }
  if ((p == "for" || p == "by") && number_at(j, e)) {
    i = j;
    return Step::Next;
  }
  // "come over here": the preposition only colours "here".
  if (j < e && (words_[j] == "here" || words_[j] == "there") && (p == "over" || p == "around" || p == "in")) {
    i = j;
    return Step::Next;
  }
  // "to the left", "to your right"
  {
    std::size_t k = j;
    if (k < e && (words_[k] == "the" || lex_.is_possessive(words_[k]))) ++k;
    if (k < e && lex_.directions.count(words_[k]) && (k + 1 >= e || is_np_stop(k + 1, e))) {
      i = k;
      return Step::Next;
    }
  }
  return Step::NotMine;
}

// The role the preposition gives its object for this action; may change
// the action ("drop … in the bin" puts, "bring the cup to the table" carries).
par::Role Grammar::prep_role(ClauseScope& s, std::size_t i, std::size_t j, const std::string& p, par::Role role,
                             std::string& relation) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const std::string pw = span_text(i, j);
  if (auto rel = lex_.relations.match(words_, i); rel && rel->second == j - i) relation = *rel->first;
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
         "I understood '" + span_text(s.text_begin, i) + "' but not '" + pw +
             " …': I only understand 'for' with a duration here ('for 5 seconds').",
         i, j);
    c.ok = false;
    role = par::Role::Theme;
  }
  // "look in the fridge", "look under the bed": what is looked at.
  if (s.u->parent == "attend" && s.u->takes(par::Role::Theme) && !s.bound(par::Role::Theme) &&
      (p == "in" || p == "into" || p == "inside" || p == "under" || p == "behind" || p == "through"))
    role = par::Role::Theme;
  if (s.staying && role == par::Role::Destination && !relation.empty() && c.par.objects.empty()) {
    go_there_first(s);
  }
  // "drop the sponge in the bin": dropping somewhere is putting it there.
  if (role == par::Role::Destination && c.par.action == "drop" && c.par.object(par::Role::Theme)) {
    if (const par::UPar* put = actionary_.find("put")) {
      s.u = put;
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
        s.u = carry;
        c.par.action = "carry";
        role = par::Role::Destination;
        if (auto rel = lex_.relations.match(words_, i); rel && rel->second == j - i) relation = *rel->first;
      }
    }
  }
  if (role == par::Role::Theme || role == par::Role::Recipient) relation.clear();
  return role;
}

// The prepositional object: bound to its role, refining the last argument, or refused.
Grammar::Step Grammar::prep_object(ClauseScope& s, std::size_t& i, std::size_t j, const std::string& p, par::Role role,
                                   const std::string& relation) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const std::string pw = span_text(i, j);
  NounPhrase np;
  const bool open_dest = s.u->takes(par::Role::Destination) && !s.bound(par::Role::Destination);
  const std::size_t k = noun_phrase(j, e, !open_dest || role == par::Role::Destination, np, 0);
  if ((k == j || (np.head.empty() && np.pronoun.empty())) && j < e && lex_.prepositions.match(words_, j) &&
      j + lex_.prepositions.match(words_, j)->second < e) {
    // "walk over to the chair": the first preposition only colours the second.
    i = j;
    return Step::Next;
  }
  if (k == j || (np.head.empty() && np.pronoun.empty())) {
    diag(Severity::Error, DiagnosticCode::Syntax, "Expected an object after '" + pw + "'.", i, j);
    i = j;
    return Step::Next;
  }
  // A place phrase the action has no slot for, or a second one, refines the
  // argument before it ("look at the cup on the table").
  // "take the ball to the table", "move the chair to the door": an object
  // taken somewhere is carried (graspable) or pushed.
  if (role == par::Role::Destination && !s.u->takes(role) && c.par.object(par::Role::Theme) &&
      (c.par.action == "pick_up" || c.par.action == "reach_for") && (p == "to" || p == "into" || p == "onto")) {
    s.u = actionary_.find("carry");
    c.par.action = "carry";
  }
  if (role == par::Role::Destination && c.par.action == "go" && c.verb_lemma == "move" &&
      c.par.object(par::Role::Path) && !c.par.object(par::Role::Path)->resolved.empty() && ctx_.world) {
    for (par::RoleBinding& rb : c.par.objects) {
      if (rb.role != par::Role::Path) continue;
      const auto id = ctx_.world->find_by_name(rb.object.resolved);
      const bool graspable = id && (ctx_.world->get(*id)->desc.flags & world::kGraspable);
      c.par.action = graspable ? "carry" : "push";
      s.u = actionary_.find(c.par.action);
      rb.role = par::Role::Theme;
    }
  }
  // "stand up from the chair": a posture names what it leaves.
  const bool fits = (s.u->takes(role) || (role == par::Role::Source && s.u->parent == "posture")) && !s.bound(role);
  // "with his right hand": the body part that does it, not a scene object.
  if (role == par::Role::Instrument && lex_.body_parts.count(np.head)) {
    par::ObjectRef ref;
    ref.text = span_text(np.first, np.last);
    ref.category = "body_part";
    c.par.objects.push_back({par::Role::Instrument, ref});
    i = k;
    return Step::Next;
  }
  if (!fits && !relation.empty() && refine_last(s, relation, np)) {
    i = k;
    return Step::Next;
  }
  if (!fits) {
    if (role == par::Role::Instrument) {
      bind(s, role, np, relation);
    } else if (s.u->takes(role)) {
      diag(Severity::Error, DiagnosticCode::Syntax,
           "I understood '" + span_text(s.text_begin, i) + "' but not '" + span_text(i, k) + "': it already has a " +
               par::to_string(role) + "; one at a time.",
           i, k);
      c.ok = false;
    } else {
      // Never act on a misreading: the words name something the action has no place for.
      diag(Severity::Error, DiagnosticCode::Syntax,
           "I understood '" + span_text(s.text_begin, i) + "' but not '" + span_text(i, k) + "': '" +
               spaced(c.par.action) + "' has no place for it.",
           i, k);
      c.ok = false;
    }
    i = k;
    return Step::Next;
  }
  bind(s, role, np, relation);
  i = k;
  return Step::Next;
}

// What say/tell says, and a body part after a possessive ("waves her left hand").
Grammar::Step Grammar::arg_utterance(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const std::string& w = words_[i];
  // say/tell: the words are the message.
  if ((c.par.action == "say" || c.par.action == "answer") && !c.par.object(par::Role::Theme)) {
    if (!find_agent(w).empty() && !s.bound(par::Role::Recipient)) {
      NounPhrase np;
      i = noun_phrase(i, e, false, np, 0);
      bind(s, par::Role::Recipient, np, "");
      return Step::Next;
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
    return Step::Next;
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
      return Step::Next;
    }
  }
  return Step::NotMine;
}

// A bare noun phrase fills the action's next open role.
Grammar::Step Grammar::arg_noun_phrase(ClauseScope& s, std::size_t& i) {
  Clause& c = s.c;
  const std::size_t e = s.e;
  const Token& t = toks_[i];
  const std::string& w = words_[i];
  if (!is_np_stop(i, e) || lex_.pronouns.match(words_, i) || lex_.determiners.count(w)) {
    NounPhrase np;
    // "drop the lettuce on the counter" puts it there (see the prepositions).
    const bool open_dest =
        (s.u->takes(par::Role::Destination) || c.par.action == "drop") && !s.bound(par::Role::Destination);
    std::optional<par::Role> role = first_open_role(s);
    if (auto pr = lex_.pronouns.match(words_, i);
        pr && *pr->first == "place" && s.u->takes(par::Role::Destination) && !s.bound(par::Role::Destination))
      role = par::Role::Destination;
    // "give ben the cup": an agent before another noun phrase is the recipient.
    // So is "me", "him", "her" there: "bring me the ball".
    const auto pro = lex_.pronouns.match(words_, i);
    const bool person =
        !find_agent(w).empty() || (pro && (*pro->first == "speaker" || *pro->first == "agent") && pro->second == 1);
    if (s.u->takes(par::Role::Recipient) && !s.bound(par::Role::Recipient) && person && i + 1 < e &&
        !is_np_stop(i + 1, e) && !lex_.conjunctions.match(words_, i + 1))
      role = par::Role::Recipient;
    else if (s.u->takes(par::Role::Recipient) && !s.bound(par::Role::Recipient) && person && i + 1 < e &&
             lex_.determiners.count(words_[i + 1]))
      role = par::Role::Recipient;
    std::string frame_relation;
    if (s.verb->frame_role && s.u == s.verb->action && !s.bound(*s.verb->frame_role) && !person) {
      role = s.verb->frame_role;
      frame_relation = s.verb->frame_relation;
    }
    const std::size_t k = noun_phrase(i, e, !open_dest || role == par::Role::Destination, np, 0);
    if (k == i) {
      diag(Severity::Error, DiagnosticCode::UnknownWord,
           "I understood '" + span_text(s.text_begin, i) + "' but not '" + t.text + "'." + suggestion_for(w), i, i + 1);
      c.ok = false;
      ++i;
      return Step::Next;
    }
    // "waves his right hand", "nods his head": the body part that moves.
    if (lex_.body_parts.count(np.head) && np.first < np.last && lex_.is_possessive(words_[np.first])) {
      par::ObjectRef ref;
      ref.text = span_text(np.first, np.last);
      ref.category = "body_part";
      c.par.objects.push_back({par::Role::Instrument, ref});
      i = k;
      return Step::Next;
    }
    if (!role) {
      diag(Severity::Error, DiagnosticCode::Syntax,
           "I understood '" + span_text(s.text_begin, i) + "' but not '" + span_text(i, k) + "': '" +
               spaced(c.par.action) + "' takes no more objects.",
           i, k);
      c.ok = false;
      i = k;
      return Step::Next;
    }
    bind(s, *role, np, frame_relation);
    i = k;
    return Step::Next;
  }
  return Step::NotMine;
}

}  // namespace vh::parser
