// Table-driven parser corpus: tests/parser/corpus.txt. Each line is
//   [+] [@noworld] [@nobody] input => expectation ; expectation ; …
// A leading "+" continues the previous line's conversation (same Parser, so a
// pending question or "it" carries over); otherwise each line starts afresh.
// @noworld parses without a scene; @nobody leaves the addressee empty.
// Expectations:
//   [agent:]action(key=value, …)   one Par, in order; keys: a role name
//       (theme, destination, …) = resolved name, or ~category when unresolved;
//       purpose, direction, mapping~text, text~text, cond=kind:text-part,
//       distance, duration, angle_deg (±0.01), queued, instead, subs=action,
//       words=a+b (manner words), time<0 / flow>0 / … (Effort factor sign),
//       speed<1 / speed>1.
//   !error:text  !warning:text  ?:text   a diagnostic containing text
//   ok   no Error and no Question;   none   no Par at all.
#include <cmath>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_scene.h"
#include "vh/parser/parser.h"

namespace vh::parser {
namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split_top(const std::string& s, char sep) {
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == sep && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!trim(cur).empty()) out.push_back(trim(cur));
  return out;
}

float factor(const par::Effort& e, const std::string& name) {
  if (name == "space") return e.space;
  if (name == "weight") return e.weight;
  if (name == "time") return e.time;
  return e.flow;
}

// Returns an empty string when the Par meets the spec, else what differs.
std::string check_par(const par::Par& p, const std::string& spec) {
  static const std::regex re(R"(^(?:(\w+):)?(\w+)\((.*)\)$)");
  std::smatch m;
  if (!std::regex_match(spec, m, re)) return "bad spec '" + spec + "'";
  if (m[1].matched && p.agent != m[1].str()) return "agent " + p.agent + " != " + m[1].str();
  if (p.action != m[2].str()) return "action " + p.action + " != " + m[2].str();
  for (const std::string& arg : split_top(m[3].str(), ',')) {
    static const std::regex kv(R"(^(\w+)\s*(=|~|<|>)\s*(.*)$)");
    std::smatch a;
    if (arg == "queued") {
      if (!p.queued) return "not queued";
      continue;
    }
    if (arg == "!queued") {
      if (p.queued) return "queued";
      continue;
    }
    if (arg == "instead") {
      if (!p.instead) return "not instead";
      continue;
    }
    if (!std::regex_match(arg, a, kv)) return "bad argument '" + arg + "'";
    const std::string key = a[1], op = a[2], val = trim(a[3]);
    if (auto role = par::role_from_string(key)) {
      const par::ObjectRef* o = p.object(*role);
      if (!o) return "no " + key;
      if (op == "=" && !val.empty() && val[0] == '~') {
        if (!o->resolved.empty() || o->category != val.substr(1))
          return key + " resolved '" + o->resolved + "' category '" + o->category + "'";
      } else if (op == "=" && o->resolved != val) {
        return key + " resolved '" + o->resolved + "' != '" + val + "'";
      } else if (op == "~" && o->text.find(val) == std::string::npos) {
        return key + " text '" + o->text + "'";
      }
    } else if (key == "purpose") {
      if (p.purpose != val) return "purpose '" + p.purpose + "'";
    } else if (key == "direction") {
      if (p.direction != val) return "direction '" + p.direction + "'";
    } else if (key == "mapping") {
      if (p.mapping.find(val) == std::string::npos) return "mapping '" + p.mapping + "'";
    } else if (key == "text") {
      if (p.text.find(val) == std::string::npos) return "text '" + p.text + "'";
    } else if (key == "cond") {
      const std::string kind = val.substr(0, val.find(':'));
      const std::string part = val.find(':') == std::string::npos ? "" : val.substr(val.find(':') + 1);
      bool found = false;
      for (const par::Condition& c : p.conditions)
        found = found || (par::to_string(c.kind) == kind && c.text.find(part) != std::string::npos);
      if (!found) return "no condition " + val;
    } else if (key == "distance" || key == "duration" || key == "angle_deg") {
      const std::optional<float>& v = key == "distance" ? p.distance_m : key == "duration" ? p.duration_s : p.angle_rad;
      if (!v) return "no " + key;
      const float want = std::stof(val) * (key == "angle_deg" ? 3.14159265f / 180.0f : 1.0f);
      if (std::fabs(*v - want) > 0.01f) return key + " " + std::to_string(*v);
    } else if (key == "subs") {
      if (p.subactions.empty() || p.subactions[0].action != val) return "subactions";
    } else if (key == "words") {
      std::string w;
      for (const std::string& x : p.manner.words) w += (w.empty() ? "" : "+") + x;
      if (w != val) return "manner words '" + w + "'";
    } else if (key == "speed") {
      const float lim = std::stof(val);
      if ((op == "<" && !(p.manner.speed < lim)) || (op == ">" && !(p.manner.speed > lim)))
        return "speed " + std::to_string(p.manner.speed);
    } else if (key == "space" || key == "weight" || key == "time" || key == "flow") {
      const float f = factor(p.manner.effort, key);
      const float lim = std::stof(val);
      if ((op == "<" && !(f < lim)) || (op == ">" && !(f > lim))) return key + " " + std::to_string(f);
    } else {
      return "unknown key " + key;
    }
  }
  return {};
}

std::string describe(const ParseResult& r) {
  std::ostringstream s;
  for (const par::Par& p : r.pars) {
    s << "  " << p.agent << ":" << p.action << "(";
    for (const par::RoleBinding& b : p.objects)
      s << par::to_string(b.role) << "=" << b.object.resolved << "/" << b.object.category << " ";
    s << (p.queued ? "queued" : "") << ") purpose=" << p.purpose << " mapping=" << p.mapping << "\n";
  }
  for (const Diagnostic& d : r.diagnostics) s << "  [" << to_string(d.severity) << "] " << d.message << "\n";
  return s.str();
}

TEST(Corpus, EveryCaseParsesAsExpected) {
  std::ifstream in(std::string(VH_SOURCE_DIR) + "/tests/parser/corpus.txt");
  ASSERT_TRUE(in) << "missing corpus";
  world::World world(testing::test_scene());
  std::unique_ptr<Parser> parser;
  std::string line;
  int lineno = 0, cases = 0, ill_formed = 0;
  while (std::getline(in, line)) {
    ++lineno;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto arrow = line.find("=>");
    ASSERT_NE(arrow, std::string::npos) << "line " << lineno << ": no =>";
    std::string input = trim(line.substr(0, arrow));
    const std::string expect = trim(line.substr(arrow + 2));
    bool cont = false, noworld = false, nobody = false;
    for (;;) {
      if (input.rfind("+ ", 0) == 0) { cont = true; input = trim(input.substr(2)); continue; }
      if (input.rfind("@noworld ", 0) == 0) { noworld = true; input = trim(input.substr(9)); continue; }
      if (input.rfind("@nobody ", 0) == 0) { nobody = true; input = trim(input.substr(8)); continue; }
      break;
    }
    if (!cont || !parser) parser = std::make_unique<Parser>();
    Context ctx;
    ctx.world = noworld ? nullptr : &world;
    ctx.agents = {"ava", "ben"};
    ctx.addressee = nobody ? "" : "ava";
    const ParseResult r = parser->parse(input, ctx);
    ++cases;
    std::size_t par_index = 0;
    bool any_bad = false;
    bool expects_pars = false;
    for (const std::string& e : split_top(expect, ';')) {
      if (e == "ok") {
        EXPECT_TRUE(r.ok()) << "line " << lineno << ": " << input << "\n" << describe(r);
      } else if (e == "none") {
        EXPECT_TRUE(r.pars.empty()) << "line " << lineno << ": " << input << "\n" << describe(r);
      } else if (e[0] == '!' || e[0] == '?') {
        any_bad = true;
        const auto colon = e.find(':');
        const std::string sev = e.substr(0, colon);
        const std::string text = colon == std::string::npos ? "" : e.substr(colon + 1);
        const Diagnostic::Severity want = sev == "?" ? Diagnostic::Severity::Question
                                          : sev == "!warning" ? Diagnostic::Severity::Warning
                                                              : Diagnostic::Severity::Error;
        bool found = false;
        for (const Diagnostic& d : r.diagnostics) {
          found = found || (d.severity == want && d.message.find(text) != std::string::npos);
          EXPECT_LE(d.begin, d.end) << "line " << lineno;
          EXPECT_LE(d.end, input.size()) << "line " << lineno;
        }
        EXPECT_TRUE(found) << "line " << lineno << ": " << input << " expected " << e << "\n" << describe(r);
      } else {
        expects_pars = true;
        if (par_index >= r.pars.size()) {
          ADD_FAILURE() << "line " << lineno << ": " << input << " missing Par " << e << "\n" << describe(r);
        } else {
          const std::string why = check_par(r.pars[par_index], e);
          EXPECT_TRUE(why.empty()) << "line " << lineno << ": " << input << " Par " << par_index << " " << e
                                   << ": " << why << "\n" << describe(r);
        }
        ++par_index;
      }
    }
    if (expects_pars) {
      EXPECT_EQ(par_index, r.pars.size()) << "line " << lineno << ": " << input << "\n" << describe(r);
    }
    ill_formed += any_bad;
  }
  EXPECT_GE(cases, 300);
  EXPECT_GE(ill_formed, 60);
}

}  // namespace
}  // namespace vh::parser
