// BML behaviours of the body beyond the arms and gaze: the jaw that speech
// (and an open-mouth face behaviour) drives, measured from the trace's
// frames against the voice's own WAV samples; posture; face behaviours;
// behaviours tied to a walk's measured end; BMLA's appendAfter.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "bml_harness.h"

namespace vh::runtime {
namespace {

using namespace bml_test;
using nlohmann::json;

// The run's trace.json, as written for `vhuman run --out`.
json trace_of(const Simulation& sim, const std::string& name) {
  const std::string path = testing::TempDir() + "/" + name + ".json";
  sim.write_trace(path);
  std::ifstream in(path);
  json t = json::parse(in);
  std::filesystem::remove(path);
  return t;
}

// Each frame's time and `agent`'s jaw opening.
std::vector<std::pair<double, double>> jaw_track(const json& trace, const std::string& agent) {
  std::vector<std::pair<double, double>> out;
  for (const json& f : trace["frames"]) out.emplace_back(f["t"].get<double>(), f["agents"][agent]["jaw"].get<double>());
  return out;
}

// Whether the voice sounds in the tick around t: the RMS of the WAV's samples
// in [t - tick/2, t + tick/2) above -60 dBFS (eSpeak NG's pauses are digital
// silence; a line's fading last sound is voice too).
bool voiced(const std::vector<std::int16_t>& wav, int rate, double t) {
  const auto from = static_cast<std::ptrdiff_t>(std::llround((t - 0.5 * kTick) * rate));
  const auto to = static_cast<std::ptrdiff_t>(std::llround((t + 0.5 * kTick) * rate));
  double sum = 0.0;
  std::ptrdiff_t n = 0;
  for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(from, 0); i < to && i < static_cast<std::ptrdiff_t>(wav.size()); ++i, ++n)
    sum += static_cast<double>(wav[static_cast<std::size_t>(i)]) * wav[static_cast<std::size_t>(i)];
  return n > 0 && std::sqrt(sum / static_cast<double>(to - from)) > 30.0;
}

constexpr double kOpen = 0.04;    // a jaw opening above this is open
constexpr double kClosed = 0.02;  // below this, closed

TEST(BmlJaw, OpensWhileTheVoiceSoundsAndClosesInThePauses) {
  Realized r;
  r.post("jaw_speech.xml");
  r.run();
  for (int i = 0; i < 20; ++i) r.sim->step();  // a silence after the line
  const auto& wav = r.sim->bml().audio().at("ava");
  const int rate = r.sim->bml().audio_rate();
  ASSERT_GT(rate, 0);
  const auto jaw = jaw_track(trace_of(*r.sim, "jaw"), "ava");
  std::vector<bool> voice;
  for (const auto& [t, j] : jaw) voice.push_back(voiced(wav, rate, t));
  const std::size_t n = jaw.size();
  // Voiced in the tick and its neighbours: the jaw is open; silent for 100
  // ms or more (before and after the line, the pause between sentences):
  // closed, but for the tick at either edge.
  int voiced_ticks = 0, open_when_voiced = 0, silent_ticks = 0, pauses = 0;
  double widest = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    widest = std::max(widest, jaw[k].second);
    if (voice[k - 1] && voice[k] && voice[k + 1]) {
      ++voiced_ticks;
      if (jaw[k].second > kOpen) ++open_when_voiced;
      else ADD_FAILURE() << "jaw " << jaw[k].second << " at " << jaw[k].first << " s, in voiced speech";
    }
  }
  for (std::size_t k = 0; k < n;) {
    std::size_t e = k;
    while (e < n && !voice[e]) ++e;
    if (e - k >= 6) {
      ++pauses;
      for (std::size_t i = k + 1; i + 1 < e; ++i, ++silent_ticks)
        EXPECT_LT(jaw[i].second, kClosed) << "jaw open at " << jaw[i].first << " s, in a silence";
    }
    k = std::max(e, k + 1);
  }
  EXPECT_GT(voiced_ticks, 60);  // more than a second of voice
  EXPECT_EQ(open_when_voiced, voiced_ticks);
  EXPECT_GE(pauses, 2);  // between the sentences, and after the line
  EXPECT_GT(silent_ticks, 15);
  // The vowels of "Ava" and "my" open it wide; speech never past [0, 1].
  EXPECT_GT(widest, 0.7);
  EXPECT_LE(widest, 1.0);
  // The first opening and the last closing are within a tick of the voice's.
  auto first_of = [&](auto pred) {
    for (std::size_t k = 0; k < n; ++k)
      if (pred(k)) return jaw[k].first;
    return std::nan("");
  };
  auto last_of = [&](auto pred) {
    for (std::size_t k = n; k-- > 0;)
      if (pred(k)) return jaw[k].first;
    return std::nan("");
  };
  EXPECT_WITHIN_TICK(first_of([&](std::size_t k) { return jaw[k].second > kOpen; }), first_of([&](std::size_t k) { return voice[k]; }));
  EXPECT_WITHIN_TICK(last_of([&](std::size_t k) { return jaw[k].second > kOpen; }), last_of([&](std::size_t k) { return voice[k]; }));
}

TEST(BmlJaw, PlainSayLinesAreVoicedToo) {
  Realized r;
  r.sim->instruct("say hello, my name is Ava", "ava");
  r.run(6.0);
  ASSERT_TRUE(r.sim->bml().audio().count("ava"));
  const auto& wav = r.sim->bml().audio().at("ava");
  const int rate = r.sim->bml().audio_rate();
  const auto jaw = jaw_track(trace_of(*r.sim, "say"), "ava");
  int voiced_open = 0, voiced_ticks = 0;
  for (const auto& [t, j] : jaw)
    if (voiced(wav, rate, t - kTick) && voiced(wav, rate, t) && voiced(wav, rate, t + kTick)) {
      ++voiced_ticks;
      if (j > kOpen) ++voiced_open;
    }
  EXPECT_GT(voiced_ticks, 30);
  EXPECT_EQ(voiced_open, voiced_ticks);
  EXPECT_LT(jaw.back().second, kClosed);
}

TEST(BmlJaw, AnInterruptedLineFallsSilentAndTheJawCloses) {
  Realized r;
  r.sim->bml().post(parse_bml(R"(<bml id="b1" characterId="ava"><speech id="s1"><text>)"
                              R"(Hello there, I am Ava, and this is my room, with a lamp and a shelf.</text></speech></bml>)",
                              "b1"));
  while (r.sim->time() < 0.8 - 1e-9) r.sim->step();
  r.sim->bml().post(parse_bml(R"(<bml id="b2" characterId="ava" composition="REPLACE"><wait id="w1" duration="0.5"/></bml>)", "b2"));
  r.run();
  const double cut = r.t("b2:start");
  const auto& wav = r.sim->bml().audio().at("ava");
  const int rate = r.sim->bml().audio_rate();
  const auto jaw = jaw_track(trace_of(*r.sim, "cut"), "ava");
  double open_before = 0.0;
  for (const auto& [t, j] : jaw) {
    if (t < cut) open_before = std::max(open_before, j);
    // Silent from a tick after the cut; the jaw closed within its 80 ms.
    if (t > cut + kTick) {
      EXPECT_FALSE(voiced(wav, rate, t)) << "voice at " << t << " s, after the cut";
    }
    if (t > cut + JawTrack::kJawCloseS + kTick) {
      EXPECT_LT(j, kClosed) << "jaw open at " << t << " s, after the cut";
    }
  }
  EXPECT_GT(open_before, 0.5);
  EXPECT_EQ(r.warnings.count("interrupted"), 1u);
}

TEST(BmlFace, OpenMouthOpensTheJawOthersAreWarnedNotRendered) {
  Realized r;
  r.post("face.xml");
  r.run();
  const double t0 = r.t("bml1:start");
  EXPECT_WITHIN_TICK(r.t("bml1:f1:start") - t0, 0.5);
  EXPECT_WITHIN_TICK(r.t("bml1:f1:attackPeak") - t0, 0.8);
  EXPECT_WITHIN_TICK(r.t("bml1:f1:end") - t0, 2.0);
  EXPECT_WITHIN_TICK(r.t("bml1:f2:start"), r.t("bml1:f1:attackPeak"));
  EXPECT_WITHIN_TICK(r.t("bml1:f3:start"), r.t("bml1:f1:end"));
  EXPECT_WITHIN_TICK(r.t("bml1:f3:end") - r.t("bml1:f3:start"), 1.0);
  // The brows and AU 1 have no face shape: warned; OPEN_MOUTH is the jaw.
  EXPECT_EQ(r.warnings.count("not_rendered"), 2u);
  const auto jaw = jaw_track(trace_of(*r.sim, "face"), "ava");
  auto at = [&](double t) {
    for (const auto& [ft, j] : jaw)
      if (ft >= t - 1e-9) return j;
    return std::nan("");
  };
  EXPECT_LT(at(t0 + 0.4), kClosed);
  EXPECT_NEAR(at(t0 + 1.2), 0.8, 0.01);  // held at its amount after the attack
  EXPECT_LT(at(t0 + 2.1), kClosed);
}

// The eye height (m) of `agent` in each frame of the trace.
std::vector<std::pair<double, double>> eye_heights(const json& trace, const std::string& agent) {
  std::vector<std::pair<double, double>> out;
  for (const json& f : trace["frames"]) out.emplace_back(f["t"].get<double>(), f["agents"][agent]["eye"][1].get<double>());
  return out;
}

// When the body came to rest before `until`: the last frame whose eye height
// is more than 2 mm from its height at `until`.
double settled(const std::vector<std::pair<double, double>>& eye, double until) {
  double at_until = 0.0;
  for (const auto& [t, y] : eye)
    if (t <= until + 1e-9) at_until = y;
  double last = 0.0;
  for (const auto& [t, y] : eye)
    if (t <= until + 1e-9 && std::abs(y - at_until) > 0.002) last = t;
  return last;
}

TEST(BmlPosture, SitsOnTheChairAndStandsUpWithTheMeasuredTimes) {
  Realized r;
  r.post("posture.xml");
  r.run();
  // SITTING is the planner's sit_down on the nearest chair (a walk to it,
  // then the sit), STANDING its stand_up; LYING is no stance vhuman takes.
  EXPECT_EQ(r.warnings.count("cannot_perform"), 1u);
  const auto lying = std::count_if(r.warnings.begin(), r.warnings.end(), [](const auto& w) {
    return w.second.find("stance 'LYING'") != std::string::npos;
  });
  EXPECT_EQ(lying, 1);
  const auto eye = eye_heights(trace_of(*r.sim, "posture"), "ava");
  ASSERT_FALSE(eye.empty());
  const double standing = eye.front().second;
  auto at = [&](double t) {
    for (const auto& [ft, y] : eye)
      if (ft >= t - 1e-9) return y;
    return std::nan("");
  };
  // Seated at the sit's end: the eyes a quarter metre and more lower (a
  // seated adult's are about 0.3–0.4 m below a standing one's), and ready,
  // relax and end are when the sit ended: the body at rest, within half a
  // second of its last movement (the sit settles its weight for ~0.35 s).
  const double sat = r.t("bml1:p1:end");
  EXPECT_LT(at(sat), standing - 0.25);
  EXPECT_WITHIN_TICK(r.t("bml1:p1:ready"), sat);
  EXPECT_WITHIN_TICK(r.t("bml1:p1:relax"), sat);
  EXPECT_GE(sat, settled(eye, sat));
  EXPECT_LT(sat - settled(eye, sat), 0.5);
  // Standing up right after: the eyes back at standing height, the rise
  // taking 1–2.5 s (adults take about 1.5–2 s), ending with the motion.
  const double stood = r.t("bml1:p2:end");
  EXPECT_WITHIN_TICK(r.t("bml1:p2:start"), sat);
  EXPECT_WITHIN_TICK(r.t("bml1:p2:ready"), stood);
  EXPECT_NEAR(at(stood), standing, 0.03);
  EXPECT_GT(stood - sat, 1.0);
  EXPECT_LT(stood - sat, 2.5);
  EXPECT_GE(stood, settled(eye, stood));
  EXPECT_LT(stood - settled(eye, stood), 0.25);
  EXPECT_WITHIN_TICK(r.t("bml1:end"), stood);
}

TEST(BmlJaw, AnAnswerIsVoicedLikeASayLine) {
  Realized r;
  for (int i = 0; i < 30; ++i) r.sim->step();
  const double asked = r.sim->time();
  r.sim->instruct("ava, where is the ball?");
  for (int i = 0; i < 120; ++i) r.sim->step();
  // The answer's voice starts when it is given and the jaw opens with it.
  const auto& wav = r.sim->bml().audio().at("ava");
  const int rate = r.sim->bml().audio_rate();
  ASSERT_GT(rate, 0);
  double first = -1.0;
  for (double t = 0.0; t < r.sim->time() && first < 0.0; t += kTick)
    if (voiced(wav, rate, t)) first = t;
  EXPECT_GE(first, asked - kTick);
  EXPECT_LT(first, asked + 0.3);
  const auto jaw = jaw_track(trace_of(*r.sim, "answer"), "ava");
  const double widest = std::max_element(jaw.begin(), jaw.end(), [](const auto& a, const auto& b) {
                          return a.second < b.second;
                        })->second;
  EXPECT_GT(widest, 0.3);
  for (const auto& [t, j] : jaw)
    if (t < asked - 1e-9) {
      EXPECT_LT(j, kClosed);
    }
}

TEST(BmlLocomotion, WhatIsTiedToTheEndWaitsForTheMeasuredArrival) {
  Realized r;
  r.post("walk_end.xml");
  double arrived = -1.0;
  while (r.sim->time() < 20.0 && !(r.sim->idle() && r.sim->time() > 1.0)) {
    r.sim->step();
    if (arrived < 0.0 && r.sim->time() > 0.5 && !r.sim->agent("ben")->body.locomotion.active()) arrived = r.sim->time();
  }
  r.collect();
  // The walk's end is when the body stopped; the nod starts half a second
  // later and the gaze held through the walk ends with it.
  EXPECT_WITHIN_TICK(r.t("bml1:l1:end"), arrived);
  EXPECT_WITHIN_TICK(r.t("bml1:l1:relax"), r.t("bml1:l1:end"));
  EXPECT_WITHIN_TICK(r.t("bml1:h1:start"), r.t("bml1:l1:end") + 0.5);
  EXPECT_WITHIN_TICK(r.t("bml1:g1:end"), r.t("bml1:l1:end"));
  EXPECT_EQ(r.warnings.count("timing"), 0u);
}

TEST(BmlComposition, AppendAfterWaitsForTheNamedBlock) {
  Realized r;
  r.sim->bml().post(parse_bml(R"(<bml id="b1" characterId="ben"><wait id="w1" duration="1.5"/></bml>)", "b1"));
  r.sim->bml().post(parse_bml(R"(<bml id="b0" characterId="ava"><wait id="w1" duration="0.5"/></bml>)", "b0"));
  r.post("append_after.xml");
  r.run();
  EXPECT_WITHIN_TICK(r.t("b2:start"), r.t("b1:end"));
  EXPECT_WITHIN_TICK(r.t("b1:end") - r.t("b1:start"), 1.5);
  EXPECT_LT(r.t("b0:end"), r.t("b2:start"));  // not named: not waited for
}

}  // namespace
}  // namespace vh::runtime
