// Agents sharing the floor: walks steer round each other (DetourCrowd) and
// round people standing still, without bodies overlapping, and still arrive.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

// Root-to-root distance below which two bodies (0.25 m crowd radius each,
// shoulders ≈ 0.2 m from the midline) would overlap, less 5 cm of slack.
constexpr float kApart = 0.45f;

world::ObjectDesc box(const std::string& name, glm::vec3 size, glm::vec3 at) {
  world::ObjectDesc o;
  o.name = name;
  o.category = name == "floor" ? "floor" : "post";
  o.shape.size = size;
  o.position = at;
  return o;
}

world::AgentDesc person(const std::string& name, glm::vec3 at, float heading) {
  world::AgentDesc a;
  a.name = name;
  a.position = at;
  a.heading = heading;
  return a;
}

// A 14 m square floor with a marker post on each side.
world::SceneDesc floor_scene(std::vector<world::AgentDesc> agents) {
  world::SceneDesc s;
  s.name = "floor";
  s.file = "<test>";
  s.objects.push_back(box("floor", {14.0f, 0.1f, 14.0f}, {0.0f, -0.1f, 0.0f}));
  s.objects.push_back(box("east_post", {0.2f, 1.2f, 0.2f}, {6.0f, 0.0f, 0.0f}));
  s.objects.push_back(box("west_post", {0.2f, 1.2f, 0.2f}, {-6.0f, 0.0f, 0.0f}));
  s.objects.push_back(box("north_post", {0.2f, 1.2f, 0.2f}, {0.0f, 0.0f, 6.0f}));
  s.objects.push_back(box("south_post", {0.2f, 1.2f, 0.2f}, {0.0f, 0.0f, -6.0f}));
  s.agents = std::move(agents);
  return s;
}

struct Walks {
  float closest = INFINITY;  // m, nearest two roots came
  std::vector<std::vector<glm::vec3>> roots;  // per agent, per tick
};

// Steps until everyone is idle (at most `seconds`), recording every root.
Walks run(Simulation& sim, double seconds) {
  Walks r;
  r.roots.resize(sim.agents().size());
  const int ticks = static_cast<int>(seconds * sim.fps());
  for (int i = 0; i < ticks; ++i) {
    sim.step();
    const auto& as = sim.agents();
    for (std::size_t a = 0; a < as.size(); ++a) {
      r.roots[a].push_back(as[a]->body.root);
      for (std::size_t b = a + 1; b < as.size(); ++b)
        r.closest = std::min(r.closest, std::hypot(as[a]->body.root.x - as[b]->body.root.x,
                                                   as[a]->body.root.z - as[b]->body.root.z));
    }
    if (sim.idle()) break;
  }
  return r;
}

std::string said(const Simulation& sim) {
  std::string all;
  for (const Narration& n : sim.said()) all += n.agent + ": " + n.text + "\n";
  return all;
}

// Where a walk to a 0.2 m post from the far side stops: the stand-off (0.35 m) short of its face.
constexpr float kStop = 6.0f - 0.1f - 0.35f;

TEST(Crowd, TwoAgentsWalkingHeadOnPassWithoutTouching) {
  Simulation sim(floor_scene({person("ava", {-4.0f, 0.0f, 0.0f}, 1.5708f),
                              person("ben", {4.0f, 0.0f, 0.03f}, -1.5708f)}),
                 {});
  sim.instruct("walk to the east post", "ava");
  sim.instruct("walk to the west post", "ben");
  const Walks r = run(sim, 30.0);
  ASSERT_TRUE(sim.idle()) << said(sim);
  EXPECT_GE(r.closest, kApart) << "the bodies overlapped";
  // Someone stepped aside: they started 3 cm apart sideways.
  float aside = 0.0f;
  for (const auto& roots : r.roots)
    for (const glm::vec3& p : roots) aside = std::max(aside, std::abs(p.z));
  EXPECT_GT(aside, 0.2f);
  // Both arrive within 10 cm of where the walk stops.
  const glm::vec3 a = sim.agent("ava")->body.root, b = sim.agent("ben")->body.root;
  EXPECT_LT(std::hypot(a.x - kStop, a.z), 0.1f) << said(sim);
  EXPECT_LT(std::hypot(b.x + kStop, b.z), 0.1f) << said(sim);
  EXPECT_EQ(said(sim).find("can't"), std::string::npos) << said(sim);
}

TEST(Crowd, PathsCrossingAtRightAnglesDoNotInterpenetrate) {
  // Both reach the centre at the same moment if neither gives way.
  Simulation sim(floor_scene({person("ava", {-4.0f, 0.0f, 0.0f}, 1.5708f),
                              person("ben", {0.0f, 0.0f, -4.0f}, 0.0f)}),
                 {});
  sim.instruct("walk to the east post", "ava");
  sim.instruct("walk to the north post", "ben");
  const Walks r = run(sim, 30.0);
  ASSERT_TRUE(sim.idle()) << said(sim);
  EXPECT_GE(r.closest, kApart);
  const glm::vec3 a = sim.agent("ava")->body.root, b = sim.agent("ben")->body.root;
  EXPECT_LT(std::hypot(a.x - kStop, a.z), 0.1f) << said(sim);
  EXPECT_LT(std::hypot(b.x, b.z - kStop), 0.1f) << said(sim);
}

TEST(Crowd, WalksRoundSomeoneStandingWhoIsNotPushed) {
  Simulation sim(floor_scene({person("ava", {-4.0f, 0.0f, 0.0f}, 1.5708f),
                              person("ben", {0.0f, 0.0f, 0.0f}, 0.0f)}),
                 {});
  const glm::vec3 ben = sim.agent("ben")->body.root;
  sim.instruct("walk to the east post", "ava");
  const Walks r = run(sim, 30.0);
  ASSERT_TRUE(sim.idle()) << said(sim);
  EXPECT_GE(r.closest, kApart);
  for (const glm::vec3& p : r.roots[1]) EXPECT_EQ(p, ben) << "ben was moved";
  const glm::vec3 a = sim.agent("ava")->body.root;
  EXPECT_LT(std::hypot(a.x - kStop, a.z), 0.1f) << said(sim);
}

TEST(Crowd, AGoalTakenBySomeoneEndsAsNearAsItCanWithAReason) {
  // Ben stands where ava's walk would stop.
  Simulation sim(floor_scene({person("ava", {-4.0f, 0.0f, 0.0f}, 1.5708f),
                              person("ben", {kStop, 0.0f, 0.0f}, 0.0f)}),
                 {});
  sim.instruct("walk to the east post", "ava");
  const Walks r = run(sim, 30.0);
  ASSERT_TRUE(sim.idle()) << said(sim);
  EXPECT_GE(r.closest, kApart);
  EXPECT_NE(said(sim).find("I can't get any nearer to the east post: people are in the way."), std::string::npos)
      << said(sim);
  EXPECT_LT(std::hypot(sim.agent("ava")->body.root.x - kStop, sim.agent("ava")->body.root.z), 1.5f);
}

TEST(Crowd, AGoalOffTheFloorGetsTheNearestPointAndSaysSo) {
  Simulation sim(floor_scene({person("ava", {0.0f, 0.0f, 3.0f}, 0.0f)}), {});
  sim.instruct("walk forward 8 meters", "ava");
  run(sim, 30.0);
  ASSERT_TRUE(sim.idle());
  // The floor ends 4 m ahead (less the body's radius): the walk stops at its edge.
  EXPECT_NE(said(sim).find("I can only get within"), std::string::npos) << said(sim);
  EXPECT_GT(sim.agent("ava")->body.root.z, 6.4f);
}

TEST(Crowd, IndirectWalkMeandersOnTheWalkableArea) {
  auto lateral = [](const char* how) {
    Simulation sim(floor_scene({person("ava", {-4.0f, 0.0f, 0.0f}, 1.5708f)}), {});
    sim.instruct(std::string("walk ") + how + " to the east post", "ava");
    const Walks r = run(sim, 30.0);
    float most = 0.0f;
    for (const glm::vec3& p : r.roots[0]) {
      EXPECT_TRUE(sim.nav().walkable(p)) << p.x << " " << p.z;
      most = std::max(most, std::abs(p.z));
    }
    EXPECT_LT(std::hypot(sim.agent("ava")->body.root.x - kStop, sim.agent("ava")->body.root.z), 0.1f) << how;
    return most;
  };
  const float direct = lateral("directly"), indirect = lateral("indirectly");
  EXPECT_LT(direct, 0.02f);
  EXPECT_GT(indirect, 0.1f);
}

TEST(Crowd, ManyAgentsCrossingARoomKeepApart) {
  // Eight walkers in two files of four, crossing through each other.
  std::vector<world::AgentDesc> people;
  for (int i = 0; i < 4; ++i) {
    const float z = -1.5f + 1.0f * static_cast<float>(i);
    people.push_back(person("w" + std::to_string(i), {-4.0f, 0.0f, z}, 1.5708f));
    people.push_back(person("e" + std::to_string(i), {4.0f, 0.0f, z + 0.2f}, -1.5708f));
  }
  Simulation sim(floor_scene(people), {});
  for (const auto& a : sim.agents())
    sim.instruct(a->body.name[0] == 'w' ? "walk to the east post" : "walk to the west post", a->body.name);
  const Walks r = run(sim, 40.0);
  EXPECT_TRUE(sim.idle()) << said(sim);
  EXPECT_GE(r.closest, kApart);
}

}  // namespace
// A ball rolling straight at a walker (1 m/s along the walk's line, from the
// far side) is a moving obstacle: the walker steps out of its way instead of
// walking through it, and still arrives; once the ball rests it is no longer
// in the crowd.
TEST(Crowd, ABallRollingAtAWalkerIsSteppedRound) {
  world::SceneDesc scene = floor_scene({person("ava", {-4.0f, 0.0f, 0.0f}, 1.5708f)});
  world::ObjectDesc ball = box("ball", glm::vec3(0.3f), {4.0f, 0.0f, 0.0f});
  ball.category = "ball";
  ball.shape.kind = world::ShapeKind::Sphere;
  ball.flags = world::kMovable;
  scene.objects.push_back(ball);
  Simulation sim(scene, {});
  const world::ObjectId id = *sim.world().find_by_name("ball");
  sim.instruct("walk to the east post", "ava");
  float closest = INFINITY;
  const int ticks = 20 * sim.fps();
  for (int i = 0; i < ticks; ++i) {
    // Rolls 7 m west over 7 s, then rests.
    const float x = std::max(-3.0f, 4.0f - static_cast<float>(i + 1) / static_cast<float>(sim.fps()));
    sim.world().set_transform(id, {x, 0.0f, 0.0f}, 0.0f, sim.tick());
    sim.step();
    const glm::vec3 a = sim.agent("ava")->body.root;
    closest = std::min(closest, std::hypot(a.x - x, a.z));
    if (sim.idle() && x <= -3.0f) break;
  }
  ASSERT_TRUE(sim.idle()) << said(sim);
  // Root to ball centre: the crowd keeps a body's radius (0.25 m) and the
  // ball's (0.15 m) apart, less 5 cm of slack.
  EXPECT_GE(closest, 0.35f) << "walked through the ball";
  const glm::vec3 a = sim.agent("ava")->body.root;
  EXPECT_LT(std::hypot(a.x - kStop, a.z), 0.1f) << said(sim);
}

}  // namespace vh::runtime
