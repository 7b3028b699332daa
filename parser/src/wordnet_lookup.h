#pragma once
// WordNet 3.0 through the C library (wordnet-dev), opened lazily on first use
// and queried under one lock: the library keeps global state and is not
// re-entrant. Results are cached per word, so a repeated unknown word costs one
// map lookup.
#include <optional>
#include <string>
#include <vector>

namespace vh::parser {

struct WordSense {
  std::vector<std::string> words;      // the synset's lemmas, '_' replaced by ' '
  std::string gloss;                   // definition without the examples
  std::string lexfile;                 // the lexicographer file: "verb.motion", "verb.contact", …
  std::vector<std::vector<std::string>> hypernyms;   // lemmas of each direct hypernym
  std::vector<std::vector<std::string>> hypernyms2;  // lemmas of the hypernyms' hypernyms
};

class WordNet {
 public:
  static WordNet& instance();
  // Opens the database if not yet done; false if it is not installed.
  bool available();
  // Base form by WordNet morphology ("ran" → "run"), or nullopt. pos: 1 noun, 2 verb.
  std::optional<std::string> base_form(const std::string& word, int pos);
  // The first `max_senses` senses of the word (in frequency order), cached.
  const std::vector<WordSense>& senses(const std::string& lemma, int pos, std::size_t max_senses = 4);
  // Milliseconds the last open took (for the benchmark), 0 if never opened.
  double load_ms() const { return load_ms_; }

 private:
  WordNet() = default;
  bool tried_ = false;
  bool ok_ = false;
  double load_ms_ = 0.0;
};

}  // namespace vh::parser
