// Root locomotion: arrives on the goal, at the preferred speed, turning first
// when the goal is behind.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/motion/locomotion.h"

namespace vh::motion {
namespace {

constexpr float kDt = 1.0f / 60.0f;

TEST(Locomotion, IdleWithoutPath) {
  Locomotion l;
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  l.update(kDt, root, heading);
  EXPECT_FALSE(l.active());
  EXPECT_EQ(root, glm::vec3(0.0f));
}

TEST(Locomotion, ArrivesAtGoalAtPreferredSpeed) {
  Locomotion l;
  glm::vec3 root{0.0f};
  float heading = 0.0f, peak = 0.0f;
  l.follow({{0.0f, 0.0f, 6.0f}}, 1.0f);
  int ticks = 0;
  while (l.active() && ticks < 6000) {
    l.update(kDt, root, heading);
    peak = std::max(peak, l.speed());
    ++ticks;
  }
  EXPECT_TRUE(l.arrived());
  EXPECT_NEAR(root.z, 6.0f, 0.03f);
  EXPECT_NEAR(peak, 1.35f, 0.01f);
  // 6 m at 1.35 m/s plus acceleration and braking: between 4.4 and 7 s.
  EXPECT_GT(ticks * kDt, 6.0f / 1.35f);
  EXPECT_LT(ticks * kDt, 7.0f);
}

TEST(Locomotion, TurnsOnTheSpotForAGoalBehind) {
  Locomotion l;
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  l.follow({{0.0f, 0.0f, -3.0f}}, 1.0f);
  l.update(kDt, root, heading);
  EXPECT_LT(glm::length(root), 1e-4f);  // no step while facing away
  for (int i = 0; i < 1200 && l.active(); ++i) l.update(kDt, root, heading);
  EXPECT_NEAR(root.z, -3.0f, 0.03f);
  EXPECT_NEAR(std::abs(heading), 3.14159f, 0.05f);
}

TEST(Locomotion, StopDeceleratesAndIsNotArrival) {
  Locomotion l;
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  l.follow({{0.0f, 0.0f, 10.0f}}, 1.0f);
  for (int i = 0; i < 120; ++i) l.update(kDt, root, heading);
  float before = root.z;
  l.stop();
  for (int i = 0; i < 120; ++i) l.update(kDt, root, heading);
  EXPECT_FALSE(l.active());
  EXPECT_FALSE(l.arrived());
  EXPECT_GT(root.z, before);        // decelerates, no instant halt
  EXPECT_LT(root.z, before + 1.5f);
}

TEST(Locomotion, SpeedFactorScalesSpeed) {
  Locomotion slow, fast;
  glm::vec3 a{0.0f}, b{0.0f};
  float ha = 0.0f, hb = 0.0f;
  slow.follow({{0.0f, 0.0f, 20.0f}}, 0.6f);
  fast.follow({{0.0f, 0.0f, 20.0f}}, 1.4f);
  for (int i = 0; i < 300; ++i) {
    slow.update(kDt, a, ha);
    fast.update(kDt, b, hb);
  }
  EXPECT_NEAR(slow.speed(), 0.6f * 1.35f, 0.01f);
  EXPECT_NEAR(fast.speed(), 1.4f * 1.35f, 0.01f);
}

}  // namespace
}  // namespace vh::motion
