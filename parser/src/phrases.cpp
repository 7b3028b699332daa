// Stage: noun phrases and what they refer to in the scene (docs/parser.md).
#include "grammar.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <set>

#include "grammar_detail.h"
#include "wordnet_lookup.h"

namespace vh::parser {

using namespace detail;

// ---------------------------------------------------------------- noun phrases

bool Grammar::is_np_stop(std::size_t i, std::size_t e) const {
  if (i >= e) return true;
  const Token& t = toks_[i];
  if (t.kind != Token::Kind::Word) return true;
  const std::string& w = words_[i];
  if (lex_.prepositions.match(words_, i) || lex_.conjunctions.match(words_, i) || lex_.relations.match(words_, i))
    return true;
  if (lex_.determiners.count(w)) return true;
  if (lex_.is_copula(w) || w == "instead" || w == "please" || w == "again" || w == "now" || w == "too" || w == "that" ||
      w == "which" || w == "who" || w == "up" || w == "down" || w == "away" || w == "of" || w == "here" ||
      lex_.purpose.match(words_, i))
    return true;
  if (match_manner(lex_, words_, i).length) return true;
  if (number_at(i, e)) return true;
  return false;
}

std::size_t Grammar::noun_phrase(std::size_t b, std::size_t e, bool attach_relations, NounPhrase& np, int depth) const {
  np = NounPhrase{};
  np.first = b;
  std::size_t i = b;
  if (i >= e) {
    np.last = i;
    return i;
  }
  // "it", "that one", "him", "there"
  if (auto p = lex_.pronouns.match(words_, i)) {
    const bool det_use =
        (words_[i] == "that" || words_[i] == "this") && p->second == 1 && i + 1 < e && !is_np_stop(i + 1, e);
    if (!det_use) {
      np.pronoun = join(std::vector<std::string>(words_.begin() + static_cast<long>(i),
                                                 words_.begin() + static_cast<long>(i + p->second)),
                        " ");
      np.last = i + p->second;
      return np.last;
    }
  }
  for (std::size_t d = 0; d < kMaxNpWords && i < e && (lex_.determiners.count(words_[i]) || words_[i] == "that" || words_[i] == "this");
       ++d)
    ++i;
  std::vector<std::string> words;
  while (i < e && words.size() < kMaxNpWords) {
    const std::string& w = words_[i];
    if (toks_[i].kind != Token::Kind::Word) break;
    // "the next room": an ordinal here, not the connective "next".
    if (w == "next" && words.empty() && i + 1 < e && toks_[i + 1].kind == Token::Kind::Word &&
        !is_np_stop(i + 1, e)) {
      np.selector = "next";
      ++i;
      continue;
    }
    if (lex_.is_selector(w)) {
      // "the cup closest to the door": after the head, a superlative with its
      // reference is a post-modifier (below).
      if (!words.empty() && (lex_.selectors.at(w) == "nearest" || lex_.selectors.at(w) == "farthest")) break;
      np.selector = lex_.selectors.at(w);
      ++i;
      continue;
    }
    if (!words.empty() && is_np_stop(i, e)) break;
    if (words.empty() && is_np_stop(i, e) && !lex_.directions.count(w)) break;
    // A direction word is an adjective only when a noun follows ("the left door").
    if (lex_.directions.count(w) && (i + 1 >= e || is_np_stop(i + 1, e))) break;
    // "walk to the door turn left", "pick up the apple put it …": a verb that
    // is no scene word, before a direction or an object, starts the next step.
    if (!words.empty() && actionary_.verbs().count(w) && i + 1 < e &&
        !std::binary_search(state_.nouns.begin(), state_.nouns.end(), w) &&
        (lex_.directions.count(words_[i + 1]) || lex_.determiners.count(words_[i + 1]) ||
         lex_.pronouns.match(words_, i + 1)))
      break;
    words.push_back(w);
    ++i;
    // Stop before a verb that starts a new clause without a conjunction.
    if (!find_agent(w).empty()) break;
  }
  if (!words.empty()) {
    np.head = words.back();
    words.pop_back();
    np.adjectives = std::move(words);
  }
  if (np.head == "ones") {
    np.head = "one";
    np.plural = true;
  }
  // Post-modifiers: "on the table", "that is on the shelf", "which is red".
  for (int guard = 0; guard < 4 && i < e && depth < kMaxNpDepth; ++guard) {
    std::size_t j = i;
    if (purpose_at(j, e)) break;  // "the sofa in order to sit down"
    bool relative = false;
    if (words_[j] == "that" || words_[j] == "which" || words_[j] == "who") {
      ++j;
      if (j < e && (words_[j] == "is" || words_[j] == "are")) ++j;
      relative = true;
    }
    if (const std::size_t k = relative_clause(j, e, relative, np, depth); k > j) {
      i = k;
      continue;
    }
    // "the top shelf of the fridge", "the end of the hall", "a loaf of bread".
    if (!relative && words_[j] == "of" && j + 1 < e) {
      NounPhrase inner;
      const std::size_t k = noun_phrase(j + 1, e, true, inner, depth + 1);
      if (k == j + 1 || (inner.head.empty() && inner.pronoun.empty())) break;
      np.modifiers.push_back({"of", {inner}});
      i = k;
      continue;
    }
    auto rel = lex_.relations.match(words_, j);
    const bool locative = rel && (*rel->first == "on" || *rel->first == "in" || *rel->first == "near" ||
                                  *rel->first == "under" || *rel->first == "above" || *rel->first == "behind" ||
                                  *rel->first == "in_front_of");
    if (locative && match_manner(lex_, words_, j).length) break;  // "in a hurry"
    if (locative && (attach_relations || relative) && *rel->first == "on") {
      // "the second door on the right", "the cup on your left": the side as the
      // agent sees it, which the scene does not record; it describes, not filters.
      std::size_t k = j + rel->second;
      if (k < e && (words_[k] == "the" || lex_.is_possessive(words_[k]))) ++k;
      if (k < e && (words_[k] == "left" || words_[k] == "right") && (k + 1 >= e || is_np_stop(k + 1, e))) {
        i = k + 1;
        continue;
      }
    }
    if (locative && (attach_relations || relative)) {
      NounPhrase inner;
      const std::size_t k = noun_phrase(j + rel->second, e, true, inner, depth + 1);
      if (k == j + rel->second || (inner.head.empty() && inner.pronoun.empty())) break;
      np.modifiers.push_back({*rel->first, {inner}});
      i = k;
      continue;
    }
    if (relative && j < e && toks_[j].kind == Token::Kind::Word && !is_np_stop(j, e)) {
      // "the cup that is red"
      while (j < e && toks_[j].kind == Token::Kind::Word && !is_np_stop(j, e) && np.adjectives.size() < kMaxNpWords) {
        np.adjectives.push_back(words_[j]);
        ++j;
      }
      i = j;
      continue;
    }
    break;
  }
  np.last = i;
  return i;
}

std::size_t Grammar::relative_clause(std::size_t j, std::size_t e, bool relative, NounPhrase& np, int depth) const {
  if (j >= e || toks_[j].kind != Token::Kind::Word) return j;
  // "(that is) closest to the edge", "nearest the window", "farthest from me".
  if (auto sel = lex_.selectors.find(words_[j]);
      sel != lex_.selectors.end() && (sel->second == "nearest" || sel->second == "farthest")) {
    std::size_t k = j + 1;
    if (k < e && (words_[k] == "to" || words_[k] == "from")) ++k;
    NounPhrase anchor;
    const std::size_t m = noun_phrase(k, e, true, anchor, depth + 1);
    np.selector = sel->second;
    if (m > k && (!anchor.head.empty() || !anchor.pronoun.empty())) {
      np.anchor = {std::move(anchor)};
      return m;
    }
    return j + 1;
  }
  // "the mug (that) ben is holding", "the cup you are carrying", "the one she has".
  std::size_t k = j;
  NounPhrase holder;
  holder.first = k;
  if (!find_agent(words_[k]).empty()) {
    holder.head = words_[k];
  } else if (words_[k] == "you" || ((relative || k + 1 < e) && lex_.subject_pronouns.count(words_[k]))) {
    holder.pronoun = words_[k];
  } else {
    return j;
  }
  holder.last = ++k;
  if (k < e && lex_.is_copula(words_[k])) ++k;
  if (k >= e || !lex_.holding_verbs.count(words_[k])) return j;
  ++k;
  if (k < e && (words_[k] == "up" || words_[k] == "on")) ++k;  // "picked up", "has on"
  np.modifiers.push_back({"held_by", {holder}});
  return k;
}

std::optional<std::string> Grammar::noun_category_wordnet(const std::string& noun) const {
  if (!ctx_.world) return std::nullopt;
  if (auto cached = state_.noun_categories.find(noun); cached != state_.noun_categories.end()) return cached->second;
  if (wordnet_budget_ <= 0) return std::nullopt;
  --wordnet_budget_;
  std::optional<std::string> found = noun_category_search(noun);
  state_.noun_categories.emplace(noun, found);
  return found;
}

std::optional<std::string> Grammar::noun_category_search(const std::string& noun) const {
  std::set<std::string> cats;
  ctx_.world->for_each([&](const world::Object& o) {
    cats.insert(o.desc.category);
    for (const std::string& s : o.desc.synonyms) cats.insert(s);
  });
  auto category_of = [&](const std::string& w) -> std::optional<std::string> {
    if (!cats.count(w)) return std::nullopt;
    std::optional<std::string> out;
    ctx_.world->for_each([&](const world::Object& o) {
      if (!out && (o.desc.category == w || contains(o.desc.synonyms, w))) out = o.desc.category;
    });
    return out;
  };
  std::vector<std::string> lemmas{noun};
  if (auto b = WordNet::instance().base_form(noun, kWordNetNoun)) lemmas.push_back(*b);
  for (const std::string& l : lemmas) {
    for (const WordSense& s : WordNet::instance().senses(l, kWordNetNoun, 3)) {
      for (const std::string& w : s.words)
        if (auto c = category_of(w)) return c;
      // "a cup (usually without a handle)": the gloss's head noun.
      std::vector<std::string> gw;
      for (const Token& t : tokenize(s.gloss).tokens)
        if (t.kind == Token::Kind::Word) gw.push_back(t.text);
      for (std::size_t g = 0; g < gw.size() && g < 4; ++g)
        if (auto c = category_of(gw[g])) return c;
      for (const auto* level : {&s.hypernyms, &s.hypernyms2})
        for (const auto& h : *level)
          for (const std::string& w : h)
            if (auto c = category_of(w)) return c;
    }
  }
  return std::nullopt;
}

std::vector<world::ObjectId> Grammar::candidates_for(const NounPhrase& np, const std::string& agent, Resolution& r,
                                                     int depth) const {
  const world::World& w = *ctx_.world;
  std::vector<world::ObjectId> ids;
  std::string noun = np.head;
  // "the sofa sofa": a slip, not a compound.
  if (!np.adjectives.empty() && np.adjectives.back() == noun) {
    r.kind = Resolution::Kind::Missing;
    r.message = "I read '" + noun + "' twice; did you mean 'the " + noun + "'?";
    return {};
  }
  if (noun == "one") {
    // The most recent referent's category that has an object fitting the
    // adjectives ("the red one") or another object ("the other one").
    noun.clear();
    for (auto it = state_.referents.rbegin(); it != state_.referents.rend() && noun.empty(); ++it) {
      if (it->category == "agent" || it->category.empty()) continue;
      std::size_t fitting = 0;
      for (world::ObjectId id : w.find(world::ObjectQuery{it->category, {}})) {
        const world::ObjectDesc& d = w.get(id)->desc;
        bool ok = !(np.selector == "other" && d.name == it->name);
        for (const std::string& adj : np.adjectives)
          ok = ok && (contains(d.adjectives, adj) || (d.state && d.state->value == adj));
        fitting += ok;
      }
      if (fitting > 0) noun = it->category;
    }
    // "the one on the table", "the red one" with nothing said before: any
    // object the description fits.
    if (noun.empty() && (!np.modifiers.empty() || !np.adjectives.empty())) {
      noun = "one";
      w.for_each([&](const world::Object& o) { ids.push_back(o.id); });
    }
    if (noun.empty()) {
      r.kind = Resolution::Kind::Missing;
      r.message = "I don't know what 'one' refers to here; name the object.";
      return {};
    }
  }
  // Exact object names first: "red cup" → red_cup, "keys", "crossing light".
  {
    std::vector<std::string> parts = np.adjectives;
    parts.push_back(noun);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      std::vector<std::string> tail(parts.begin() + static_cast<long>(k), parts.end());
      // A one-word name is found with the category below, so that "the chair"
      // also meets the armchair whose category is chair.
      if (parts.size() < 2) break;
      if (auto id = w.find_by_name(join(tail, "_")); id && k == 0) {
        r.category = w.get(*id)->desc.category;
        ids = {*id};
      }
    }
  }
  std::vector<std::string> adjectives = np.adjectives;
  if (!ids.empty()) {
    if (noun != "one") adjectives.clear();  // the exact name said them
  } else {
    // Multi-word categories and synonyms: "traffic light".
    for (std::size_t k = 0; k < adjectives.size(); ++k) {
      std::vector<std::string> parts(adjectives.begin() + static_cast<long>(k), adjectives.end());
      parts.push_back(noun);
      std::vector<world::ObjectId> found = w.find(world::ObjectQuery{join(parts, " "), {}});
      if (!found.empty()) {
        ids = std::move(found);
        noun = join(parts, " ");
        adjectives.resize(k);
        break;
      }
    }
    if (ids.empty()) ids = w.find(world::ObjectQuery{noun, {}});
    if (ids.empty() && singular(noun) != noun) {
      noun = singular(noun);
      ids = w.find(world::ObjectQuery{noun, {}});
    }
    // "the kitchen counter" in a living room: a fixture of a room the scene
    // does not have, so no WordNet relative here stands in for it.
    const bool placed = std::any_of(np.adjectives.begin(), np.adjectives.end(), [&](const std::string& a) {
      return lex_.places.count(a) > 0 && !lex_.part_nouns.count(a);
    });
    if (ids.empty() && !placed) {
      if (auto c = noun_category_wordnet(np.head)) {
        r.mapping = "wordnet:" + np.head + "→" + *c;
        noun = *c;
        ids = w.find(world::ObjectQuery{noun, {}});
      }
    }
    if (ids.empty()) {
      r.kind = Resolution::Kind::Missing;
      r.absent = true;
      r.message = "I don't see " +
                  std::string(np.plural ? "any "
                                        : (std::string("aeiou").find(np.head[0]) != std::string::npos ? "an " : "a ")) +
                  np.head + " here." + noun_suggestion_for(np.head);
      return {};
    }
    r.category = w.get(ids.front())->desc.category;
  }
  // Adjectives: the object's own, its state value ("the green light"), or part of its name.
  for (const std::string& adj : adjectives) {
    // "the bathroom door": a room word says where, which the scene does not record.
    if (lex_.places.count(adj) && !lex_.part_nouns.count(adj)) continue;
    std::vector<world::ObjectId> kept;
    for (world::ObjectId id : ids) {
      const world::ObjectDesc& d = w.get(id)->desc;
      const bool name_part = ("_" + d.name + "_").find("_" + adj + "_") != std::string::npos;
      const bool state = d.state && d.state->value == adj;
      if (contains(d.adjectives, adj) || name_part || state) kept.push_back(id);
    }
    if (kept.empty()) {
      // "the microwave door": a part named by its whole, which is the object meant.
      if (std::vector<world::ObjectId> whole = w.find(world::ObjectQuery{adj, {}});
          whole.size() == 1 && std::find(ids.begin(), ids.end(), whole.front()) == ids.end()) {
        ids = std::move(whole);
        r.category = w.get(ids.front())->desc.category;
        noun = r.category;
        break;
      }
      std::vector<std::string> seen;
      for (world::ObjectId id : ids) seen.push_back(describe_candidate(id, ids));
      r.kind = Resolution::Kind::Missing;
      r.message = "There is no " + adj + " " + noun + " here; I see " + join(seen, ", ") + "." + [&] {
        if (speculative_) return std::string();
        std::vector<std::string> adjs;
        for (world::ObjectId id : ids)
          for (const std::string& a : w.get(id)->desc.adjectives) adjs.push_back(a);
        const std::string s = nearest_word(adj, adjs);
        return s.empty() ? std::string() : " Did you mean '" + s + " " + noun + "'?";
      }();
      return {};
    }
    ids = std::move(kept);
  }
  // Post-modifiers filter by spatial relation.
  for (const NounPhrase::Modifier& m : np.modifiers) {
    if (depth >= kMaxNpDepth || m.np.empty()) break;
    if (m.relation == "held_by") {
      if (!held_by(ids, m.np.front(), noun, agent, r)) return {};
      continue;
    }
    Resolution inner_r;
    std::vector<world::ObjectId> inner;
    const NounPhrase& inp = m.np.front();
    // "the lamp in the living room": rooms are not in the scene, so they do not filter.
    if (inp.pronoun.empty() && (lex_.places.count(inp.head) || lex_.places.count(singular(inp.head))) &&
        inp.modifiers.empty())
      continue;
    if (!inp.pronoun.empty()) {
      Resolution pr = resolve(inp, agent);
      if (pr.kind == Resolution::Kind::Resolved)
        if (auto id = w.find_by_name(pr.name)) inner.push_back(*id);
    } else {
      inner = candidates_for(inp, agent, inner_r, depth + 1);
      inner = filter_by_selector(inner, inp, agent);
    }
    if (inner_r.kind == Resolution::Kind::Missing) {
      r = inner_r;
      return {};
    }
    std::vector<world::ObjectId> kept;
    for (world::ObjectId id : ids) {
      for (world::ObjectId o : inner) {
        if (o == id) continue;
        bool holds = false;
        if (m.relation == "on")
          holds = w.is_on(id, o);
        else if (m.relation == "in")
          holds = w.is_in(id, o);
        else if (m.relation == "near" || m.relation == "at")
          holds = w.distance(id, o) <= kNearM;
        else if (m.relation == "of")
          holds = w.is_in(id, o) || w.is_on(id, o) || w.distance(id, o) <= kNearM;
        else if (m.relation == "under")
          holds = w.is_on(o, id) || w.bounds(o).min.y >= w.bounds(id).max.y - 0.02f;
        else if (m.relation == "above")  // higher up and close by: "the cabinet above the sink"
          holds = w.bounds(id).min.y >= w.bounds(o).max.y - 0.02f && w.distance(id, o) <= 2.0f * kNearM;
        else
          holds = true;  // behind / in front of depend on the viewer: not filtered
        if (holds) {
          kept.push_back(id);
          break;
        }
      }
    }
    if (kept.empty()) {
      r.kind = Resolution::Kind::Missing;
      r.message = "There is no " + noun + " " + m.relation + " the " + inp.head + ".";
      return {};
    }
    ids = std::move(kept);
  }
  return ids;
}

bool Grammar::held_by(std::vector<world::ObjectId>& ids, const NounPhrase& holder, const std::string& noun,
                      const std::string& agent, Resolution& r) const {
  const world::World& w = *ctx_.world;
  std::string who = find_agent(holder.head);
  if (holder.pronoun == "you") {
    who = agent;
  } else if (!holder.pronoun.empty()) {
    NounPhrase him;  // "he", "she": the agent "him"/"her" would name
    him.pronoun = "him";
    const Resolution hr = resolve(him, agent);
    if (hr.kind == Resolution::Kind::Resolved) who = hr.name;
  }
  int body = -1;
  for (std::size_t b = 0; b < w.bodies().size(); ++b)
    if (lower_equal(w.bodies()[b].agent, who)) body = static_cast<int>(b);
  std::vector<world::ObjectId> kept;
  for (world::ObjectId id : ids)
    if (body >= 0 && w.get(id)->held_by == body) kept.push_back(id);
  if (kept.empty()) {
    r.kind = Resolution::Kind::Missing;
    r.message = who.empty()       ? "I don't know who is holding the " + noun + "."
                : who == agent    ? "I'm not holding a " + noun + "."
                                  : spaced(who) + " is not holding a " + noun + ".";
    if (!who.empty() && who != agent) r.message[0] = static_cast<char>(std::toupper(r.message[0]));
    return false;
  }
  ids = std::move(kept);
  return true;
}

std::optional<glm::vec3> Grammar::anchor_point(const NounPhrase& anchor, const std::string& agent) const {
  const Resolution ar = resolve(anchor, agent);
  if (ar.kind != Resolution::Kind::Resolved) return std::nullopt;
  if (auto id = ctx_.world->find_by_name(ar.name)) return ctx_.world->bounds(*id).center();
  return std::nullopt;  // an agent or the speaker: measured from the agent's body
}

std::vector<world::ObjectId> Grammar::filter_by_selector(std::vector<world::ObjectId> ids, const NounPhrase& np,
                                                         const std::string& agent) const {
  if (ids.size() < 2 || np.selector.empty() || !ctx_.world) return ids;
  const world::World& w = *ctx_.world;
  if (np.selector == "other") {
    // Drop the most recently mentioned of these.
    for (auto it = state_.referents.rbegin(); it != state_.referents.rend(); ++it) {
      auto found =
          std::find_if(ids.begin(), ids.end(), [&](world::ObjectId id) { return w.get(id)->desc.name == it->name; });
      if (found != ids.end()) {
        ids.erase(found);
        break;
      }
    }
    return ids;
  }
  if ((np.selector == "nearest" || np.selector == "farthest") && !np.anchor.empty()) {
    const NounPhrase& a = np.anchor.front();
    std::function<float(world::ObjectId)> dist;
    if (a.pronoun.empty() && (a.head == "edge" || a.head == "edges")) {
      // "closest to the edge": of what it stands on, or of the whole named ("of the table").
      std::optional<world::ObjectId> whole;
      for (const NounPhrase::Modifier& m : a.modifiers)
        if (m.relation == "of" && !m.np.empty())
          if (const Resolution wr = resolve(m.np.front(), agent); wr.kind == Resolution::Kind::Resolved)
            whole = w.find_by_name(wr.name);
      dist = [&w, whole](world::ObjectId id) {
        std::optional<world::ObjectId> support = whole;
        if (!support)
          w.for_each([&](const world::Object& o) {
            if (!support && o.id != id && w.is_on(id, o.id)) support = o.id;
          });
        if (!support) return 1e9f;
        const world::Aabb b = w.bounds(*support);
        const glm::vec3 c = w.bounds(id).center();
        return std::min({c.x - b.min.x, b.max.x - c.x, c.z - b.min.z, b.max.z - c.z});
      };
    } else if (auto p = anchor_point(a, agent)) {
      dist = [&w, q = *p](world::ObjectId id) {
        const glm::vec3 c = w.bounds(id).center();
        return (c.x - q.x) * (c.x - q.x) + (c.z - q.z) * (c.z - q.z);
      };
    }
    if (dist) {
      auto less = [&](world::ObjectId x, world::ObjectId y) { return dist(x) < dist(y); };
      return {np.selector == "nearest" ? *std::min_element(ids.begin(), ids.end(), less)
                                       : *std::max_element(ids.begin(), ids.end(), less)};
    }
  }
  if (np.selector == "nearest" || np.selector == "farthest") {
    const world::Body* body = nullptr;
    for (const world::Body& b : w.bodies())
      if (lower_equal(b.agent, agent)) body = &b;
    glm::vec3 p{0.0f};
    if (body && !body->capsules.empty()) {
      for (const world::Capsule& c : body->capsules) p += (c.a + c.b) * 0.5f;
      p /= static_cast<float>(body->capsules.size());
    } else if (auto start = w.agent_start(agent)) {
      // No body yet (`vhuman parse`): where the scene puts the agent, which is
      // where the REPL's agent stands before it moves.
      p = *start;
    } else {
      return ids;
    }
    auto dist = [&](world::ObjectId id) {
      const glm::vec3 c = w.bounds(id).center();
      return (c.x - p.x) * (c.x - p.x) + (c.z - p.z) * (c.z - p.z);
    };
    auto it = np.selector == "nearest"
                  ? std::min_element(ids.begin(), ids.end(), [&](auto a, auto b) { return dist(a) < dist(b); })
                  : std::max_element(ids.begin(), ids.end(), [&](auto a, auto b) { return dist(a) < dist(b); });
    return {*it};
  }
  std::size_t k = 0;
  if (np.selector == "first")
    k = 0;
  else if (np.selector == "second")
    k = 1;
  else if (np.selector == "third")
    k = 2;
  else if (np.selector == "last")
    k = ids.size() - 1;
  else
    return ids;
  if (k >= ids.size()) return ids;
  return {ids[k]};
}

std::string Grammar::describe_candidate(world::ObjectId id, const std::vector<world::ObjectId>& all) const {
  const world::World& w = *ctx_.world;
  const world::ObjectDesc& d = w.get(id)->desc;
  for (const std::string& a : d.adjectives) {
    bool unique = true;
    for (world::ObjectId o : all)
      if (!(o == id) && contains(w.get(o)->desc.adjectives, a)) unique = false;
    if (unique) return "the " + a + " " + d.category;
  }
  return "the " + spaced(d.name);
}

std::string Grammar::which_question(const std::string& noun, const std::vector<world::ObjectId>& ids) const {
  std::vector<std::string> descs;
  for (world::ObjectId id : ids) descs.push_back(describe_candidate(id, ids));
  std::string list;
  for (std::size_t k = 0; k < descs.size(); ++k) {
    if (k > 0) list += (k + 1 == descs.size()) ? " or " : ", ";
    list += descs[k];
  }
  return "Which " + noun + ": " + list + "?";
}

Resolution Grammar::resolve(const NounPhrase& np, const std::string& agent) const {
  Resolution r;
  if (!np.pronoun.empty()) {
    const std::string& p = np.pronoun;
    std::string pk = "thing";
    if (auto m = lex_.pronouns.match(words_, np.first)) pk = *m->first;
    if (pk == "thing" || pk == "place") {
      // "it" prefers what was acted on, "there" a place something went to.
      const bool want_theme = pk == "thing";
      // "put the bowl in the cabinet, then close it": what opens and closes
      // is a container, so "it" is the latest container named in this input.
      if (want_theme && ctx_.world && (current_action_ == "open" || current_action_ == "close")) {
        for (auto it = state_.referents.rbegin(); it != state_.referents.rend(); ++it) {
          if (it->turn != state_.turn || it->name.empty()) continue;
          const auto id = ctx_.world->find_by_name(it->name);
          if (id && (ctx_.world->get(*id)->desc.flags & world::kContainer)) {
            r.kind = Resolution::Kind::Resolved;
            r.name = it->name;
            r.category = it->category;
            return r;
          }
        }
      }
      // Within this input first ("pick up the cup, walk to the shelf and put it
      // there"; "walk to the door, open it"), then the latest of the wanted
      // kind, then anything.
      for (int pass = 0; pass < 4; ++pass)
        for (auto it = state_.referents.rbegin(); it != state_.referents.rend(); ++it) {
          if (it->category == "agent") continue;
          if (pass < 2 && it->turn != state_.turn) continue;
          if ((pass == 0 || pass == 2) && it->theme != want_theme) continue;
          r.kind = it->name.empty() ? Resolution::Kind::Unchecked : Resolution::Kind::Resolved;
          r.name = it->name;
          r.category = it->category;
          return r;
        }
      if (!ctx_.world) return r;
      r.kind = Resolution::Kind::Missing;
      r.message = "I don't know what '" + p + "' refers to; name the object.";
      return r;
    }
    if (pk == "agent") {
      for (auto it = state_.referents.rbegin(); it != state_.referents.rend(); ++it) {
        if (it->category == "agent" && !lower_equal(it->name, agent)) {
          r.kind = Resolution::Kind::Resolved;
          r.name = it->name;
          r.category = "agent";
          return r;
        }
      }
      std::vector<std::string> others;
      for (const std::string& a : ctx_.agents)
        if (!lower_equal(a, agent)) others.push_back(a);
      if (others.size() == 1) {
        r.kind = Resolution::Kind::Resolved;
        r.name = others.front();
        r.category = "agent";
        return r;
      }
      r.category = "agent";
      return r;
    }
    if (pk == "self") {
      r.kind = Resolution::Kind::Resolved;
      r.name = agent;
      r.category = "agent";
      return r;
    }
    r.category = pk;  // speaker
    return r;
  }
  if (const std::string a = find_agent(np.head); !a.empty()) {
    r.kind = Resolution::Kind::Resolved;
    r.name = a;
    r.category = "agent";
    return r;
  }
  if (np.head.empty()) {
    r.kind = Resolution::Kind::Missing;
    r.message = "Expected the name of an object here.";
    return r;
  }
  const bool of_phrase = !np.modifiers.empty() && np.modifiers.front().relation == "of" &&
                         !np.modifiers.front().np.empty();
  // "the edge of the tub", "the end of the hall": the part is found by its whole.
  if (of_phrase && lex_.part_nouns.count(np.head)) {
    Resolution whole = resolve(np.modifiers.front().np.front(), agent);
    if (whole.kind != Resolution::Kind::Missing || !ctx_.world) return whole;
  }
  if (lex_.places.count(np.head) || lex_.places.count(singular(np.head))) {
    r.category = "place";
    return r;
  }
  if (!ctx_.world) {
    r.category = np.head == "one" ? std::string() : singular(np.head);
    return r;
  }
  std::vector<world::ObjectId> ids = candidates_for(np, agent, r, 0);
  // "a loaf of bread", "a glass of water": a measure of the thing the scene holds.
  if (r.kind == Resolution::Kind::Missing && of_phrase) {
    const bool was = speculative_;
    Resolution inner = resolve(np.modifiers.front().np.front(), agent);
    speculative_ = was;
    if (inner.kind != Resolution::Kind::Missing) return inner;
  }
  if (r.kind == Resolution::Kind::Missing) return r;
  ids = filter_by_selector(std::move(ids), np, agent);
  if (ids.size() == 1) {
    r.kind = Resolution::Kind::Resolved;
    r.name = ctx_.world->get(ids.front())->desc.name;
    r.category = ctx_.world->get(ids.front())->desc.category;
    return r;
  }
  r.kind = Resolution::Kind::Ambiguous;
  r.candidates = std::move(ids);
  return r;
}

}  // namespace vh::parser
