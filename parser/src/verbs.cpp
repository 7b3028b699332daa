// Stage: lexical categories of verbs — the Actionary, verb frames, turn
// idioms, unsupported verbs and WordNet (docs/parser.md).
#include "grammar.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "grammar_detail.h"
#include "wordnet_lookup.h"

namespace vh::parser {

using namespace detail;

// ---------------------------------------------------------------- verbs

const std::vector<std::string>& Grammar::lemmas_at(std::size_t i) const {
  if (lemmas_.size() != words_.size()) lemmas_.assign(words_.size(), std::nullopt);
  if (!lemmas_[i]) lemmas_[i] = verb_lemmas(words_[i]);
  return *lemmas_[i];
}

std::vector<std::string> Grammar::verb_lemmas(const std::string& w) const {
  std::vector<std::string> out{w};
  if (auto it = lex_.irregular_verbs.find(w); it != lex_.irregular_verbs.end()) out.push_back(it->second);
  auto ends = [&](const char* s) {
    const std::size_t k = std::char_traits<char>::length(s);
    return w.size() > k + 1 && w.compare(w.size() - k, k, s) == 0;
  };
  auto stem = [&](std::size_t k) { return w.substr(0, w.size() - k); };
  if (ends("ies")) out.push_back(stem(3) + "y");
  if (ends("es")) out.push_back(stem(2));
  if (ends("s")) out.push_back(stem(1));
  if (ends("ing")) {
    const std::string s = stem(3);
    out.push_back(s);
    out.push_back(s + "e");
    if (s.size() > 2 && s[s.size() - 1] == s[s.size() - 2]) out.push_back(s.substr(0, s.size() - 1));
  }
  if (ends("ied")) out.push_back(stem(3) + "y");
  if (ends("ed")) {
    const std::string s = stem(2);
    out.push_back(s);
    out.push_back(s + "e");
    if (s.size() > 2 && s[s.size() - 1] == s[s.size() - 2]) out.push_back(s.substr(0, s.size() - 1));
  }
  return out;
}

std::optional<Grammar::VerbMatch> Grammar::verb_from_wordnet(const std::string& lemma) const {
  if (wordnet_budget_ <= 0) return std::nullopt;
  --wordnet_budget_;
  WordNet& wn = WordNet::instance();
  const std::vector<WordSense>& senses = wn.senses(lemma, kWordNetVerb, 4);
  // First pass: synonyms and the gloss's genus verb in any sense; second pass:
  // hypernyms. A sense that names the action outright beats a distant one.
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t si = 0; si < senses.size(); ++si) {
      const WordSense& s = senses[si];
      // Hypernyms of rarer senses reach too far ("touch" → affect → move).
      if (pass == 1 && si >= 2) break;
      std::vector<std::string> tries;
      if (pass == 0)
        for (const std::string& w : s.words)
          if (w != lemma) tries.push_back(w);
      // The gloss usually starts with its genus verb: "walk leisurely", "run or move…".
      if (pass == 0) {
        std::vector<std::string> gw;
        for (const Token& t : tokenize(s.gloss).tokens)
          if (t.kind == Token::Kind::Word) gw.push_back(t.text);
        std::size_t g = 0;
        if (g < gw.size() && gw[g] == "to") ++g;
        if (g < gw.size()) {
          if (g + 1 < gw.size()) tries.push_back(gw[g] + " " + gw[g + 1]);
          tries.push_back(gw[g]);
        }
      } else {
        // Direct hypernyms only: two levels up, most verbs become "move".
        for (const auto& h : s.hypernyms)
          for (const std::string& w : h) tries.push_back(w);
      }
      for (const std::string& t : tries) {
        const par::UPar* u = actionary_.find_verb(t);
        if (!u) continue;
        // Only a sense of the action's own kind maps: "stroll" (motion) walks,
        // "generate" (creation) does not give, "relax" (change) does not turn.
        if (auto dm = lex_.wordnet_domains.find(u->parent);
            dm != lex_.wordnet_domains.end() && !dm->second.count(s.lexfile))
          continue;
        VerbMatch m;
        m.action = u;
        m.length = 1;
        m.lemma = lemma;
        m.mapping = "wordnet:" + lemma + "→" + t;
        // The gloss's own adverbs carry the verb's manner ("walk leisurely").
        std::vector<std::string> gw;
        for (const Token& tk : tokenize(s.gloss).tokens)
          if (tk.kind == Token::Kind::Word) gw.push_back(tk.text);
        for (std::size_t g = 0; g < gw.size();) {
          MannerMatch mm = match_manner(lex_, gw, g);
          if (mm.length == 0) {
            ++g;
            continue;
          }
          m.manner.push_back(mm.phrase);
          g += mm.length;
        }
        return m;
      }
    }
  return std::nullopt;
}

std::optional<Grammar::VerbMatch> Grammar::match_verb(std::size_t i, std::size_t e, bool report) const {
  if (i >= e || toks_[i].kind != Token::Kind::Word) return std::nullopt;
  const std::string& word = words_[i];
  const auto& verbs = actionary_.verbs();
  std::optional<VerbMatch> best;
  for (const std::string& lemma : lemmas_at(i)) {
    for (auto it = verbs.lower_bound(lemma); it != verbs.end(); ++it) {
      const std::string& v = it->first;
      if (v.compare(0, lemma.size(), lemma) != 0) break;
      if (v.size() > lemma.size() && v[lemma.size()] != ' ') continue;
      // Match the verb's remaining words, allowing a possessive before them
      // ("shake your head" against "shake head").
      std::vector<std::string> rest;
      for (std::size_t p = lemma.size() + 1; p <= v.size();) {
        const std::size_t q = v.find(' ', p);
        rest.push_back(v.substr(p, q == std::string::npos ? std::string::npos : q - p));
        if (q == std::string::npos) break;
        p = q + 1;
      }
      std::size_t k = i + 1;
      bool ok = true;
      for (const std::string& r : rest) {
        if (k < e && words_[k] != r && lex_.is_possessive(words_[k]) && k + 1 < e && words_[k + 1] == r) ++k;
        if (k >= e || toks_[k].kind != Token::Kind::Word || words_[k] != r) {
          ok = false;
          break;
        }
        ++k;
      }
      if (!ok) continue;
      // "turn to the right" is turn + direction, not "turn to" (face).
      if (!rest.empty() && lex_.prepositions.contains(rest.back())) {
        std::size_t q = k;
        if (q < e && (words_[q] == "the" || lex_.is_possessive(words_[q]))) ++q;
        if (q < e && lex_.directions.count(words_[q])) continue;
      }
      if (!best || k - i > best->length) {
        VerbMatch m;
        m.action = actionary_.find(actionary_.actions()[it->second].name);
        m.length = k - i;
        m.mapping = "lexicon";
        m.lemma = lemma;
        best = m;
      }
    }
    if (best) break;
  }
  if (!best) {
    // "pick the ball up": a phrasal verb whose particle comes after the object.
    for (const std::string& lemma : lemmas_at(i)) {
      for (std::size_t k = i + 2; k < e && k < i + 2 + kMaxNpWords + 2 && !best; ++k) {
        if (toks_[k].kind != Token::Kind::Word || !lex_.is_particle(words_[k])) continue;
        if (const par::UPar* up = actionary_.find_verb(lemma + " " + words_[k])) {
          VerbMatch m;
          m.action = up;
          m.length = 1;
          m.mapping = "lexicon";
          m.lemma = lemma;
          best = m;
        }
      }
      if (best) break;
    }
  }
  // Verbs the Actionary lacks that name one of its actions with a fixed role
  // or direction: "exit the room", "enter the kitchen", "back up".
  for (const std::string& lemma : lemmas_at(i)) {
    // Frames are at most a few words: only those are compared.
    std::vector<std::string> ws(words_.begin() + static_cast<long>(i),
                                words_.begin() + static_cast<long>(std::min(e, i + 4)));
    ws[0] = lemma;
    auto f = lex_.verb_frames.match(ws, 0);
    if (!f || (best && best->length >= f->second)) continue;
    // "walk out of the room": "out of" is the preposition, "walk" the verb.
    if (f->second > 1 && i + f->second < e) {
      const std::vector<std::string> pair{ws[f->second - 1], words_[i + f->second]};
      if (auto pp = lex_.prepositions.match(pair, 0); pp && pp->second == 2) continue;
    }
    const par::UPar* u = actionary_.find(f->first->action);
    if (!u) continue;
    VerbMatch m;
    m.action = u;
    m.length = f->second;
    m.mapping = "lexicon";
    m.lemma = lemma;
    m.frame_role = f->first->role;
    m.frame_relation = f->first->relation;
    m.frame_direction = f->first->direction;
    best = m;
    break;
  }
  if (best) {
    if (auto vm = lex_.verb_manner.find(best->lemma); vm != lex_.verb_manner.end()) best->manner = vm->second;
    return best;
  }
  if (unsupported_verb(i, e)) {
    if (report) {
      std::string lemma = word;
      for (const std::string& l : lemmas_at(i))
        if (lex_.unsupported_verbs.count(l)) lemma = l;
      const_cast<Grammar*>(this)->diag(Severity::Error, DiagnosticCode::Unsupported,
                                       "I know how to say '" + lemma + "' but I can't do it yet.", i, i + 1);
    }
    return std::nullopt;
  }
  // Words the scene or the grammar already knows are not verbs in disguise.
  const bool known = lex_.determiners.count(word) || lex_.prepositions.match(words_, i) || !find_agent(word).empty() ||
                     lex_.places.count(word) || std::binary_search(scene_words_.begin(), scene_words_.end(), word) ||
                     lex_.conjunctions.match(words_, i) || lex_.pronouns.match(words_, i) ||
                     lex_.directions.count(word) || word == "you" || word == "i";
  if (!known) {
    std::vector<std::string> lemmas = lemmas_at(i);
    if (auto b = WordNet::instance().base_form(word, kWordNetVerb)) lemmas.insert(lemmas.begin() + 1, *b);
    for (const std::string& l : lemmas) {
      if (auto m = verb_from_wordnet(l)) {
        if (auto vm = lex_.verb_manner.find(l); vm != lex_.verb_manner.end())
          for (const std::string& p : vm->second)
            if (!contains(m->manner, p)) m->manner.push_back(p);
        return m;
      }
    }
  }
  if (report) {
    std::vector<std::string> firsts;
    for (const auto& [v, idx] : verbs) firsts.push_back(v.substr(0, v.find(' ')));
    firsts.erase(std::unique(firsts.begin(), firsts.end()), firsts.end());
    std::string s = closest(word, {&firsts});
    auto* self = const_cast<Grammar*>(this);
    if (is_known_word(i) || !find_agent(word).empty())
      self->diag(Severity::Error, DiagnosticCode::Syntax,
                 "Expected an action (a verb such as 'walk' or 'look at') before '" + toks_[i].text + "'.", i, i + 1);
    else
      self->diag(Severity::Error, DiagnosticCode::UnknownWord,
                 "I don't know how to '" + word + "'." + (s.empty() ? std::string() : " Did you mean '" + s + "'?"), i,
                 i + 1);
  }
  return std::nullopt;
}

bool Grammar::unsupported_verb(std::size_t i, std::size_t e) const {
  if (i >= e || toks_[i].kind != Token::Kind::Word) return false;
  for (const std::string& l : lemmas_at(i))
    if (lex_.unsupported_verbs.count(l)) return true;
  return false;
}

std::size_t Grammar::third_person_subject(std::size_t i, std::size_t e) const {
  std::size_t k = i;
  if (k < e && lex_.subject_pronouns.count(words_[k])) {
    ++k;
  } else {
    if (k < e && lex_.determiners.count(words_[k])) ++k;
    // "an old man", "a young woman": up to two words before the noun.
    std::size_t n = k;
    while (n < e && n < k + 3 && !lex_.subject_nouns.count(words_[n]) && toks_[n].kind == Token::Kind::Word) ++n;
    if (n >= e || !lex_.subject_nouns.count(words_[n])) return 0;
    k = n + 1;
  }
  if (k < e && lex_.is_copula(words_[k])) ++k;
  if (k >= e) return 0;
  for (int guard = 0; guard < 3 && k < e; ++guard) {
    MannerMatch mm = match_manner(lex_, words_, k);
    if (!mm.length) break;
    k += mm.length;
  }
  if (match_verb(k, e, false) || unsupported_verb(k, e) || motion_idiom(k, e)) return k - i;
  return 0;
}

std::size_t Grammar::purpose_at(std::size_t i, std::size_t e) const {
  auto p = lex_.purpose.match(words_, i);
  if (!p) return 0;
  const std::size_t k = i + p->second;
  if (k >= e || lex_.determiners.count(words_[k]) || lex_.directions.count(words_[k])) return 0;
  // "walk to door": a scene noun after "to" is the destination, not a verb.
  if (std::binary_search(state_.nouns.begin(), state_.nouns.end(), words_[k]) && !unsupported_verb(k, e)) return 0;
  if (unsupported_verb(k, e) || starts_clause(k, e)) return p->second;
  return 0;
}

std::optional<Grammar::VerbMatch> Grammar::motion_idiom(std::size_t i, std::size_t e) const {
  if (i + 1 >= e || toks_[i].kind != Token::Kind::Word) return std::nullopt;
  const TurnIdioms& t = lex_.turn_idioms;
  std::string lemma;
  for (const std::string& l : lemmas_at(i))
    if (t.verbs.count(l)) lemma = l;
  if (lemma.empty()) return std::nullopt;
  std::size_t k = i + 1;
  // "take three steps back", "take a step forward", "take a few steps".
  {
    std::size_t q = k;
    float n = 1.0f;
    if (auto num = number_at(q, e)) {
      n = num->first;
      q += num->second;
    } else if (q < e && toks_[q].kind == Token::Kind::Number) {
      n = static_cast<float>(toks_[q].number);
      ++q;
    } else if (q + 1 < e && words_[q] == "a" && words_[q + 1] == "few") {
      n = 3.0f;
      q += 2;
    } else if (q < e && (words_[q] == "a" || words_[q] == "an" || words_[q] == "one")) {
      ++q;
    } else if (q < e && (words_[q] == "several" || words_[q] == "some" || words_[q] == "few")) {
      n = 4.0f;
      ++q;
    }
    if (q < e && (words_[q] == "step" || words_[q] == "steps") && lemma == "take") {
      VerbMatch m;
      m.action = actionary_.find("walk");
      if (!m.action) return std::nullopt;
      m.length = q + 1 - i;
      m.mapping = "lexicon";
      m.lemma = "step";
      if (auto u = lex_.units.find("steps"); u != lex_.units.end()) m.frame_distance = n * u->second.scale;
      return m;
    }
  }
  if (k < e && t.determiners.count(words_[k])) ++k;
  while (k < e && t.modifiers.count(words_[k])) ++k;
  if (k >= e || !t.heads.count(words_[k])) return std::nullopt;
  VerbMatch m;
  m.action = actionary_.find("turn");
  if (!m.action) return std::nullopt;
  m.length = k + 1 - i;
  m.mapping = "lexicon";
  m.lemma = "turn";
  if (words_[k] == "left" || words_[k] == "right") m.frame_direction = words_[k];
  return m;
}

bool Grammar::is_known_word(std::size_t i) const {
  const std::string& w = words_[i];
  return lex_.determiners.count(w) || lex_.prepositions.match(words_, i) || lex_.conjunctions.match(words_, i) ||
         lex_.pronouns.match(words_, i) || lex_.politeness.match(words_, i) || lex_.directions.count(w) ||
         lex_.places.count(w) || lex_.cancel.match(words_, i) || lex_.intensifiers.match(words_, i) ||
         match_manner(lex_, words_, i).length || w == "instead" || w == "you" || w == "i" ||
         std::binary_search(scene_words_.begin(), scene_words_.end(), w);
}

bool Grammar::starts_clause(std::size_t i, std::size_t e) const {
  if (i < e && toks_[i].kind == Token::Kind::Punct && toks_[i].text == ",") ++i;
  for (int guard = 0; guard < 6 && i < e; ++guard) {
    if (auto p = lex_.politeness.match(words_, i)) {
      i += p->second;
      continue;
    }
    if (words_[i] == "you" || !find_agent(words_[i]).empty() || lex_.is_copula(words_[i]) || words_[i] == "instead") {
      ++i;
      continue;
    }
    if (words_[i] == "do" && i + 1 < e && words_[i + 1] == "not") {
      i += 2;
      continue;
    }
    if (words_[i] == "never" || words_[i] == "then") {
      ++i;
      continue;
    }
    MannerMatch mm = match_manner(lex_, words_, i);
    if (mm.length) {
      i += mm.length;
      continue;
    }
    break;
  }
  if (i >= e) return false;
  if (lex_.cancel.match(words_, i)) return true;
  if (unsupported_verb(i, e) || motion_idiom(i, e)) return true;
  if (third_person_subject(i, e)) return true;
  return match_verb(i, e, false).has_value();
}

}  // namespace vh::parser
