#include "tokenizer.h"

#include <cctype>
#include <cstdlib>

namespace vh::parser {
namespace {

bool is_alpha(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }
char lower(unsigned char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : static_cast<char>(c); }

// Length of the valid UTF-8 sequence starting at text[i], or 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  std::size_t n = 0;
  unsigned min = 0;
  unsigned cp = 0;
  if (c >= 0xC2 && c <= 0xDF) { n = 2; cp = c & 0x1F; min = 0x80; }
  else if (c >= 0xE0 && c <= 0xEF) { n = 3; cp = c & 0x0F; min = 0x800; }
  else if (c >= 0xF0 && c <= 0xF4) { n = 4; cp = c & 0x07; min = 0x10000; }
  else return 0;
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto cc = static_cast<unsigned char>(text[i + k]);
    if ((cc & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (cc & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

struct Contraction {
  const char* word;
  const char* first;
  const char* second;
};
constexpr Contraction kContractions[] = {
    {"don't", "do", "not"},     {"doesn't", "does", "not"}, {"didn't", "did", "not"},
    {"can't", "can", "not"},    {"cannot", "can", "not"},   {"won't", "will", "not"},
    {"isn't", "is", "not"},     {"aren't", "are", "not"},   {"wasn't", "was", "not"},
    {"shouldn't", "should", "not"}, {"couldn't", "could", "not"},
    {"what's", "what", "is"},   {"where's", "where", "is"}, {"who's", "who", "is"},
    {"it's", "it", "is"},       {"that's", "that", "is"},   {"there's", "there", "is"},
    {"let's", "let", "us"},     {"i'm", "i", "am"},         {"you're", "you", "are"},
    {"i'd", "i", "would"},      {"what're", "what", "are"},
};

}  // namespace

Tokenized tokenize(std::string_view text) {
  Tokenized out;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c <= ' ' || c == 0x7F) { ++i; continue; }
    if (c >= 0x80) {
      const std::size_t len = utf8_length(text, i);
      if (len == 0) {
        out.invalid_utf8.push_back(i);
        ++i;
      } else {
        // Typographic apostrophes and quotes are folded to ASCII; other
        // characters are reported and skipped.
        const std::string_view seq = text.substr(i, len);
        if (seq == "\xE2\x80\x99" || seq == "\xE2\x80\x98") {
          out.tokens.push_back({Token::Kind::Punct, "'", i, i + len, 0.0});
        } else if (seq != "\xE2\x80\x9C" && seq != "\xE2\x80\x9D") {
          out.foreign.push_back(i);
        }
        i += len;
      }
      continue;
    }
    if (c == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close != std::string_view::npos) {
        out.tokens.push_back({Token::Kind::Quote, valid_utf8(text.substr(i + 1, close - i - 1)), i, close + 1, 0.0});
        i = close + 1;
        continue;
      }
      ++i;
      continue;
    }
    const bool negative_number = (c == '-' && i + 1 < n && is_digit(static_cast<unsigned char>(text[i + 1])) &&
                                  (out.tokens.empty() || out.tokens.back().end < i));
    if (is_digit(c) || negative_number ||
        (c == '.' && i + 1 < n && is_digit(static_cast<unsigned char>(text[i + 1])))) {
      std::size_t j = i + (negative_number ? 1 : 0);
      bool dot = false;
      while (j < n && (is_digit(static_cast<unsigned char>(text[j])) ||
                       (!dot && text[j] == '.' && j + 1 < n && is_digit(static_cast<unsigned char>(text[j + 1]))))) {
        if (text[j] == '.') dot = true;
        ++j;
        if (j - i > 32) break;  // absurdly long numbers stop here; the rest is a new token
      }
      const std::string digits(text.substr(i, j - i));
      out.tokens.push_back({Token::Kind::Number, digits, i, j, std::strtod(digits.c_str(), nullptr)});
      i = j;
      continue;
    }
    if (is_alpha(c)) {
      std::size_t j = i;
      std::string word;
      while (j < n) {
        const auto d = static_cast<unsigned char>(text[j]);
        const bool inner = (d == '\'' || d == '-') && j + 1 < n && is_alpha(static_cast<unsigned char>(text[j + 1]));
        // Scene names as `:objects` lists them ("red_cup", "post_3") stay one word.
        const bool named = d == '_' && j + 1 < n && std::isalnum(static_cast<unsigned char>(text[j + 1]));
        const bool name_digit = std::isdigit(d) && word.find('_') != std::string::npos;
        if (!is_alpha(d) && !inner && !named && !name_digit) break;
        word += lower(d);
        ++j;
        if (word.size() > 64) break;  // no English word is longer
      }
      bool split = false;
      for (const Contraction& k : kContractions) {
        if (word == k.word) {
          out.tokens.push_back({Token::Kind::Word, k.first, i, j, 0.0});
          out.tokens.push_back({Token::Kind::Word, k.second, i, j, 0.0});
          split = true;
          break;
        }
      }
      if (!split) {
        // A possessive "'s" adds nothing the grammar uses: "ava's cup" → "ava cup".
        if (word.size() > 2 && word.compare(word.size() - 2, 2, "'s") == 0) word.resize(word.size() - 2);
        out.tokens.push_back({Token::Kind::Word, word, i, j, 0.0});
      }
      i = j;
      continue;
    }
    out.tokens.push_back({Token::Kind::Punct, std::string(1, static_cast<char>(c)), i, i + 1, 0.0});
    ++i;
  }
  return out;
}

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {
      out += text[i++];
      continue;
    }
    const std::size_t len = utf8_length(text, i);
    if (len == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text.substr(i, len));
      i += len;
    }
  }
  return out;
}

}  // namespace vh::parser
