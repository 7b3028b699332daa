// Gaze measured from the traces of the stories in scripts/tests/, against the
// human figures of human-data.md: a fixation held through a body turn, the
// trace's gaze direction as eye plus head, the listener's and speaker's shares
// of gaze in a conversation, blinks, and idle fixations. The same figures are
// printed by scripts/gaze_figures (docs/attention.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/base/angles.h"
#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"

namespace vh::runtime {
namespace {

using nlohmann::json;

// Runs scripts/tests/NAME.story, writing its outputs to a folder of the
// build, and returns its trace.
// The trace of scripts/tests/NAME.story; a seed > 0 replaces the story's own
// (its "seed N" line) to sample the same situation again.
json run_trace(const std::string& name, int seed = 0) {
  std::string path = std::string(VH_SOURCE_DIR) + "/scripts/tests/" + name + ".story";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string source = text.str();
  if (seed > 0) source = std::regex_replace(source, std::regex("(^|\n)seed [0-9]+"), "$1seed " + std::to_string(seed));
  Story story = parse_story(source, path);
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / ("vh_gaze_figures_" + name + std::to_string(seed))).string();
  RunSummary r = run_story(story, o);
  EXPECT_EQ(r.failed(), 0) << name;
  std::ifstream t(o.out_dir + "/trace.json");
  return json::parse(t);
}

glm::vec3 vec(const json& v) { return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()}; }

float angle_deg(const glm::vec3& a, const glm::vec3& b) {
  float d = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::clamp(d, -1.0f, 1.0f)) * kRadToDeg;
}

glm::vec3 direction(float yaw_deg, float pitch_deg) {
  float y = yaw_deg * kDegToRad, p = pitch_deg * kDegToRad;
  return {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)};
}

std::vector<json> events(const json& trace, const std::string& type, const std::string& agent = "") {
  std::vector<json> out;
  for (const json& e : trace["events"])
    if (e["type"] == type && (agent.empty() || e["agent"] == agent)) out.push_back(e);
  return out;
}

// The largest angle between a frame's gaze_dir and the direction of heading +
// head + eye, over every agent of every frame, degrees.
float gaze_dir_lag(const json& trace) {
  float worst = 0.0f;
  for (const json& f : trace["frames"])
    for (const auto& [name, a] : f["agents"].items()) {
      glm::vec3 d = direction(a["heading_deg"].get<float>() + a["head_yaw_deg"].get<float>() + a["eye_yaw_deg"].get<float>(),
                              a["head_pitch_deg"].get<float>() + a["eye_pitch_deg"].get<float>());
      worst = std::max(worst, angle_deg(d, vec(a["gaze_dir"])));
    }
  return worst;
}

// Watching the red cup (centre 0.8 m up at (−0.3, 0.95)) while the body turns
// 60° left: people hold the fixation (VOR; a few °/s of slip), so the error
// stays under 2° on every tick of the turn and no catch-up saccade is needed.
TEST(GazeFigures, FixationHoldsThroughASixtyDegreeTurn) {
  json t = run_trace("fixation_turn");
  const glm::vec3 cup(-0.3f, 0.8f, 0.95f);
  const json& frames = t["frames"];
  float worst = 0.0f, turned = 0.0f;
  double first = -1.0, last = -1.0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const json& a = frames[i]["agents"]["ava"];
    float dh = a["heading_deg"].get<float>() - frames[i - 1]["agents"]["ava"]["heading_deg"].get<float>();
    if (std::abs(dh) < 1e-3f) continue;
    turned += dh;
    if (first < 0.0) first = frames[i]["t"].get<double>();
    last = frames[i]["t"].get<double>();
    worst = std::max(worst, angle_deg(vec(a["gaze_dir"]), cup - vec(a["eye"])));
  }
  EXPECT_NEAR(turned, 60.0f, 1.0f);
  EXPECT_LT(worst, 2.0f) << "fixation error during the turn";
  int during = 0;
  for (const json& g : events(t, "gaze_shift", "ava"))
    if (g["t"].get<double>() >= first && g["t"].get<double>() <= last) ++during;
  EXPECT_EQ(during, 0) << "catch-up saccades during the turn";
  EXPECT_LT(gaze_dir_lag(t), 0.5f);
}

// Shifts of about 125° between the shelf and the rug: the trace's gaze
// direction is eye plus head on every tick (it ran up to 45° ahead before).
TEST(GazeFigures, GazeDirIsEyePlusHeadInLargeShifts) {
  json t = run_trace("large_shift");
  float largest = 0.0f;
  for (const json& g : events(t, "gaze_shift", "ava")) largest = std::max(largest, g["amplitude_deg"].get<float>());
  EXPECT_GT(largest, 100.0f);
  EXPECT_LT(gaze_dir_lag(t), 0.5f);
}

// A long line said to someone: the listener looks at the speaker ≈ 70–75 %
// of the time, the speaker at the listener ≈ 40 % (Argyle and Cook 1976); the
// speaker looks away as it begins and is on the listener at the end (Kendon
// 1967); speech runs at 150–180 words a minute.
TEST(GazeFigures, ListenerAndSpeakerShareGazeAsInDyads) {
  json t = run_trace("conversation");
  std::vector<json> says = events(t, "say", "ava");
  ASSERT_EQ(says.size(), 1u);
  const json& s = says[0];
  ASSERT_EQ(s["to"], "ben");
  double t0 = s["t"].get<double>(), t1 = t0 + s["duration_s"].get<double>();
  std::istringstream words(s["text"].get<std::string>());
  int n = 0;
  for (std::string w; words >> w;) ++n;
  double wpm = n / (t1 - t0) * 60.0;
  EXPECT_GE(wpm, 150.0);
  EXPECT_LE(wpm, 180.0);

  int ticks = 0, listener = 0, speaker = 0, mutual = 0;
  for (const json& f : t["frames"]) {
    double ft = f["t"].get<double>();
    if (ft < t0 || ft >= t1) continue;
    ++ticks;
    bool l = f["agents"]["ben"]["gaze_target"] == "ava", sp = f["agents"]["ava"]["gaze_target"] == "ben";
    listener += l;
    speaker += sp;
    mutual += l && sp;
  }
  ASSERT_GT(ticks, 0);
  double lf = static_cast<double>(listener) / ticks, sf = static_cast<double>(speaker) / ticks;
  EXPECT_GE(lf, 0.62) << "listener at speaker";
  EXPECT_LE(lf, 0.85) << "listener at speaker";
  EXPECT_GE(sf, 0.30) << "speaker at listener";
  EXPECT_LE(sf, 0.50) << "speaker at listener";
  EXPECT_GT(mutual, 0);

  // The speaker's first shift of the line is a look away; at the end it is on the listener.
  std::vector<json> aversions = events(t, "gaze_aversion", "ava");
  ASSERT_FALSE(aversions.empty());
  EXPECT_LT(aversions.front()["t"].get<double>(), t0 + 0.6);
  EXPECT_EQ(aversions.front()["from"], "ben");
  for (const json& f : t["frames"]) {
    double ft = f["t"].get<double>();
    if (ft >= t1 - 0.4 && ft < t1) {
      EXPECT_EQ(f["agents"]["ava"]["gaze_target"], "ben") << ft;
    }
  }
  // Mutual gaze is reported in bouts, each with its length.
  std::vector<json> bouts = events(t, "mutual_gaze");
  ASSERT_FALSE(bouts.empty());
  int ends = 0;
  for (const json& b : bouts)
    if (b["status"] == "end") {
      ++ends;
      EXPECT_GT(b["duration_s"].get<double>(), 0.0);
    }
  EXPECT_GT(ends, 0);
  // ben, spoken to at length, turned to face ava.
  const json& last = t["frames"].back()["agents"];
  glm::vec3 to_ava = vec(last["ava"]["root"]) - vec(last["ben"]["root"]);
  float bearing = std::atan2(to_ava.x, to_ava.z) * kRadToDeg;
  EXPECT_LT(std::abs(wrap_angle((bearing - last["ben"]["heading_deg"].get<float>()) * kDegToRad)) * kRadToDeg, 20.0f);
  EXPECT_LT(gaze_dir_lag(t), 0.5f);
}

// A minute of idling: 10–20 blinks a minute, closing in 50–100 ms and
// opening slower, 100–400 ms in all, the eyelid shut in the frames; idle
// fixations of 0.2–0.6 s median with small saccades (≤ 10°) among the larger
// shifts, and no cycle through the same places.
TEST(GazeFigures, IdleBlinksAndFixationsAtHumanRates) {
  json t = run_trace("idle_blinks");
  std::vector<json> blinks = events(t, "blink", "ava");
  // The rate over three minutes (the story's and two more seeds): a minute's
  // count of a renewal process about 16/min spreads by ± 4.
  double count = static_cast<double>(blinks.size()), duration = t["duration"].get<double>();
  for (int seed : {5, 6}) {
    json again = run_trace("idle_blinks", seed);
    count += static_cast<double>(events(again, "blink", "ava").size());
    duration += again["duration"].get<double>();
  }
  double rate = count / duration * 60.0;
  EXPECT_GE(rate, 10.0);
  EXPECT_LE(rate, 20.0);
  for (const json& b : blinks) {
    EXPECT_GE(b["close_s"].get<double>(), 0.05 - 1e-6);
    EXPECT_LE(b["close_s"].get<double>(), 0.1 + 1e-6);
    EXPECT_GT(b["open_s"].get<double>(), b["close_s"].get<double>());
    EXPECT_GE(b["duration_s"].get<double>(), 0.1);
    EXPECT_LE(b["duration_s"].get<double>(), 0.4);
  }
  float lid = 0.0f;
  for (const json& f : t["frames"]) lid = std::max(lid, f["agents"]["ava"]["eyelid"].get<float>());
  EXPECT_GT(lid, 0.95f);

  std::vector<json> idle;
  for (const json& g : events(t, "gaze_shift", "ava"))
    if (g["behavior"] == "spontaneous") idle.push_back(g);
  ASSERT_GT(idle.size(), 40u);
  std::vector<double> fix;
  int small = 0;
  for (std::size_t i = 0; i < idle.size(); ++i) {
    if (idle[i]["amplitude_deg"].get<double>() <= 10.0) ++small;
    if (i + 1 < idle.size())
      fix.push_back(idle[i + 1]["t"].get<double>() - idle[i]["t"].get<double>() - idle[i]["duration_s"].get<double>());
  }
  std::sort(fix.begin(), fix.end());
  double median = fix[fix.size() / 2];
  EXPECT_GE(median, 0.2);
  EXPECT_LE(median, 0.6);
  EXPECT_GE(small, static_cast<int>(idle.size() / 4)) << "small saccades";
  EXPECT_LT(small, static_cast<int>(idle.size())) << "larger shifts";
  // No cycle: sequences of four landing points (to 10 cm) hardly ever repeat.
  std::vector<std::string> places;
  for (const json& g : idle) {
    glm::vec3 p = vec(g["point"]);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f,%.1f,%.1f", p.x, p.y, p.z);
    places.emplace_back(buf);
  }
  std::set<std::string> grams;
  std::size_t total = 0;
  for (std::size_t i = 0; i + 4 <= places.size(); ++i, ++total)
    grams.insert(places[i] + ";" + places[i + 1] + ";" + places[i + 2] + ";" + places[i + 3]);
  EXPECT_GE(static_cast<double>(grams.size()) / total, 0.9) << "repeated sequences of idle looks";
}

// Glances at `target` while `agent` walks: gaze shifts onto it from
// something else (catch-up saccades on it are the same glance).
int glances_while_walking(const json& trace, const std::string& agent, const std::string& target) {
  double from = -1.0, to = -1.0;
  for (const json& e : events(trace, "task", agent)) {
    if (e["task"] != "walk") continue;
    if (e["status"] == "started") from = e["t"].get<double>();
    if (e["status"] == "done") to = e["t"].get<double>();
  }
  EXPECT_GT(to, from);
  int n = 0;
  std::string last;
  for (const json& g : events(trace, "gaze_shift", agent)) {
    std::string what = g["target"].is_null() ? "" : g["target"].get<std::string>();
    double t = g["t"].get<double>();
    if (t >= from && t <= to && what == target && last != target) ++n;
    last = what;
  }
  return n;
}

// Limit monitoring while walking past the light: on yellow it is checked at
// least twice as often as on green (ava.md: uncertainty raises the rate).
TEST(GazeFigures, YellowLightIsGlancedAtTwiceAsOftenAsGreenWhileWalking) {
  int green = glances_while_walking(run_trace("crossing_walk_green"), "ava", "crossing_light");
  int yellow = glances_while_walking(run_trace("crossing_walk_yellow"), "ava", "crossing_light");
  EXPECT_GE(green, 1);
  EXPECT_GE(yellow, 2 * green) << "yellow " << yellow << ", green " << green;
}

// One scripted move of the ball: from `from` at `t0` to `to` over `over_s`.
struct BallMove {
  double t0 = 0.0, over_s = 0.0;
  glm::vec3 from{0.0f}, to{0.0f};
};

// The ball's moves as the story scripts them (world, move the ball to …),
// each starting where the one before left it.
std::vector<BallMove> ball_moves(const std::string& name) {
  std::string path = std::string(VH_SOURCE_DIR) + "/scripts/tests/" + name + ".story";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::vector<BallMove> out;
  glm::vec3 at(-1.5f, 0.0f, -1.0f);  // the ball in the default scene
  for (const Cue& c : parse_story(text.str(), path).cues) {
    if (!c.world || c.world->kind != WorldEvent::Kind::Move) continue;
    out.push_back({c.t, c.world->over_s, at, c.world->to});
    at = c.world->to;
  }
  return out;
}

// The ball's base centre at time t along its scripted moves.
glm::vec3 ball_at(const std::vector<BallMove>& moves, double t) {
  glm::vec3 p = moves.front().from;
  for (const BallMove& m : moves) {
    if (t < m.t0) break;
    double f = m.over_s > 0.0 ? std::min(1.0, (t - m.t0) / m.over_s) : 1.0;
    p = m.from + (m.to - m.from) * static_cast<float>(f);
  }
  return p;
}

// Pursuit over one move of the ball, from the trace's per-tick angles.
struct PursuitFigures {
  double target_dps = 0.0;  // mean target speed round the eye, after the first 0.5 s
  double latency_s = -1.0;  // move start to the gaze's smooth movement (> 10 % of the target's)
  double gain = 0.0;        // smooth gaze velocity / target velocity, after the first 0.5 s
  double head_share = 0.0;  // head velocity / gaze velocity, same ticks
  int catch_ups = 0;        // gaze shifts during the move
};

PursuitFigures pursuit_during(const json& t, const std::vector<BallMove>& moves, const BallMove& m) {
  std::vector<std::pair<double, double>> saccades;
  PursuitFigures r;
  const double t1 = m.t0 + m.over_s;
  for (const json& g : events(t, "gaze_shift", "ava")) {
    double s = g["t"].get<double>();
    saccades.emplace_back(s, s + g["duration_s"].get<double>());
    if (s > m.t0 && s <= t1) ++r.catch_ups;
  }
  const double dt = 1.0 / t["fps"].get<double>();
  auto in_saccade = [&](double ft) {
    for (const auto& [a, b] : saccades)
      if (ft >= a - dt && ft <= b + dt) return true;
    return false;
  };
  auto yaw_to = [](const glm::vec3& from, const glm::vec3& to) { return std::atan2(to.x - from.x, to.z - from.z); };
  const json& frames = t["frames"];
  double target_sum = 0.0, gaze_sum = 0.0, head_sum = 0.0;
  int n = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const double ft = frames[i]["t"].get<double>();
    if (ft <= m.t0 || ft > t1) continue;
    const json& a = frames[i]["agents"]["ava"];
    const json& b = frames[i - 1]["agents"]["ava"];
    const double pt = frames[i - 1]["t"].get<double>();
    auto head = [](const json& x) { return x["heading_deg"].get<double>() + x["head_yaw_deg"].get<double>(); };
    auto gaze = [&](const json& x) { return head(x) + x["eye_yaw_deg"].get<double>(); };
    const double step = ft - pt;
    const double target_v = wrap_angle(yaw_to(vec(a["eye"]), ball_at(moves, ft)) -
                                       yaw_to(vec(b["eye"]), ball_at(moves, pt))) *
                            kRadToDeg / step;
    const double sign = target_v < 0.0 ? -1.0 : 1.0;
    const double gaze_v = sign * (gaze(a) - gaze(b)) / step, head_v = sign * (head(a) - head(b)) / step;
    const bool smooth = !in_saccade(ft) && !in_saccade(pt);
    if (r.latency_s < 0.0 && smooth && gaze_v > 0.1 * std::abs(target_v)) r.latency_s = ft - m.t0;
    if (ft - m.t0 < 0.5 || !smooth) continue;
    target_sum += std::abs(target_v);
    gaze_sum += gaze_v;
    head_sum += head_v;
    ++n;
  }
  if (n > 0) {
    r.target_dps = target_sum / n;
    r.gain = gaze_sum / target_sum;
    r.head_share = head_sum / std::max(1e-9, gaze_sum);
  }
  std::printf("pursuit at %5.1f deg/s: latency %.3f s, gain %.2f, head share %.2f, %d catch-ups\n", r.target_dps,
              r.latency_s, r.gain, r.head_share, r.catch_ups);
  return r;
}

// Watching the ball rolled across at about 10, 25 and 55 °/s round the eye
// (pursuit_ball): onset 100–150 ms after the ball starts, gain ≈ 1 below
// 30 °/s with no catch-up saccade when slow, lower with catch-ups when fast,
// and the head's share of the gaze's motion rising with speed (Bahill and
// McDonald 1983; human-data.md).
TEST(GazeFigures, PursuitOfARolledBallAtThreeSpeeds) {
  json t = run_trace("pursuit_ball");
  std::vector<BallMove> moves;
  for (const BallMove& m : ball_moves("pursuit_ball"))
    if (m.over_s > 0.0) moves.push_back(m);
  ASSERT_EQ(moves.size(), 3u);
  std::vector<BallMove> all = ball_moves("pursuit_ball");
  PursuitFigures slow = pursuit_during(t, all, moves[0]), medium = pursuit_during(t, all, moves[1]),
                 fast = pursuit_during(t, all, moves[2]);
  EXPECT_NEAR(slow.target_dps, 10.0, 2.0);
  EXPECT_NEAR(medium.target_dps, 25.0, 5.0);
  EXPECT_GT(fast.target_dps, 45.0);
  for (const PursuitFigures* f : {&slow, &medium}) {
    EXPECT_GE(f->latency_s, 0.10 - 1e-6);
    EXPECT_LE(f->latency_s, 0.15 + 1e-6);
  }
  EXPECT_GT(slow.gain, 0.9);
  EXPECT_LT(slow.gain, 1.1);
  EXPECT_GT(medium.gain, 0.85);
  EXPECT_EQ(slow.catch_ups, 0);
  EXPECT_LT(fast.gain, medium.gain);
  EXPECT_GE(fast.catch_ups, 1);
  EXPECT_LT(slow.head_share, 0.05);
  EXPECT_GT(fast.head_share, medium.head_share);
  EXPECT_GT(fast.head_share, 0.1);
}

// Looking for keys hidden behind the cabinet (search_absent): two sweeps of
// fixations of 250–300 ms (Henderson 2003), the body turning with the head
// during them (the trunk joins large gaze turns: Land 2004), not only round
// between them, and the room covered: every 10° of world yaw within the
// field's half width (100°) of the head at some search fixation.
TEST(GazeFigures, SearchSweepTurnsTheBodyWithTheHead) {
  json t = run_trace("search_absent");
  std::vector<json> s;
  for (const json& g : events(t, "gaze_shift", "ava"))
    if (g["behavior"] == "search") s.push_back(g);
  ASSERT_GT(s.size(), 30u);
  const json& frames = t["frames"];
  auto frame_at = [&](double ft) -> const json& {
    std::size_t best = 0;
    for (std::size_t i = 0; i < frames.size(); ++i)
      if (std::abs(frames[i]["t"].get<double>() - ft) < std::abs(frames[best]["t"].get<double>() - ft)) best = i;
    return frames[best]["agents"]["ava"];
  };
  std::vector<double> fix;
  int turning = 0;
  double turned = 0.0;
  std::set<int> covered;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double landed = s[i]["t"].get<double>() + s[i]["duration_s"].get<double>();
    const json& a = frame_at(landed);
    const double head = a["heading_deg"].get<double>() + a["head_yaw_deg"].get<double>();
    for (int b = 0; b < 36; ++b)
      if (std::abs(wrap_angle(static_cast<float>((b * 10 + 5 - head) * kDegToRad))) * kRadToDeg <= 100.0) covered.insert(b);
    if (i + 1 == s.size()) continue;
    const double next = s[i + 1]["t"].get<double>();
    fix.push_back(next - landed);
    // The 180° turn between the sweeps is no fixation of the sweep.
    if (next - landed > 0.6) continue;
    const double dh = std::abs(wrap_angle(static_cast<float>(
                          (frame_at(next)["heading_deg"].get<double>() - a["heading_deg"].get<double>()) * kDegToRad))) *
                      kRadToDeg;
    turned += dh;
    if (dh > 1.0) ++turning;
  }
  std::sort(fix.begin(), fix.end());
  const double median = fix[fix.size() / 2];
  std::printf("search: %zu shifts, fixation median %.3f s, body turned %.0f deg during %d fixations, covered %zu/36\n",
              s.size(), median, turned, turning, covered.size());
  EXPECT_GE(median, 0.25);
  EXPECT_LE(median, 0.30);
  EXPECT_GE(turning, 8) << "fixations during which the body turned";
  EXPECT_GT(turned, 90.0) << "degrees the body turned during the sweeps' fixations";
  EXPECT_EQ(covered.size(), 36u);
}

// A third person joining two who talk draws a glance from each.
TEST(GazeFigures, ThirdPersonJoiningDrawsGlances) {
  json t = run_trace("third_joins");
  double joined = -1.0;
  for (const json& e : events(t, "task", "cleo"))
    if (e["task"] == "walk" && e["status"] == "started") joined = e["t"].get<double>();
  ASSERT_GT(joined, 0.0);
  for (const char* who : {"ava", "ben"}) {
    bool glanced = false;
    for (const json& g : events(t, "gaze_shift", who))
      glanced = glanced || (g["target"] == "cleo" && g["t"].get<double>() > joined);
    EXPECT_TRUE(glanced) << who;
  }
}

}  // namespace
}  // namespace vh::runtime
