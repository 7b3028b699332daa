#include "vh/base/spelling.h"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace vh {
namespace {
constexpr std::size_t kMaxLen = 64;
}

int edit_distance(std::string_view a, std::string_view b) {
  if (a.size() > kMaxLen || b.size() > kMaxLen) return 1000;
  // Three rolling rows of the OSA table.
  std::array<int, kMaxLen + 1> prev2{}, prev{}, cur{};
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      int v = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) v = std::min(v, prev2[j - 2] + 1);
      cur[j] = v;
    }
    prev2 = prev;
    prev = cur;
  }
  return prev[b.size()];
}

std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates) {
  const int bound = word.size() <= 4 ? 1 : (word.size() <= 8 ? 2 : 3);
  std::string best;
  int best_d = bound + 1;
  for (const std::string& c : candidates) {
    if (c == word) continue;
    const int len_gap = std::abs(static_cast<int>(c.size()) - static_cast<int>(word.size()));
    if (len_gap >= best_d) continue;
    const int d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace vh
