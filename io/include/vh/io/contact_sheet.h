#pragma once
// A contact sheet: frames of a run tiled left to right, top to bottom into one
// PNG, each labelled with its time in seconds (like the paper's Figs. 4 and 5).
#include <string>
#include <vector>

#include "vh/world/ray_scene.h"

namespace vh::io {

class ContactSheet {
 public:
  // columns >= 1: tiles per row; gap: pixels between tiles (and around them).
  explicit ContactSheet(int columns = 5, int gap = 4);

  // Adds a rendered view (every tile must have the first one's size) taken at
  // t seconds. Throws std::invalid_argument for a size that differs.
  void add(const world::ViewBuffers& view, double t);
  std::size_t size() const { return tiles_.size(); }

  // The tiled image: white background, a time label in each tile's corner.
  world::ViewBuffers compose() const;
  // Writes compose() as PNG atomically; throws std::runtime_error.
  void write(const std::string& path) const;

 private:
  struct Tile {
    std::vector<std::uint8_t> rgb;
    double t;
  };
  int columns_, gap_;
  int width_ = 0, height_ = 0;
  std::vector<Tile> tiles_;
};

}  // namespace vh::io
