#pragma once
// Where user input went wrong, and what was expected there. Every loader and the
// parser report errors this way; libraries throw InputError and never exit.
#include <cstddef>
#include <cstdint>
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

// What kind of problem a Diagnostic reports, so a caller can act on it (defer
// what the world may still change, refuse what it never will) without reading
// or re-deriving its text.
enum class DiagnosticCode : std::uint8_t {
  Other,         // none of the kinds below
  Syntax,        // the words do not make an instruction of the kinds understood
  UnknownWord,   // a word (verb, filler) the lexicon does not know
  UnknownAgent,  // a name that is nobody in the scene
  Reference,     // an object phrase that fits nothing in the world as it is now
  Ambiguous,     // more than one thing fits (asked as a Question)
  Range,         // a quantity or coordinate out of its range
  Limit,         // the input is longer or has more steps than the bounds allow
  Unsupported,   // understood, but not something the agents can do
  Ignored,       // a word that fit nothing and was left out
  Assumed,       // a default was taken (a number without unit)
  Cancelled,     // "never mind": the pending instruction is dropped
};
const char* to_string(DiagnosticCode c);
// Whether the same words could read differently once the world changes (an
// object brought in or removed, a second cup put down): Reference, Ambiguous.
bool depends_on_world(DiagnosticCode c);

// One finding about a piece of input text (an instruction), by byte span.
struct Diagnostic {
  enum class Severity : std::uint8_t { Error, Warning, Question } severity = Severity::Error;
  std::string message;
  std::size_t begin = 0, end = 0;  // byte span in the input, end exclusive
  DiagnosticCode code = DiagnosticCode::Other;
};
const char* to_string(Diagnostic::Severity s);

}  // namespace vh
