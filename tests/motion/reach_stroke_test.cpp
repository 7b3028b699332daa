// The Reaching stroke (emote.h): reaches, grasps, places and hand-overs keep
// within the human envelope for every manner (Jeannerod 1984; Marteniuk et
// al. 1987; Flash and Hogan 1985) and show Effort's signatures at a size a
// viewer sees; the Expressive stroke keeps EMOTE's extremes for strikes.
// Measured from the produced wrist trajectory (ArmMotion::evaluate at 240 Hz),
// onset and stop at 5 % of the peak speed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/motion/emote.h"

namespace vh::motion {
namespace {

par::Effort effort(float space, float weight, float time, float flow) { return {space, weight, time, flow}; }

const Skeleton& skel() {
  static const Skeleton s = Skeleton::humanoid(1.75f);
  return s;
}

Keypoint key(glm::vec3 p) {
  Keypoint k;
  k.position = p;
  return k;
}

// A 0.75 m reach of the left arm: from the hand at the side to in front at
// chest height, shoulder frame (+X left, +Y up, +Z forward).
const glm::vec3 kFrom{0.05f, -0.50f, 0.12f};
const glm::vec3 kTo{0.0f, 0.2f, 0.40f};

ArmMotionDef reach(const par::Effort& e, Stroke stroke = Stroke::Reaching) {
  ArmMotionDef d;
  d.keypoints = {key(kFrom), key(kTo)};
  d.effort = e;
  d.stroke = stroke;
  return d;
}

struct Stroked {
  float duration = 0, peak = 0, peak_at = 0, end_accel = 0, anticipation = 0, overshoot = 0, curvature = 0;
  float max_accel = 0, brake = 0;
};

Stroked measure(const ArmMotion& m) {
  constexpr float fps = 240.0f;
  std::vector<glm::vec3> w;
  for (int i = 0; i <= static_cast<int>(std::ceil(m.duration() * fps)) + 2; ++i)
    w.push_back(m.evaluate(static_cast<float>(i) / fps).wrist);
  std::vector<float> v(w.size(), 0.0f);
  for (std::size_t i = 1; i < w.size(); ++i) v[i] = glm::length(w[i] - w[i - 1]) * fps;
  Stroked s;
  const std::size_t ip = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  s.peak = v[ip];
  std::size_t on = ip, off = ip;
  while (on > 1 && v[on - 1] > 0.05f * s.peak) --on;
  while (off + 1 < v.size() && v[off + 1] > 0.05f * s.peak) ++off;
  s.duration = static_cast<float>(off - on + 1) / fps;
  s.peak_at = (static_cast<float>(ip - on) + 0.5f) / static_cast<float>(off - on + 1);
  // Acceleration: its largest while speeding up, and its largest braking
  // (what stops the hand) after the peak; and what is left of it over the
  // last 10 ms of movement (the hand comes to rest with it, not against it).
  std::size_t last = v.size() - 1;
  while (last > ip && v[last] < 1e-3f) --last;
  for (std::size_t i = 2; i < v.size(); ++i) {
    const float a = (v[i] - v[i - 1]) * fps;
    if (i <= ip) s.max_accel = std::max(s.max_accel, a);
    if (i > ip) s.brake = std::max(s.brake, -a);
    if (i + 2 >= last && i <= last) s.end_accel = std::max(s.end_accel, std::abs(a));
  }
  const glm::vec3 u = glm::normalize(kTo - kFrom);
  for (const glm::vec3& p : w) {
    const glm::vec3 rel = p - kFrom;
    s.anticipation = std::max(s.anticipation, -glm::dot(rel, u));
    s.overshoot = std::max(s.overshoot, glm::dot(p - kTo, u));
    s.curvature = std::max(s.curvature, glm::length(rel - glm::dot(rel, u) * u) / glm::length(kTo - kFrom));
  }
  return s;
}

struct Manner {
  const char* name;
  par::Effort e;
};
const Manner kManners[] = {
    {"neutral", {}},
    {"Direct", effort(1, 0, 0, 0)},
    {"Indirect", effort(-1, 0, 0, 0)},
    {"Strong", effort(0, 1, 0, 0)},
    {"Light", effort(0, -1, 0, 0)},
    {"Sudden", effort(0, 0, 1, 0)},
    {"Sustained", effort(0, 0, -1, 0)},
    {"Bound", effort(0, 0, 0, 1)},
    {"Free", effort(0, 0, 0, -1)},
    {"Strong Sudden", effort(0, 1, 1, 0)},
    {"Strong Sudden Direct Bound", effort(1, 1, 1, 1)},
    {"Light Sustained Indirect Free", effort(-1, -1, -1, -1)},
};

TEST(ReachStroke, TheCurveIsAMinimumJerkFamily) {
  ReachCurve c;
  c.peak = 0.5f;
  // pk = 0.5 is minimum jerk: 10τ³ − 15τ⁴ + 6τ⁵.
  for (float t : {0.1f, 0.3f, 0.5f, 0.8f}) EXPECT_NEAR(c.base(t), t * t * t * (10 - 15 * t + 6 * t * t), 1e-5f);
  for (float pk : {0.35f, 0.42f, 0.5f}) {
    c.peak = pk;
    EXPECT_NEAR(c.base(0.0f), 0.0f, 1e-6f);
    EXPECT_NEAR(c.base(1.0f), 1.0f, 1e-6f);
    // The speed peaks at pk.
    float best = 0.0f, at = 0.0f;
    for (int i = 1; i < 1000; ++i) {
      const float t = static_cast<float>(i) / 1000.0f;
      const float sp = c.base(t + 5e-4f) - c.base(t - 5e-4f);
      if (sp > best) {
        best = sp;
        at = t;
      }
    }
    EXPECT_NEAR(at, pk, 0.01f);
  }
}

// Every manner of reach: 0.75 m peaking at most ~3 m/s at 0.35–0.5 of the
// stroke, and a smooth stop: braking no harder than twice the speeding up (a
// punch brakes ≈ 290 m/s² against ≈ 60), and the last 10 ms of movement with
// under 30 % of that acceleration left (minimum jerk: ≈ 20 %; a dead stop
// keeps all of it).
TEST(ReachStroke, EveryMannerStaysInTheHumanEnvelope) {
  for (const Manner& m : kManners) {
    const ArmMotion motion(skel(), reach(m.e));
    const Stroked s = measure(motion);
    std::printf("[stroke] %-30s %.2f s, peak %.2f m/s at %.2f, accel %.1f, brake %.1f, at rest %.2f m/s², "
                "anticipation %.1f mm, "
                "overshoot %.1f mm, curvature %.3f\n",
                m.name, static_cast<double>(s.duration), static_cast<double>(s.peak), static_cast<double>(s.peak_at),
                static_cast<double>(s.max_accel), static_cast<double>(s.brake), static_cast<double>(s.end_accel),
                1e3 * static_cast<double>(s.anticipation), 1e3 * static_cast<double>(s.overshoot),
                static_cast<double>(s.curvature));
    EXPECT_LE(s.peak, 3.0f) << m.name;
    EXPECT_GE(s.peak_at, 0.35f) << m.name;
    EXPECT_LE(s.peak_at, 0.51f) << m.name;
    EXPECT_LE(s.brake, 2.0f * s.max_accel) << m.name;
    EXPECT_LE(s.end_accel, 0.3f * s.max_accel) << m.name;
    EXPECT_LT(glm::length(motion.evaluate(motion.duration()).wrist - kTo), 0.01f) << m.name;
  }
}

// The Expressive stroke keeps EMOTE's punch for strikes: a Sudden Strong
// stroke peaks late and fast.
TEST(ReachStroke, StrikesKeepTheExpressiveExtremes) {
  const Stroked punch = measure(ArmMotion(skel(), reach(effort(0, 1, 1, 0), Stroke::Expressive)));
  const Stroked reached = measure(ArmMotion(skel(), reach(effort(0, 1, 1, 0))));
  EXPECT_GT(punch.peak_at, 0.8f);
  EXPECT_GT(punch.peak, 1.5f * reached.peak);
}

TEST(ReachStroke, StrongAnticipatesLightAndFreeOvershoot) {
  const float full = 0.03f;
  for (const Manner& m : kManners) {
    const Stroked s = measure(ArmMotion(skel(), reach(m.e)));
    const EffortElements e = effort_elements(m.e);
    if (e.str >= 1.0f) {
      EXPECT_GE(s.anticipation, 0.02f) << m.name;
      EXPECT_LE(s.anticipation, 0.04f) << m.name;
    } else {
      EXPECT_LT(s.anticipation, 1e-3f) << m.name;
    }
    if (std::max(e.lgt, e.fre) >= 1.0f) {
      EXPECT_GE(s.overshoot, 0.02f) << m.name;
      EXPECT_LE(s.overshoot, 0.04f) << m.name;
    } else {
      EXPECT_LT(s.overshoot, 1e-3f) << m.name;
    }
  }
  // Manner words at 0.8 still show it.
  EXPECT_GE(measure(ArmMotion(skel(), reach(effort(0, 0.8f, 0, 0)))).anticipation, 0.8f * full - 0.004f);
  EXPECT_GE(measure(ArmMotion(skel(), reach(effort(0, -0.8f, 0, 0)))).overshoot, 0.8f * full - 0.004f);
}

TEST(ReachStroke, IndirectBowsAtLeastTwiceAsMuchAsDirect) {
  const Stroked direct = measure(ArmMotion(skel(), reach(effort(1, 0, 0, 0))));
  const Stroked indirect = measure(ArmMotion(skel(), reach(effort(-1, 0, 0, 0))));
  const Stroked neutral = measure(ArmMotion(skel(), reach({})));
  EXPECT_GE(indirect.curvature, 2.0f * std::max(direct.curvature, 0.02f));
  EXPECT_GE(indirect.curvature, 2.0f * neutral.curvature);
}

// Effort's Time scales the stroke: Sudden shorter, Sustained longer.
TEST(ReachStroke, TimeScalesTheDuration) {
  const float neutral = ArmMotion(skel(), reach({})).duration();
  EXPECT_LT(ArmMotion(skel(), reach(effort(0, 0, 1, 0))).duration(), 0.7f * neutral);
  EXPECT_GT(ArmMotion(skel(), reach(effort(0, 0, -1, 0))).duration(), 1.5f * neutral);
}

}  // namespace
}  // namespace vh::motion
