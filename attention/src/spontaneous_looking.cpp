#include "vh/attention/spontaneous_looking.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vh::attention {
namespace {

float rgb_distance(const std::uint8_t* a, const std::uint8_t* b) {
  float dr = float(a[0]) - float(b[0]), dg = float(a[1]) - float(b[1]), db = float(a[2]) - float(b[2]);
  return std::sqrt(dr * dr + dg * dg + db * db);
}

}  // namespace

std::vector<ConspicuousPoint> conspicuous_points(const world::ViewBuffers& view,
                                                 const glm::vec3& eye, int count,
                                                 int separation_px, float min_score,
                                                 std::vector<float>& scores) {
  const int w = view.width, h = view.height;
  std::vector<ConspicuousPoint> out;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (w <= 0 || h <= 0 || count <= 0 || view.rgb.size() < 3 * n || view.id.size() < n ||
      view.position.size() < n)
    return out;
  scores.assign(n, 0.0f);
  // Each neighbouring pair's distance once, added to both pixels.
  const std::uint8_t* rgb = view.rgb.data();
  for (int y = 0; y < h; ++y) {
    std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      std::size_t i = row + static_cast<std::size_t>(x);
      if (x + 1 < w) {
        float d = rgb_distance(rgb + 3 * i, rgb + 3 * (i + 1));
        scores[i] += d;
        scores[i + 1] += d;
      }
      if (y + 1 < h) {
        std::size_t j = i + static_cast<std::size_t>(w);
        float d = rgb_distance(rgb + 3 * i, rgb + 3 * j);
        scores[i] += d;
        scores[j] += d;
      }
    }
  }

  // The best pixel of each separation-sized cell, then a greedy pass that keeps
  // the best cells at least separation_px apart.
  const int cell = std::max(1, separation_px);
  struct Candidate {
    float score;
    int x, y;
  };
  std::vector<Candidate> cells;
  for (int cy = 0; cy < h; cy += cell) {
    for (int cx = 0; cx < w; cx += cell) {
      Candidate best{min_score, -1, -1};
      for (int y = cy; y < std::min(h, cy + cell); ++y) {
        std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        for (int x = cx; x < std::min(w, cx + cell); ++x) {
          std::size_t i = row + static_cast<std::size_t>(x);
          if (scores[i] > best.score && view.id[i] != -1) best = {scores[i], x, y};
        }
      }
      if (best.x >= 0) cells.push_back(best);
    }
  }
  std::stable_sort(cells.begin(), cells.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  for (const Candidate& c : cells) {
    if (static_cast<int>(out.size()) >= count) break;
    bool clear = std::all_of(out.begin(), out.end(), [&](const ConspicuousPoint& p) {
      return std::max(std::abs(p.x - c.x), std::abs(p.y - c.y)) >= separation_px;
    });
    if (!clear) continue;
    // Figure over ground: the nearest hit around a silhouette pixel.
    std::size_t pick = static_cast<std::size_t>(c.y) * static_cast<std::size_t>(w) +
                       static_cast<std::size_t>(c.x);
    float nearest = glm::length(view.position[pick] - eye);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        int x = c.x + dx, y = c.y + dy;
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                        static_cast<std::size_t>(x);
        if (view.id[i] == -1) continue;
        float d = glm::length(view.position[i] - eye);
        if (d < nearest) {
          nearest = d;
          pick = i;
        }
      }
    }
    out.push_back({view.position[pick], c.score, c.x, c.y, view.id[pick]});
  }
  return out;
}

}  // namespace vh::attention
