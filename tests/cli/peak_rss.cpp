// peak_rss MB_MORE SHORT_STORY LONG_STORY -- VHUMAN ARGS...: runs
// `VHUMAN run STORY ARGS... --out DIR-of-each` for both stories and fails
// unless the long run's peak resident memory is within MB_MORE of the short
// one's. A run that kept its samples in memory would grow with its simulated
// length (two agents: about 50 MB per 10 minutes of poses alone); one that
// streams them stays flat (issue #19). The peak is the child's ru_maxrss from
// wait4, so it covers writing the outputs at the end too.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

// Peak RSS in MB of the command, or -1 if it could not run or did not exit 0.
double run_peak_mb(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1.0;
  if (pid == 0) {
    // The narration is not the point here.
    if (std::FILE* null = std::freopen("/dev/null", "w", stdout)) (void)null;
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7 || std::string(argv[4]) != "--") {
    std::fprintf(stderr, "usage: peak_rss MB_MORE SHORT_STORY LONG_STORY -- VHUMAN OUT_PREFIX\n");
    return 2;
  }
  const double allowed = std::atof(argv[1]);
  const std::string vhuman = argv[5], prefix = argv[6];
  double peak[2];
  for (int i = 0; i < 2; ++i) {
    const std::string out = prefix + (i ? "-long" : "-short");
    std::system(("rm -rf '" + out + "'").c_str());
    peak[i] = run_peak_mb({vhuman, "run", argv[2 + i], "--out", out});
    if (peak[i] < 0) {
      std::printf("peak_rss: %s run %s failed\n", vhuman.c_str(), argv[2 + i]);
      return 1;
    }
    std::printf("peak_rss: %s: %.1f MB\n", argv[2 + i], peak[i]);
  }
  if (peak[1] > peak[0] + allowed) {
    std::printf("peak_rss: the long run peaked %.1f MB above the short one (allowed %.1f)\n", peak[1] - peak[0],
                allowed);
    return 1;
  }
  std::printf("peak_rss: flat\n");
  return 0;
}
