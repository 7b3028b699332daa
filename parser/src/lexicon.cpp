#include "lexicon.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

#include "vh/data/embedded.h"
#include "vh/base/diagnostic.h"

namespace vh::parser {
namespace {

using nlohmann::json;

// Split at blanks. Called for every phrase of every table when the lexicon
// loads: a stream per phrase was a quarter of the first parse's instructions.
std::vector<std::string> split_words(const std::string& phrase) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < phrase.size()) {
    while (i < phrase.size() && std::isspace(static_cast<unsigned char>(phrase[i]))) ++i;
    std::size_t j = i;
    while (j < phrase.size() && !std::isspace(static_cast<unsigned char>(phrase[j]))) ++j;
    if (j > i) out.emplace_back(phrase, i, j - i);
    i = j;
  }
  return out;
}

// Speed factors stay in this range however many manner words combine.
constexpr float kMinSpeed = 0.2f;
constexpr float kMaxSpeed = 3.0f;

par::Effort scaled(const par::Effort& e, float k) { return {e.space * k, e.weight * k, e.time * k, e.flow * k}; }

}  // namespace

template <typename T>
void PhraseTable<T>::add(const std::string& phrase, T value) {
  std::vector<std::string> words = split_words(phrase);
  if (words.empty()) return;
  auto& list = by_first_[words.front()];
  list.emplace_back(std::move(words), std::move(value));
}

template <typename T>
std::optional<std::pair<const T*, std::size_t>> PhraseTable<T>::match(const std::vector<std::string>& words,
                                                                       std::size_t i) const {
  if (i >= words.size()) return std::nullopt;
  auto it = by_first_.find(words[i]);
  if (it == by_first_.end()) return std::nullopt;
  const T* best = nullptr;
  std::size_t best_len = 0;
  for (const auto& [phrase, value] : it->second) {
    if (phrase.size() <= best_len || i + phrase.size() > words.size()) continue;
    bool ok = true;
    for (std::size_t k = 1; k < phrase.size() && ok; ++k) ok = words[i + k] == phrase[k];
    if (ok) {
      best = &value;
      best_len = phrase.size();
    }
  }
  if (!best) return std::nullopt;
  return std::make_pair(best, best_len);
}

template <typename T>
bool PhraseTable<T>::contains(std::string_view phrase) const {
  const std::vector<std::string> words = split_words(std::string(phrase));
  auto m = match(words, 0);
  return m && m->second == words.size();
}

template <typename T>
std::vector<std::string> PhraseTable<T>::phrases() const {
  std::vector<std::string> out;
  for (const auto& [first, list] : by_first_) {
    for (const auto& [phrase, value] : list) {
      std::string s;
      for (const std::string& w : phrase) s += (s.empty() ? "" : " ") + w;
      out.push_back(std::move(s));
    }
  }
  return out;
}

template class PhraseTable<std::string>;
template class PhraseTable<int>;
template class PhraseTable<float>;
template class PhraseTable<par::Role>;
template class PhraseTable<MannerEntry>;
template class PhraseTable<VerbFrame>;

Lexicon Lexicon::from_json(std::string_view text, const std::string& filename) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw InputError(locate(filename, text, e.byte > 0 ? e.byte - 1 : 0), std::string("invalid JSON: ") + e.what());
  }
  auto fail = [&](const std::string& key, const std::string& msg) -> void {
    const std::size_t at = text.find("\"" + key + "\"");
    throw InputError(locate(filename, text, at == std::string_view::npos ? 0 : at), "\"" + key + "\": " + msg);
  };
  std::string current;  // the section being read, to place type errors
  auto section = [&](const char* key, json::value_t type) -> const json& {
    current = key;
    if (!doc.is_object() || !doc.contains(key) || doc[key].type() != type)
      fail(key, type == json::value_t::array ? "expected an array" : "expected an object");
    return doc[key];
  };
  Lexicon lex;
  try {
    for (const json& w : section("determiners", json::value_t::array)) lex.determiners.insert(w.get<std::string>());
    for (auto& [k, v] : section("pronouns", json::value_t::object).items()) lex.pronouns.add(k, v.get<std::string>());
    for (const json& w : section("politeness", json::value_t::array)) lex.politeness.add(w.get<std::string>(), 0);
    for (auto& [k, v] : section("prepositions", json::value_t::object).items()) {
      auto role = par::role_from_string(v.get<std::string>());
      if (!role) fail(k, "unknown role \"" + v.get<std::string>() + "\"");
      lex.prepositions.add(k, *role);
    }
    for (auto& [k, v] : section("relations", json::value_t::object).items()) lex.relations.add(k, v.get<std::string>());
    for (auto& [k, v] : section("directions", json::value_t::object).items()) lex.directions[k] = v.get<float>();
    for (auto& [k, v] : section("numbers", json::value_t::object).items()) lex.numbers.add(k, v.get<float>());
    for (auto& [k, v] : section("units", json::value_t::object).items()) {
      if (!v.is_array() || v.size() != 2) fail(k, "expected [kind, scale]");
      const std::string kind = v[0].get<std::string>();
      Unit u;
      if (kind == "distance") u.kind = UnitKind::Distance;
      else if (kind == "duration") u.kind = UnitKind::Duration;
      else if (kind == "angle") u.kind = UnitKind::Angle;
      else fail(k, "unit kind must be distance, duration or angle");
      u.scale = v[1].get<float>();
      lex.units[k] = u;
    }
    for (auto& [k, v] : section("irregular_verbs", json::value_t::object).items()) lex.irregular_verbs[k] = v.get<std::string>();
    for (const json& w : section("places", json::value_t::array)) lex.places.insert(w.get<std::string>());
    for (auto& [k, v] : section("intensifiers", json::value_t::object).items()) lex.intensifiers.add(k, v.get<float>());
    static const char* kFactors[] = {"space", "weight", "time", "flow"};
    for (auto& [k, v] : section("effort_words", json::value_t::object).items()) {
      int idx = -1;
      for (int f = 0; f < 4; ++f)
        if (v[0].get<std::string>() == kFactors[f]) idx = f;
      if (idx < 0) fail(k, "expected [space|weight|time|flow, value]");
      lex.effort_words[k] = {idx, v[1].get<float>()};
    }
    for (const json& w : section("effort_nouns", json::value_t::array)) lex.effort_nouns.insert(w.get<std::string>());
    for (auto& [k, v] : section("verb_manner", json::value_t::object).items())
      lex.verb_manner[k] = v.get<std::vector<std::string>>();
    for (const json& w : section("vocative_groups", json::value_t::array)) lex.vocative_groups.add(w.get<std::string>(), 0);
    for (auto& [k, v] : section("conjunctions", json::value_t::object).items()) lex.conjunctions.add(k, v.get<std::string>());
    for (const json& w : section("cancel", json::value_t::array)) lex.cancel.add(w.get<std::string>(), 0);
    for (const json& m : section("manner", json::value_t::array)) {
      MannerEntry e;
      const std::string phrase = m.at("phrase").get<std::string>();
      e.words = split_words(phrase);
      const json& ef = m.at("effort");
      e.shift = {ef.value("space", 0.0f), ef.value("weight", 0.0f), ef.value("time", 0.0f), ef.value("flow", 0.0f)};
      e.speed = m.value("speed", 1.0f);
      if (!(e.speed > 0.0f)) fail(phrase, "speed must be > 0");
      lex.manner.add(phrase, e);
    }
    // Sections a replacement lexicon from before them may lack.
    auto optional = [&](const char* key, json::value_t type) -> const json* {
      current = key;
      if (!doc.contains(key)) return nullptr;
      if (doc[key].type() != type) fail(key, type == json::value_t::array ? "expected an array" : "expected an object");
      return &doc[key];
    };
    auto words = [&](const char* key, std::set<std::string, std::less<>>& out) {
      if (const json* a = optional(key, json::value_t::array))
        for (const json& w : *a) out.insert(w.get<std::string>());
    };
    auto phrases = [&](const char* key, PhraseTable<int>& out) {
      if (const json* a = optional(key, json::value_t::array))
        for (const json& w : *a) out.add(w.get<std::string>(), 0);
    };
    phrases("fillers", lex.fillers);
    if (const json* c = optional("compounds", json::value_t::object))
      for (auto& [k, v] : c->items()) lex.compounds[k] = split_words(v.get<std::string>());
    words("part_nouns", lex.part_nouns);
    words("unsupported_verbs", lex.unsupported_verbs);
    words("subject_nouns", lex.subject_nouns);
    words("subject_pronouns", lex.subject_pronouns);
    phrases("prompt_wrappers", lex.prompt_wrappers);
    phrases("purpose", lex.purpose);
    words("body_parts", lex.body_parts);
    words("possessives", lex.possessives);
    words("copulas", lex.copulas);
    words("particles", lex.particles);
    words("greetings", lex.greetings);
    words("skip_words", lex.skip_words);
    words("holding_verbs", lex.holding_verbs);
    if (const json* sel = optional("selectors", json::value_t::object))
      for (auto& [k, v] : sel->items()) lex.selectors[k] = v.get<std::string>();
    if (const json* t = optional("turn_idioms", json::value_t::object)) {
      for (const char* k : {"verbs", "determiners", "modifiers", "heads"}) {
        auto& set = std::string(k) == "verbs"         ? lex.turn_idioms.verbs
                    : std::string(k) == "determiners" ? lex.turn_idioms.determiners
                    : std::string(k) == "modifiers"   ? lex.turn_idioms.modifiers
                                                      : lex.turn_idioms.heads;
        for (const json& w : t->value(k, json::array())) set.insert(w.get<std::string>());
      }
    }
    if (const json* dm = optional("wordnet_domains", json::value_t::object))
      for (auto& [k, v] : dm->items())
        if (v.is_array())
          for (const json& w : v) lex.wordnet_domains[k].insert(w.get<std::string>());
    if (const json* f = optional("verb_frames", json::value_t::object)) {
      for (auto& [k, v] : f->items()) {
        VerbFrame vf;
        vf.action = v.at("action").get<std::string>();
        if (v.contains("role")) {
          vf.role = par::role_from_string(v["role"].get<std::string>());
          if (!vf.role) fail(k, "unknown role \"" + v["role"].get<std::string>() + "\"");
        }
        vf.relation = v.value("relation", std::string());
        vf.direction = v.value("direction", std::string());
        lex.verb_frames.add(k, vf);
      }
    }
  } catch (const json::exception& e) {
    fail(current, std::string("unexpected value type (") + e.what() + ")");
  }
  return lex;
}

void Lexicon::add_manner_templates(std::string_view text, const std::string& filename) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw InputError(locate(filename, text, e.byte > 0 ? e.byte - 1 : 0), std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("templates") || !doc["templates"].is_array())
    throw InputError(locate(filename, text, 0), "\"templates\": expected an array");
  try {
    for (const json& t : doc["templates"]) {
      MannerEntry e;
      const json& ef = t.at("effort");
      e.shift = {ef.value("space", 0.0f), ef.value("weight", 0.0f), ef.value("time", 0.0f), ef.value("flow", 0.0f)};
      e.speed = t.value("speed", 1.0f);
      if (!(e.speed > 0.0f)) throw InputError(locate(filename, text, 0), "speed must be > 0");
      for (const json& w : t.at("like")) {
        const std::string who = w.get<std::string>();
        const bool vowel = !who.empty() && std::string("aeiou").find(who[0]) != std::string::npos;
        for (const std::string& phrase :
             {"like " + who, std::string("like ") + (vowel ? "an " : "a ") + who, "like the " + who}) {
          if (manner.match(split_words(phrase), 0) && manner.contains(phrase)) continue;
          MannerEntry m = e;
          m.words = split_words(phrase);
          manner.add(phrase, m);
        }
      }
    }
  } catch (const json::exception& e) {
    throw InputError(locate(filename, text, 0), std::string("\"templates\": unexpected value (") + e.what() + ")");
  }
}

const Lexicon& Lexicon::builtin() {
  static const Lexicon instance = [] {
    auto text = data::file("lexicon.json");
    if (!text) throw InputError(SourceLoc{"lexicon.json"}, "the embedded lexicon is missing");
    Lexicon lex = from_json(*text, data::origin("lexicon.json"));
    if (auto templates = data::file("manner_templates.json"))
      lex.add_manner_templates(*templates, data::origin("manner_templates.json"));
    return lex;
  }();
  return instance;
}

MannerMatch match_manner(const Lexicon& lex, const std::vector<std::string>& words, std::size_t i) {
  MannerMatch out;
  std::size_t j = i;
  float k = 1.0f;
  std::string intens;
  // Intensifiers multiply: "very very slowly" is stronger than "very slowly".
  for (int guard = 0; guard < 4; ++guard) {
    auto m = lex.intensifiers.match(words, j);
    if (!m) break;
    k *= *m->first;
    for (std::size_t q = 0; q < m->second; ++q) intens += words[j + q] + " ";
    j += m->second;
  }
  std::string phrase;
  const MannerEntry* entry = nullptr;
  std::size_t len = 0;
  if (auto m = lex.manner.match(words, j)) {
    entry = m->first;
    len = m->second;
  } else if (j + 1 < words.size() && words[j] == "more" && words[j + 1].size() > 2) {
    // "more slowly" is the comparative of the adverb.
    if (auto m2 = lex.manner.match(words, j + 1)) {
      entry = m2->first;
      len = m2->second + 1;
      k *= 0.7f;
    }
  }
  if (!entry && j + 2 < words.size() && (words[j] == "in" || words[j] == "with" || words[j] == "at")) {
    // "in a careful way", "in a relaxed manner": the adjective's adverb; and
    // "with strong weight", "with a light touch": Effort words.
    std::size_t q = j + 1;
    if (words[q] == "a" || words[q] == "an") ++q;
    if (q + 1 < words.size()) {
      const std::string& adj = words[q];
      const std::string& noun = words[q + 1];
      // "at a slow pace": only a pace follows "at".
      const bool frame = words[j] == "at" ? (noun == "pace" || noun == "speed" || noun == "tempo")
                                          : noun == "way" || noun == "manner" || noun == "fashion" ||
                                                lex.effort_nouns.count(noun);
      if (frame) {
        std::vector<std::string> forms{adj + "ly", adj};
        if (adj.size() > 2 && adj.back() == 'y') forms.push_back(adj.substr(0, adj.size() - 1) + "ily");
        if (adj.size() > 2 && adj.compare(adj.size() - 2, 2, "le") == 0) forms.push_back(adj.substr(0, adj.size() - 1) + "y");
        for (const std::string& f : forms) {
          if (auto m3 = lex.manner.match(std::vector<std::string>{f}, 0)) {
            entry = m3->first;
            len = q + 2 - j;
            break;
          }
        }
        if (!entry) {
          if (auto ew = lex.effort_words.find(adj); ew != lex.effort_words.end()) {
            par::Effort e{};
            float* factor[4] = {&e.space, &e.weight, &e.time, &e.flow};
            *factor[ew->second.first] = ew->second.second;
            out.shift = scaled(e, k);
            out.speed = 1.0f;
            out.length = q + 2 - i;
            for (std::size_t w = i; w < i + out.length; ++w) out.phrase += (w > i ? " " : "") + words[w];
            return out;
          }
        }
      }
    }
  }
  if (!entry) return out;
  out.length = j + len - i;
  for (std::size_t w = i; w < i + out.length; ++w) out.phrase += (w > i ? " " : "") + words[w];
  out.shift = scaled(entry->shift, k);
  out.speed = std::clamp(std::pow(entry->speed, k), kMinSpeed, kMaxSpeed);
  return out;
}

}  // namespace vh::parser
