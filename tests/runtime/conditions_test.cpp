// Start and end conditions from the language, through the whole pipeline.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

world::ObjectId id(const Simulation& sim, const char* name) { return *sim.world().find_by_name(name); }

std::string said(const Simulation& sim) {
  std::string all;
  for (const Narration& n : sim.said()) all += n.text + "\n";
  return all;
}

TEST(Conditions, UnknownConditionIsSaid) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("when the piano plays, walk to the door", "ava");
  sim.step();
  EXPECT_FALSE(said(sim).empty());
  EXPECT_TRUE(sim.agent("ava")->tasks.idle());
}

TEST(Conditions, WhenTheLightTurnsGreenCrossWhileMonitoringIt) {
  Simulation sim(world::default_scene(), {});
  sim.world().set_state(id(sim, "crossing_light"), "red");
  glm::vec3 start = sim.agent("ava")->body.root;
  sim.instruct("when the light turns green, cross to the door", "ava");
  for (int i = 0; i < 240; ++i) sim.step();
  // Still waiting where she stood, looking at the light.
  EXPECT_LT(glm::length(sim.agent("ava")->body.root - start), 0.05f);
  nlohmann::json t = nlohmann::json::parse(sim.trace().str(sim.time()));
  int light_looks = 0;
  for (const auto& e : t["events"])
    if (e["type"] == "gaze_shift" && e["target"] == "crossing_light") ++light_looks;
  EXPECT_GE(light_looks, 1);
  sim.world().set_state(id(sim, "crossing_light"), "green");
  sim.run_until_idle(30.0);
  EXPECT_LT(sim.agent("ava")->body.reach_distance(sim.world(), id(sim, "door")), 0.6f) << said(sim);
}

TEST(Conditions, WalkUntilYouReachTheTableStopsThere) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the chair until you reach the table", "ava");
  sim.run_until_idle(30.0);
  const auto& body = sim.agent("ava")->body;
  EXPECT_LE(body.reach_distance(sim.world(), id(sim, "table")), 0.75f);
  EXPECT_GT(body.reach_distance(sim.world(), id(sim, "chair")), 0.5f);
}

TEST(Conditions, WaitUntilTheLightTurnsGreen) {
  Simulation sim(world::default_scene(), {});
  sim.world().set_state(id(sim, "crossing_light"), "red");
  sim.instruct("wait until the light turns green, then walk to the lamp", "ben");
  for (int i = 0; i < 120; ++i) sim.step();
  EXPECT_EQ(sim.agent("ben")->tasks.running(), std::vector<std::string>{"wait"});
  sim.world().set_state(id(sim, "crossing_light"), "green");
  sim.run_until_idle(30.0);
  EXPECT_LT(sim.agent("ben")->body.reach_distance(sim.world(), id(sim, "lamp")), 0.6f) << said(sim);
}

}  // namespace
}  // namespace vh::runtime
