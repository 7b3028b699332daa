#include "json_locations.h"

#include <algorithm>
#include <unordered_map>

#include <nlohmann/json.hpp>

namespace vh::world {
namespace {

using nlohmann::json;

// Only watches for the first error: nlohmann reports where its lexer stopped,
// which plain json::parse exceptions do not give for a number overflow.
class SyntaxChecker : public nlohmann::json_sax<json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    failed = true;
    chars_read = position;
    token = last_token;
    id = ex.id;
    what = ex.what();
    return false;
  }

  bool failed = false;
  std::size_t chars_read = 0;  // bytes the lexer had read when it stopped
  std::string token;
  int id = 0;
  std::string what;
};

// nlohmann's own text minus its "[json.exception…] parse error at line L,
// column C: " prefix, which would repeat (with a different column rule) what
// the SourceLoc says.
std::string strip_prefix(const std::string& what) {
  std::string_view m = what;
  if (m.starts_with('[')) {
    std::size_t close = m.find("] ");
    if (close != std::string_view::npos) m.remove_prefix(close + 2);
  }
  if (m.starts_with("parse error")) {
    std::size_t colon = m.find(": ");
    if (colon != std::string_view::npos) m.remove_prefix(colon + 2);
  }
  return std::string(m);
}

[[noreturn]] void throw_syntax_error(const SyntaxChecker& c, std::string_view text,
                                     const std::string& file) {
  constexpr int kNumberOverflow = 406;
  if (c.id == kNumberOverflow) {
    // The lexer stops right after the number, so the token ends at chars_read.
    std::size_t start = c.chars_read >= c.token.size() ? c.chars_read - c.token.size() : 0;
    if (text.substr(start, c.token.size()) != c.token) start = c.chars_read;
    throw InputError(locate(file, text, start),
                     "expected a finite number, got " + c.token + " (too large for a double)");
  }
  // The lexer's count includes the byte that revealed the error: point at it,
  // unless a whole string or number arrived where it may not be (a missing
  // comma): then point at that token's first byte. Only string and number
  // tokens are recorded exactly by nlohmann, hence the restriction.
  std::size_t at = c.chars_read > 0 ? c.chars_read - 1 : 0;
  bool misplaced_token = c.what.find("unexpected string literal") != std::string::npos ||
                         c.what.find("unexpected number literal") != std::string::npos;
  if (misplaced_token && c.chars_read >= c.token.size() &&
      text.substr(c.chars_read - c.token.size(), c.token.size()) == c.token)
    at = c.chars_read - c.token.size();
  std::string message = "invalid JSON: " + strip_prefix(c.what);
  // nlohmann says what it expected for misplaced tokens, not for bad ones.
  if (message.find("expected") == std::string::npos) {
    if (message.find("invalid literal") != std::string::npos)
      message += "; expected a value: true, false, null, a number, a string, an array or an object";
    else if (message.find("invalid string") != std::string::npos)
      message += "; expected a string of UTF-8 text with escapes \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX";
    else
      message += "; expected JSON as in RFC 8259";
  }
  throw InputError(locate(file, text, at), message);
}

// Walks text that nlohmann has already accepted, so it only needs to find where
// each value starts and ends; it never has to diagnose bad syntax.
class LocationScanner {
 public:
  LocationScanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  JsonLocation document() {
    if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
    return value(0);
  }

 private:
  // Deep enough for any scene; shallow enough that recursion cannot overflow
  // the stack on hostile input such as 100000 nested '['.
  static constexpr int kMaxDepth = 256;

  void skip_space() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
  }

  void skip_string() {
    ++pos_;  // opening quote
    while (pos_ < text_.size() && text_[pos_] != '"') pos_ += text_[pos_] == '\\' ? 2 : 1;
    ++pos_;  // closing quote
  }

  std::string key_text(std::size_t start, std::size_t end) const {
    std::string_view quoted = text_.substr(start, end - start);
    if (quoted.find('\\') == std::string_view::npos)
      return std::string(quoted.substr(1, quoted.size() - 2));
    return json::parse(quoted).get<std::string>();
  }

  JsonLocation value(int depth) {
    skip_space();
    JsonLocation loc;
    loc.offset = pos_;
    if (depth > kMaxDepth)
      throw InputError(locate(file_, text_, pos_),
                       "expected at most " + std::to_string(kMaxDepth) + " nested arrays or objects");
    char c = text_[pos_];
    if (c == '{') {
      ++pos_;
      // Key → index in loc.members: a duplicate is found in O(1), not by a
      // scan of the members so far (quadratic in an object of 100 000 keys).
      std::unordered_map<std::string, std::size_t> keys;
      for (skip_space(); text_[pos_] != '}'; skip_space()) {
        if (text_[pos_] == ',') {
          ++pos_;
          skip_space();
        }
        std::size_t key_start = pos_;
        skip_string();
        std::string key = key_text(key_start, pos_);
        if (auto [it, added] = keys.try_emplace(key, loc.members.size()); !added)
          throw InputError(locate(file_, text_, key_start),
                           "duplicate key \"" + key + "\" (first given at " +
                               locate(file_, text_, loc.members[it->second].second.key_offset).str() +
                               "); expected each key once per object");
        skip_space();
        ++pos_;  // ':'
        JsonLocation member = value(depth + 1);
        member.key_offset = key_start;
        loc.members.emplace_back(std::move(key), std::move(member));
      }
      ++pos_;
    } else if (c == '[') {
      ++pos_;
      for (skip_space(); text_[pos_] != ']'; skip_space()) {
        if (text_[pos_] == ',') ++pos_;
        loc.elements.push_back(value(depth + 1));
      }
      ++pos_;
    } else if (c == '"') {
      skip_string();
    } else {
      // A number or true/false/null: runs to the next delimiter.
      while (pos_ < text_.size() && std::string_view(" \t\n\r,]}").find(text_[pos_]) == std::string_view::npos)
        ++pos_;
    }
    loc.end = pos_;
    return loc;
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

}  // namespace

const JsonLocation* JsonLocation::member(std::string_view key) const {
  auto it = std::find_if(members.begin(), members.end(),
                         [&](const auto& m) { return m.first == key; });
  return it == members.end() ? nullptr : &it->second;
}

void parse_located_json(std::string_view text, const std::string& file, json& value,
                        JsonLocation& where) {
  SyntaxChecker checker;
  json::sax_parse(text.begin(), text.end(), &checker);
  // nlohmann's lexer takes a NUL byte outside a string for the end of the
  // input: "{}\0anything" would be accepted, and "{\"a\":\0}" reported as
  // ending early. Inside a string it is the control character it reports.
  const std::size_t nul = text.find('\0');
  const bool in_string = checker.failed && checker.what.find("control character") != std::string::npos;
  if (nul != std::string_view::npos && !in_string && (!checker.failed || nul < checker.chars_read))
    throw InputError(locate(file, text, nul),
                     "invalid JSON: a NUL byte (0x00); expected JSON text, which has none outside an escape");
  if (checker.failed) throw_syntax_error(checker, text, file);
  value = json::parse(text.begin(), text.end());
  where = LocationScanner(text, file).document();
}

}  // namespace vh::world
