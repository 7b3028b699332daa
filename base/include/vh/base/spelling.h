#pragma once
// "Did you mean …?": the nearest words by edit distance, for every message
// that suggests a word (instructions, stories, expectations).
#include <string>
#include <string_view>
#include <vector>

namespace vh {

// Optimal-string-alignment distance (insertions, deletions, substitutions and
// adjacent transpositions). Words longer than 64 bytes compare as far apart.
int edit_distance(std::string_view a, std::string_view b);

// The closest candidate within a length-dependent bound (1 edit up to 4 letters,
// 2 up to 8, else 3), ties broken by candidate order; empty if none is close.
std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace vh
