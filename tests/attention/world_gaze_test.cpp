// The gaze held in the world, the gaze as eye plus head, blinks and gaze in
// conversation, measured from GazeNet's produced angles and shifts against
// human-data.md.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/attention/gaze_net.h"
#include "vh/base/angles.h"

namespace vh::attention {
namespace {

constexpr double kDt = 1.0 / 120.0;

glm::vec3 dir(float heading, float yaw, float pitch) {
  float y = heading + yaw;
  return {std::cos(pitch) * std::sin(y), std::sin(pitch), std::cos(pitch) * std::cos(y)};
}

float angle_deg(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)) * kRadToDeg;
}

AttentionRequest at_point(const glm::vec3& p, Behavior b = Behavior::Look) {
  AttentionRequest r;
  r.behavior = b;
  r.target.point = p;
  r.target.name = "spot";
  return r;
}

// The world direction of eye plus head for the body's heading.
glm::vec3 eye_plus_head(const GazeState& s, float heading) {
  return dir(heading, s.head_yaw + s.eye_yaw, s.head_pitch + s.eye_pitch);
}

TEST(WorldGaze, FixationHeldWhileTheBodyTurns) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  glm::vec3 spot = body.eye + glm::vec3(0.5f, -0.4f, 2.0f);
  net.post(at_point(spot), 0.0);
  double t = 0.0;
  for (int i = 0; i < 120; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  net.take_shifts();
  // Turn 60° to the left at 120 °/s, then 60° back to the right at 240 °/s.
  float worst = 0.0f;
  for (int i = 0; i < 60; ++i) {
    body.heading += 60.0f * kDegToRad / 60.0f;
    net.update(t += kDt, static_cast<float>(kDt), body, w);
    worst = std::max(worst, angle_deg(net.state().direction, spot - body.eye));
  }
  for (int i = 0; i < 30; ++i) {
    body.heading -= 60.0f * kDegToRad / 30.0f;
    net.update(t += kDt, static_cast<float>(kDt), body, w);
    worst = std::max(worst, angle_deg(net.state().direction, spot - body.eye));
  }
  EXPECT_LT(worst, 0.5f);
  EXPECT_TRUE(net.take_shifts().empty()) << "no catch-up saccade";
}

TEST(WorldGaze, TurnBetweenUpdatesIsTakenUpBeforeThePose) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  glm::vec3 spot = body.eye + glm::vec3(0.0f, 0.0f, 3.0f);
  net.post(at_point(spot), 0.0);
  double t = 0.0;
  for (int i = 0; i < 120; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  // The walk turns the body after attention ran: follow_body keeps the gaze.
  net.follow_body(0.3f);
  EXPECT_LT(angle_deg(net.state().direction, spot - body.eye), 0.1f);
  EXPECT_NEAR(net.state().head_yaw + net.state().eye_yaw, -0.3f, 1e-4f);
}

TEST(WorldGaze, BeyondEyeAndHeadTheBodyCarriesTheGaze) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  net.post(at_point(body.eye + glm::vec3(0.0f, 0.0f, 3.0f)), 0.0);
  double t = 0.0;
  for (int i = 0; i < 120; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  net.follow_body(170.0f * kDegToRad);
  const GazeState& s = net.state();
  EXPECT_LE(std::abs(s.head_yaw) * kRadToDeg, 75.0f + 1e-3f);
  EXPECT_LE(std::abs(s.eye_yaw) * kRadToDeg, 45.0f + 1e-3f);
}

// A 93° shift from 40° to one side to 53° to the other: the gaze never runs
// ahead of eye plus head, and the reported duration is when it lands.
TEST(WorldGaze, LargeShiftIsEyePlusHeadAndLandsWhenReported) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  int first = net.post(at_point(body.eye + dir(0.0f, -40.0f * kDegToRad, 0.0f) * 5.0f), 0.0);
  double t = 0.0;
  for (int i = 0; i < 240; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  net.withdraw(first);
  glm::vec3 goal = body.eye + dir(0.0f, 53.0f * kDegToRad, 0.0f) * 5.0f;
  net.post(at_point(goal), t);
  net.take_shifts();
  std::vector<GazeShift> shifts;
  double landed = -1.0;
  float lag = 0.0f;
  for (int i = 0; i < 240; ++i) {
    net.update(t += kDt, static_cast<float>(kDt), body, w);
    for (GazeShift& g : net.take_shifts()) shifts.push_back(g);
    lag = std::max(lag, angle_deg(net.state().direction, eye_plus_head(net.state(), body.heading)));
    if (landed < 0.0 && !shifts.empty() && angle_deg(net.state().direction, goal - body.eye) < 0.5f) landed = t;
  }
  ASSERT_EQ(shifts.size(), 1u);
  EXPECT_NEAR(shifts[0].amplitude_deg, 93.0f, 1.0f);
  EXPECT_LT(lag, 0.01f);
  ASSERT_GT(landed, 0.0);
  EXPECT_NEAR(landed - shifts[0].t, shifts[0].duration_s, 2.5 * kDt);
  // Longer than the eye's main sequence (21 + 2.2 ms/°): the head brings the gaze in.
  EXPECT_GT(shifts[0].duration_s, 0.021f + 0.0022f * 93.0f);
}

// Blink rate over a long run: `target` moves (tracking, a demanding visual
// task) or not (a look).
double blinks_per_minute(Behavior b, double seconds, std::vector<Blink>* out = nullptr) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  net.post(at_point(body.eye + glm::vec3(0.0f, 0.0f, 3.0f), b), 0.0);
  std::size_t n = 0;
  double t = 0.0;
  for (int i = 0; i * kDt < seconds; ++i) {
    net.update(t += kDt, static_cast<float>(kDt), body, w);
    for (const Blink& bl : net.take_blinks()) {
      ++n;
      if (out) out->push_back(bl);
    }
  }
  return n / seconds * 60.0;
}

TEST(Blinks, HumanRateAndTimingSuppressedByADemandingTask) {
  std::vector<Blink> blinks;
  double rest = blinks_per_minute(Behavior::Look, 300.0, &blinks);
  EXPECT_GE(rest, 11.0);
  EXPECT_LE(rest, 17.0);
  double busy = blinks_per_minute(Behavior::Track, 300.0);
  EXPECT_GE(busy, 4.0);
  EXPECT_LE(busy, 10.0);
  for (const Blink& b : blinks) {
    EXPECT_GE(b.close_s, 0.05f - 1e-6f);
    EXPECT_LE(b.close_s, 0.1f);
    EXPECT_GT(b.open_s, 1.5f * b.close_s);
    float whole = b.close_s + b.closed_s + b.open_s;
    EXPECT_GE(whole, 0.1f);
    EXPECT_LE(whole, 0.4f);
  }
}

TEST(Blinks, LargeGazeShiftsBringBlinks) {
  // Alternating 80° shifts every 2 s: most come with a blink, small ones do not.
  auto evoked_share = [](float amplitude_deg) {
    world::World w;
    GazeNet net;
    BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
    double t = 0.0;
    int shifts = 0, evoked = 0, id = 0;
    for (int k = 0; k < 60; ++k) {
      if (id) net.withdraw(id);
      float yaw = (k % 2 ? 0.5f : -0.5f) * amplitude_deg * kDegToRad;
      id = net.post(at_point(body.eye + dir(0.0f, yaw, 0.0f) * 5.0f), t);
      for (int i = 0; i < 240; ++i) {
        net.update(t += kDt, static_cast<float>(kDt), body, w);
        shifts += static_cast<int>(net.take_shifts().size());
        for (const Blink& b : net.take_blinks()) evoked += b.gaze_evoked;
      }
    }
    return static_cast<double>(evoked) / shifts;
  };
  EXPECT_GT(evoked_share(80.0f), 0.5);
  EXPECT_EQ(evoked_share(15.0f), 0.0);
}

TEST(Blinks, EyelidClosesAndOpens) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  double t = 0.0, shut_at = -1.0, open_at = -1.0;
  std::vector<Blink> blinks;
  for (int i = 0; i < 2400 && open_at < 0.0; ++i) {
    net.update(t += kDt, static_cast<float>(kDt), body, w);
    for (const Blink& b : net.take_blinks()) blinks.push_back(b);
    if (!blinks.empty() && shut_at < 0.0 && net.state().eyelid >= 0.999f) shut_at = t;
    if (shut_at > 0.0 && net.state().eyelid <= 0.0f) open_at = t;
  }
  ASSERT_FALSE(blinks.empty());
  EXPECT_NEAR(shut_at - blinks[0].t, blinks[0].close_s, 1.5 * kDt);
  EXPECT_NEAR(open_at - blinks[0].t, blinks[0].close_s + blinks[0].closed_s + blinks[0].open_s, 1.5 * kDt);
}

// A speaker's and a listener's gaze over a 20 s utterance, alone: the share
// of time on the other, and the speaker's look away at the start and back
// at the end.
struct Talk {
  double at_other = 0.0;
  bool first_away = false;
  bool on_other_at_end = false;
  int aversions = 0;
};

Talk talk(Behavior b, std::uint64_t seed) {
  world::World w;
  GazeParams params;
  params.seed = seed;
  GazeNet net(params);
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  AttentionRequest r = at_point(body.eye + glm::vec3(0.3f, 0.0f, 1.5f), b);
  r.target.name = "other";
  r.speech = {0.0, 20.0, {4.0, 9.0, 13.5}};
  net.post(r, 0.0);
  Talk out;
  int ticks = 0, on = 0;
  bool first = true;
  double t = 0.0;
  while (t < 20.0) {
    net.update(t += kDt, static_cast<float>(kDt), body, w);
    for (const GazeShift& g : net.take_shifts()) {
      if (first) out.first_away = g.behavior == Behavior::Avert;
      first = false;
      out.aversions += g.behavior == Behavior::Avert;
    }
    ++ticks;
    on += net.state().target == "other";
    if (t > 19.6) out.on_other_at_end = net.state().target == "other";
  }
  out.at_other = static_cast<double>(on) / ticks;
  return out;
}

TEST(Conversation, ListenerAndSpeakerShares) {
  double speaker = 0.0, listener = 0.0;
  constexpr int kRuns = 8;
  for (std::uint64_t seed = 1; seed <= kRuns; ++seed) {
    Talk s = talk(Behavior::Speak, seed), l = talk(Behavior::Listen, seed);
    EXPECT_TRUE(s.first_away) << seed;
    EXPECT_TRUE(s.on_other_at_end) << seed;
    EXPECT_GT(s.aversions, 1) << seed;
    EXPECT_FALSE(l.first_away) << seed;
    speaker += s.at_other / kRuns;
    listener += l.at_other / kRuns;
  }
  EXPECT_NEAR(speaker, 0.40, 0.07);
  EXPECT_NEAR(listener, 0.72, 0.07);
}

}  // namespace
}  // namespace vh::attention
