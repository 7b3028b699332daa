#pragma once
// JSON parsed together with where each value sits in the text, so a loader can
// report a semantic error (a negative size, an unknown key) at the offending
// value's file:line:column. nlohmann/json stays out of the public headers.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "vh/base/diagnostic.h"

namespace vh::world {

// The byte span of one JSON value and, recursively, of its members or elements.
// Offsets are 0-based byte offsets into the parsed text; turn them into a
// SourceLoc with vh::locate.
struct JsonLocation {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  // A named member; its own type, defined below, because a std::pair of this
  // still-incomplete struct is rejected by clang with libstdc++ 12.
  struct Member;

  std::size_t offset = 0;        // first byte of the value ('{', '[', '"', digit, …)
  std::size_t end = 0;           // one past its last byte
  std::size_t key_offset = npos; // opening quote of its key, for object members
  std::vector<Member> members;         // objects, file order
  std::vector<JsonLocation> elements;                         // arrays

  // The member with this (decoded) key, or nullptr.
  const JsonLocation* member(std::string_view key) const;
};

struct JsonLocation::Member {
  Member(std::string key, JsonLocation where) : first(std::move(key)), second(std::move(where)) {}
  std::string first;    // the decoded key
  JsonLocation second;  // where its value is
};

// Parses strict JSON (RFC 8259; a UTF-8 byte order mark is skipped). Throws
// InputError naming file:line:column for a syntax error, a number too large for
// a double (1e999), or a key given twice in one object (at the second one).
// `value` receives the document, `where` its locations; the two trees match.
void parse_located_json(std::string_view text, const std::string& file, nlohmann::json& value,
                        JsonLocation& where);

}  // namespace vh::world
