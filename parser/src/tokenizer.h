#pragma once
// Splits an instruction into lower-cased words, numbers, quoted strings and
// punctuation, each with its byte span, and reports bytes that are not valid UTF-8.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vh::parser {

struct Token {
  enum class Kind { Word, Number, Quote, Punct } kind = Kind::Word;
  std::string text;  // lower case; a Quote's contents as typed; a Punct's character
  std::size_t begin = 0, end = 0;  // bytes in the input, end exclusive
  double number = 0.0;             // for Number
};

struct Tokenized {
  std::vector<Token> tokens;
  std::vector<std::size_t> invalid_utf8;  // offsets of bytes that start no valid sequence
  std::vector<std::size_t> foreign;       // offsets of valid non-ASCII characters skipped
};

// Contractions become two words ("don't" → "do" "not", "where's" → "where" "is"),
// both spanning the contraction. Control characters are whitespace.
Tokenized tokenize(std::string_view text);

// The text with every byte that starts no valid UTF-8 sequence replaced by
// U+FFFD, so that it can be printed as JSON.
std::string valid_utf8(std::string_view text);

}  // namespace vh::parser
