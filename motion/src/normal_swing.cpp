#include "normal_swing.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {

// Degrees every 5 % of the cycle from 60 % to 100 %: hip flexion (the thigh
// against a level pelvis), knee flexion, ankle dorsiflexion.
constexpr std::array<float, 9> kHip = {-2, 7, 16, 23, 28, 30, 29, 27, 25};
constexpr std::array<float, 9> kKnee = {36, 52, 62, 65, 60, 47, 30, 12, 5};
constexpr std::array<float, 9> kAnkle = {-14, -18, -10, -4, -1, 0, 1, 1, 0};

float at(const std::array<float, 9>& table, float t) {
  const float x = t * 8.0f;
  const auto i = std::min(static_cast<std::size_t>(x), std::size_t{7});
  const float k = x - static_cast<float>(i);
  return (table[i] + (table[i + 1] - table[i]) * k) * kDegToRad;
}

}  // namespace

SwingAngles normal_swing(float t, float from_thigh, float from_shank) {
  t = std::clamp(t, 0.0f, 1.0f);
  const float u = std::clamp(t / 0.35f, 0.0f, 1.0f);
  const float settle = 1.0f - u * u * (3.0f - 2.0f * u);
  const float thigh0 = at(kHip, 0.0f), shank0 = thigh0 - at(kKnee, 0.0f);
  SwingAngles a;
  a.thigh = at(kHip, t) + (from_thigh - thigh0) * settle;
  a.shank = at(kHip, t) - at(kKnee, t) + (from_shank - shank0) * settle;
  a.ankle = at(kAnkle, t);
  return a;
}

}  // namespace vh::motion
