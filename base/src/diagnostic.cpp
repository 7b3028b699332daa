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

const char* to_string(DiagnosticCode c) {
  switch (c) {
    case DiagnosticCode::Other: return "other";
    case DiagnosticCode::Syntax: return "syntax";
    case DiagnosticCode::UnknownWord: return "unknown_word";
    case DiagnosticCode::UnknownAgent: return "unknown_agent";
    case DiagnosticCode::Reference: return "reference";
    case DiagnosticCode::Ambiguous: return "ambiguous";
    case DiagnosticCode::Range: return "range";
    case DiagnosticCode::Limit: return "limit";
    case DiagnosticCode::Unsupported: return "unsupported";
    case DiagnosticCode::Ignored: return "ignored";
    case DiagnosticCode::Assumed: return "assumed";
    case DiagnosticCode::Cancelled: return "cancelled";
  }
  return "other";
}

bool depends_on_world(DiagnosticCode c) { return c == DiagnosticCode::Reference || c == DiagnosticCode::Ambiguous; }

const char* to_string(Diagnostic::Severity s) {
  switch (s) {
    case Diagnostic::Severity::Error: return "error";
    case Diagnostic::Severity::Warning: return "warning";
    case Diagnostic::Severity::Question: return "question";
  }
  return "error";
}

InputError::InputError(SourceLoc loc, const std::string& message)
    : std::runtime_error(full_message(loc, message)), loc_(std::move(loc)), message_(message) {}

}  // namespace vh
