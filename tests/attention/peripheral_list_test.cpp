// The PList on its own: a thing moving in the periphery is exposed to capture
// at a hazard per update and, noticed, bids; the load of the task makes it
// later and rarer; the same motion near the line of sight is not; something
// heading for the agent is a collision threat, reported once.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../attention/src/perception.h"
#include "vh/attention/peripheral_list.h"
#include "vh/world/ray_scene.h"

namespace vh::attention {
namespace {

constexpr double kDt = 1.0 / 60.0;

// A ball moving at `velocity` (m/s) from `start`, seen by an agent at the
// origin facing +Z with its gaze straight ahead, sensed at 60 Hz.
struct PeripheryRig {
  world::World world;
  world::ObjectId ball;
  std::unique_ptr<world::RayScene> rays;
  GazeParams params;
  GazeState state;
  ServedBid served;
  Random rng{3};
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  PeripheralList plist;
  std::vector<Bid> bids;
  std::vector<CaptureEvent> events;
  std::uint64_t tick = 0;
  double now = 0.0, last_now = -1.0;
  glm::vec3 velocity;
  float load = 0.0f;  // the observer's cognitive load

  PeripheryRig(glm::vec3 start, glm::vec3 v) : velocity(v) {
    world::ObjectDesc d;
    d.name = "ball";
    d.category = "ball";
    d.shape.kind = world::ShapeKind::Sphere;
    d.shape.size = glm::vec3(0.22f);
    d.position = start;
    d.flags = world::kMovable;
    ball = world.add(d);
    rays = std::make_unique<world::RayScene>(world);
    params.distractibility = 1.0f;
  }
  void step() {
    std::uint64_t last_tick = tick;
    ++tick;
    now += kDt;
    glm::vec3 q = world.get(ball)->desc.position + velocity * static_cast<float>(kDt);
    world.set_transform(ball, q, 0.0f, tick);
    rays->update(world);
    Perception p{world, rays.get(), -1, tick, &rng};
    Tick k{now, body, p, rng, glm::vec3(0.0f), params, state, served, -1.0};
    plist.sense(k, 1.0f, load, last_now, last_tick);
    bids.clear();
    plist.bid(k, bids);
    for (const CaptureEvent& e : plist.take_events()) events.push_back(e);
    last_now = now;
  }
  void run(int steps) {
    for (int i = 0; i < steps; ++i) step();
  }
};

TEST(PeripheralList, MotionInThePeripheryCapturesAttention) {
  // 40° to the left, 3 m away, rolling away from the agent.
  PeripheryRig rig({1.93f, 1.0f, 2.3f}, {0.0f, 0.0f, 0.5f});
  rig.run(60);
  ASSERT_EQ(rig.events.size(), 1u);  // captured, then the refractory period
  EXPECT_EQ(rig.events[0].object, "ball");
  EXPECT_TRUE(rig.events[0].noticed);  // distractibility 1, fully diffuse attention
  EXPECT_FALSE(rig.events[0].collision);
  EXPECT_GT(rig.events[0].exposure_s, 0.0f);  // at some tick, not on the first
  ASSERT_EQ(rig.bids.size(), 1u);
  EXPECT_EQ(rig.bids[0].behavior, Behavior::Peripheral);
  EXPECT_EQ(rig.bids[0].key.level, Level::Exogenous);
  EXPECT_EQ(rig.bids[0].priority, rig.params.capture_priority);
  EXPECT_EQ(rig.plist.distractors(), 1u);
}

// Capture in continuous time: over many exposures the time to capture is
// spread over ticks (a hazard, not a roll a second), and a loaded observer is
// captured later.
TEST(PeripheralList, CaptureTimeIsSpreadAndGrowsWithLoad) {
  auto mean_exposure = [](float load, int& distinct) {
    double sum = 0.0;
    int n = 0;
    std::vector<float> seen;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      PeripheryRig rig({1.93f, 1.0f, 2.3f}, {0.0f, 0.0f, 0.3f});
      rig.rng.seed(seed);
      rig.load = load;
      rig.run(60);
      for (const CaptureEvent& e : rig.events)
        if (e.noticed) {
          sum += e.exposure_s;
          ++n;
          if (std::find(seen.begin(), seen.end(), e.exposure_s) == seen.end()) seen.push_back(e.exposure_s);
        }
    }
    distinct = static_cast<int>(seen.size());
    return n > 0 ? sum / n : 1e9;
  };
  int distinct_idle = 0, distinct_loaded = 0;
  double idle = mean_exposure(0.0f, distinct_idle), loaded = mean_exposure(2.0f, distinct_loaded);
  EXPECT_GE(distinct_idle, 5);
  EXPECT_LT(idle, 0.3);
  EXPECT_GT(loaded, 1.5 * idle);
}

TEST(PeripheralList, MotionNearTheLineOfSightIsNotACapture) {
  // Straight ahead, within the parafovea, rolling away.
  PeripheryRig rig({0.0f, 1.4f, 3.0f}, {0.0f, 0.0f, 0.5f});
  rig.run(30);
  EXPECT_TRUE(rig.events.empty());
  EXPECT_TRUE(rig.bids.empty());
}

TEST(PeripheralList, StillThingsAreNotSensed) {
  PeripheryRig rig({1.93f, 1.0f, 2.3f}, {0.0f, 0.0f, 0.0f});
  rig.run(30);
  EXPECT_TRUE(rig.events.empty());
}

TEST(PeripheralList, SomethingHeadingForTheAgentIsAThreatReportedOnce) {
  PeripheryRig rig({0.2f, 1.0f, 4.0f}, {0.0f, 0.0f, -2.0f});
  rig.run(10);
  ASSERT_EQ(rig.plist.threats().size(), 1u);
  EXPECT_EQ(rig.plist.threats()[0].object, "ball");
  EXPECT_LT(rig.plist.threats()[0].closest_m, rig.params.collision_radius_m);
  ASSERT_EQ(rig.events.size(), 1u);
  EXPECT_TRUE(rig.events[0].collision);
  EXPECT_TRUE(rig.events[0].noticed);
  ASSERT_EQ(rig.bids.size(), 1u);
  EXPECT_EQ(rig.bids[0].behavior, Behavior::Collision);
  EXPECT_EQ(rig.bids[0].priority, rig.params.collision_priority);
}

}  // namespace
}  // namespace vh::attention
