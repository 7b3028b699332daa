#include "vh/parser/parser.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "grammar.h"
#include "lexicon.h"
#include "tokenizer.h"

namespace vh::parser {

struct Parser::State : DialogueState {};

bool ParseResult::ok() const {
  return std::none_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) {
    return d.severity != Diagnostic::Severity::Warning;
  });
}

Parser::Parser() : state_(std::make_unique<State>()) {}
Parser::~Parser() = default;
Parser::Parser(Parser&&) noexcept = default;
Parser& Parser::operator=(Parser&&) noexcept = default;

bool Parser::pending() const { return state_->pending.has_value(); }

ParseResult Parser::parse(std::string_view text, const Context& ctx) {
  ParseResult result;
  if (text.size() > kMaxInputBytes) {
    state_->pending.reset();
    result.diagnostics.push_back({Diagnostic::Severity::Error,
                                  "The instruction is too long (" + std::to_string(text.size()) +
                                      " bytes; the limit is " + std::to_string(kMaxInputBytes) +
                                      "): split it into shorter instructions.",
                                  0, text.size(), DiagnosticCode::Limit});
    return result;
  }
  Tokenized tok = tokenize(text);
  if (!tok.invalid_utf8.empty()) {
    const std::size_t at = tok.invalid_utf8.front();
    result.diagnostics.push_back({Diagnostic::Severity::Error,
                                  "The input is not valid UTF-8 (" + std::to_string(tok.invalid_utf8.size()) +
                                      " bad byte(s), the first at byte " + std::to_string(at) + ").",
                                  at, at + 1, DiagnosticCode::Syntax});
  }
  if (!tok.foreign.empty()) {
    const std::size_t at = tok.foreign.front();
    result.diagnostics.push_back({Diagnostic::Severity::Warning,
                                  "Ignored " + std::to_string(tok.foreign.size()) +
                                      " character(s) I cannot read, the first at byte " + std::to_string(at) + ".",
                                  at, at + 1, DiagnosticCode::Ignored});
  }
  // "1e999" arrives as the number 1, the word "e" and the number 999, which the
  // grammar would take for an object called "e": say what it is instead.
  for (std::size_t i = 0; i + 2 < tok.tokens.size(); ++i) {
    const Token& a = tok.tokens[i];
    const Token& e = tok.tokens[i + 1];
    std::size_t k = i + 2;
    if (k + 1 < tok.tokens.size() && tok.tokens[k].kind == Token::Kind::Punct &&
        (tok.tokens[k].text == "+" || tok.tokens[k].text == "-") && tok.tokens[k].begin == e.end)
      ++k;
    const Token& b = tok.tokens[k];
    if (a.kind == Token::Kind::Number && e.kind == Token::Kind::Word && e.text == "e" && e.begin == a.end &&
        b.kind == Token::Kind::Number && b.begin == tok.tokens[k - 1].end) {
      state_->pending.reset();
      const std::string written(text.substr(a.begin, b.end - a.begin));
      result.diagnostics.push_back({Diagnostic::Severity::Error,
                                    "'" + written + "' is not a number I can use; expected a plain number "
                                    "(like 2 or 2.5).",
                                    a.begin, b.end, DiagnosticCode::Range});
      return result;
    }
  }
  Grammar grammar(Lexicon::builtin(), par::Actionary::builtin(), ctx, *state_, text, result);
  grammar.run(tok.tokens);
  // "faster" and "a bit slower" refer to the last instruction carried out.
  if (result.ok() && !result.pars.empty()) state_->last = result.pars;
  std::erase_if(result.absent, [&](std::size_t k) { return k >= std::min(result.diagnostics.size(), kMaxDiagnostics); });
  if (result.diagnostics.size() > kMaxDiagnostics) {
    const std::size_t dropped = result.diagnostics.size() - kMaxDiagnostics;
    result.diagnostics.resize(kMaxDiagnostics);
    result.diagnostics.push_back({Diagnostic::Severity::Error,
                                  "… and " + std::to_string(dropped) + " more problem(s) not shown.", 0,
                                  text.size(), DiagnosticCode::Limit});
  }
  return result;
}

std::vector<std::string> Parser::completions(std::string_view prefix, const Context& ctx) const {
  std::set<std::string> out;
  auto offer = [&](const std::string& w) {
    if (w.compare(0, prefix.size(), prefix) == 0) out.insert(w);
  };
  for (const auto& [verb, index] : par::Actionary::builtin().verbs()) offer(verb);
  for (const std::string& a : ctx.agents) offer(a);
  if (ctx.world) {
    ctx.world->for_each([&](const world::Object& o) {
      std::string spaced = o.desc.name;
      std::replace(spaced.begin(), spaced.end(), '_', ' ');
      offer(spaced);
      offer(o.desc.category);
      for (const std::string& s : o.desc.synonyms) offer(s);
    });
  }
  return {out.begin(), out.end()};
}

void load_lexicon() { Lexicon::builtin(); }

par::Manner parse_manner(std::string_view phrase, const par::Effort& base) {
  const Lexicon& lex = Lexicon::builtin();
  std::vector<std::string> words;
  for (const Token& t : tokenize(phrase).tokens)
    if (t.kind == Token::Kind::Word) words.push_back(t.text);
  par::Manner m;
  par::Effort shift;
  float speed = 1.0f;
  for (std::size_t i = 0; i < words.size();) {
    MannerMatch mm = match_manner(lex, words, i);
    if (mm.length == 0) {
      ++i;
      continue;
    }
    m.words.push_back(mm.phrase);
    shift = {shift.space + mm.shift.space, shift.weight + mm.shift.weight, shift.time + mm.shift.time,
             shift.flow + mm.shift.flow};
    speed *= mm.speed;
    i += mm.length;
  }
  m.effort = par::shifted(base, shift);
  m.speed = std::clamp(speed, 0.2f, 3.0f);
  return m;
}

}  // namespace vh::parser
