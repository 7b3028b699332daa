// AVA's behaviours checked by their measurable signature, in worlds sensed
// through RayScene: search, tracking behind an occluder, monitoring and limit
// monitoring, locomotion glances, reach, peripheral capture, spontaneous
// looking and cognitive load.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/angles.h"
#include "vh/attention/gaze_net.h"
#include "vh/world/ray_scene.h"
#include "scene_rig.h"

namespace vh::attention {
namespace {

// --- visual search -----------------------------------------------------------

TEST(Search, PresentKeysAreReachedWithOneSaccadeAndACorrection) {
  Rig rig{world::World(world::default_scene())};
  rig.build();
  rig.body = {{-1.5f, 1.57f, -2.5f}, 0.0f};  // ava's place in the default scene
  int id = rig.post(Behavior::Search, rig.object("keys"));
  EXPECT_EQ(rig.net.status(id), RequestStatus::Searching);
  glm::vec3 keys = rig.world.bounds(*rig.world.find_by_name("keys")).center();
  const float away = rig.gaze_error(keys);
  ASSERT_GT(away, 40.0f);  // about 65° to the side
  rig.run(3.0);
  ASSERT_EQ(rig.net.status(id), RequestStatus::Found);
  ASSERT_TRUE(rig.net.known_position(id));
  EXPECT_LT(glm::length(*rig.net.known_position(id) - keys), 0.05f);
  EXPECT_LT(rig.gaze_error(keys), 3.0f);
  // A target already seen: one saccade most of the way (large saccades fall
  // about a tenth short), then one small correction onto it; no walk of
  // intermediate steps (Findlay and Gilchrist 2003).
  for (const GazeShift& s : rig.shifts)
    std::printf("search shift at %.3f s: %.1f deg of the %.1f deg to the keys\n", s.t,
                static_cast<double>(s.amplitude_deg), static_cast<double>(away));
  ASSERT_EQ(rig.shifts.size(), 2u);
  for (const GazeShift& s : rig.shifts) EXPECT_EQ(s.behavior, Behavior::Search);
  EXPECT_GT(rig.shifts[0].amplitude_deg, 0.85f * away);
  EXPECT_LT(rig.shifts[1].amplitude_deg, 0.15f * away);
  EXPECT_EQ(rig.shifts[1].target, "keys");
  // The correction comes after a short fixation, and the find after the
  // search fixation on the keys.
  double fixation = rig.shifts[1].t - (rig.shifts[0].t + rig.shifts[0].duration_s);
  EXPECT_GE(fixation, rig.net.params().min_fixation_s - kDt);
  EXPECT_LE(fixation, 0.3);
}

TEST(Search, AbsentKeysGiveAFullSweepThenNotFound) {
  world::World w(world::default_scene());
  world::ObjectId keys = *w.find_by_name("keys");
  Rig rig{std::move(w)};
  GazeTarget t = rig.object("keys");
  rig.world.remove(keys);  // the agent was told about keys that are not there
  rig.build();
  rig.body = {{-1.5f, 1.57f, -2.5f}, 0.0f};
  int id = rig.post(Behavior::Search, t);
  const GazeParams& p = rig.net.params();
  int per_row = static_cast<int>(std::ceil(2 * p.search_sweep_yaw_deg / p.search_sweep_step_deg)) + 1;
  double found_not_found_at = -1.0;
  float min_yaw = 0, max_yaw = 0;
  for (int i = 0; i < 60 * 20 && found_not_found_at < 0; ++i) {
    rig.step();
    min_yaw = std::min(min_yaw, rig.net.state().gaze_yaw);
    max_yaw = std::max(max_yaw, rig.net.state().gaze_yaw);
    if (rig.net.status(id) == RequestStatus::NotFound) found_not_found_at = rig.now;
    else EXPECT_EQ(rig.net.status(id), RequestStatus::Searching);
  }
  ASSERT_GT(found_not_found_at, 0.0);
  // Every sweep fixation was made, over the whole range, before giving up.
  ASSERT_EQ(static_cast<int>(rig.shifts.size()), 2 * per_row);
  EXPECT_LT(min_yaw, -(p.search_sweep_yaw_deg - 1.0f) * kDeg);
  EXPECT_GT(max_yaw, (p.search_sweep_yaw_deg - 1.0f) * kDeg);
  const GazeShift& last = rig.shifts.back();
  EXPECT_GE(found_not_found_at, last.t + last.duration_s + p.search_fixation_s - kDt);
  // Each sweep fixation, landing to the next saccade, lasts about 250–300 ms
  // (Henderson 2003): the next saccade is programmed during it.
  for (std::size_t i = 1; i < rig.shifts.size(); ++i) {
    double fixation = rig.shifts[i].t - (rig.shifts[i - 1].t + rig.shifts[i - 1].duration_s);
    EXPECT_GE(fixation, 0.25 - kDt) << i;
    EXPECT_LE(fixation, 0.30) << i;
  }
}

TEST(Search, OccludedTargetIsNotFoundButVisibleOneIs) {
  // Only visible things can be found: the same cup, behind a screen or not.
  auto make = [](bool screened) {
    world::World w;
    w.add(box("cup", {0.1f, 0.1f, 0.1f}, {0.5f, 1.0f, 3.0f}, {0.8f, 0.1f, 0.1f}));
    if (screened) w.add(box("screen", {2.0f, 2.5f, 0.05f}, {0.0f, 0.0f, 1.5f}, {0.5f, 0.5f, 0.5f}));
    return w;
  };
  for (bool screened : {false, true}) {
    Rig rig{make(screened)};
    rig.build();
    int id = rig.post(Behavior::Search, rig.object("cup"));
    rig.run(15.0);
    EXPECT_EQ(rig.net.status(id), screened ? RequestStatus::NotFound : RequestStatus::Found) << screened;
  }
}

TEST(Search, TargetBehindIsFoundByTurningTheHeadDuringTheSweep) {
  // 150° to the left: outside the field until the sweep turns the head, and
  // beyond what eyes and head reach, so it is found where it was seen.
  world::World w;
  w.add(box("cup", {0.2f, 0.2f, 0.2f}, {3.0f * std::sin(150 * kDeg), 1.4f, 3.0f * std::cos(150 * kDeg)},
            {0.8f, 0.1f, 0.1f}));
  Rig rig{std::move(w)};
  rig.build();
  int id = rig.post(Behavior::Search, rig.object("cup"));
  rig.run(0.5);
  EXPECT_EQ(rig.net.status(id), RequestStatus::Searching);
  rig.run(15.0);
  ASSERT_EQ(rig.net.status(id), RequestStatus::Found);
  EXPECT_LT(glm::length(*rig.net.known_position(id) - rig.world.bounds(*rig.world.find_by_name("cup")).center()),
            0.01f);
  EXPECT_GT(rig.net.state().head_yaw, 60 * kDeg);  // looking as far round as it can
}

TEST(Search, TheAgentsOwnBodyDoesNotHideTheWorld) {
  // The eyes sit inside the head capsule: only with the own body ignored is
  // anything visible.
  for (bool ignore : {true, false}) {
    world::World w;
    w.add(box("cup", {0.1f, 0.1f, 0.1f}, {0.3f, 1.0f, 2.0f}, {0.8f, 0.1f, 0.1f}));
    int self = w.add_body("ava");
    w.set_body(self, std::vector<world::Capsule>{{{0, 0.3f, 0}, {0, 1.45f, 0}, 0.2f}, {{0, 1.5f, 0}, {0, 1.7f, 0}, 0.12f}}, 0);
    Rig rig{std::move(w)};
    rig.self_body = ignore ? self : -1;
    rig.build();
    int id = rig.post(Behavior::Search, rig.object("cup"));
    rig.run(15.0);
    EXPECT_EQ(rig.net.status(id), ignore ? RequestStatus::Found : RequestStatus::NotFound) << ignore;
  }
}

// --- visual tracking ---------------------------------------------------------

TEST(Track, GazeWaitsAtThePredictedExitBeforeTheBallReappears) {
  world::World w;
  w.add(box("cabinet", {1.0f, 2.0f, 0.2f}, {0.0f, 0.0f, 3.9f}, {0.3f, 0.05f, 0.05f}));
  world::ObjectId ball = w.add(sphere("ball", 0.2f, {-2.0f, 0.9f, 5.0f}));
  Rig rig{std::move(w)};
  rig.build();
  int id = rig.post(Behavior::Track, rig.object("ball"));
  rig.run(0.8);  // acquire it
  const float speed = 0.6f;  // m/s: about 7 °/s at 5 m, pursuit
  double hidden_at = -1, back_at = -1, arrived_at = -1;
  glm::vec3 reappear{0.0f};
  bool was_hidden_status = false;
  std::vector<glm::vec3> positions;
  for (int i = 0; i < 60 * 8 && back_at < 0; ++i) {
    glm::vec3 p = rig.world.get(ball)->desc.position + glm::vec3(speed * kDt, 0, 0);
    rig.world.set_transform(ball, p, 0.0f, rig.next_tick());
    rig.step();
    float vis = rig.rays->visibility(rig.body.eye, ball);
    glm::vec3 c = rig.world.bounds(ball).center();
    positions.push_back(c);
    if (hidden_at < 0 && vis < rig.net.params().min_visible_fraction) hidden_at = rig.now;
    if (hidden_at >= 0 && rig.net.status(id) == RequestStatus::Hidden) was_hidden_status = true;
    if (hidden_at >= 0 && back_at < 0 && vis >= rig.net.params().min_visible_fraction) {
      back_at = rig.now;
      reappear = c;
    }
  }
  ASSERT_GT(hidden_at, 0);
  ASSERT_GT(back_at, hidden_at + 1.0);
  EXPECT_TRUE(was_hidden_status);
  // Replay: when did the gaze settle within 3° of where the ball came out?
  // The shifts say where the gaze went while the ball was hidden.
  const GazeShift* ahead = nullptr;
  for (const GazeShift& s : rig.shifts)
    if (s.t > hidden_at && s.t < back_at && s.behavior == Behavior::Track) ahead = &s;
  ASSERT_NE(ahead, nullptr);
  arrived_at = ahead->t + ahead->duration_s;
  EXPECT_LT(arrived_at, back_at);
  glm::vec3 d0 = glm::normalize(ahead->point - rig.body.eye), d1 = glm::normalize(reappear - rig.body.eye);
  EXPECT_LT(std::acos(std::clamp(glm::dot(d0, d1), -1.0f, 1.0f)) / kDeg, 3.0f);
  // And the ball was still hidden at that point on arrival: the gaze led it.
  EXPECT_GT(ahead->point.x, positions[static_cast<std::size_t>((arrived_at - 0.8) / kDt)].x + 0.3f);
}

TEST(Track, BallBehindAPersonIsAwaitedWhereItComesOut) {
  // The occluder is another agent's body, 2.5 m ahead.
  world::World w;
  int ava = w.add_body("ava");
  w.set_body(ava, std::vector<world::Capsule>{{{0.0f, 0.3f, 2.5f}, {0.0f, 1.4f, 2.5f}, 0.25f}}, 0);
  world::ObjectId ball = w.add(sphere("ball", 0.2f, {-1.5f, 0.7f, 4.0f}));
  Rig rig{std::move(w)};
  rig.build();
  int id = rig.post(Behavior::Track, rig.object("ball"));
  rig.run(0.8);
  double hidden_at = -1, back_at = -1;
  bool hidden_status = false;
  for (int i = 0; i < 60 * 6 && back_at < 0; ++i) {
    glm::vec3 p = rig.world.get(ball)->desc.position + glm::vec3(0.4f * kDt, 0, 0);
    rig.world.set_transform(ball, p, 0.0f, rig.next_tick());
    rig.step();
    float vis = rig.rays->visibility(rig.body.eye, ball);
    if (hidden_at < 0 && vis < rig.net.params().min_visible_fraction) hidden_at = rig.now;
    if (hidden_at >= 0 && rig.net.status(id) == RequestStatus::Hidden) hidden_status = true;
    if (hidden_at >= 0 && back_at < 0 && vis >= rig.net.params().min_visible_fraction) back_at = rig.now;
  }
  ASSERT_GT(hidden_at, 0);
  ASSERT_GT(back_at, hidden_at);
  EXPECT_TRUE(hidden_status);
  const GazeShift* ahead = nullptr;
  for (const GazeShift& s : rig.shifts)
    if (s.t > hidden_at && s.t < back_at) ahead = &s;
  ASSERT_NE(ahead, nullptr);
  EXPECT_LT(ahead->t + ahead->duration_s, back_at);
  EXPECT_GT(ahead->point.x, 0.25f);  // on the far side of the figure
}

TEST(Track, SlowTargetIsPursuedWithoutSaccades) {
  world::World w;
  world::ObjectId ball = w.add(sphere("ball", 0.2f, {0.0f, 1.5f, 5.0f}));
  Rig rig{std::move(w)};
  rig.build();
  rig.post(Behavior::Track, rig.object("ball"));
  rig.run(1.0);
  rig.shifts.clear();
  for (int i = 0; i < 120; ++i) {
    glm::vec3 p = rig.world.get(ball)->desc.position + glm::vec3(0.8f * kDt, 0, 0);  // ~9 °/s
    rig.world.set_transform(ball, p, 0.0f, rig.next_tick());
    rig.step();
  }
  EXPECT_TRUE(rig.shifts.empty());
  EXPECT_LT(rig.gaze_error(rig.world.bounds(ball).center()), 3.0f);
  // A fast one (≈ 60 °/s) needs catch-up saccades.
  for (int i = 0; i < 60; ++i) {
    glm::vec3 p = rig.world.get(ball)->desc.position + glm::vec3(-5.0f * kDt, 0, 0);
    rig.world.set_transform(ball, p, 0.0f, rig.next_tick());
    rig.step();
  }
  EXPECT_GE(rig.shifts.size(), 2u);
}

// --- monitoring --------------------------------------------------------------

int light_checks(const std::string& state, double seconds) {
  world::World w;
  world::ObjectDesc light = box("crossing_light", {0.3f, 2.2f, 0.25f}, {1.0f, 0.0f, 4.0f}, {0.05f, 0.05f, 0.05f});
  light.state = world::ObjectState{"light", {"green", "yellow", "red"}, state};
  w.add(light);
  w.add(box("wall", {40.0f, 20.0f, 0.1f}, {0.0f, -5.0f, 6.0f}, {0.7f, 0.7f, 0.7f}));
  w.add(box("poster", {0.6f, 0.6f, 0.05f}, {-1.5f, 1.2f, 5.9f}, {0.1f, 0.3f, 0.9f}));
  Rig rig{std::move(w)};
  rig.build();
  rig.post(Behavior::Monitor, rig.object("crossing_light"), 3);
  rig.run(seconds);
  int n = 0;
  for (const GazeShift& s : rig.shifts) {
    if (s.target != "crossing_light") continue;
    EXPECT_EQ(s.behavior, Behavior::Limit);
    ++n;
  }
  return n;
}

TEST(Monitor, YellowLightIsCheckedAtLeastTwiceAsOftenAsGreen) {
  int green = light_checks("green", 30.0), yellow = light_checks("yellow", 30.0);
  EXPECT_GE(green, 4);
  EXPECT_GE(yellow, 2 * green);
}

TEST(Monitor, GlanceIntervalFollowsThresholdOverRate) {
  // Between checks the gaze is elsewhere; a check comes when rate × time since
  // the last one crosses the threshold, then one latency later the saccade.
  for (float rate : {0.25f, 0.5f}) {
    GazeParams p;
    p.monitor_rate_per_s = rate;
    world::World w;
    w.add(box("gauge", {0.2f, 0.2f, 0.05f}, {1.0f, 1.4f, 4.0f}, {0.9f, 0.9f, 0.1f}));
    w.add(box("wall", {40.0f, 20.0f, 0.1f}, {0.0f, -5.0f, 6.0f}, {0.7f, 0.7f, 0.7f}));
    w.add(box("poster", {0.6f, 0.6f, 0.05f}, {-1.5f, 1.2f, 5.9f}, {0.1f, 0.3f, 0.9f}));
    Rig rig{std::move(w), p};
    rig.build();
    rig.post(Behavior::Monitor, rig.object("gauge"), 3);
    rig.run(30.0);
    std::vector<double> starts;
    for (const GazeShift& s : rig.shifts)
      if (s.target == "gauge") starts.push_back(s.t);
    ASSERT_GE(starts.size(), 4u);
    double mean = (starts.back() - starts.front()) / static_cast<double>(starts.size() - 1);
    // dwell, then threshold/rate of growing uncertainty, then the latency.
    double expected = p.monitor_dwell_s + p.monitor_threshold / rate + p.latency_s;
    EXPECT_NEAR(mean, expected, 0.15 * expected) << rate;
  }
}

// --- locomotion --------------------------------------------------------------

struct Walk {
  std::vector<double> ground, destination;  // shift start times
};

Walk walk(GazeParams p, bool also_watch, double seconds) {
  world::World w;
  w.add(box("floor", {20.0f, 0.1f, 60.0f}, {0.0f, -0.1f, 20.0f}, {0.3f, 0.27f, 0.24f}));
  w.add(box("door", {1.0f, 2.0f, 0.1f}, {0.0f, 0.0f, 40.0f}, {0.4f, 0.2f, 0.1f}));
  w.add(box("sign", {0.5f, 0.5f, 0.1f}, {-6.0f, 1.5f, 8.0f}, {0.9f, 0.9f, 0.1f}));
  Rig rig{std::move(w), p};
  rig.build();
  rig.post(Behavior::Locomotion, rig.object("door"), 1);
  if (also_watch) rig.post(Behavior::Look, rig.object("sign"), 5);
  for (double end = seconds; rig.now < end;) {
    rig.body.eye.z += static_cast<float>(1.3 * kDt);  // walking at 1.3 m/s
    rig.step();
  }
  Walk out;
  for (const GazeShift& s : rig.shifts) {
    EXPECT_EQ(s.behavior, also_watch && s.target == "sign" ? Behavior::Look : Behavior::Locomotion);
    if (s.target == "ground") {
      out.ground.push_back(s.t);
      EXPECT_LT(s.point.y, 0.05f);  // on the floor
      EXPECT_GT(s.point.z, rig.body.eye.z - 1.3 * (rig.now - s.t));  // ahead of the walker
    }
    if (s.target == "door") out.destination.push_back(s.t);
  }
  return out;
}

double mean_interval(const std::vector<double>& t) {
  return t.size() < 2 ? 0.0 : (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

TEST(Locomotion, WalkerGlancesAtTheGroundAtTheThresholdSetRate) {
  for (float rate : {0.8f, 1.6f}) {
    GazeParams p;
    p.ground_rate_per_s = rate;
    Walk w = walk(p, false, 15.0);
    ASSERT_GE(w.ground.size(), 4u) << rate;
    // Each ground glance is followed by a look back at the destination.
    EXPECT_GE(w.destination.size(), w.ground.size());
    double expected = p.ground_dwell_s + p.monitor_threshold / rate + p.latency_s;
    EXPECT_NEAR(mean_interval(w.ground), expected, 0.2 * expected) << rate;
  }
}

TEST(Locomotion, DestinationIsStillGlancedAtWhileWatchingSomethingElse) {
  Walk w = walk(GazeParams{}, true, 15.0);
  EXPECT_GE(w.destination.size(), 3u);
  EXPECT_GE(w.ground.size(), 3u);
}

// --- reach -------------------------------------------------------------------

TEST(Reach, EyeGoesToTheGraspSiteFirst) {
  world::World w;
  world::ObjectDesc cup = box("cup", {0.08f, 0.1f, 0.08f}, {0.3f, 0.75f, 0.6f}, {0.8f, 0.1f, 0.1f},
                              world::kMovable | world::kGraspable);
  cup.sites.push_back({"grasp", {0.0f, 0.09f, 0.0f}});
  w.add(cup);
  Rig rig{std::move(w)};
  rig.build();
  rig.body.eye = {0.0f, 1.5f, 0.0f};
  int id = rig.post(Behavior::Reach, rig.object("cup"));
  EXPECT_FALSE(rig.net.fixating(id));
  rig.run(0.4);
  ASSERT_EQ(rig.shifts.size(), 1u);
  EXPECT_EQ(rig.shifts[0].behavior, Behavior::Reach);
  glm::vec3 site = *rig.world.site(*rig.world.find_by_name("cup"), "grasp");
  EXPECT_LT(glm::length(rig.shifts[0].point - site), 0.01f);
  // The hand can start: the gaze is already on the site, within 0.4 s.
  EXPECT_TRUE(rig.net.fixating(id));
}

// --- involuntary capture -----------------------------------------------------

// Fraction of trials in which a ball rolling across the periphery captured the
// gaze while the agent did `behavior` on a cup ahead.
double capture_rate(float distractibility, Behavior behavior, int trials, int* rolls = nullptr) {
  int noticed = 0, rolled = 0;
  for (int trial = 0; trial < trials; ++trial) {
    GazeParams p;
    p.distractibility = distractibility;
    world::World w;
    world::ObjectDesc cup = box("cup", {0.1f, 0.1f, 0.1f}, {0.0f, 1.0f, 2.0f}, {0.8f, 0.1f, 0.1f},
                                world::kMovable | world::kGraspable);
    cup.sites.push_back({"grasp", {0.0f, 0.08f, 0.0f}});
    w.add(cup);
    world::ObjectId ball = w.add(sphere("ball", 0.22f, {2.0f, 0.3f, 2.5f}));  // ≈ 40° left, below
    Rig rig{std::move(w), p};
    rig.rng.seed(1000 + static_cast<std::uint64_t>(trial));
    rig.build();
    rig.post(behavior, rig.object("cup"));
    rig.run(1.0);
    for (int i = 0; i < 30; ++i) {
      glm::vec3 q = rig.world.get(ball)->desc.position + glm::vec3(1.0f * kDt, 0, 0);  // away to the left
      rig.world.set_transform(ball, q, 0.0f, rig.next_tick());
      rig.step();
    }
    rig.run(0.8);
    bool captured = false;
    for (const CaptureEvent& c : rig.captures) {
      EXPECT_EQ(c.object, "ball");
      EXPECT_FALSE(c.collision);
      ++rolled;
      if (c.noticed) captured = true;
    }
    bool looked = false;
    for (const GazeShift& s : rig.shifts)
      if (s.level == Level::Exogenous && s.target == "ball") looked = true;
    EXPECT_EQ(captured, looked);  // noticed means a glance at it
    noticed += captured;
  }
  if (rolls) *rolls = rolled;
  return static_cast<double>(noticed) / trials;
}

TEST(Capture, DistractibilityZeroNeverCaptures) {
  int rolls = 0;
  EXPECT_EQ(capture_rate(0.0f, Behavior::Reach, 20, &rolls), 0.0);
  EXPECT_EQ(rolls, 20);  // the motion was sensed each time, and ignored
  EXPECT_EQ(capture_rate(0.0f, Behavior::Search, 20), 0.0);
}

TEST(Capture, DistractibleAgentIsCapturedMoreDuringSearchThanFocusedReach) {
  double search = capture_rate(1.0f, Behavior::Search, 60), reach = capture_rate(1.0f, Behavior::Reach, 60);
  EXPECT_GT(search, 0.75);
  EXPECT_LT(reach, search - 0.3);
  EXPECT_GT(reach, 0.0);
}

TEST(Capture, IdleDistractibleAgentIsAlwaysCaptured) {
  GazeParams p;
  p.distractibility = 1.0f;
  world::World w;
  // 60° to the left: in the field, outside the rendered view idle looks come from.
  world::ObjectId ball = w.add(sphere("ball", 0.22f, {3.5f, 0.3f, 2.0f}));
  w.add(box("poster", {0.6f, 0.6f, 0.05f}, {-0.5f, 1.2f, 4.0f}, {0.1f, 0.3f, 0.9f}));
  Rig rig{std::move(w), p};
  rig.build();
  rig.run(0.5);
  for (int i = 0; i < 20; ++i) {
    glm::vec3 q = rig.world.get(ball)->desc.position + glm::vec3(0.0f, 0.0f, 1.0f * kDt);
    rig.world.set_transform(ball, q, 0.0f, rig.next_tick());
    rig.step();
  }
  rig.run(0.6);
  ASSERT_EQ(rig.captures.size(), 1u);
  EXPECT_TRUE(rig.captures[0].noticed);
  EXPECT_GT(rig.captures[0].probability, 0.99f);  // of capture within the window
}

std::vector<world::Capsule> standing(glm::vec3 at) {
  return {{at + glm::vec3(0, 0.3f, 0), at + glm::vec3(0, 1.4f, 0), 0.2f},
          {at + glm::vec3(0, 1.5f, 0), at + glm::vec3(0, 1.7f, 0), 0.12f}};
}

TEST(Capture, PersonEnteringIsNoticed) {
  GazeParams p;
  p.distractibility = 0.0f;  // noticing people does not depend on it
  world::World w;
  w.add(box("cup", {0.1f, 0.1f, 0.1f}, {0.0f, 1.0f, 2.0f}, {0.8f, 0.1f, 0.1f}));
  int ben = w.add_body("ben");
  w.set_body(ben, standing({0.0f, 0.0f, -4.0f}), 0);  // behind the agent
  Rig rig{std::move(w), p};
  rig.build();
  rig.post(Behavior::Look, rig.object("cup"));
  rig.run(1.0);
  EXPECT_TRUE(rig.captures.empty());
  // Ben walks in from behind on the right, at 1.2 m/s, to stand at 3 m, 50° right.
  glm::vec3 from{-4.0f, 0.0f, -2.0f}, to{-2.3f, 0.0f, 1.9f};
  for (int i = 0; i <= 240; ++i) {
    float f = static_cast<float>(i) / 240.0f;
    rig.world.set_body(ben, standing(from + (to - from) * f), rig.next_tick());
    rig.step();
  }
  rig.run(1.0);
  ASSERT_FALSE(rig.captures.empty());
  EXPECT_TRUE(rig.captures[0].person);
  EXPECT_EQ(rig.captures[0].object, "ben");
  EXPECT_TRUE(rig.captures[0].noticed);
  bool looked = false;
  for (const GazeShift& s : rig.shifts)
    if (s.level == Level::Exogenous && s.target == "ben") looked = true;
  EXPECT_TRUE(looked);
}

// Someone already seen, back in view because the observer turned (ben
// stands still), is not a new arrival: no roll, no capture (issue 16).
TEST(Capture, PersonBackInViewByOwnTurnIsNotANewArrival) {
  GazeParams p;
  p.distractibility = 0.0f;
  world::World w;
  w.add(box("cup", {0.1f, 0.1f, 0.1f}, {0.0f, 1.0f, 2.0f}, {0.8f, 0.1f, 0.1f}));
  int ben = w.add_body("ben");
  w.set_body(ben, standing({2.0f, 0.0f, 2.0f}), 0);  // ahead on the left, known from the start
  Rig rig{std::move(w), p};
  rig.build();
  rig.post(Behavior::Look, rig.object("cup"));
  rig.run(1.0);
  // Turn round (ben goes out of the field), then back.
  for (int i = 0; i < 120; ++i) {
    rig.body.heading += kPi / 120.0f;
    rig.step();
  }
  rig.run(0.5);
  for (int i = 0; i < 120; ++i) {
    rig.body.heading -= kPi / 120.0f;
    rig.step();
  }
  rig.run(1.0);
  for (const CaptureEvent& c : rig.captures) EXPECT_NE(c.object, "ben") << c.t;
}

// In a crowd only the nearest max_sensed_people are sensed: a person coming
// in far off, behind a ring of nearer people (standing aside, not in the
// way), is noticed only when the limit admits them.
bool far_entrance_noticed(int max_sensed) {
  GazeParams p;
  p.distractibility = 0.0f;
  p.max_sensed_people = max_sensed;
  world::World w;
  w.add(box("cup", {0.1f, 0.1f, 0.1f}, {0.0f, 1.0f, 2.0f}, {0.8f, 0.1f, 0.1f}));
  for (int i = 0; i < 4; ++i) {
    const int b = w.add_body("near_" + std::to_string(i));
    w.set_body(b, standing({-3.0f + 2.0f * static_cast<float>(i), 0.0f, -2.5f}), 0);  // behind
  }
  int ben = w.add_body("ben");
  w.set_body(ben, standing({-9.0f, 0.0f, -6.0f}), 0);
  Rig rig{std::move(w), p};
  rig.build();
  rig.post(Behavior::Look, rig.object("cup"));
  rig.run(1.0);
  glm::vec3 from{-9.0f, 0.0f, -6.0f}, to{-6.0f, 0.0f, 6.0f};
  for (int i = 0; i <= 480; ++i) {
    float f = static_cast<float>(i) / 480.0f;
    rig.world.set_body(ben, standing(from + (to - from) * f), rig.next_tick());
    rig.step();
  }
  rig.run(1.0);
  return std::any_of(rig.captures.begin(), rig.captures.end(),
                     [](const CaptureEvent& c) { return c.object == "ben" && c.noticed; });
}

TEST(Capture, InACrowdOnlyTheNearestPeopleAreSensed) {
  EXPECT_TRUE(far_entrance_noticed(16));
  EXPECT_FALSE(far_entrance_noticed(4)) << "four nearer people take the whole limit";
}

TEST(Capture, ObjectOnACollisionCourseIsTrackedAndReported) {
  world::World w;
  w.add(box("cup", {0.1f, 0.1f, 0.1f}, {1.0f, 1.0f, 3.0f}, {0.8f, 0.1f, 0.1f}));
  world::ObjectId ball = w.add(sphere("ball", 0.22f, {-3.0f, 0.11f, 4.0f}));
  Rig rig{std::move(w)};
  rig.build();
  rig.post(Behavior::Look, rig.object("cup"));
  rig.run(0.8);
  bool reported = false;
  for (int i = 0; i < 60; ++i) {
    // Rolling toward the agent's feet at 2.5 m/s.
    glm::vec3 q = rig.world.get(ball)->desc.position + glm::normalize(glm::vec3(3.0f, 0.0f, -4.0f)) * float(2.5 * kDt);
    rig.world.set_transform(ball, q, 0.0f, rig.next_tick());
    rig.step();
    for (const CollisionThreat& t : rig.net.collision_threats()) {
      EXPECT_EQ(t.object, "ball");
      EXPECT_LT(t.closest_m, rig.net.params().collision_radius_m);
      reported = true;
    }
  }
  EXPECT_TRUE(reported);
  // The trace hears of it once, as a noticed collision capture.
  int collisions = 0;
  for (const CaptureEvent& c : rig.captures) collisions += c.collision && c.noticed && c.object == "ball";
  EXPECT_EQ(collisions, 1);
  bool tracked = false;
  for (const GazeShift& s : rig.shifts)
    if (s.behavior == Behavior::Collision && s.target == "ball") tracked = true;
  EXPECT_TRUE(tracked);
}

// --- spontaneous looking -----------------------------------------------------

TEST(Idle, LooksLandOnConspicuousFeaturesNotBlankWallsAndDoNotRepeat) {
  world::World w;
  // A wall far larger than the view, so its edges never show.
  w.add(box("wall", {40.0f, 20.0f, 0.1f}, {0.0f, -5.0f, 5.0f}, {0.7f, 0.7f, 0.7f}));
  std::vector<world::ObjectId> features = {
      w.add(box("red", {0.3f, 0.3f, 0.1f}, {-1.5f, 1.0f, 4.9f}, {0.9f, 0.1f, 0.1f})),
      w.add(box("blue", {0.3f, 0.3f, 0.1f}, {1.2f, 1.8f, 4.9f}, {0.1f, 0.2f, 0.9f})),
      w.add(box("green", {0.3f, 0.3f, 0.1f}, {0.2f, 0.3f, 4.9f}, {0.1f, 0.8f, 0.2f})),
      w.add(box("yellow", {0.3f, 0.3f, 0.1f}, {-2.5f, 2.2f, 4.9f}, {0.9f, 0.9f, 0.1f}))};
  Rig rig{std::move(w)};
  rig.build();
  rig.run(20.0);
  ASSERT_GE(rig.shifts.size(), 10u);
  // Standing still in a still scene, one view serves throughout.
  EXPECT_EQ(rig.net.views_rendered(), 1u);
  // The larger shifts go from feature to feature, never back to the last;
  // between them, small saccades (≤ idle_small_saccade_deg) look about the
  // feature reached.
  const GazeShift* prev = nullptr;
  int small = 0, large = 0;
  for (const GazeShift& s : rig.shifts) {
    EXPECT_EQ(s.level, Level::Idle);
    EXPECT_EQ(s.behavior, Behavior::Spontaneous);
    if (s.amplitude_deg <= rig.net.params().idle_small_saccade_deg + 0.5f) {
      ++small;
      continue;
    }
    ++large;
    float nearest = 1e9f;
    for (world::ObjectId f : features) {
      world::Aabb b = rig.world.bounds(f);
      glm::vec3 c = glm::clamp(s.point, b.min, b.max);
      nearest = std::min(nearest, glm::length(c - s.point));
    }
    EXPECT_LT(nearest, 0.05f) << s.point.x << " " << s.point.y << " " << s.point.z;
    if (prev) {
      glm::vec3 a = glm::normalize(prev->point - rig.body.eye), b = glm::normalize(s.point - rig.body.eye);
      EXPECT_GT(std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f)) / kDeg, rig.net.params().ior_radius_deg);
    }
    prev = &s;
  }
  EXPECT_GE(large, 5);
  EXPECT_GE(small, 5);
}

TEST(Idle, ViewIsRenderedAgainAfterSomethingMovedInIt) {
  GazeParams p;
  p.distractibility = 0.0f;
  world::World w;
  w.add(box("wall", {40.0f, 20.0f, 0.1f}, {0.0f, -5.0f, 5.0f}, {0.7f, 0.7f, 0.7f}));
  w.add(box("poster", {0.4f, 0.4f, 0.05f}, {-1.0f, 1.2f, 4.9f}, {0.1f, 0.3f, 0.9f}));
  world::ObjectId ball = w.add(sphere("ball", 0.3f, {1.0f, 1.0f, 4.5f}));
  Rig rig{std::move(w), p};
  rig.build();
  rig.run(1.0);
  EXPECT_EQ(rig.net.views_rendered(), 1u);
  rig.world.set_transform(ball, {1.8f, 0.4f, 4.5f}, 0.0f, rig.next_tick());
  rig.step();
  rig.run(p.idle_refresh_s - 1.2);
  EXPECT_EQ(rig.net.views_rendered(), 1u);  // not before the view is idle_refresh_s old
  rig.run(0.5);
  EXPECT_EQ(rig.net.views_rendered(), 2u);
  // Later looks go to where the ball is now, never where it was.
  rig.shifts.clear();
  rig.run(12.0);
  bool at_new = false;
  for (const GazeShift& s : rig.shifts) {
    EXPECT_GT(glm::length(s.point - glm::vec3(1.0f, 1.15f, 4.65f)), 0.3f);
    if (glm::length(s.point - glm::vec3(1.8f, 0.55f, 4.5f)) < 0.3f) at_new = true;
  }
  EXPECT_TRUE(at_new);
}

TEST(Idle, SameSeedSameLooks) {
  auto looks = [](std::uint64_t seed) {
    world::World w(world::default_scene());
    Rig rig{std::move(w)};
    rig.rng.seed(seed);
    rig.build();
    rig.body = {{-1.5f, 1.57f, -2.5f}, 0.0f};
    rig.run(10.0);
    std::vector<float> out;
    for (const GazeShift& s : rig.shifts) out.insert(out.end(), {float(s.t), s.point.x, s.point.y, s.point.z});
    return out;
  };
  std::vector<float> a = looks(3), b = looks(3), c = looks(4);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// --- cognitive load ----------------------------------------------------------

double acquisition_time(int concurrent) {
  world::World w;
  w.add(box("target", {0.2f, 0.2f, 0.2f}, {1.5f, 1.4f, 3.0f}, {0.8f, 0.1f, 0.1f}));
  w.add(box("gauge", {0.2f, 0.2f, 0.2f}, {-1.5f, 1.4f, 3.0f}, {0.1f, 0.8f, 0.1f}));
  w.add(box("clock", {0.2f, 0.2f, 0.2f}, {0.0f, 2.0f, 3.0f}, {0.1f, 0.1f, 0.8f}));
  // Idle looking kept out: a spontaneous saccade in flight when the look is
  // posted would add its own duration to the unloaded case.
  GazeParams quiet;
  quiet.idle_onset_s = 10.0f;
  Rig rig{std::move(w), quiet};
  rig.build();
  if (concurrent >= 2) rig.post(Behavior::Monitor, rig.object("gauge"), 1);
  if (concurrent >= 3) rig.post(Behavior::Track, rig.object("clock"), 2);
  rig.run(2.0);
  double asked = rig.now;
  int id = rig.post(Behavior::Look, rig.object("target"), 5);
  while (!rig.net.fixating(id) && rig.now < asked + 3.0) rig.step();
  return rig.now - asked;
}

TEST(Load, SameTargetIsAcquiredLaterWithThreeConcurrentTasks) {
  double one = acquisition_time(1), three = acquisition_time(3);
  const GazeParams p;
  EXPECT_LT(one, p.latency_s + 0.1);
  // load = look 1 + track 1 + monitor 0.5 = 2.5 → 1.5 × load_latency_s later.
  EXPECT_NEAR(three - one, 1.5 * p.load_latency_s, 2 * kDt);
}

}  // namespace
}  // namespace vh::attention
