// Whole-simulation cost: one tick of the default scene with both agents walking
// and looking, and the latency from an instruction to the first tick of motion.
#include <string>

#include <benchmark/benchmark.h>

#include "vh/runtime/simulation.h"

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

// A larger generated scene: a 40 m × 40 m floor with a grid of posts to walk
// between, and N agents, each walking from post to post. Trace frames are
// sampled once a second (trace_every = 60) so the cost is the simulation's.
vh::world::SceneDesc crowd_scene(int agents) {
  vh::world::SceneDesc s;
  s.name = "crowd";
  s.file = "<generated>";
  vh::world::ObjectDesc floor;
  floor.name = "floor";
  floor.category = "floor";
  floor.shape.size = {40.0f, 0.1f, 40.0f};
  floor.position = {0.0f, -0.1f, 0.0f};
  s.objects.push_back(floor);
  for (int i = 0; i < 36; ++i) {
    vh::world::ObjectDesc post;
    post.name = "post_" + std::to_string(i);
    post.category = "post";
    post.shape.size = {0.4f, 1.2f, 0.4f};
    post.position = {-17.5f + 7.0f * static_cast<float>(i % 6), 0.0f, -17.5f + 7.0f * static_cast<float>(i / 6)};
    s.objects.push_back(post);
  }
  for (int i = 0; i < agents; ++i) {
    vh::world::AgentDesc a;
    a.name = "agent_" + std::to_string(i);
    a.position = {-19.0f + 38.0f * static_cast<float>(i % 25) / 24.0f, 0.0f,
                  -19.0f + 1.5f * static_cast<float>(i / 25)};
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
    for (const auto& a : sim.agents())
      if (a->tasks.idle())
        sim.instruct("walk to the post_" + std::to_string((next++ * 7) % 36), a->body.name);
  };
  give_walks();
  // Warm up past the first ticks, where every agent renders its first view.
  for (int i = 0; i < 120; ++i) sim.step();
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
}
BENCHMARK(BM_Crowd)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
