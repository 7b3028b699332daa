#pragma once
// Spontaneous looking (Kahneman 1973, as AVA uses it): in a rendered view of
// what the agent sees, the pixels whose colour is furthest in RGB space from
// their neighbours are the informative ones; the ray tracer's hit buffer gives
// their world positions directly.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/world/ray_scene.h"

namespace vh::attention {

struct ConspicuousPoint {
  glm::vec3 point{0.0f};  // world frame, metres
  float score = 0.0f;     // summed RGB distance to the 4 neighbours, sRGB units [0, 4·441]
  int x = 0, y = 0;       // pixel
  std::int32_t id = -1;   // ViewBuffers::id of the hit
};

// Scores every pixel of `view` (which must have rgb, id and position filled)
// and returns up to `count` of the most conspicuous, best first, at least
// `separation_px` apart (Chebyshev distance) and scoring above `min_score`.
// Where the best pixel lies on a silhouette, the point is taken from the
// nearest hit in its 3 × 3 neighbourhood, the figure rather than the ground
// behind it. `eye` is the camera position. Pixels that hit nothing are skipped.
// `scores` is scratch space (resized to width × height), so repeated calls do
// not allocate.
std::vector<ConspicuousPoint> conspicuous_points(const world::ViewBuffers& view,
                                                 const glm::vec3& eye, int count,
                                                 int separation_px, float min_score,
                                                 std::vector<float>& scores);

}  // namespace vh::attention
