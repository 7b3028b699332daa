// Whole-simulation cost: one tick of the default scene with both agents walking
// and looking, and the latency from an instruction to the first tick of motion.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "vh/runtime/simulation.h"
#include "vh/world/nav_mesh.h"
#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace {

using vh::runtime::Simulation;

// Both agents walk back and forth between two places while the ticks are timed.
void BM_Tick_DefaultScene(benchmark::State& state) {
  Simulation sim(vh::world::default_scene(), {});
  const char* places[] = {"door", "shelf", "cabinet", "lamp"};
  int next = 0;
  for (auto _ : state) {
    if (sim.idle()) {
      state.PauseTiming();
      sim.instruct(std::string("walk to the ") + places[next % 4], "ava");
      sim.instruct(std::string("ben, walk to the ") + places[(next + 2) % 4] + " and look at ava", "ben");
      ++next;
      state.ResumeTiming();
    }
    sim.step();
  }
  state.counters["agent_steps/s"] =
      benchmark::Counter(2.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Tick_DefaultScene)->Unit(benchmark::kMicrosecond);

// Instruction to first motion: parse, plan, submit, and the tick that starts
// the walk and moves the root.
void BM_InstructionToFirstMotion(benchmark::State& state) {
  Simulation sim(vh::world::default_scene(), {});
  for (auto _ : state) {
    sim.instruct("walk to the door", "ava");
    sim.step();
    state.PauseTiming();
    sim.instruct("stop", "ava");
    sim.run_until_idle(5.0);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_InstructionToFirstMotion)->Unit(benchmark::kMicrosecond);

// A larger generated scene: a 60 m × 60 m floor (longer past 1000 agents) with
// an 8 × 8 grid of posts 7.5 m apart, and N agents standing 1.8 m apart in
// rows, each walking from
// post to post (every third walk waving as it goes), steering round the
// others (crowd avoidance) and looking about (GazeNet). Trace frames are
// sampled once a second (trace_every = 60) so the cost is the simulation's.
constexpr int kPostsPerSide = 8;
vh::world::SceneDesc crowd_scene(int agents) {
  vh::world::SceneDesc s;
  s.name = "crowd";
  s.file = "<generated>";
  constexpr int kPerRow = 32;
  // The floor runs 2 m past the last row of agents (more than 1000 need more
  // than the 60 m square).
  const int rows = (agents + kPerRow - 1) / kPerRow;
  const float far_z = std::max(30.0f, -29.0f + 1.8f * static_cast<float>(rows - 1) + 2.0f);
  vh::world::ObjectDesc floor;
  floor.name = "floor";
  floor.category = "floor";
  floor.shape.size = {60.0f, 0.1f, far_z + 30.0f};
  floor.position = {0.0f, -0.1f, 0.5f * (far_z - 30.0f)};
  s.objects.push_back(floor);
  for (int i = 0; i < kPostsPerSide * kPostsPerSide; ++i) {
    vh::world::ObjectDesc post;
    post.name = "post_" + std::to_string(i);
    post.category = "post";
    post.shape.size = {0.4f, 1.2f, 0.4f};
    post.position = {-26.25f + 7.5f * static_cast<float>(i % kPostsPerSide), 0.0f,
                     -26.25f + 7.5f * static_cast<float>(i / kPostsPerSide)};
    s.objects.push_back(post);
  }
  for (int i = 0; i < agents; ++i) {
    vh::world::AgentDesc a;
    a.name = "agent_" + std::to_string(i);
    a.position = {-28.0f + 1.8f * static_cast<float>(i % kPerRow) + 0.9f * static_cast<float>((i / kPerRow) % 2),
                  0.0f, -29.0f + 1.8f * static_cast<float>(i / kPerRow)};
    s.agents.push_back(a);
  }
  return s;
}

void BM_Crowd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  vh::runtime::SimOptions o;
  o.trace_every = 60;
  Simulation sim(crowd_scene(n), o);
  int next = 0;
  auto give_walks = [&] {
    for (const auto& a : sim.agents()) {
      if (!a->tasks.idle()) continue;
      const int post = (next * 11 + 5) % (kPostsPerSide * kPostsPerSide);
      sim.instruct("walk to the post_" + std::to_string(post) + (next % 3 == 0 ? " and wave" : ""), a->body.name);
      ++next;
    }
  };
  give_walks();
  // Warm up past the first ticks, where every agent renders its first view.
  for (int i = 0; i < 120; ++i) sim.step();
  const vh::runtime::SimProfile before = sim.profile();
  auto views = [&] {
    double v = 0.0;
    for (const auto& a : sim.agents()) v += static_cast<double>(a->body.gaze.views_rendered());
    return v;
  };
  const double views_before = views();
  for (auto _ : state) {
    if (sim.tick() % 60 == 0) {
      state.PauseTiming();
      give_walks();
      state.ResumeTiming();
    }
    sim.step();
  }
  state.counters["agent_steps/s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  // Simulated seconds per CPU second: 1/60 s per tick.
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(state.iterations()) / 60.0,
                                                     benchmark::Counter::kIsRate);
  // Idle-view renders per agent per simulated second.
  state.counters["views_per_agent_s"] =
      (views() - views_before) / (static_cast<double>(n) * static_cast<double>(state.iterations()) / 60.0);
  // Where the timed ticks' time went, as fractions.
  const vh::runtime::SimProfile& p = sim.profile();
  const double phases[] = {p.tasks - before.tasks, p.gaze - before.gaze,   p.crowd - before.crowd,
                           p.pose - before.pose,   p.world - before.world, p.rays - before.rays,
                           p.trace - before.trace};
  double total = 0.0;
  for (double t : phases) total += t;
  const char* names[] = {"f_tasks", "f_gaze", "f_crowd", "f_pose", "f_world", "f_rays", "f_trace"};
  for (int i = 0; i < 7; ++i) state.counters[names[i]] = total > 0.0 ? phases[i] / total : 0.0;
}
BENCHMARK(BM_Crowd)->Arg(1)->Arg(10)->Arg(100)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

// The floor any crowd runtime pays: bare DetourCrowd (through world::NavCrowd,
// a thin wrapper) moving the same agents on the same nav mesh from post to post
// with its own path planning and avoidance, and nothing else: no gait, no pose,
// no attention, no tasks. docs/performance.md reports BM_Crowd as a ratio of it.
void BM_BareDetourCrowd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const vh::world::SceneDesc scene = crowd_scene(n);
  vh::world::World world(scene);
  vh::world::NavMesh mesh(world, vh::world::nav_mesh_params(scene));
  vh::world::NavCrowd crowd(mesh, std::max(n, 1));
  std::vector<glm::vec3> posts;
  for (const auto& o : scene.objects)
    if (o.category == "post") posts.push_back(o.position + glm::vec3(0.6f, 0.0f, 0.0f));
  vh::world::CrowdAgentParams p;
  p.radius = mesh.params().agent_radius;
  p.max_speed = 1.1f * 1.35f;  // the simulation's walking pace and margin
  std::vector<int> members;
  std::vector<std::size_t> goal;
  for (int i = 0; i < n; ++i) {
    members.push_back(crowd.add(scene.agents[static_cast<std::size_t>(i)].position, p));
    goal.push_back(static_cast<std::size_t>(i * 11 + 5) % posts.size());
    crowd.set_goal(members.back(), posts[goal.back()]);
  }
  for (auto _ : state) {
    crowd.update(1.0f / 60.0f);
    // A member within half a metre of its post heads for the next one.
    for (std::size_t i = 0; i < members.size(); ++i) {
      const glm::vec3 at = crowd.position(members[i]);
      const glm::vec3& g = posts[goal[i]];
      if (std::hypot(at.x - g.x, at.z - g.z) < 0.5f) {
        goal[i] = (goal[i] + 11) % posts.size();
        crowd.set_goal(members[i], posts[goal[i]]);
      }
    }
  }
  state.counters["agent_steps/s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(state.iterations()) / 60.0,
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareDetourCrowd)->Arg(1)->Arg(10)->Arg(100)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
