// Distance and angle instructions end where they say, measured on the body's
// world pose once it stands again (the midpoint of the two ankles, the feet's
// direction): "walk forward 7 meters" ends within ±5 cm of 7 m along the
// heading it started with, "turn left 90 degrees" within ±3°, and "take 3
// steps back" ends 3 steps (0.7 m each, lexicon.json) behind.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "vh/base/angles.h"
#include "bare_floor.h"
#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

using motion::Joint;
using motion::index;

struct Stance {
  glm::vec3 feet{0.0f};  // midpoint of the ankles on the floor, m
  float facing = 0.0f;   // rad, heading of the mean ankle → ball direction
};

Stance stance(const motion::WorldPose& w) {
  const auto at = [&](Joint j) { return w.position[index(j)]; };
  Stance s;
  s.feet = 0.5f * (at(Joint::LeftFoot) + at(Joint::RightFoot));
  s.feet.y = 0.0f;
  const glm::vec3 d = at(Joint::LeftToeBase) - at(Joint::LeftFoot) + at(Joint::RightToeBase) - at(Joint::RightFoot);
  s.facing = std::atan2(d.x, d.z);
  return s;
}

// The stance before and after an instruction told on an open floor.
std::pair<Stance, Stance> perform(const std::string& instruction) {
  Simulation sim(testing::bare_floor(30.0f, {0.0f, 0.0f, -6.0f}), {});
  sim.step();
  const Stance before = stance(sim.agent("ava")->body.world_pose);
  sim.instruct(instruction, "ava");
  // Until the task is done and the feet have squared up (closing steps).
  int still = 0;
  for (int i = 0; i < 60 * 30 && still < 60; ++i) {
    sim.step();
    still = sim.idle() ? still + 1 : 0;
  }
  EXPECT_GE(still, 60) << instruction << ": still going after 30 s";
  return {before, stance(sim.agent("ava")->body.world_pose)};
}

TEST(InstructedDistance, WalkForwardSevenMetresEndsAtSevenMetres) {
  const auto [a, b] = perform("walk forward 7 meters");
  const glm::vec3 ahead{std::sin(a.facing), 0.0f, std::cos(a.facing)};
  const glm::vec3 moved = b.feet - a.feet;
  EXPECT_NEAR(glm::dot(moved, ahead), 7.0f, 0.05f);
  EXPECT_LT(glm::length(moved - ahead * glm::dot(moved, ahead)), 0.05f) << "sideways drift";
  EXPECT_LT(std::abs(wrap_angle(b.facing - a.facing)), 3.0f * kDegToRad);
}

TEST(InstructedDistance, TurnLeftNinetyDegreesEndsWithinThreeDegrees) {
  const auto [a, b] = perform("turn left 90 degrees");
  // Left of a body facing +Z is +X: the heading grows.
  EXPECT_NEAR(wrap_angle(b.facing - a.facing) * kRadToDeg, 90.0f, 3.0f);
  EXPECT_LT(glm::length(b.feet - a.feet), 0.1f) << "a turn on the spot stays on the spot";
}

// "3 steps back" is 2.1 m behind where it started. The body turns round to
// walk there (the gait walks forward only), where people step back facing
// the way they were: not yet.
TEST(InstructedDistance, ThreeStepsBackEndThreeStepsBehind) {
  const auto [a, b] = perform("take 3 steps back");
  const glm::vec3 ahead{std::sin(a.facing), 0.0f, std::cos(a.facing)};
  EXPECT_NEAR(glm::dot(b.feet - a.feet, ahead), -2.1f, 0.05f);
  EXPECT_LT(glm::length(b.feet - a.feet - ahead * glm::dot(b.feet - a.feet, ahead)), 0.05f) << "sideways drift";
}

}  // namespace
}  // namespace vh::runtime
