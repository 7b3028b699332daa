// Start-up: whole vhuman processes, spawned (posix_spawn) and waited for
// (wait4) as a shell runs them, with standard input, output and error on
// /dev/null. BM_True times /bin/true, the floor of spawning a process here.
// Counters, per repetition:
//   wall_ms     wall time of one run, ms (the manual time, averaged over iterations)
//   max_rss_mb  the largest maximum resident set size of a run, MB (2^20 bytes),
//               from wait4; Linux counts in it the memory the child shared with
//               this process until exec, so no run reads below this process's
//               own few MB (BM_True shows how many)
//   x_true      wall time of a run / that of /bin/true, which each iteration
//               also runs (untimed), so both see the same load
// Targets: `vhuman --version` and `vhuman parse 'walk to the door'` under 30 ms
// and 30 MB; `vhuman test` of a 10 s story (bench/startup.story) under 150 ms.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

extern char** environ;

// Both set by bench/CMakeLists.txt.
#ifndef VH_VHUMAN
#error "VH_VHUMAN: the path of the vhuman binary"
#endif
#ifndef VH_STARTUP_STORY
#error "VH_STARTUP_STORY: the path of bench/startup.story"
#endif

namespace {

struct Run {
  double wall_s = 0.0;
  long max_rss_kib = 0;  // ru_maxrss: KiB on Linux
  std::string error;     // empty when the process exited 0
};

// One whole process: from before posix_spawn to after wait4 returns.
Run run_once(const std::vector<std::string>& argv) {
  Run r;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &files, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) {
    r.error = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return r;
  }
  int status = 0;
  rusage usage{};
  pid_t got = 0;
  do got = wait4(pid, &status, 0, &usage);
  while (got < 0 && errno == EINTR);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.max_rss_kib = usage.ru_maxrss;
  if (got < 0)
    r.error = "wait4: " + std::string(std::strerror(errno));
  else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    r.error = argv[0] + (WIFEXITED(status) ? " exited " + std::to_string(WEXITSTATUS(status))
                                           : " killed by signal " + std::to_string(WTERMSIG(status)));
  return r;
}

void spawn_bench(benchmark::State& state, const std::vector<std::string>& argv, bool against_true) {
  const std::vector<std::string> floor = {"/bin/true"};
  double wall = 0.0, true_wall = 0.0;
  long rss = 0;
  for (auto _ : state) {
    const Run r = run_once(argv);
    if (!r.error.empty()) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    state.SetIterationTime(r.wall_s);
    wall += r.wall_s;
    rss = std::max(rss, r.max_rss_kib);
    if (against_true) {
      const Run t = run_once(floor);
      if (!t.error.empty()) {
        state.SkipWithError(t.error.c_str());
        return;
      }
      true_wall += t.wall_s;
    }
  }
  state.counters["wall_ms"] = benchmark::Counter(wall * 1e3, benchmark::Counter::kAvgIterations);
  state.counters["max_rss_mb"] = static_cast<double>(rss) / 1024.0;
  if (against_true && true_wall > 0.0) state.counters["x_true"] = wall / true_wall;
}

void BM_True(benchmark::State& state) { spawn_bench(state, {"/bin/true"}, false); }
void BM_Version(benchmark::State& state) { spawn_bench(state, {VH_VHUMAN, "--version"}, true); }
void BM_Parse(benchmark::State& state) { spawn_bench(state, {VH_VHUMAN, "parse", "walk to the door"}, true); }
void BM_Test(benchmark::State& state) { spawn_bench(state, {VH_VHUMAN, "test", VH_STARTUP_STORY}, true); }

BENCHMARK(BM_True)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Version)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Parse)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Test)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
