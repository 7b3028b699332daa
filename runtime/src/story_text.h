#pragma once
// Text helpers shared by the storyboard and expectation parsers: views into
// one line, so every error can name its column.
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vh::runtime::story_text {

// A problem in one line: where (a view into the line) and what was expected.
struct LineError : std::runtime_error {
  LineError(std::string_view at, const std::string& message) : std::runtime_error(message), at(at) {}
  std::string_view at;
};

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view s);
std::string lower(std::string_view s);
// Splits on spaces and tabs; each word is a view into s.
std::vector<std::string_view> words(std::string_view s);
// The part of s after its first word (trimmed); empty if none.
std::string_view after_word(std::string_view s, std::string_view word);
// "2.5" or "2.5s", in [0, one day]; nullopt otherwise.
std::optional<double> seconds(std::string_view s);
std::optional<double> number(std::string_view s);
// s starts with `prefix` followed by a space or the end (case-sensitive).
bool starts_with_word(std::string_view s, std::string_view prefix);
// "the red cup" → "red cup"; "the" / "a" / "an" dropped from the front.
std::string_view strip_article(std::string_view s);
// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& options);

}  // namespace vh::runtime::story_text
