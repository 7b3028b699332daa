// Motion costs per frame: one EMOTE arm evaluation (timing curve, TCB path,
// IK, flourishes) for each interpolation space, and one agent's frame (two
// arms composed onto a base pose, FK, body capsules). Targets: < 2 µs per arm,
// < 10 µs per agent.
#include <benchmark/benchmark.h>

#include "vh/motion/emote.h"
#include "vh/motion/gesture.h"
#include "vh/motion/ik.h"
#include "vh/motion/pose_layers.h"
#include "vh/motion/skeleton.h"

namespace {

using namespace vh::motion;

const Skeleton& skel() {
  static const Skeleton s = Skeleton::humanoid(1.75f);
  return s;
}

ArmMotionDef demo(const vh::par::Effort& e) {
  const Gesture& g = *GestureLibrary::builtin().find("emote_demo");
  return gesture_motion(g, skel(), Side::Left, e);
}

void run_arm(benchmark::State& state, const vh::par::Effort& e) {
  const ArmMotion m(skel(), demo(e));
  const float dt = 1.0f / 60.0f;
  float t = 0.0f;
  for (auto _ : state) {
    ArmSample s = m.evaluate(t);
    benchmark::DoNotOptimize(s);
    t += dt;
    if (t > m.duration()) t = 0.0f;
  }
  state.SetLabel(interpolation_space_name(m.space()));
}

void BM_ArmEvaluateNeutral(benchmark::State& state) { run_arm(state, {}); }
void BM_ArmEvaluateIndirect(benchmark::State& state) { run_arm(state, {-1, 0, 0, 0}); }
void BM_ArmEvaluateFree(benchmark::State& state) { run_arm(state, {0, 0, 0, -1}); }
void BM_ArmEvaluateStrongSudden(benchmark::State& state) { run_arm(state, {1, 1, 1, 1}); }
BENCHMARK(BM_ArmEvaluateNeutral);
BENCHMARK(BM_ArmEvaluateIndirect);
BENCHMARK(BM_ArmEvaluateFree);
BENCHMARK(BM_ArmEvaluateStrongSudden);

void BM_ArmIk(benchmark::State& state) {
  LimbRotations r;
  float x = 0.0f;
  for (auto _ : state) {
    IkResult res = solve_arm_local(skel(), Side::Left, glm::vec3(0.1f + 0.05f * x, -0.1f, 0.35f), 0.4f, 0.0f, r);
    benchmark::DoNotOptimize(res);
    x = x > 1.0f ? 0.0f : x + 0.01f;
  }
}
BENCHMARK(BM_ArmIk);

void BM_ForwardKinematics(benchmark::State& state) {
  const Pose p = rest_pose(skel());
  WorldPose w;
  for (auto _ : state) {
    forward_kinematics(skel(), p, w);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_ForwardKinematics);

// One agent's frame: base pose (locomotion stand-in), both arms evaluated and
// layered, limits clamped, FK, capsules for the world's body.
void BM_AgentFrame(benchmark::State& state) {
  const ArmMotion left(skel(), demo({}));
  const Gesture& wave = *GestureLibrary::builtin().find("wave");
  const ArmMotion right(skel(), gesture_motion(wave, skel(), Side::Right, {0, -0.5f, 0, -0.5f}));
  PoseComposer composer(skel());
  const Pose base = rest_pose(skel());
  Pose arms = base;
  float t = 0.0f;
  for (auto _ : state) {
    composer.reset(base);
    left.apply(left.evaluate(t), arms, false);
    right.apply(right.evaluate(t), arms, true);
    composer.override_layer(arms, JointMask::arm(Side::Left), 1.0f);
    composer.override_layer(arms, JointMask::arm(Side::Right) | JointMask::spine(), 0.8f);
    composer.clamp_to_limits();
    const WorldPose& w = composer.world();
    auto caps = body_capsules(skel(), w);
    benchmark::DoNotOptimize(caps);
    t += 1.0f / 60.0f;
    if (t > left.duration()) t = 0.0f;
  }
}
BENCHMARK(BM_AgentFrame);

}  // namespace

BENCHMARK_MAIN();
