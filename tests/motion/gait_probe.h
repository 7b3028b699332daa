#pragma once
// Measurements shared by the walking and running gait tests. A recording is
// any type with `frames` (each with `planted[2]` and a `world` pose) and `dt`
// (seconds between frames).
#include <algorithm>
#include <cstddef>

#include <glm/geometric.hpp>

#include "gait_cycle.h"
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

// Largest speed (m/s) of a planted foot's pivot between consecutive frames,
// from the world pose: the pivot is whichever of the heel's contact point
// (about which the foot rolls flat after heel strike) and the ball (about
// which the heel rises) moved less.
template <class Recording>
float max_stance_speed(const Recording& r) {
  float worst = 0.0f;
  for (std::size_t i = 1; i < r.frames.size(); ++i)
    for (int s = 0; s < 2; ++s)
      if (r.frames[i].planted[s] && r.frames[i - 1].planted[s]) {
        const WorldPose& a = r.frames[i - 1].world;
        const WorldPose& b = r.frames[i].world;
        const Joint j = toe_of(s);
        const float ball = glm::distance(b.position[index(j)], a.position[index(j)]);
        const float heel =
            glm::distance(leg_angles(r.skeleton, b, s).heel_point, leg_angles(r.skeleton, a, s).heel_point);
        worst = std::max(worst, std::min(ball, heel) / r.dt);
      }
  return worst;
}

}  // namespace vh::motion::test
