#pragma once
// Stage 1½, between the tokenizer and the grammar: the words that carry no
// instruction are dropped ("um", "thank you") and run-together verbs are split
// ("pickup" → pick up, "goto" → go to), both from data/lexicon.json, so that
// later stages see one spelling. Spans are kept: a split word's parts all
// span the typed word.
#include <vector>

#include "lexicon.h"
#include "tokenizer.h"

namespace vh::parser {

std::vector<Token> normalize(const std::vector<Token>& tokens, const Lexicon& lex);

}  // namespace vh::parser
