// Whole-simulation cost: one tick of the default scene with both agents walking
// and looking, and the latency from an instruction to the first tick of motion.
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

}  // namespace

BENCHMARK_MAIN();
