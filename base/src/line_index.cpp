#include "vh/base/line_index.h"

#include <algorithm>

namespace vh {

LineIndex::LineIndex(std::string_view text) : size_(text.size()), starts_{0} {
  for (std::size_t i = text.find('\n'); i != std::string_view::npos; i = text.find('\n', i + 1))
    starts_.push_back(i + 1);
}

SourceLoc LineIndex::locate(const std::string& file, std::size_t offset) const {
  offset = std::min(offset, size_);
  // The last line starting at or before offset.
  const auto line = std::upper_bound(starts_.begin(), starts_.end(), offset) - 1;
  return SourceLoc{file, static_cast<int>(line - starts_.begin()) + 1, static_cast<int>(offset - *line) + 1};
}

}  // namespace vh
