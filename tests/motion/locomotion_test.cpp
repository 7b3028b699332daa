// Root locomotion: arrives on the goal, at the preferred speed, turning first
// when the goal is behind.
#include <algorithm>
#include <cmath>
#include <vector>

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

// Distance from p to the polyline (horizontal), metres.
float off_path(const glm::vec3& p, const std::vector<glm::vec3>& line) {
  float best = INFINITY;
  for (std::size_t i = 1; i < line.size(); ++i) {
    glm::vec3 a = line[i - 1], b = line[i], ab = b - a;
    float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    best = std::min(best, glm::length(glm::vec3(p.x, 0, p.z) - (a + ab * t)));
  }
  return best;
}

struct Walked {
  float max_off = 0.0f;   // m, largest distance from the path
  int crossings = 0;      // sign changes of the side it walks on, first leg
  glm::vec3 end{0.0f};
  bool arrived = false;
};

// An L-shaped path, 8 m then 6 m, walked at neutral speed with Laban Space `space`.
Walked walk_l(float space) {
  const std::vector<glm::vec3> line{{0, 0, 0}, {0, 0, 8}, {6, 0, 8}};
  Locomotion l;
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  l.follow({line[1], line[2]}, 1.0f, space);
  Walked w;
  float last_side = 0.0f;
  for (int i = 0; i < 60 * 30 && l.active(); ++i) {
    l.update(kDt, root, heading);
    w.max_off = std::max(w.max_off, off_path(root, line));
    if (root.z > 1.0f && root.z < 7.0f && std::abs(root.x) > 0.02f) {
      float side = std::copysign(1.0f, root.x);
      if (last_side != 0.0f && side != last_side) ++w.crossings;
      last_side = side;
    }
  }
  w.end = root;
  w.arrived = l.arrived();
  return w;
}

TEST(Locomotion, DirectFollowsThePathTightlyIndirectMeanders) {
  const Walked direct = walk_l(1.0f), neutral = walk_l(0.0f), indirect = walk_l(-1.0f);
  for (const Walked* w : {&direct, &neutral, &indirect}) {
    EXPECT_TRUE(w->arrived);
    EXPECT_LT(glm::distance(w->end, glm::vec3(6, 0, 8)), 0.03f);
  }
  // Direct cuts the corner least (it turns fastest); neither strays 15 cm.
  EXPECT_LT(direct.max_off, 0.15f);
  EXPECT_LE(direct.max_off, neutral.max_off);
  EXPECT_EQ(direct.crossings, 0);
  // Indirect weaves about the path: ±0.1–0.3 m, crossing it on the 8 m leg.
  EXPECT_GT(indirect.max_off, 0.1f);
  EXPECT_LT(indirect.max_off, 0.3f);
  EXPECT_GE(indirect.crossings, 2);
}

TEST(Locomotion, HeldBackItSlowsAndPushedAsideItTurns) {
  Locomotion l;
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  l.follow({{0.0f, 0.0f, 20.0f}}, 1.0f);
  for (int i = 0; i < 180; ++i) l.update(kDt, root, heading);
  ASSERT_NEAR(l.speed(), 1.35f, 0.01f);
  // Someone in the way: the root moves at 0.3 m/s whatever the walk wants.
  for (int i = 0; i < 30; ++i) {
    glm::vec3 want = l.steer(kDt, root, heading);
    glm::vec3 got = glm::length(want) > 0.3f ? want * (0.3f / glm::length(want)) : want;
    root += got * kDt;
    l.moved(kDt, got, heading);
  }
  EXPECT_LT(l.speed(), 0.3f + 0.5f + 1e-4f);
  // Pushed to the right at 45°: the body turns toward it, beyond 20° of crabbing.
  const float before = heading;
  for (int i = 0; i < 30; ++i) {
    l.steer(kDt, root, heading);
    glm::vec3 got{-0.7f, 0.0f, 0.7f};
    root += got * kDt;
    l.moved(kDt, got, heading);
  }
  EXPECT_LT(heading, before - 0.05f);
}

}  // namespace
}  // namespace vh::motion
