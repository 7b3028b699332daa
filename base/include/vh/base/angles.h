#pragma once
// Angles and the horizontal frame, defined once for every module (as Box2D's
// math header and Recast's RC_PI are). Conventions (docs/architecture.md):
// radians inside, Y up, an agent at heading 0 faces +Z, heading grows toward +X
// (heading = atan2(x, z)).
#include <cmath>

#include <glm/vec3.hpp>

namespace vh {

inline constexpr float kPi = 3.14159265358979f;
inline constexpr float kTwoPi = 2.0f * kPi;
inline constexpr float kHalfPi = 0.5f * kPi;
inline constexpr double kPiDouble = 3.14159265358979323846;
// Multiply radians by kRadToDeg to get degrees, degrees by kDegToRad for radians.
inline constexpr float kRadToDeg = 180.0f / kPi;
inline constexpr float kDegToRad = kPi / 180.0f;

// The angle a brought into (-π, π], radians. Exact for the few turns that
// headings and gaze angles accumulate; a larger |a| (up to any finite float) is
// first reduced with a remainder, so the cost is bounded. NaN stays NaN.
inline float wrap_angle(float a) {
  if (!(std::fabs(a) < 64.0f * kPi)) a = std::remainder(a, kTwoPi);
  while (a > kPi) a -= kTwoPi;
  while (a <= -kPi) a += kTwoPi;
  return a;
}

// The horizontal unit vector an agent at `heading` (radians) faces.
inline glm::vec3 forward(float heading) { return {std::sin(heading), 0.0f, std::cos(heading)}; }

// The heading (radians, in (-π, π]) of a direction's horizontal part; 0 for a
// vertical or zero direction.
inline float heading_of(const glm::vec3& d) { return std::atan2(d.x, d.z); }

// The elevation of a direction above the horizontal, radians in [-π/2, π/2].
inline float pitch_of(const glm::vec3& d) { return std::atan2(d.y, std::hypot(d.x, d.z)); }

}  // namespace vh
