#pragma once
// What the grammar's stages share: the bounds on work per input and small
// word tests (grammar.cpp: clauses and sentences; verbs.cpp: verbs and their
// lexical categories; phrases.cpp: noun phrases and what they refer to).
#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "vh/base/diagnostic.h"
#include "vh/base/spelling.h"

namespace vh::parser::detail {

using Severity = Diagnostic::Severity;

// Bounds on work per input, whatever its shape.
constexpr int kMaxClauses = 64;
constexpr int kMaxNpDepth = 8;          // "the cup on the table near the shelf …"
constexpr std::size_t kMaxNpWords = 6;  // adjectives + head
constexpr float kMaxDistanceM = 1000.0f;
constexpr float kMaxDurationS = 3600.0f;
constexpr float kMaxAngleRad = 62.8318531f;  // ten turns
constexpr float kNearM = 1.0f;               // "near", "by", "next to": within this of the bounds
constexpr int kMaxRepeat = 10;             // "wave 10 times" at most
constexpr float kVerbMannerWeight = 0.5f;  // share of a verb's own manner (WordNet gloss, lexicon)

constexpr int kWordNetVerb = 2;
constexpr int kWordNetNoun = 1;

// The closest word of several classes: the fewest edits first, then a word
// that keeps the first letter ("trun" → turn rather than run), then the class
// listed first. Empty when none is within nearest_word's bound.
inline std::string closest(const std::string& word, std::initializer_list<const std::vector<std::string>*> classes) {
  const int bound = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
  std::string best;
  int best_score = 1 << 20;
  for (const std::vector<std::string>* c : classes) {
    for (const std::string& w : *c) {
      if (w == word) continue;
      // The distance is at least the difference in length: most candidates stop here.
      const int gap = static_cast<int>(w.size()) - static_cast<int>(word.size());
      if (gap > bound || -gap > bound) continue;
      const int d = edit_distance(word, w);
      if (d > bound) continue;
      const int score = d * 2 + (w.empty() || word.empty() || w[0] != word[0] ? 1 : 0);
      if (score < best_score) {
        best_score = score;
        best = w;
      }
    }
  }
  return best;
}

inline std::string spaced(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

inline std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

inline bool contains(const std::vector<std::string>& v, std::string_view w) {
  return std::find(v.begin(), v.end(), w) != v.end();
}

inline bool lower_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

// Actions whose "at"/"to" object is what they are about rather than a place.
inline bool at_is_theme(const std::string& a) {
  return a == "look_at" || a == "glance_at" || a == "point_at" || a == "face" || a == "watch" || a == "monitor" ||
         a == "look_for" || a == "reach_for";
}
inline bool to_is_recipient(const std::string& a) {
  return a == "give" || a == "say" || a == "answer" || a == "wave" || a == "nod" || a == "shake_head";
}

}  // namespace vh::parser::detail
