#pragma once
// Where user input went wrong, and what was expected there. Every loader and the
// parser report errors this way; libraries throw InputError and never exit.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace vh {

// A place in a named input. line and column are 1-based; 0 means "unknown".
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:column", dropping the parts that are unknown.
  std::string str() const;
};

// 1-based line and column of byte `offset` in `text` (columns count bytes).
SourceLoc locate(const std::string& file, std::string_view text, std::size_t offset);

// Bad user input: a malformed file, story, flag or instruction. what() is the
// full message "file:line:column: error: message".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc loc, const std::string& message);
  const SourceLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

}  // namespace vh
