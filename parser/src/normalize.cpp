#include "normalize.h"

namespace vh::parser {

std::vector<Token> normalize(const std::vector<Token>& tokens, const Lexicon& lex) {
  std::vector<std::string> words;
  words.reserve(tokens.size());
  for (const Token& t : tokens) words.push_back(t.kind == Token::Kind::Word ? t.text : std::string());
  std::vector<Token> out;
  out.reserve(tokens.size());
  for (std::size_t i = 0; i < tokens.size();) {
    const Token& t = tokens[i];
    if (t.kind == Token::Kind::Word) {
      if (auto f = lex.fillers.match(words, i)) {
        i += f->second;
        continue;
      }
      if (auto c = lex.compounds.find(t.text); c != lex.compounds.end()) {
        for (const std::string& w : c->second) {
          Token part = t;
          part.text = w;
          out.push_back(std::move(part));
        }
        ++i;
        continue;
      }
    }
    out.push_back(t);
    ++i;
  }
  return out;
}

}  // namespace vh::parser
