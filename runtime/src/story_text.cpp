#include "story_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "vh/base/spelling.h"
#include "vh/runtime/expectation.h"

namespace vh::runtime {

std::string suggest(std::string_view word, const std::vector<std::string>& options) {
  std::string w = story_text::lower(word);
  std::string best;
  std::size_t best_d = SIZE_MAX;
  for (const std::string& o : options) {
    const auto d = static_cast<std::size_t>(edit_distance(w, o));
    if (d < best_d) {
      best_d = d;
      best = o;
    }
  }
  // About a third of the word's letters (at least one, at most three) may be wrong.
  std::size_t allowed = std::clamp<std::size_t>((w.size() + 1) / 3, 1, 3);
  // Equal but for case is worth saying; equal is not.
  if (best == word || best_d > allowed) return {};
  return best;
}

namespace story_text {

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string_view after_word(std::string_view s, std::string_view word) {
  std::size_t end = static_cast<std::size_t>(word.data() + word.size() - s.data());
  return trim(s.substr(std::min(end, s.size())));
}

std::optional<double> number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<double> seconds(std::string_view s) {
  // Largest time a story may name, seconds (a day): beyond it is a typo.
  constexpr double kMaxTime = 86400.0;
  s = trim(s);
  if (!s.empty() && s.back() == 's') s.remove_suffix(1);
  auto v = number(s);
  if (!v || *v < 0.0 || *v > kMaxTime) return std::nullopt;
  return v;
}

bool starts_with_word(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix && (s.size() == prefix.size() || is_space(s[prefix.size()]));
}

std::string_view strip_article(std::string_view s) {
  s = trim(s);
  for (std::string_view a : {"the", "a", "an"})
    if (starts_with_word(s, a)) return trim(s.substr(a.size()));
  return s;
}

std::size_t first_non_text(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) return i;
      ++i;
      continue;
    }
    // Length and the range of the second byte, which rules out overlong forms,
    // surrogates and code points past U+10FFFF.
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c == 0xE0) n = 3, lo = 0xA0;
    else if (c == 0xED) n = 3, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) n = 3;
    else if (c == 0xF0) n = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 4;
    else if (c == 0xF4) n = 4, hi = 0x8F;
    else return i;
    if (i + n > s.size()) return i;
    const auto c1 = static_cast<unsigned char>(s[i + 1]);
    if (c1 < lo || c1 > hi) return i;
    for (std::size_t k = 2; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string non_text_message(std::string_view s, std::size_t at) {
  char hex[8];
  const auto c = static_cast<unsigned char>(s[at]);
  std::snprintf(hex, sizeof hex, "0x%02X", c);
  if (c < 0x80) return std::string("expected text, got control character ") + hex;
  return std::string("expected UTF-8 text, got byte ") + hex;
}

std::string shown(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;  // bytes
  if (s.size() <= kMaxShown) return std::string(s);
  std::size_t cut = kMaxShown;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return std::string(s.substr(0, cut)) + "...";
}

bool non_finite_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  std::string w = lower(s);
  if (w == "nan" || w == "inf" || w == "infinity") return true;
  double v = 0.0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  // Out of range upwards only: 1e-999 underflows to a tiny number, not to infinity.
  return ec == std::errc::result_out_of_range && p == s.data() + s.size() && w.find("e-") == std::string::npos;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& options) {
  std::string s = suggest(word, options);
  return s.empty() ? std::string() : " (did you mean '" + shown(s) + "'?)";
}

}  // namespace story_text
}  // namespace vh::runtime
