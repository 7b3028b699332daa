// Joint angles stay continuous when tasks start, end and are interrupted: the
// composed pose never jumps between ticks.
#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

using motion::Joint;

bool is_leg(std::size_t j) {
  return j >= motion::index(Joint::LeftUpLeg) && j <= motion::index(Joint::RightToeBase);
}

// Legs swing faster than the rest; the gait's closing steps when it stops
// reach about 1500 °/s at the knee, which is quick for a person.
constexpr float kLegAllowance = 2.0f;

// Largest rotation of any joint but the eyes and lids (saccades and blinks are
// fast by nature: a lid shuts in 50–100 ms) between two poses, degrees, with
// leg joints' steps divided by kLegAllowance.
float largest_step_deg(const motion::Pose& a, const motion::Pose& b) {
  float worst = 0.0f;
  for (std::size_t j = 0; j < motion::kJointCount; ++j) {
    if (j == motion::index(Joint::LeftEye) || j == motion::index(Joint::RightEye) ||
        j == motion::index(Joint::LeftEyelid) || j == motion::index(Joint::RightEyelid))
      continue;
    float scale = is_leg(j) ? 1.0f / kLegAllowance : 1.0f;
    float d = std::abs(glm::dot(glm::normalize(a.rotation[j]), glm::normalize(b.rotation[j])));
    worst = std::max(worst, scale * 2.0f * std::acos(std::min(1.0f, d)) * 57.29578f);
  }
  return worst;
}

// Runs the simulation for `ticks`, returning the worst per-tick joint step.
float run_and_measure(Simulation& sim, const char* agent, int ticks) {
  float worst = 0.0f;
  motion::Pose before = sim.agent(agent)->body.pose;
  for (int i = 0; i < ticks; ++i) {
    sim.step();
    const motion::Pose& now = sim.agent(agent)->body.pose;
    worst = std::max(worst, largest_step_deg(before, now));
    before = now;
  }
  return worst;
}

// The runs tick at 240 Hz, so that a fast but continuous motion (a knee in
// swing, up to about 750 °/s) moves a few degrees a tick, while a pop, which
// does not shrink with the tick, would stand out.
constexpr int kFps = 240;
constexpr float kMaxStepDeg = 4.0f;

SimOptions fine() {
  SimOptions o;
  o.fps = kFps;
  return o;
}

TEST(Continuity, StartingWalkingAndStoppingIsSmooth) {
  Simulation sim(world::default_scene(), fine());
  sim.instruct("walk to the door", "ava");
  EXPECT_LT(run_and_measure(sim, "ava", 90 * 4), kMaxStepDeg);
  sim.instruct("stop", "ava");
  EXPECT_LT(run_and_measure(sim, "ava", 120 * 4), kMaxStepDeg);
}

TEST(Continuity, InterruptedReachIsSmooth) {
  Simulation sim(world::default_scene(), fine());
  sim.instruct("walk to the red cup", "ava");
  sim.run_until_idle(30.0);
  sim.instruct("pick up the red cup", "ava");
  // Run until the arm is moving, then stop everything mid-reach.
  float worst = 0.0f;
  motion::Pose before = sim.agent("ava")->body.pose;
  for (int i = 0; i < 600 * 4; ++i) {
    sim.step();
    worst = std::max(worst, largest_step_deg(before, sim.agent("ava")->body.pose));
    before = sim.agent("ava")->body.pose;
    const auto& arms = sim.agent("ava")->body.arms;
    if (arms[0].active() || arms[1].active()) break;
  }
  EXPECT_LT(worst, kMaxStepDeg);
  EXPECT_LT(run_and_measure(sim, "ava", 10 * 4), kMaxStepDeg);
  sim.instruct("stop", "ava");
  EXPECT_LT(run_and_measure(sim, "ava", 120 * 4), kMaxStepDeg);
  EXPECT_TRUE(sim.agent("ava")->tasks.idle());
}

TEST(Continuity, ANewInstructionInterruptsAWalkSmoothly) {
  Simulation sim(world::default_scene(), fine());
  sim.instruct("walk to the door", "ava");
  run_and_measure(sim, "ava", 60 * 4);
  sim.instruct("walk to the lamp", "ava");
  EXPECT_LT(run_and_measure(sim, "ava", 240 * 4), kMaxStepDeg);
}

}  // namespace
}  // namespace vh::runtime
