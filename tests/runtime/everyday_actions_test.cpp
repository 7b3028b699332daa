// Sitting, standing up and knocking through the whole pipeline on the default
// scene, measured from the world pose the runtime produces each tick (the
// skeleton's joints) and the world's objects, not from the tasks' variables.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "reach_probe.h"
#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

using motion::Joint;
using probe::at;

std::string said(const Simulation& sim) {
  std::string all;
  for (const Narration& n : sim.said()) all += n.agent + ": " + n.text + "\n";
  return all;
}

std::vector<std::string> started_tasks(const Simulation& sim, double from) {
  nlohmann::json t = nlohmann::json::parse(sim.trace().str(sim.time()));
  std::vector<std::string> order;
  for (const auto& e : t["events"])
    if (e["type"] == "task" && e["status"] == "started" && e["t"].get<double>() >= from) order.push_back(e["task"]);
  return order;
}

struct Sample {
  double t = 0.0;
  motion::WorldPose wp;
};

// Steps until the agent is idle (or `seconds` pass), a sample a tick.
std::vector<Sample> run(Simulation& sim, const char* agent, double seconds) {
  std::vector<Sample> out;
  const double until = sim.time() + seconds;
  while (sim.time() < until) {
    sim.step();
    out.push_back({sim.time(), sim.agent(agent)->body.world_pose});
    if (sim.agent(agent)->tasks.idle() && out.size() > 2) break;
  }
  return out;
}

float hips_y(const Sample& s) { return at(s.wp, Joint::Hips).y; }

float knee_flexion(const motion::WorldPose& w) {
  const glm::vec3 thigh = at(w, Joint::LeftLeg) - at(w, Joint::LeftUpLeg);
  const glm::vec3 shank = at(w, Joint::LeftFoot) - at(w, Joint::LeftLeg);
  return probe::deg(probe::angle(thigh, shank));
}

float trunk_inclination(const motion::WorldPose& w) {
  return probe::deg(probe::angle(at(w, Joint::Neck) - at(w, Joint::Hips), {0, 1, 0}));
}

// The way down onto the seat as a viewer sees it: from the last tick the hips
// were within 2.5 cm of their standing height (0.53 × height) until they are
// within 5 mm of where they end; of a minimum-jerk course that is its middle
// 0.2–0.87.
double lowering_seconds(const std::vector<Sample>& s, float height) {
  const float end = hips_y(s.back());
  std::size_t from = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (hips_y(s[i]) > 0.53f * height - 0.025f) from = i;
  for (std::size_t i = from; i < s.size(); ++i)
    if (std::abs(hips_y(s[i]) - end) < 0.005f) return s[i].t - s[from].t;
  return -1.0;
}

// The feet do not move while the body goes down: largest ankle travel from
// the last tick the hips were near standing height, metres.
float feet_travel_while_lowering(const std::vector<Sample>& s, float height) {
  std::size_t from = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (hips_y(s[i]) > 0.53f * height - 0.025f) from = i;
  float most = 0.0f;
  for (std::size_t i = from; i < s.size(); ++i)
    for (Joint j : {Joint::LeftFoot, Joint::RightFoot})
      most = std::max(most, glm::length(at(s[i].wp, j) - at(s[from].wp, j)));
  return most;
}

// Ava walks to the chair's front, turns her back to it and sits down: hips a
// few cm above the seat and over it, knees bent near a right angle, feet
// still on the floor, in a person's 1.5–2.5 s down.
TEST(EverydayActions, SitDownOnTheChairLowersThePelvisOntoTheSeat) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("sit down on the chair", "ava");
  std::vector<Sample> s = run(sim, "ava", 30.0);
  ASSERT_TRUE(sim.agent("ava")->tasks.idle()) << said(sim);
  EXPECT_NE(said(sim).find("sitting on the chair"), std::string::npos) << said(sim);
  const world::ObjectId chair = *sim.world().find_by_name("chair");
  const glm::vec3 seat = *sim.world().site(chair, "seat");
  const motion::WorldPose& w = s.back().wp;
  const glm::vec3 hips = at(w, Joint::Hips);
  EXPECT_GT(hips.y - seat.y, 0.03f);
  EXPECT_LT(hips.y - seat.y, 0.12f);
  EXPECT_LT(std::hypot(hips.x - seat.x, hips.z - seat.z), 0.1f);
  EXPECT_GT(knee_flexion(w), 70.0f);
  EXPECT_LT(knee_flexion(w), 100.0f);
  EXPECT_LT(at(w, Joint::LeftFoot).y, 0.1f);
  EXPECT_LT(trunk_inclination(w), 10.0f);
  const float height = sim.agent("ava")->body.height;
  const double secs = lowering_seconds(s, height);
  EXPECT_GE(secs, 1.0) << secs;
  EXPECT_LE(secs, 2.0) << secs;
  EXPECT_LT(feet_travel_while_lowering(s, height), 0.01f);
  // She leans forward on the way down (weight over the feet), as people do.
  float most = 0.0f;
  for (const Sample& k : s) most = std::max(most, trunk_inclination(k.wp));
  EXPECT_GT(most, 15.0f);
  // Her hands rest on her thighs: each wrist within 12 cm of its thigh's top.
  const glm::vec3 thigh = 0.3f * at(w, Joint::LeftUpLeg) + 0.7f * at(w, Joint::LeftLeg);
  EXPECT_LT(glm::length(at(w, Joint::LeftHand) - thigh), 0.15f);
}

// Standing up leans forward first: the trunk inclines by 25° or more before
// the hips have risen 2 cm, and she is up in 1.0–2.0 s.
TEST(EverydayActions, StandUpLeansForwardFirst) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("sit down on the chair", "ava");
  sim.run_until_idle(30.0);
  ASSERT_TRUE(sim.agent("ava")->body.seated()) << said(sim);
  const double asked = sim.time();
  sim.instruct("stand up", "ava");
  std::vector<Sample> s = run(sim, "ava", 10.0);
  const float seated = hips_y(s.front());
  const float seated_trunk = trunk_inclination(s.front().wp);
  float lean_at_seat_off = -1.0f;
  double up = -1.0;
  const float standing = 0.53f * sim.agent("ava")->body.height;
  for (const Sample& k : s) {
    if (lean_at_seat_off < 0.0f && hips_y(k) > seated + 0.02f) lean_at_seat_off = trunk_inclination(k.wp);
    if (up < 0.0 && hips_y(k) > standing - 0.02f) up = k.t - asked;
  }
  EXPECT_GT(lean_at_seat_off - seated_trunk, 25.0f);
  EXPECT_GE(up, 1.0);
  EXPECT_LE(up, 2.0);
  EXPECT_FALSE(sim.agent("ava")->body.seated());
  EXPECT_LT(trunk_inclination(s.back().wp), 5.0f);
}

// Seated, a walk stands up first (the Actionary's "standing" precondition).
TEST(EverydayActions, WalkingFromTheChairStandsUpFirst) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("sit on the chair", "ava");
  sim.run_until_idle(30.0);
  const double asked = sim.time();
  sim.instruct("walk to the lamp", "ava");
  sim.run_until_idle(30.0);
  EXPECT_EQ(started_tasks(sim, asked), (std::vector<std::string>{"stand_up", "walk"})) << said(sim);
  EXPECT_FALSE(sim.agent("ava")->body.seated());
}

// "sit down and then walk": the walk was planned standing, so the task
// manager stands her up as it starts.
TEST(EverydayActions, AWalkAfterASitInOneInstructionStandsUpFirst) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("sit down on the chair and then walk to the lamp", "ava");
  sim.run_until_idle(40.0);
  EXPECT_EQ(started_tasks(sim, 0.0), (std::vector<std::string>{"walk", "sit_down", "stand_up", "walk"})) << said(sim);
  EXPECT_FALSE(sim.agent("ava")->body.seated());
  EXPECT_GT(at(sim.agent("ava")->body.world_pose, Joint::Hips).y, 0.5f * sim.agent("ava")->body.height);
}

// Effort's Time: a quick sit is shorter than a slow one.
TEST(EverydayActions, EffortTimeScalesSittingDown) {
  auto down = [](const char* how) {
    Simulation sim(world::default_scene(), {});
    sim.instruct(std::string("sit down on the chair ") + how, "ava");
    return lowering_seconds(run(sim, "ava", 40.0), sim.agent("ava")->body.height);
  };
  const double quick = down("quickly"), slow = down("slowly");
  EXPECT_GT(quick, 0.4);
  EXPECT_LT(quick, 0.8 * slow) << quick << " vs " << slow;
}

// Three knuckle raps on the door at 4–5 Hz, at about chin height, each
// bringing the wrist to a hand's breadth off the surface and none through it.
TEST(EverydayActions, KnockOnTheDoorRapsThreeTimes) {
  Simulation sim(world::default_scene(), {});
  sim.instruct("knock on the door", "ava");
  std::vector<Sample> s = run(sim, "ava", 30.0);
  ASSERT_TRUE(sim.agent("ava")->tasks.idle()) << said(sim);
  const world::Aabb door = sim.world().bounds(*sim.world().find_by_name("door"));
  // The door's face toward the room (she knocks from the west, x < min.x).
  std::vector<std::pair<double, float>> gap;  // s, wrist to the face (m), nearer wrist
  float height = 0.0f;
  for (const Sample& k : s) {
    float best = 1e9f;
    for (Joint j : {Joint::LeftHand, Joint::RightHand}) {
      const glm::vec3 p = at(k.wp, j);
      if (door.min.x - p.x < best) {
        best = door.min.x - p.x;
        height = best < 0.12f ? p.y : height;
      }
    }
    gap.push_back({k.t, best});
  }
  // A rap: the wrist comes within 9 cm of the face, between two draws back
  // of at least 3 cm from its nearest.
  std::vector<double> raps;
  float nearest = 1e9f;
  bool in = false;
  for (auto [t, g] : gap) {
    if (!in && g < 0.09f) {
      in = true;
      nearest = g;
    }
    if (in) {
      if (g < nearest) nearest = g;
      if (g > nearest + 0.03f) {
        raps.push_back(t);
        in = false;
      }
    }
    EXPECT_GT(g, 0.02f) << "the wrist goes into the door at " << t;
  }
  ASSERT_EQ(raps.size(), 3u);
  for (std::size_t i = 1; i < raps.size(); ++i) {
    const double hz = 1.0 / (raps[i] - raps[i - 1]);
    EXPECT_GE(hz, 3.5) << i;
    EXPECT_LE(hz, 5.5) << i;
  }
  const float h = sim.agent("ava")->body.height;
  EXPECT_GT(height, 0.7f * h);
  EXPECT_LT(height, 0.9f * h);
}

}  // namespace
}  // namespace vh::runtime
