// Capture under cognitive load, measured from the gaze shifts across seeds:
// a person walking into view is looked at later and missed more often the
// more the agent attends to (inattentional blindness: under a demanding task
// about half of observers miss an unexpected salient event, Simons and
// Chabris 1999; human-data.md).
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_rig.h"

namespace vh::attention {
namespace {

std::vector<world::Capsule> standing(glm::vec3 at) {
  return {{at + glm::vec3(0, 0.3f, 0), at + glm::vec3(0, 1.4f, 0), 0.2f},
          {at + glm::vec3(0, 1.5f, 0), at + glm::vec3(0, 1.7f, 0), 0.12f}};
}

struct Noticing {
  float load = 0.0f;
  int trials = 0, noticed = 0;
  double latency_sum = 0.0;  // s, from ben coming into view to the gaze shift at him
  double mean_latency() const { return noticed > 0 ? latency_sum / noticed : 0.0; }
};

// Ben walks in from behind on the right while the agent attends to `items`
// of: a cup ahead (look), a ball to the left (track), a light and a poster
// (monitor). Default parameters (distractibility 0.3).
Noticing person_walks_in(int items, int trials) {
  Noticing n;
  for (int trial = 0; trial < trials; ++trial) {
    world::World w;
    w.add(box("cup", {0.1f, 0.1f, 0.1f}, {0.0f, 1.0f, 2.0f}, {0.8f, 0.1f, 0.1f}));
    w.add(sphere("ball", 0.2f, {1.0f, 1.2f, 3.0f}));
    w.add(box("light", {0.3f, 0.6f, 0.2f}, {-0.8f, 1.4f, 3.5f}, {0.1f, 0.8f, 0.1f}));
    w.add(box("poster", {0.6f, 0.6f, 0.05f}, {0.6f, 1.6f, 4.0f}, {0.1f, 0.3f, 0.9f}));
    int ben = w.add_body("ben");
    w.set_body(ben, standing({-4.0f, 0.0f, -2.0f}), 0);  // behind the agent
    Rig rig{std::move(w)};
    rig.rng.seed(500 + static_cast<std::uint64_t>(trial));
    rig.build();
    const Behavior what[] = {Behavior::Look, Behavior::Track, Behavior::Monitor, Behavior::Monitor};
    const char* names[] = {"cup", "ball", "light", "poster"};
    for (int i = 0; i < items; ++i) rig.post(what[i], rig.object(names[i]));
    rig.run(1.5);
    n.load = rig.net.state().load;
    rig.shifts.clear();
    // Ben walks at 1.2 m/s to stand 3 m away, 50° to the right, then stays.
    glm::vec3 from{-4.0f, 0.0f, -2.0f}, to{-2.3f, 0.0f, 1.9f};
    double in_view = -1.0;
    for (int i = 0; i <= 360; ++i) {
      float f = std::min(1.0f, static_cast<float>(i) / 240.0f);
      rig.world.set_body(ben, standing(from + (to - from) * f), rig.next_tick());
      rig.step();
      glm::vec3 head = rig.world.bodies()[static_cast<std::size_t>(ben)].top;
      float yaw = std::atan2(head.x - rig.body.eye.x, head.z - rig.body.eye.z);
      if (in_view < 0.0 && std::abs(wrap_angle(yaw - rig.net.state().head_yaw)) < 100.0f * kDeg &&
          rig.rays->body_visibility(rig.body.eye, ben) > 0.1f)
        in_view = rig.now;
    }
    ++n.trials;
    for (const GazeShift& s : rig.shifts)
      if (s.level == Level::Exogenous && s.target == "ben" && in_view >= 0.0) {
        ++n.noticed;
        n.latency_sum += s.t - in_view;
        break;
      }
  }
  std::printf("load %.1f: ben noticed in %d of %d trials, %.0f %% missed, mean latency %.2f s\n",
              static_cast<double>(n.load), n.noticed, n.trials, 100.0 * (n.trials - n.noticed) / n.trials,
              n.mean_latency());
  return n;
}

TEST(CaptureUnderLoad, MissesRiseToAboutHalfUnderADemandingTaskAndLatencyGrows) {
  const int trials = 24;
  Noticing easy = person_walks_in(1, trials), busy = person_walks_in(2, trials), demanding = person_walks_in(4, trials);
  EXPECT_LT(easy.load, busy.load);
  EXPECT_LT(busy.load, demanding.load);
  EXPECT_GE(easy.noticed, trials * 9 / 10);
  EXPECT_LT(demanding.noticed, busy.noticed + 1);
  // Simons and Chabris: about half miss it under a demanding task.
  EXPECT_GE(demanding.noticed, trials * 3 / 10);
  EXPECT_LE(demanding.noticed, trials * 7 / 10);
  EXPECT_GT(demanding.mean_latency(), easy.mean_latency());
}

}  // namespace
}  // namespace vh::attention
