#pragma once
// Measurements shared by the walking and running gait tests. A recording is
// any type with `frames` (each with `planted[2]` and a `world` pose) and `dt`
// (seconds between frames).
#include <algorithm>
#include <cstddef>

#include <glm/geometric.hpp>

#include "vh/motion/skeleton.h"
#include "vh/par/effort.h"

namespace vh::motion::test {

constexpr float kHeight = 1.75f;   // m, the body the gait tests measure
constexpr float kArmsDown = 1.3f;  // rad, arms lowered from the T-pose, as the runtime does

// An Effort with Time, Weight and Flow set (Space is not used by the gait).
inline par::Effort effort(float time, float weight, float flow) {
  par::Effort e;
  e.time = time;
  e.weight = weight;
  e.flow = flow;
  return e;
}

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
