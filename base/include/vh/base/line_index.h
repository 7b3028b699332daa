#pragma once
// Where each line of a text starts, found once (one pass, O(n)); then a byte
// offset becomes a 1-based line and column by binary search (O(log lines)).
// vh::locate counts newlines from the start at every call, which made a
// located loader quadratic: a scene of 20 000 objects took 24 s to validate.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "vh/base/diagnostic.h"

namespace vh {

class LineIndex {
 public:
  explicit LineIndex(std::string_view text);

  // The same SourceLoc as vh::locate(file, text, offset): columns count bytes,
  // and an offset past the end names the end of the text.
  SourceLoc locate(const std::string& file, std::size_t offset) const;

 private:
  std::size_t size_;
  std::vector<std::size_t> starts_;  // offset of each line's first byte; starts_[0] == 0
};

}  // namespace vh
