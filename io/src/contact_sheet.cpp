#include "vh/io/contact_sheet.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "vh/io/frame_renderer.h"

namespace vh::io {
namespace {

// A 3 × 5 pixel font for the time labels: digits, '.' and 's'; each row is
// three bits, the high bit on the left.
constexpr unsigned char kGlyphs[12][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}, {0, 0, 0, 0, 2}, {0, 3, 4, 1, 6},
};
// Label pixels are this many image pixels wide.
constexpr int kLabelScale = 2;

int glyph(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  return c == '.' ? 10 : c == 's' ? 11 : -1;
}

}  // namespace

ContactSheet::ContactSheet(int columns, int gap) : columns_(std::max(1, columns)), gap_(std::max(0, gap)) {}

void ContactSheet::add(const world::ViewBuffers& view, double t) {
  if (tiles_.empty()) {
    width_ = view.width;
    height_ = view.height;
  } else if (view.width != width_ || view.height != height_) {
    throw std::invalid_argument("ContactSheet: every frame must have the first one's size");
  }
  tiles_.push_back({view.rgb, t});
}

world::ViewBuffers ContactSheet::compose() const {
  world::ViewBuffers out;
  if (tiles_.empty()) return out;
  const int n = static_cast<int>(tiles_.size());
  const int cols = std::min(columns_, n), rows = (n + cols - 1) / cols;
  out.width = gap_ + cols * (width_ + gap_);
  out.height = gap_ + rows * (height_ + gap_);
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  int x0 = 0, y0 = 0;  // the tile being drawn; labels stay inside it
  auto put = [&](int x, int y, std::uint8_t v) {
    if (x < x0 || y < y0 || x >= x0 + width_ || y >= y0 + height_) return;
    std::size_t i = (static_cast<std::size_t>(y) * out.width + x) * 3;
    out.rgb[i] = out.rgb[i + 1] = out.rgb[i + 2] = v;
  };
  for (int k = 0; k < n; ++k) {
    x0 = gap_ + (k % cols) * (width_ + gap_);
    y0 = gap_ + (k / cols) * (height_ + gap_);
    for (int y = 0; y < height_; ++y)
      std::copy_n(tiles_[static_cast<std::size_t>(k)].rgb.begin() + static_cast<std::ptrdiff_t>(y) * width_ * 3,
                  width_ * 3,
                  out.rgb.begin() + (static_cast<std::ptrdiff_t>(y0 + y) * out.width + x0) * 3);
    char label[32];
    std::snprintf(label, sizeof label, "%.2fs", tiles_[static_cast<std::size_t>(k)].t);
    // White box, black digits, in the tile's top-left corner.
    const int len = static_cast<int>(std::char_traits<char>::length(label));
    const int bw = (len * 4 + 1) * kLabelScale, bh = 7 * kLabelScale;
    for (int y = 0; y < bh; ++y)
      for (int x = 0; x < bw; ++x) put(x0 + x, y0 + y, 255);
    for (int c = 0; c < len; ++c) {
      int g = glyph(label[c]);
      if (g < 0) continue;
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (kGlyphs[g][row] & (4 >> col))
            for (int dy = 0; dy < kLabelScale; ++dy)
              for (int dx = 0; dx < kLabelScale; ++dx)
                put(x0 + ((1 + c * 4 + col) * kLabelScale) + dx, y0 + (1 + row) * kLabelScale + dy, 0);
    }
  }
  return out;
}

void ContactSheet::write(const std::string& path) const {
  if (tiles_.empty()) throw std::runtime_error("cannot write " + path + ": no frames for the contact sheet");
  write_png(path, compose());
}

}  // namespace vh::io
