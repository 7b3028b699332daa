#pragma once
// Directions and angles shared by GazeNet's parts, and the mechanical limits of
// eye and head (human-data.md). Angles are radians in the body frame (yaw
// positive to the agent's left, pitch up) unless a name ends in _deg.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "vh/attention/gaze_types.h"
#include "vh/base/angles.h"

namespace vh::attention {

inline constexpr float kDeg = kDegToRad;

// Mechanical limits: eye in head, and head on the body (yaw, pitch).
inline constexpr float kEyeMechanicalDeg = 45.0f;
inline constexpr float kHeadYawLimitDeg = 75.0f;
inline constexpr float kHeadPitchLimitDeg = 40.0f;
inline constexpr float kGazePitchLimitDeg = 60.0f;
// Gaze counts as on a target within this angle (fovea plus a margin).
inline constexpr float kOnTargetDeg = 3.0f;
// Farthest gaze yaw eye and head reach together; beyond it the body must turn.
inline constexpr float kGazeYawReachDeg = kHeadYawLimitDeg + kEyeMechanicalDeg;

// World-frame unit direction of a body-frame yaw and pitch, for a body facing `heading`.
inline glm::vec3 direction_of(float heading, float yaw, float pitch) {
  float y = heading + yaw;
  return {std::cos(pitch) * std::sin(y), std::sin(pitch), std::cos(pitch) * std::cos(y)};
}

// Angle between two gaze directions given as body-frame yaw/pitch, degrees.
inline float angle_between(float y0, float p0, float y1, float p1) {
  glm::vec3 a = direction_of(0, y0, p0), b = direction_of(0, y1, p1);
  return std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f)) / kDeg;
}

// Angle between two world-frame vectors, degrees (0 if either is null).
inline float angle_between(const glm::vec3& a, const glm::vec3& b) {
  float la = glm::length(a), lb = glm::length(b);
  if (la < 1e-6f || lb < 1e-6f) return 0.0f;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f)) / kDeg;
}

// Body-frame yaw and pitch of a world point seen from the eye.
struct YawPitch {
  float yaw, pitch;
};
inline YawPitch yaw_pitch_of(const glm::vec3& p, const BodyFrame& body) {
  glm::vec3 d = p - body.eye;
  float horizontal = std::sqrt(d.x * d.x + d.z * d.z);
  return {wrap_angle(heading_of(d) - body.heading), std::atan2(d.y, horizontal)};
}

}  // namespace vh::attention
