#pragma once
// Measurements shared by the walking and running gait tests. A recording is
// any type with `frames` (each with `planted[2]` and a `world` pose) and `dt`
// (seconds between frames).
#include <algorithm>
#include <cstddef>

#include <glm/geometric.hpp>

#include "vh/motion/skeleton.h"

namespace vh::motion::test {

// The ToeBase joint of side 0 (left) or 1 (right): where a planted foot pivots.
inline Joint toe_of(int side) { return side == 0 ? Joint::LeftToeBase : Joint::RightToeBase; }

// Largest speed (m/s) of a planted foot's ball between consecutive frames.
template <class Recording>
float max_stance_speed(const Recording& r) {
  float worst = 0.0f;
  for (std::size_t i = 1; i < r.frames.size(); ++i)
    for (int s = 0; s < 2; ++s)
      if (r.frames[i].planted[s] && r.frames[i - 1].planted[s]) {
        const Joint j = toe_of(s);
        const float v = glm::distance(r.frames[i].world.position[index(j)], r.frames[i - 1].world.position[index(j)]);
        worst = std::max(worst, v / r.dt);
      }
  return worst;
}

}  // namespace vh::motion::test
