// Arm tasks through the whole pipeline on the default scene: preparatory walks,
// eye leads hand, taking, carrying, putting down, giving, switching, and
// failures said in words.
#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

nlohmann::json trace_of(const Simulation& sim) { return nlohmann::json::parse(sim.trace().str(sim.time())); }

std::string said(const Simulation& sim) {
  std::string all;
  for (const Narration& n : sim.said()) all += n.agent + ": " + n.text + "\n";
  return all;
}

world::ObjectId id(const Simulation& sim, const char* name) { return *sim.world().find_by_name(name); }

bool holds(Simulation& sim, const char* agent, const char* object) {
  return sim.agent(agent)->body.holding(id(sim, object)).has_value();
}

TEST(Manipulation, NotGraspableIsRefusedWithAReason) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("pick up the table", "ava");
  sim.run_until_idle(30.0);
  EXPECT_NE(said(sim).find("can't pick up the table"), std::string::npos) << said(sim);
}

TEST(Manipulation, PickUpFromAcrossTheRoomWalksThereFirstAndHolds) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("pick up the red cup", "ava");
  sim.run_until_idle(30.0);
  ASSERT_TRUE(holds(sim, "ava", "red_cup")) << said(sim);
  nlohmann::json t = trace_of(sim);
  std::vector<std::string> order;
  for (const auto& e : t["events"])
    if (e["type"] == "task" && e["status"] == "started") order.push_back(e["task"]);
  EXPECT_EQ(order, (std::vector<std::string>{"walk", "pick_up"}));
  // The cup travels with the hand.
  const Agent* a = sim.agent("ava");
  glm::vec3 cup = sim.world().bounds(id(sim, "red_cup")).center();
  float nearest = std::min(glm::length(cup - a->body.hand(planner::Hand::Left)),
                           glm::length(cup - a->body.hand(planner::Hand::Right)));
  EXPECT_LT(nearest, 0.12f);
  EXPECT_EQ(sim.world().get(id(sim, "red_cup"))->held_by, a->body.body);
}

// Standing at the table, a pick-up needs no walk (a lean and a step as she
// turns) and the cup is in the hand within a person's 1.0–1.5 s (issue #15;
// was 3.8 s: a walk, two turns and a bend before the stroke).
TEST(Manipulation, PickUpAtTheTableTakesAsLongAsAPersons) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the table", "ava");
  sim.run_until_idle(30.0);
  sim.instruct("pick up the red cup", "ava");
  const double asked = sim.time();
  double taken = -1.0;
  for (int i = 0; i < 5 * sim.fps() && taken < 0.0; ++i) {
    sim.step();
    if (holds(sim, "ava", "red_cup")) taken = sim.time() - asked;
  }
  ASSERT_GT(taken, 0.0) << said(sim);
  EXPECT_GE(taken, 1.0);
  EXPECT_LE(taken, 1.5);
  sim.run_until_idle(10.0);
  nlohmann::json t = trace_of(sim);
  std::vector<std::string> order;
  for (const auto& e : t["events"])
    if (e["type"] == "task" && e["status"] == "started" && e["t"].get<double>() >= asked) order.push_back(e["task"]);
  EXPECT_EQ(order, (std::vector<std::string>{"pick_up"}));
}

TEST(Manipulation, EyeLeadsHand) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the red cup", "ava");
  sim.run_until_idle(30.0);
  sim.instruct("pick up the red cup", "ava");
  double asked = sim.time();
  sim.run_until_idle(30.0);
  nlohmann::json t = trace_of(sim);
  double gaze_landed = -1.0;
  for (const auto& e : t["events"])
    if (e["type"] == "gaze_shift" && e["behavior"] == "reach" && e["t"].get<double>() >= asked && gaze_landed < 0)
      gaze_landed = e["t"].get<double>() + e["duration_s"].get<double>();
  ASSERT_GT(gaze_landed, 0.0);
  // First frame in which either hand has moved 2 cm in the body's frame (so
  // that turning to face the cup does not count).
  double hand_moved = -1.0;
  glm::vec3 l0{0.0f}, r0{0.0f};
  bool first = true;
  for (const auto& f : t["frames"]) {
    if (f["t"].get<double>() < asked) continue;
    const auto& a = f["agents"]["ava"];
    glm::vec3 root(a["root"][0], a["root"][1], a["root"][2]);
    float h = a["heading_deg"].get<float>() * 3.14159265f / 180.0f;
    auto local = [&](const nlohmann::json& j) {
      glm::vec3 d = glm::vec3(j[0], j[1], j[2]) - root;
      return glm::vec3(d.x * std::cos(h) - d.z * std::sin(h), d.y, d.x * std::sin(h) + d.z * std::cos(h));
    };
    glm::vec3 l = local(a["left_hand"]), r = local(a["right_hand"]);
    if (first) {
      l0 = l;
      r0 = r;
      first = false;
    }
    if (glm::length(l - l0) > 0.02f || glm::length(r - r0) > 0.02f) {
      hand_moved = f["t"];
      break;
    }
  }
  ASSERT_GT(hand_moved, 0.0);
  EXPECT_LT(gaze_landed, hand_moved);
}

TEST(Manipulation, PutItOnTheShelfCarriesItThere) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("pick up the red cup", "ava");
  sim.run_until_idle(30.0);
  sim.instruct("put it on the shelf", "ava");
  sim.run_until_idle(40.0);
  EXPECT_FALSE(holds(sim, "ava", "red_cup")) << said(sim);
  EXPECT_TRUE(sim.world().is_on(id(sim, "red_cup"), id(sim, "shelf"))) << said(sim);
  EXPECT_EQ(sim.world().get(id(sim, "red_cup"))->held_by, -1);
}

TEST(Manipulation, PutWithoutHoldingPicksUpFirst) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("put the blue cup on the shelf", "ben");
  sim.run_until_idle(60.0);
  EXPECT_TRUE(sim.world().is_on(id(sim, "blue_cup"), id(sim, "shelf"))) << said(sim);
}

TEST(Manipulation, GiveHandsTheObjectOver) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("pick up the blue cup", "ben");
  sim.run_until_idle(30.0);
  sim.instruct("give the blue cup to ava", "ben");
  sim.run_until_idle(40.0);
  EXPECT_TRUE(holds(sim, "ava", "blue_cup")) << said(sim);
  EXPECT_FALSE(holds(sim, "ben", "blue_cup"));
}

TEST(Manipulation, FullHandsPutSomethingDownFirst) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("pick up the red cup", "ava");
  sim.run_until_idle(30.0);
  sim.instruct("pick up the blue cup", "ava");
  sim.run_until_idle(30.0);
  ASSERT_TRUE(holds(sim, "ava", "red_cup") && holds(sim, "ava", "blue_cup")) << said(sim);
  sim.instruct("pick up the ball", "ava");
  sim.run_until_idle(40.0);
  EXPECT_TRUE(holds(sim, "ava", "ball")) << said(sim);
  int held = holds(sim, "ava", "red_cup") + holds(sim, "ava", "blue_cup");
  EXPECT_EQ(held, 1);
}

TEST(Manipulation, TurnOnTheLampChangesItsState) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("turn on the lamp", "ben");
  sim.run_until_idle(30.0);
  EXPECT_EQ(sim.world().get(id(sim, "lamp"))->desc.state->value, "on") << said(sim);
  EXPECT_NE(said(sim).find("The lamp is on now."), std::string::npos);
}

TEST(Manipulation, WaveUsesAFreeArmWhileTheOtherCarries) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("pick up the red cup", "ava");
  sim.run_until_idle(30.0);
  sim.instruct("wave at ben", "ava");
  bool waved = false;
  for (int i = 0; i < 600 && !waved; ++i) {
    sim.step();
    auto running = sim.agent("ava")->tasks.running();
    waved = std::find(running.begin(), running.end(), "wave") != running.end();
  }
  EXPECT_TRUE(waved);
  sim.run_until_idle(30.0);
  EXPECT_TRUE(holds(sim, "ava", "red_cup"));
}

TEST(Manipulation, SearchFindsTheKeys) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("look for the keys", "ava");
  sim.run_until_idle(30.0);
  EXPECT_NE(said(sim).find("There it is: the keys."), std::string::npos) << said(sim);
}

// A search that finds nothing turns the body round; walks told during that
// turn take the heading, and the search still gives up within its patience.
// (The 600 s soak once found a search turning against walks for ever; this
// scene does not recreate that exact interleaving: the fix, patience before
// the turn, is checked by the soak.)
TEST(Manipulation, ASearchTurningRoundWhileWalksGoOnStillEnds) {
  world::SceneDesc scene;
  scene.name = "hidden";
  scene.file = "<test>";
  const auto box = [](const char* name, const char* category, glm::vec3 size, glm::vec3 at) {
    world::ObjectDesc o;
    o.name = name;
    o.category = category;
    o.shape.size = size;
    o.position = at;
    return o;
  };
  scene.objects.push_back(box("floor", "floor", {14.0f, 0.1f, 14.0f}, {0.0f, -0.1f, 0.0f}));
  scene.objects.push_back(box("north_post", "post", {0.2f, 1.2f, 0.2f}, {0.0f, 0.0f, 6.0f}));
  scene.objects.push_back(box("south_post", "post", {0.2f, 1.2f, 0.2f}, {0.0f, 0.0f, -6.0f}));
  // The cup stands inside a closed crate: no ray reaches it.
  scene.objects.push_back(box("crate", "crate", {1.0f, 1.0f, 1.0f}, {3.0f, 0.0f, 3.0f}));
  world::ObjectDesc cup = box("cup", "cup", {0.08f, 0.1f, 0.08f}, {3.0f, 0.4f, 3.0f});
  cup.flags = world::kMovable;
  scene.objects.push_back(cup);
  world::AgentDesc ava;
  ava.name = "ava";
  scene.agents.push_back(ava);
  Simulation sim(scene, {});
  sim.instruct("look for the cup", "ava");
  const float heading = sim.agent("ava")->body.heading;
  const auto searching = [&] {
    const auto running = sim.agent("ava")->tasks.running();
    return std::find(running.begin(), running.end(), "search") != running.end();
  };
  bool turned = false, north = true;
  int t = 0;
  for (; t < 90 * sim.fps() && (!turned || searching()); ++t) {
    sim.step();
    if (!turned && std::abs(sim.agent("ava")->body.heading - heading) > 0.2f) turned = true;
    // A new walk every 2 s, each interrupting the last: the legs never rest.
    if (turned && t % (2 * sim.fps()) == 0) {
      sim.instruct(north ? "walk to the north post" : "walk to the south post", "ava");
      north = !north;
    }
  }
  ASSERT_TRUE(turned) << "the search never turned round: " << said(sim);
  EXPECT_FALSE(searching()) << said(sim);
  EXPECT_LT(t, 50 * sim.fps()) << "the search outlived its patience (45 s)";
  EXPECT_NE(said(sim).find("I can't find the cup."), std::string::npos) << said(sim);
}

}  // namespace
}  // namespace vh::runtime
