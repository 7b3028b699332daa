// Motion costs per frame: one EMOTE arm evaluation (timing curve, TCB path,
// IK, flourishes) for each interpolation space, one agent's frame (two
// arms composed onto a base pose, FK, body capsules), and one walking or
// running agent's tick as a crowd pays it (gait update, full-body pose,
// limits, FK, capsules). Targets: < 2 µs per arm, < 10 µs per agent.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "vh/motion/emote.h"
#include "vh/motion/gait.h"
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

// A root walking (or running) round a 20 m circle at speed_cm_s / 100 m/s,
// 60 Hz, with the head glancing side to side.
struct CircleWalk {
  float speed;
  float t = 0.0f;
  explicit CircleWalk(float speed_m_s) : speed(speed_m_s) {}
  static constexpr float kRadius = 20.0f;
  glm::vec3 root() const {
    const float a = speed * t / kRadius;
    return {kRadius * (1.0f - std::cos(a)), 0.0f, kRadius * std::sin(a)};
  }
  float heading() const { return speed * t / kRadius; }
};

glm::quat yaw_pitch(float yaw, float pitch) {
  return glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(-pitch, glm::vec3(1, 0, 0));
}

// One agent's pose phase of a crowd tick, as Simulation::step pays it: the
// gait's update, a base pose with the gait applied, neck, head and eyes set
// from the gaze, every joint held to its limits, FK and the body's capsules
// (into a buffer kept across ticks).
// Arg: root speed, cm/s (135: walking, 300: running).
void BM_WalkingAgentTick(benchmark::State& state) {
  const float dt = 1.0f / 60.0f;
  CircleWalk walk(static_cast<float>(state.range(0)) / 100.0f);
  Gait gait(skel());
  gait.reset(walk.root(), walk.heading());
  // Warm up into a steady gait (and, at a run's speed, into running).
  for (int k = 0; k < 300; ++k) {
    walk.t += dt;
    gait.update(dt, walk.root(), walk.heading(), {});
  }
  Pose pose;
  WorldPose world;
  std::vector<vh::world::Capsule> caps;
  for (auto _ : state) {
    walk.t += dt;
    gait.update(dt, walk.root(), walk.heading(), {});
    pose = Pose{};
    pose.root = walk.root() + skel().offset[index(Joint::Hips)];
    pose.rotation[index(Joint::Hips)] = glm::angleAxis(walk.heading(), glm::vec3(0, 1, 0));
    pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-1.35f, glm::vec3(0, 0, 1));
    pose.rotation[index(Joint::RightArm)] = glm::angleAxis(1.35f, glm::vec3(0, 0, 1));
    gait.apply(pose, 1.0f);
    const float glance = 0.6f * std::sin(0.7f * walk.t);
    pose.rotation[index(Joint::Neck)] = yaw_pitch(0.4f * glance, -0.04f);
    pose.rotation[index(Joint::Head)] = yaw_pitch(0.6f * glance, -0.06f);
    pose.rotation[index(Joint::LeftEye)] = yaw_pitch(0.2f * glance, -0.05f);
    pose.rotation[index(Joint::RightEye)] = yaw_pitch(0.2f * glance, -0.05f);
    for (std::size_t j = 1; j < kJointCount; ++j) pose.rotation[j] = clamp_to_limits(pose.rotation[j], skel().limits[j]);
    forward_kinematics(skel(), pose, world);
    body_capsules(skel(), world, caps);
    benchmark::DoNotOptimize(caps.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(gait.running() ? "running" : "walking");
}
BENCHMARK(BM_WalkingAgentTick)->Arg(135)->Arg(300);

// The parts of that tick on their own: the gait's update, the limits of a
// full walking pose, and the capsules.
void BM_GaitUpdate(benchmark::State& state) {
  const float dt = 1.0f / 60.0f;
  CircleWalk walk(static_cast<float>(state.range(0)) / 100.0f);
  Gait gait(skel());
  gait.reset(walk.root(), walk.heading());
  for (auto _ : state) {
    walk.t += dt;
    gait.update(dt, walk.root(), walk.heading(), {});
    benchmark::DoNotOptimize(gait.phase());
  }
}
BENCHMARK(BM_GaitUpdate)->Arg(135)->Arg(300);

void BM_ClampToLimits(benchmark::State& state) {
  Gait gait(skel());
  CircleWalk walk(1.35f);
  for (int k = 0; k < 100; ++k) {
    walk.t += 1.0f / 60.0f;
    gait.update(1.0f / 60.0f, walk.root(), walk.heading(), {});
  }
  Pose pose;
  gait.apply(pose, 1.0f);
  for (auto _ : state) {
    for (std::size_t j = 1; j < kJointCount; ++j) {
      glm::quat q = clamp_to_limits(pose.rotation[j], skel().limits[j]);
      benchmark::DoNotOptimize(q);
    }
  }
}
BENCHMARK(BM_ClampToLimits);

void BM_BodyCapsules(benchmark::State& state) {
  const Pose p = rest_pose(skel());
  WorldPose w;
  forward_kinematics(skel(), p, w);
  for (auto _ : state) {
    auto caps = body_capsules(skel(), w);
    benchmark::DoNotOptimize(caps.data());
  }
}
BENCHMARK(BM_BodyCapsules);

// The same into a buffer kept across calls (no allocation).
void BM_BodyCapsulesIntoBuffer(benchmark::State& state) {
  const Pose p = rest_pose(skel());
  WorldPose w;
  forward_kinematics(skel(), p, w);
  std::vector<vh::world::Capsule> caps;
  for (auto _ : state) {
    body_capsules(skel(), w, caps);
    benchmark::DoNotOptimize(caps.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BodyCapsulesIntoBuffer);

}  // namespace

BENCHMARK_MAIN();
