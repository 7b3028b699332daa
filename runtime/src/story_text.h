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
// Offset of the first byte that is not text: not UTF-8 (RFC 3629: no overlong
// forms, no surrogates, at most U+10FFFF), or a control character other than
// tab and carriage return; npos when every byte is text.
std::size_t first_non_text(std::string_view s);
// What that byte is, as a message: "expected UTF-8 text, got byte 0xE9" or
// "expected text, got control character 0x00".
std::string non_text_message(std::string_view s, std::size_t at);
// s quoted as written when short, else its first bytes and "..." (never cut
// inside a UTF-8 character): a message names the word, it does not repeat a
// megabyte of it.
std::string shown(std::string_view s);
// Whether s reads as a number that is not finite: nan, inf, infinity (any case,
// with a sign) or one too large for a double (1e999).
bool non_finite_number(std::string_view s);
// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& options);

}  // namespace vh::runtime::story_text
