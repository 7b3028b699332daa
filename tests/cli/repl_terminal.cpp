// repl_terminal VHUMAN: the interactive REPL (issue #14 part 6) driven through
// a real pseudo-terminal, as a user at a terminal meets it: Tab completes by
// context through readline, Ctrl-C stops a running instruction and brings the
// prompt back, keys typed during a run are not echoed raw over the narration
// (but kept for the next prompt when the run ends by itself),
// and Ctrl-C twice at an empty prompt quits with status 0. Every step waits
// for what the terminal shows (up to kTimeoutS on a loaded machine), never a
// fixed sleep. Prints what failed and exits 1.
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

constexpr double kTimeoutS = 20.0;  // per step; a step takes milliseconds when the machine is idle

int g_master = -1;
std::string g_seen;  // everything the terminal showed so far

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Reads until `text` appears after position `from` of g_seen; its end, or npos.
std::size_t wait_for(const std::string& text, std::size_t from) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    if (std::size_t at = g_seen.find(text, from); at != std::string::npos) return at + text.size();
    const double left = kTimeoutS - seconds_since(t0);
    if (left <= 0) return std::string::npos;
    pollfd p{g_master, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
    char buf[4096];
    const ssize_t n = read(g_master, buf, sizeof buf);
    if (n <= 0) return std::string::npos;  // the REPL has gone
    g_seen.append(buf, static_cast<std::size_t>(n));
  }
}

void send(const std::string& keys) {
  for (std::size_t done = 0; done < keys.size();) {
    const ssize_t n = write(g_master, keys.data() + done, keys.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The REPL's own quiet mode during a run (no echo, no line editing, but the
// CR→NL mapping readline turns off while it reads): the moment keys typed
// "during the run" really are typed during it. The pty's settings are shared
// by both ends, so the master reads them.
bool wait_running() {
  const auto t0 = std::chrono::steady_clock::now();
  while (seconds_since(t0) < kTimeoutS) {
    termios t{};
    if (tcgetattr(g_master, &t) == 0 && !(t.c_lflag & (ECHO | ICANON)) && (t.c_iflag & ICRNL)) return true;
    usleep(1000);
  }
  return false;
}

int fail(const char* what) {
  std::fprintf(stderr, "repl_terminal: %s\n--- the terminal showed:\n%s\n---\n", what, g_seen.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: repl_terminal VHUMAN\n");
    return 2;
  }
  // A history file of its own, not the user's.
  char home[] = "/tmp/vh_repl_terminal_XXXXXX";
  if (!mkdtemp(home)) return fail("no temporary folder");
  const std::string history = std::string(home) + "/.vhuman_history";
  winsize ws{24, 100, 0, 0};
  const pid_t pid = forkpty(&g_master, nullptr, nullptr, &ws);
  if (pid < 0) return fail("forkpty failed");
  if (pid == 0) {
    setenv("HOME", home, 1);
    setenv("TERM", "dumb", 1);
    unsetenv("INPUTRC");
    execl(argv[1], argv[1], static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string prompt = "vhuman> ";
  std::size_t at = wait_for(prompt, 0);
  if (at == std::string::npos) return fail("no first prompt");

  // Tab: past a verb it completes an object in the scene, at the start an agent.
  send("ava, pick up the ba\t");
  if ((at = wait_for("ball", at)) == std::string::npos) return fail("Tab after 'pick up the ba' did not complete 'ball'");
  send("\x15" "av\t");  // Ctrl-U empties the line
  if ((at = wait_for("ava", at)) == std::string::npos) return fail("Tab at the start did not complete the agent 'ava'");
  send("\x15");

  // Keys typed during a run that ends by itself (a minute simulated: about
  // 0.2 s of wall time in Release, a few seconds under the sanitizers): not
  // echoed over it, but there to edit at the next prompt.
  send(":wait 60\r");
  if ((at = wait_for(":wait 60", at)) == std::string::npos) return fail("the line was not shown");
  if (!wait_running()) return fail("the run never set the terminal quiet");
  send("plugh");
  const std::size_t next = wait_for(prompt, at);
  if (next == std::string::npos) return fail("no prompt after ':wait 60'");
  if (g_seen.find("plugh", at) < next) return fail("keys typed during the run were echoed");
  if ((at = wait_for("plugh", next)) == std::string::npos) return fail("keys typed during the run were lost");
  send("\x15");

  // Ctrl-C during a long run: stopped, told so, prompt back; keys typed meanwhile not echoed.
  send(":wait 3600\r");
  if ((at = wait_for(":wait 3600", at)) == std::string::npos) return fail("the line was not shown");
  if (!wait_running()) return fail("the run never set the terminal quiet");
  send("xyzzy");
  send("\x03");
  const std::size_t stopped = wait_for("interrupted", at);
  if (stopped == std::string::npos) return fail("Ctrl-C did not interrupt ':wait 3600'");
  if (g_seen.find("xyzzy", at) < stopped) return fail("keys typed during the run were echoed");
  if ((at = wait_for(prompt, stopped)) == std::string::npos) return fail("no prompt after the interrupt");

  // Ctrl-C twice at an empty prompt: the first says how to leave, the second leaves.
  send("\x03");
  if ((at = wait_for("Ctrl-C again", at)) == std::string::npos) return fail("the first Ctrl-C said nothing");
  if ((at = wait_for(prompt, at)) == std::string::npos) return fail("no prompt after the first Ctrl-C");
  send("\x03");
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (seconds_since(t0) > kTimeoutS) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return fail("the second Ctrl-C at an empty prompt did not quit");
    }
    wait_for("\x01", at);  // drain what it prints while it leaves; returns at EOF
  }
  std::remove(history.c_str());
  rmdir(home);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return fail("the REPL did not exit with status 0");
  std::printf("repl_terminal: ok\n");
  return 0;
}
