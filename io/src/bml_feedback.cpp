#include "vh/io/bml_feedback.h"

#include <cmath>
#include <cstdio>

namespace vh::io {
namespace {

// XML attribute and text escaping: ids and texts come from the user's file.
std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Seconds as the trace writes them: rounded to 4 decimals, no trailing zeros.
std::string seconds(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", std::round(v * 1e4) / 1e4);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

}  // namespace

const char* to_string(BmlFeedback::Kind k) {
  switch (k) {
    case BmlFeedback::Kind::BlockProgress: return "blockProgress";
    case BmlFeedback::Kind::SyncPointProgress: return "syncPointProgress";
    case BmlFeedback::Kind::Warning: return "warningFeedback";
  }
  return "warningFeedback";
}

std::string to_xml(const BmlFeedback& f) {
  std::string out = std::string("<") + to_string(f.kind) + " id=\"" + escape(f.id) + "\" characterId=\"" +
                    escape(f.character) + "\"";
  if (f.kind == BmlFeedback::Kind::SyncPointProgress) out += " time=\"" + seconds(f.time) + "\"";
  if (f.kind == BmlFeedback::Kind::Warning) {
    out += " type=\"" + escape(f.type) + "\" globalTime=\"" + seconds(f.global_time) + "\">" + escape(f.text) +
           "</warningFeedback>";
    return out;
  }
  return out + " globalTime=\"" + seconds(f.global_time) + "\"/>";
}

}  // namespace vh::io
