#include "wordnet_lookup.h"

#include <chrono>
#include <map>
#include <mutex>
#include <vector>

#include <wn.h>

namespace vh::parser {
namespace {

std::mutex& wordnet_mutex() {
  static std::mutex m;
  return m;
}

std::string lemma_text(const char* w) {
  std::string s(w);
  for (char& c : s) {
    if (c == '_') c = ' ';
    else if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

std::vector<std::string> synset_words(SynsetPtr s) {
  std::vector<std::string> out;
  for (int i = 0; i < s->wcount; ++i) out.push_back(lemma_text(s->words[i]));
  return out;
}

// "(walk leisurely and with no apparent aim; "He strolled…")" → the definition.
std::string clean_gloss(const char* defn) {
  if (!defn) return {};
  std::string g(defn);
  if (!g.empty() && g.front() == '(') g.erase(0, 1);
  const std::size_t semi = g.find(';');
  if (semi != std::string::npos) g.resize(semi);
  if (!g.empty() && g.back() == ')') g.pop_back();
  return g;
}

// WordNet words are at most a few dozen bytes; longer input cannot be a lemma.
constexpr std::size_t kMaxWordBytes = 64;
// WordNet 3.0 has 45 lexicographer files (lexnames(5WN)); wn.h gives no bound.
constexpr int kLexFiles = 45;

}  // namespace

WordNet& WordNet::instance() {
  static WordNet wn;
  return wn;
}

bool WordNet::available() {
  std::lock_guard lock(wordnet_mutex());
  if (!tried_) {
    tried_ = true;
    const auto t0 = std::chrono::steady_clock::now();
    ok_ = wninit() == 0;
    load_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return ok_;
}

std::optional<std::string> WordNet::base_form(const std::string& word, int pos) {
  if (word.empty() || word.size() > kMaxWordBytes || !available()) return std::nullopt;
  static std::map<std::pair<std::string, int>, std::optional<std::string>> cache;
  std::lock_guard lock(wordnet_mutex());
  auto key = std::make_pair(word, pos);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  std::vector<char> buf(word.begin(), word.end());
  buf.push_back('\0');
  const char* m = morphstr(buf.data(), pos);
  std::optional<std::string> out;
  if (m) out = lemma_text(m);
  cache.emplace(key, out);
  return out;
}

const std::vector<WordSense>& WordNet::senses(const std::string& lemma, int pos, std::size_t max_senses) {
  static const std::vector<WordSense> kNone;
  if (lemma.empty() || lemma.size() > kMaxWordBytes || !available()) return kNone;
  static std::map<std::pair<std::string, int>, std::vector<WordSense>> cache;
  std::lock_guard lock(wordnet_mutex());
  auto key = std::make_pair(lemma, pos);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  std::vector<WordSense> out;
  std::string query = lemma;
  for (char& c : query)
    if (c == ' ') c = '_';
  std::vector<char> buf(query.begin(), query.end());
  buf.push_back('\0');
  SynsetPtr head = findtheinfo_ds(buf.data(), pos, HYPERPTR, ALLSENSES);
  for (SynsetPtr s = head; s && out.size() < max_senses; s = s->nextss) {
    WordSense sense;
    sense.words = synset_words(s);
    sense.gloss = clean_gloss(s->defn);
    if (s->fnum >= 0 && s->fnum < kLexFiles && lexfiles[s->fnum]) sense.lexfile = lexfiles[s->fnum];
    for (SynsetPtr h = s->ptrlist; h; h = h->nextss) {
      sense.hypernyms.push_back(synset_words(h));
      // The search gives the first level; one more level is read directly.
      for (int p = 0; p < h->ptrcount; ++p) {
        if (h->ptrtyp[p] != HYPERPTR) continue;
        SynsetPtr hh = read_synset(pos, h->ptroff[p], nullptr);
        if (hh) {
          sense.hypernyms2.push_back(synset_words(hh));
          free_synset(hh);
        }
      }
    }
    out.push_back(std::move(sense));
  }
  if (head) free_syns(head);
  return cache.emplace(key, std::move(out)).first->second;
}

}  // namespace vh::parser
