// The whole pipeline on the default scene: text → PAR → tasks → motion and gaze
// → trace, checked by what the agents end up doing.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

nlohmann::json trace_of(const Simulation& sim) { return nlohmann::json::parse(sim.trace().str(sim.time())); }

std::vector<nlohmann::json> events(const nlohmann::json& trace, const std::string& type) {
  std::vector<nlohmann::json> out;
  for (const auto& e : trace["events"])
    if (e["type"] == type) out.push_back(e);
  return out;
}

std::string said(const nlohmann::json& trace) {
  std::string all;
  for (const auto& e : events(trace, "say")) all += e["text"].get<std::string>() + "\n";
  return all;
}

float distance_to(const Simulation& sim, const std::string& agent, const std::string& object) {
  const Agent* a = const_cast<Simulation&>(sim).agent(agent);
  auto id = sim.world().find_by_name(object);
  return a->body.reach_distance(sim.world(), *id);
}

TEST(Simulation, UnknownInstructionIsAnsweredNotActedOn) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("frobnicate the table", "ava");
  sim.run_until_idle(5.0);
  nlohmann::json t = trace_of(sim);
  EXPECT_NE(said(t).find("frobnicate"), std::string::npos) << said(t);
  EXPECT_TRUE(events(t, "task").empty());
}

TEST(Simulation, WalkToTheTableArrivesAndLooksAtIt) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the table", "ava");
  sim.run_until_idle(30.0);
  EXPECT_TRUE(sim.idle());
  EXPECT_LT(distance_to(sim, "ava", "table"), 0.5f);
  nlohmann::json t = trace_of(sim);
  auto tasks = events(t, "task");
  ASSERT_GE(tasks.size(), 3u);
  EXPECT_EQ(tasks.back()["status"], "done");
  EXPECT_EQ(tasks.back()["task"], "walk");
  bool looked = false;
  for (const auto& g : events(t, "gaze_shift"))
    looked = looked || (g["target"] == "table" && g["behavior"] == "locomotion");
  EXPECT_TRUE(looked);
  // The path is walked at human speed: 1.2–1.5 m/s at its fastest.
  float peak = 0.0f;
  const auto& frames = t["frames"];
  for (std::size_t i = 1; i < frames.size(); ++i) {
    auto a = frames[i - 1]["agents"]["ava"]["root"], b = frames[i]["agents"]["ava"]["root"];
    float d = std::hypot(b[0].get<float>() - a[0].get<float>(), b[2].get<float>() - a[2].get<float>());
    peak = std::max(peak, d * 60.0f);
  }
  EXPECT_GT(peak, 1.2f);
  EXPECT_LT(peak, 1.5f);
}

TEST(Simulation, WalksGoAroundFurniture) {
  // Wherever ava walks, her root never enters a static object's footprint
  // grown by 0.2 m (the body's radius is 0.25 m, the navmesh keeps that clear).
  for (const char* place : {"door", "shelf", "cabinet", "lamp", "crossing light", "chair", "table"}) {
    Simulation sim(world::default_scene(), {});
    sim.instruct(std::string("walk to the ") + place, "ava");
    sim.run_until_idle(40.0);
    std::string name = place;
    std::replace(name.begin(), name.end(), ' ', '_');
    EXPECT_LT(distance_to(sim, "ava", name), 0.5f) << place;
    nlohmann::json t = trace_of(sim);
    for (const auto& f : t["frames"]) {
      float x = f["agents"]["ava"]["root"][0], z = f["agents"]["ava"]["root"][2];
      sim.world().for_each([&](const world::Object& o) {
        if (!(o.desc.flags & world::kStatic) || o.desc.category == "floor" || o.desc.category == "rug") return;
        world::Aabb b = sim.world().bounds(o.id);
        if (b.min.y > 0.3f) return;  // hangs on a wall: nothing to walk into
        bool inside = x > b.min.x - 0.2f && x < b.max.x + 0.2f && z > b.min.z - 0.2f && z < b.max.z + 0.2f;
        EXPECT_FALSE(inside) << "walking to the " << place << ", ava at (" << x << ", " << z
                             << ") is inside " << o.desc.name;
      });
    }
  }
}

TEST(Simulation, WalkAndLookRunInParallel) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the door and look at the ball", "ben");
  for (int i = 0; i < 30; ++i) sim.step();
  auto running = sim.agent("ben")->tasks.running();
  EXPECT_EQ(running.size(), 2u);
  sim.run_until_idle(30.0);
  EXPECT_NE(std::string(trace_of(sim).dump()).find("\"target\":\"ball\""), std::string::npos);
}

TEST(Simulation, NewConflictingInstructionInterrupts) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the door", "ava");
  for (int i = 0; i < 60; ++i) sim.step();
  sim.instruct("walk to the chair", "ava");
  sim.run_until_idle(30.0);
  nlohmann::json t = trace_of(sim);
  bool interrupted = false;
  for (const auto& e : events(t, "task")) interrupted = interrupted || e["status"] == "interrupted";
  EXPECT_TRUE(interrupted);
  EXPECT_LT(distance_to(sim, "ava", "chair"), 0.5f);
}

TEST(Simulation, ThenQueues) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("look at the lamp and then walk to the chair", "ava");
  for (int i = 0; i < 30; ++i) sim.step();
  EXPECT_EQ(sim.agent("ava")->tasks.running(), std::vector<std::string>{"look_at"});
  sim.run_until_idle(30.0);
  EXPECT_LT(distance_to(sim, "ava", "chair"), 0.5f);
}

TEST(Simulation, AnswersWhereSomethingIs) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("where is the red cup?", "ava");
  sim.step();
  EXPECT_NE(said(trace_of(sim)).find("table"), std::string::npos) << said(trace_of(sim));
}

TEST(Simulation, SameInputsSameBytes) {
  auto run = [] {
    SimOptions o;
    o.seed = 11;
    Simulation sim(world::default_scene(), o);
    sim.instruct("walk to the shelf", "ava");
    sim.instruct("ben, look at ava", "ava");
    sim.run_until_idle(20.0);
    return sim.trace().str(sim.time());
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace vh::runtime
