#pragma once
// The gait cycle as a motion-capture lab reads it, from the produced world
// pose only (joint positions and the pelvis's orientation, never the gait's
// own variables): sagittal hip, knee and ankle angles from segment
// directions, foot contacts from the heel, ball and toe-tip heights, cycles
// cut at the left foot's initial contacts, and the comparison with normal
// human walking (RMS difference and Pearson r over the cycle).
//
// Walking is along +Z (heading 0), so the sagittal plane is the world's YZ.
// Angles in degrees: hip and knee flexion +, ankle dorsiflexion +, foot
// toes-up relative to the floor +.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/geometric.hpp>

#include "vh/base/angles.h"
#include "vh/motion/skeleton.h"

namespace vh::motion::test {

// Normal adult walking at natural cadence: sagittal joint angles (degrees)
// every 5 % of the cycle from initial contact (0 %) to the next (100 %).
// Ensemble means rounded to the degree, as read from the normal-cadence
// curves of Winter D.A. (1991) *The Biomechanics and Motor Control of Human
// Gait*, 2nd ed. (hip: thigh relative to the pelvis), which agree within a
// few degrees with Perry J. (1992) *Gait Analysis*, ch. 4–6 (knee ≈ 5° at
// contact, 15–20° in loading response, ≈ 5° at 40 %, ≈ 40° at toe-off
// (≈ 60 %), 60–65° peak at ≈ 72 %; hip ≈ 25–30° at contact, ≈ −10° at
// 50 %; ankle ≈ 0° at contact, −5° by 7 %, +10° at 45 %, −15 to −20° at
// 62 %, ≈ 0° through swing).
struct NormalGait {
  static constexpr std::size_t kPoints = 21;
  static constexpr std::array<float, kPoints> hip = {25, 24, 21, 17, 12, 7, 3, -1, -5, -8, -10,
                                                      -8, -2, 7,  16, 23, 28, 30, 29, 27, 25};
  static constexpr std::array<float, kPoints> knee = {5,  12, 18, 20, 18, 14, 10, 7,  5,  6, 10,
                                                       20, 36, 52, 62, 65, 60, 47, 30, 12, 5};
  static constexpr std::array<float, kPoints> ankle = {0,  -5, -3, 0,  3,  5,  7,  9, 10, 10, 7,
                                                        -2, -14, -18, -10, -4, -1, 0, 1, 1, 0};
};

// Linear interpolation of a 5 %-spaced table at cycle fraction u in [0, 1].
inline float table_at(const std::array<float, NormalGait::kPoints>& t, float u) {
  const float x = std::clamp(u, 0.0f, 1.0f) * static_cast<float>(NormalGait::kPoints - 1);
  const auto i = std::min(static_cast<std::size_t>(x), NormalGait::kPoints - 2);
  const float k = x - static_cast<float>(i);
  return t[i] + (t[i + 1] - t[i]) * k;
}

// One side's sagittal angles and contact points in one frame.
struct LegAngles {
  float hip = 0.0f, knee = 0.0f, ankle = 0.0f, foot = 0.0f;  // degrees
  float heel = 0.0f, ball = 0.0f, tip = 0.0f;                // m, lowest points above the floor
  glm::vec3 heel_point{0.0f}, tip_point{0.0f};                 // the heel's and toe tip's lowest points
};

// Forward tilt from the downward vertical in the sagittal plane, degrees
// (+: the segment's lower end ahead, along +Z).
inline float tilt(const glm::vec3& down) { return std::atan2(down.z, -down.y) * kRadToDeg; }

// side 0 = left. The contact points are the bottoms of the foot's capsules
// (skeleton.cpp: the heel sphere below and behind the ankle, the ball, the
// toe tip), so "height" is the gap between the surface and the floor.
inline LegAngles leg_angles(const Skeleton& sk, const WorldPose& w, int side) {
  const bool l = side == 0;
  const auto at = [&](Joint j) { return w.position[index(j)]; };
  const glm::vec3 hip = at(l ? Joint::LeftUpLeg : Joint::RightUpLeg);
  const glm::vec3 knee = at(l ? Joint::LeftLeg : Joint::RightLeg);
  const glm::vec3 ankle = at(l ? Joint::LeftFoot : Joint::RightFoot);
  const glm::vec3 ball = at(l ? Joint::LeftToeBase : Joint::RightToeBase);
  const glm::quat foot_q = w.orientation[index(l ? Joint::LeftFoot : Joint::RightFoot)];
  const glm::quat toe_q = w.orientation[index(l ? Joint::LeftToeBase : Joint::RightToeBase)];
  const float h = sk.height;
  const glm::vec3 pelvis_down = w.orientation[index(Joint::Hips)] * glm::vec3(0, -1, 0);
  const float thigh = tilt(knee - hip), shank = tilt(ankle - knee);
  const glm::vec3 rest_foot = sk.offset[index(Joint::LeftToeBase)];
  const glm::vec3 f = ball - ankle;
  LegAngles a;
  a.hip = thigh - tilt(pelvis_down);
  a.knee = thigh - shank;
  a.foot = (std::atan2(f.y, std::hypot(f.x, f.z)) - std::atan2(rest_foot.y, rest_foot.z)) * kRadToDeg;
  a.ankle = a.foot - shank;
  const glm::vec3 heel = ankle + foot_q * glm::vec3(0.0f, (0.020f - 0.039f) * h, -0.025f * h);
  const glm::vec3 tip = ball + toe_q * glm::vec3(0.0f, 0.0f, sk.toe_length - 0.015f * h);
  a.heel = heel.y - 0.020f * h;
  a.ball = ball.y - 0.020f * h;
  a.tip = tip.y - 0.015f * h;
  a.tip_point = tip - glm::vec3(0.0f, 0.015f * h, 0.0f);
  // The heel's contact is the point of the foot that touches the floor when
  // flat (a toes-up foot turns about it; within 2 mm of the sphere's bottom).
  a.heel_point = ankle + foot_q * glm::vec3(0.0f, -0.039f * h, -0.025f * h);
  return a;
}

// A foot surface closer to the floor than this is in contact, m (the toe
// tip's capsule rests 7 mm up on a 1.75 m body).
constexpr float kContact = 0.010f;
// And it must have been this high in the swing before, m.
constexpr float kAirborne = 0.02f;

inline float lowest(const LegAngles& a) { return std::min({a.heel, a.ball, a.tip}); }

// Frame indices of one side's initial contacts in a sequence of per-frame angles.
inline std::vector<std::size_t> initial_contacts(const std::vector<LegAngles>& leg) {
  std::vector<std::size_t> out;
  bool air = false;
  for (std::size_t i = 0; i < leg.size(); ++i) {
    const float y = lowest(leg[i]);
    if (y > kAirborne) air = true;
    if (air && y < kContact) {
      out.push_back(i);
      air = false;
    }
  }
  return out;
}

// Mean curve over the cycles between consecutive initial contacts, sampled at
// n points (fraction k / (n - 1) of the cycle); field picks the angle.
template <class Field>
std::vector<float> mean_cycle(const std::vector<LegAngles>& leg, const std::vector<std::size_t>& ic, std::size_t n,
                              Field field) {
  std::vector<float> mean(n, 0.0f);
  if (ic.size() < 2) return mean;
  for (std::size_t c = 0; c + 1 < ic.size(); ++c) {
    const auto a = static_cast<float>(ic[c]), b = static_cast<float>(ic[c + 1]);
    for (std::size_t k = 0; k < n; ++k) {
      const float x = a + (b - a) * static_cast<float>(k) / static_cast<float>(n - 1);
      const auto i = std::min(static_cast<std::size_t>(x), leg.size() - 2);
      const float u = x - static_cast<float>(i);
      mean[k] += field(leg[i]) + (field(leg[i + 1]) - field(leg[i])) * u;
    }
  }
  for (float& m : mean) m /= static_cast<float>(ic.size() - 1);
  return mean;
}

struct CurveFit {
  float rms = 0.0f;  // degrees
  float r = 0.0f;    // Pearson correlation
};

// A cycle curve sampled at n points against a normative table.
inline CurveFit compare(const std::vector<float>& curve, const std::array<float, NormalGait::kPoints>& table) {
  const std::size_t n = curve.size();
  std::vector<float> ref(n);
  for (std::size_t k = 0; k < n; ++k) ref[k] = table_at(table, static_cast<float>(k) / static_cast<float>(n - 1));
  double ma = 0, mb = 0, se = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ma += curve[k];
    mb += ref[k];
    se += (curve[k] - ref[k]) * (curve[k] - ref[k]);
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sab += (curve[k] - ma) * (ref[k] - mb);
    saa += (curve[k] - ma) * (curve[k] - ma);
    sbb += (ref[k] - mb) * (ref[k] - mb);
  }
  CurveFit f;
  f.rms = static_cast<float>(std::sqrt(se / static_cast<double>(n)));
  f.r = saa > 0 && sbb > 0 ? static_cast<float>(sab / std::sqrt(saa * sbb)) : 0.0f;
  return f;
}

}  // namespace vh::motion::test
