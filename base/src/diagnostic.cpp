#include "vh/base/diagnostic.h"

#include <algorithm>
#include <string_view>
#include <utility>

namespace vh {

std::string SourceLoc::str() const {
  std::string out = file;
  if (line <= 0) return out;
  if (!out.empty()) out += ':';
  out += std::to_string(line);
  if (column > 0) out += ':' + std::to_string(column);
  return out;
}

SourceLoc locate(const std::string& file, std::string_view text, std::size_t offset) {
  // An offset past the end names the end of input (where "unexpected end" errors are).
  offset = std::min(offset, text.size());
  std::string_view before = text.substr(0, offset);
  std::size_t last_newline = before.rfind('\n');
  int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  std::size_t line_start = last_newline == std::string_view::npos ? 0 : last_newline + 1;
  return SourceLoc{file, line, static_cast<int>(offset - line_start) + 1};
}

namespace {

std::string full_message(const SourceLoc& loc, const std::string& message) {
  std::string where = loc.str();
  return where.empty() ? "error: " + message : where + ": error: " + message;
}

}  // namespace

InputError::InputError(SourceLoc loc, const std::string& message)
    : std::runtime_error(full_message(loc, message)), loc_(std::move(loc)), message_(message) {}

}  // namespace vh
