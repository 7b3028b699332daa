#pragma once
// Runs the development corpus (README.md beside this file) through the parser
// and computes coverage, role accuracy, precision and refusals per split.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "scene.h"
#include "vh/parser/parser.h"

namespace vh::parser::corpus {

struct ExpectedPar {
  std::string agent = "ava";
  std::string action;
  std::vector<std::pair<std::string, std::string>> fields;  // key, value
};

struct Case {
  std::string file;
  int line = 0;
  std::string text;
  bool continues = false;  // "+ ": same conversation as the line before
  bool held_out = false;
  enum class Kind { Accept, Reject, Ask, None } kind = Kind::Accept;
  std::vector<ExpectedPar> pars;
  std::string word, suggestion;  // reject:WORD>SUGGESTION
  std::string label;
};

struct Split {
  int lines = 0;
  int accept_lines = 0, covered = 0;
  int fields = 0, fields_right = 0;
  int accepted = 0, fully_right = 0;
  int refuse_lines = 0, refused_right = 0;
  double coverage() const { return accept_lines ? 100.0 * covered / accept_lines : 0.0; }
  double role_accuracy() const { return fields ? 100.0 * fields_right / fields : 0.0; }
  double precision() const { return accepted ? 100.0 * fully_right / accepted : 0.0; }
  double refusals() const { return refuse_lines ? 100.0 * refused_right / refuse_lines : 0.0; }
};

struct Report {
  Split dev, held_out;
  std::vector<std::string> dev_failures;  // one description per failing development line
  std::vector<std::string> errors;        // malformed labels
};

inline std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

inline std::vector<std::string> split_top(const std::string& s, char sep) {
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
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

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::string singular(const std::string& n) {
  if (n.size() > 3 && n.compare(n.size() - 3, 3, "ies") == 0) return n.substr(0, n.size() - 3) + "y";
  if (n.size() > 2 && n.back() == 's' && n[n.size() - 2] != 's') return n.substr(0, n.size() - 1);
  return n;
}

inline std::vector<std::string> words_of(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : lower(s) + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'') {
      cur += c;
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  return out;
}

// The head noun of a noun phrase's words: the last word before its first
// preposition or relative word ("the top shelf of the fridge" → shelf).
inline std::string text_head(const std::string& text) {
  static const std::vector<std::string> kStops = {"of",    "on",     "in",   "at",     "near", "by",   "next",
                                                  "that",  "which",  "who",  "under",  "behind", "beside", "from",
                                                  "to",    "with",   "closest", "for", "above", "below", "inside"};
  std::string head;
  const std::vector<std::string> ws = words_of(text);
  for (std::size_t i = 0; i < ws.size(); ++i) {
    const bool stop = std::find(kStops.begin(), kStops.end(), ws[i]) != kStops.end() &&
                      (ws[i] != "next" || (i + 1 < ws.size() && ws[i + 1] == "to"));
    if (stop && !head.empty()) break;
    head = ws[i];
  }
  return head;
}

inline bool head_matches(const par::ObjectRef& o, const std::string& label) {
  const std::string l = lower(label);
  if (o.category == l || o.resolved == l || o.resolved == [&] {
        std::string u = l;
        std::replace(u.begin(), u.end(), ' ', '_');
        return u;
      }())
    return true;
  const std::string h = text_head(o.text);
  if (!h.empty() && (h == l || singular(h) == singular(l))) return true;
  // A multi-word label ("coffee table", "alarm clock") inside the words typed.
  return l.find(' ') != std::string::npos && (" " + lower(o.text) + " ").find(" " + l + " ") != std::string::npos;
}

inline std::optional<par::Role> role_key(const std::string& k) {
  if (k == "theme") return par::Role::Theme;
  if (k == "dest") return par::Role::Destination;
  if (k == "source") return par::Role::Source;
  if (k == "path") return par::Role::Path;
  if (k == "recipient") return par::Role::Recipient;
  return std::nullopt;
}

// Parses one expectation; returns an error message or empty.
inline std::string parse_expectation(const std::string& expect, Case& c) {
  if (expect == "ask") {
    c.kind = Case::Kind::Ask;
    return {};
  }
  if (expect == "none") {
    c.kind = Case::Kind::None;
    return {};
  }
  if (expect.rfind("reject", 0) == 0) {
    c.kind = Case::Kind::Reject;
    if (expect.size() > 6) {
      if (expect[6] != ':') return "bad reject '" + expect + "'";
      const std::string rest = expect.substr(7);
      const auto gt = rest.find('>');
      c.word = lower(trim(rest.substr(0, gt)));
      if (gt != std::string::npos) c.suggestion = lower(trim(rest.substr(gt + 1)));
    }
    return {};
  }
  for (const std::string& spec : split_top(expect, ';')) {
    ExpectedPar p;
    std::string head = spec, args;
    if (const auto open = spec.find('('); open != std::string::npos) {
      if (spec.back() != ')') return "bad par '" + spec + "'";
      head = trim(spec.substr(0, open));
      args = spec.substr(open + 1, spec.size() - open - 2);
    }
    if (const auto colon = head.find(':'); colon != std::string::npos) {
      p.agent = trim(head.substr(0, colon));
      head = trim(head.substr(colon + 1));
    }
    p.action = head;
    if (p.action.empty()) return "no action in '" + spec + "'";
    for (const std::string& a : split_top(args, ',')) {
      const auto eq = a.find('=');
      if (eq == std::string::npos) return "bad field '" + a + "'";
      const std::string k = trim(a.substr(0, eq)), v = trim(a.substr(eq + 1));
      if (!role_key(k) && k != "manner" && k != "cond" && k != "dir") return "unknown field '" + k + "'";
      p.fields.emplace_back(k, v);
    }
    c.pars.push_back(std::move(p));
  }
  return {};
}

inline std::vector<Case> load_cases(const std::string& dir, const std::vector<std::string>& files,
                                    std::vector<std::string>& errors) {
  std::vector<Case> cases;
  for (const std::string& f : files) {
    std::ifstream in(dir + "/" + f);
    if (!in) {
      errors.push_back("missing " + f);
      continue;
    }
    std::string line;
    int lineno = 0, conversation = -1;
    while (std::getline(in, line)) {
      ++lineno;
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      const auto arrow = t.rfind("=>");
      if (arrow == std::string::npos) {
        errors.push_back(f + ":" + std::to_string(lineno) + ": no =>");
        continue;
      }
      Case c;
      c.file = f;
      c.line = lineno;
      c.text = line.substr(0, line.rfind("=>"));
      // Keep the instruction's own spacing (the corpus tests it), but drop the
      // one space before "=>".
      if (!c.text.empty() && c.text.back() == ' ') c.text.pop_back();
      c.label = trim(t.substr(arrow + 2));
      if (trim(c.text).rfind("+ ", 0) == 0) {
        c.continues = true;
        c.text = trim(c.text).substr(2);
      } else {
        ++conversation;
      }
      c.held_out = conversation % 5 == 4;
      if (std::string e = parse_expectation(c.label, c); !e.empty()) {
        errors.push_back(f + ":" + std::to_string(lineno) + ": " + e);
        continue;
      }
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

inline std::vector<std::string> corpus_files() {
  return {"household.txt", "navigation.txt", "motion.txt", "repl.txt", "adversarial.txt"};
}

inline std::string describe(const ParseResult& r) {
  std::ostringstream s;
  for (const par::Par& p : r.pars) {
    s << " " << p.agent << ":" << p.action << "(";
    for (const par::RoleBinding& b : p.objects)
      s << par::to_string(b.role) << "=" << (b.object.resolved.empty() ? b.object.category : b.object.resolved)
        << "[" << b.object.text << "] ";
    if (!p.direction.empty()) s << "dir=" << p.direction << " ";
    for (const std::string& m : p.manner.words) s << "manner=" << m << " ";
    for (const par::Condition& c : p.conditions) s << "cond=" << c.text << " ";
    s << ")";
  }
  for (const Diagnostic& d : r.diagnostics) s << " [" << to_string(d.severity) << "] " << d.message;
  return s.str();
}

// Scores one accepted Par against its label: adds to fields / fields_right and
// returns true when everything labelled is right and nothing extra is bound.
inline bool score_par(const par::Par& p, const ExpectedPar& e, int& fields, int& right) {
  bool all = true;
  auto field = [&](bool ok) {
    ++fields;
    right += ok;
    all = all && ok;
  };
  field(p.action == e.action);
  field(p.agent == e.agent);
  std::vector<bool> used(p.objects.size(), false);
  for (const auto& [k, v] : e.fields) {
    if (auto role = role_key(k)) {
      bool ok = false;
      for (std::size_t i = 0; i < p.objects.size() && !ok; ++i)
        if (!used[i] && p.objects[i].role == *role && head_matches(p.objects[i].object, v)) ok = used[i] = true;
      field(ok);
    } else if (k == "manner") {
      std::vector<std::string> have;
      for (const std::string& m : p.manner.words)
        for (const std::string& w : words_of(m)) have.push_back(w);
      for (const std::string& w : words_of(v)) field(std::find(have.begin(), have.end(), w) != have.end());
    } else if (k == "cond") {
      bool ok = false;
      for (const par::Condition& c : p.conditions) ok = ok || lower(c.text).find(lower(v)) != std::string::npos;
      field(ok);
    } else if (k == "dir") {
      field(p.direction == v);
    }
  }
  for (std::size_t i = 0; i < p.objects.size(); ++i)
    if (!used[i] && p.objects[i].role != par::Role::Instrument) field(false);
  return all;
}

inline Report run_corpus(const std::string& dir) {
  Report rep;
  const std::vector<Case> cases = load_cases(dir, corpus_files(), rep.errors);
  world::World world(scene());
  Context ctx;
  ctx.world = &world;
  ctx.agents = {"ava", "ben"};
  ctx.addressee = "ava";
  std::unique_ptr<Parser> parser;
  for (const Case& c : cases) {
    if (!c.continues || !parser) parser = std::make_unique<Parser>();
    const ParseResult r = parser->parse(c.text, ctx);
    Split& s = c.held_out ? rep.held_out : rep.dev;
    ++s.lines;
    const bool accepted = r.ok() && !r.pars.empty();
    const bool ignored = std::any_of(r.diagnostics.begin(), r.diagnostics.end(),
                                     [](const Diagnostic& d) { return d.code == DiagnosticCode::Ignored; });
    bool right = false;
    if (c.kind == Case::Kind::Accept) {
      ++s.accept_lines;
      s.covered += accepted && !ignored;
      int fields = 0, fields_right = 0;
      bool all = accepted && r.pars.size() == c.pars.size();
      for (std::size_t i = 0; i < c.pars.size(); ++i) {
        if (accepted && i < r.pars.size()) {
          all = score_par(r.pars[i], c.pars[i], fields, fields_right) && all;
        } else {
          int f = 0, ok = 0;
          score_par(par::Par{}, c.pars[i], f, ok);
          fields += f;
        }
      }
      if (accepted)
        for (std::size_t i = c.pars.size(); i < r.pars.size(); ++i) ++fields;  // a Par too many
      s.fields += fields;
      s.fields_right += fields_right;
      right = all && !ignored;
    } else if (c.kind == Case::Kind::None) {
      ++s.refuse_lines;
      right = r.pars.empty() && std::none_of(r.diagnostics.begin(), r.diagnostics.end(), [](const Diagnostic& d) {
                return d.severity == Diagnostic::Severity::Error;
              });
      s.refused_right += right;
    } else {
      ++s.refuse_lines;
      std::string messages;
      for (const Diagnostic& d : r.diagnostics) messages += " " + lower(d.message);
      right = !accepted && (c.word.empty() || messages.find(c.word) != std::string::npos) &&
              (c.suggestion.empty() || messages.find("'" + c.suggestion + "'") != std::string::npos);
      s.refused_right += right;
    }
    if (accepted) {
      ++s.accepted;
      s.fully_right += right && c.kind == Case::Kind::Accept;
    }
    if (!right && !c.held_out)
      rep.dev_failures.push_back(c.file + ":" + std::to_string(c.line) + ": " + c.text + "\n    want: " + c.label +
                                 "\n    got: " + describe(r));
  }
  return rep;
}

inline std::string format(const char* name, const Split& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%-9s %4d lines  coverage %5.1f%% (%d/%d)  role accuracy %5.1f%%  precision %5.1f%% (%d/%d)  "
                "refusals %5.1f%% (%d/%d)",
                name, s.lines, s.coverage(), s.covered, s.accept_lines, s.role_accuracy(), s.precision(),
                s.fully_right, s.accepted, s.refusals(), s.refused_right, s.refuse_lines);
  return buf;
}

}  // namespace vh::parser::corpus
