#include "repl.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>

#include <readline/history.h>
#include <readline/readline.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

namespace vh::app {
namespace {

// readline's completion callbacks are plain C functions; this is the session
// they complete against while run_interactive runs.
runtime::Session* g_session = nullptr;
std::vector<std::string> g_matches;

// Ctrl-C: set by the handler, read by the line reader and the run.
volatile std::sig_atomic_t g_sigint = 0;

void on_sigint(int) {
  g_sigint = 1;
  if (g_session) g_session->interrupt();
}

// readline's reader with one change: a Ctrl-C at the prompt ends the line
// (emptied) instead of being lost, so the loop can count it. SIGINT is blocked
// from the test of g_sigint until ppoll waits with it unblocked: a Ctrl-C that
// comes just before the wait (as the prompt is drawn) still ends the wait,
// where a plain read() would sleep through it until the next key.
bool g_prompt_interrupted = false;
bool g_prompt_was_empty = false;
int read_key(FILE* in) {
  sigset_t sigint, unblocked;
  sigemptyset(&sigint);
  sigaddset(&sigint, SIGINT);
  for (;;) {
    sigprocmask(SIG_BLOCK, &sigint, &unblocked);
    if (g_sigint) {
      sigprocmask(SIG_SETMASK, &unblocked, nullptr);
      g_sigint = 0;
      g_prompt_interrupted = true;
      g_prompt_was_empty = rl_end == 0;
      rl_replace_line("", 0);
      return '\n';
    }
    pollfd p{fileno(in), POLLIN, 0};
    const int ready = ppoll(&p, 1, nullptr, &unblocked);
    sigprocmask(SIG_SETMASK, &unblocked, nullptr);
    if (ready < 0) {
      if (errno == EINTR) continue;
      return EOF;
    }
    unsigned char ch = 0;
    const ssize_t n = ::read(fileno(in), &ch, 1);
    if (n == 1) return ch;
    if (n == 0 || errno != EINTR) return EOF;
  }
}

// Keys typed while an instruction runs are kept for the next prompt but not
// echoed over the narration; Ctrl-C still raises SIGINT.
class QuietKeys {
 public:
  QuietKeys() {
    // Read here, not in the member initialisers: saved_ is initialised after
    // on_, and its {} would wipe what tcgetattr read (a run with ISIG off,
    // then a terminal left with every flag cleared).
    on_ = isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &saved_) == 0;
    if (!on_) return;
    termios t = saved_;
    t.c_lflag &= static_cast<tcflag_t>(~(ECHO | ICANON));
    tcsetattr(STDIN_FILENO, TCSANOW, &t);
  }
  ~QuietKeys() {
    if (on_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }
  QuietKeys(const QuietKeys&) = delete;
  QuietKeys& operator=(const QuietKeys&) = delete;

 private:
  bool on_ = false;
  termios saved_{};
};

char* next_match(const char* text, int state) {
  if (state == 0) {
    // The words before the one being completed give the context.
    const std::size_t start = static_cast<std::size_t>(std::max(0, rl_point - static_cast<int>(std::strlen(text))));
    g_matches = g_session->completions(std::string_view(rl_line_buffer, start), text);
  }
  if (static_cast<std::size_t>(state) >= g_matches.size()) return nullptr;
  return strdup(g_matches[static_cast<std::size_t>(state)].c_str());
}

char** complete(const char* text, int, int) {
  rl_attempted_completion_over = 1;  // no file-name fallback
  return rl_completion_matches(text, next_match);
}

}  // namespace

std::string history_path() {
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.vhuman_history";
}

int run_interactive(runtime::Session& session) {
  g_session = &session;
  rl_attempted_completion_function = complete;
  rl_getc_function = read_key;
  rl_catch_signals = 0;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a read at the prompt returns EINTR
  struct sigaction old {};
  sigaction(SIGINT, &sa, &old);
  // ':' starts commands; keep it part of the word being completed.
  rl_basic_word_break_characters = const_cast<char*>(" \t\n\"',;?!");
  const std::string history = history_path();
  read_history(history.c_str());
  std::cout << "vhuman — type an instruction, or help. Ctrl-D or quit to leave.\n";
  int empty_interrupts = 0;  // Ctrl-C at an empty prompt, in a row
  while (!session.quit()) {
    g_prompt_interrupted = false;
    g_sigint = 0;  // a Ctrl-C during the run was for the run
    char* line = readline("vhuman> ");
    if (!line) break;
    std::string text(line);
    std::free(line);
    if (g_prompt_interrupted) {
      empty_interrupts = g_prompt_was_empty ? empty_interrupts + 1 : 0;
      if (empty_interrupts >= 2) break;
      std::cout << (g_prompt_was_empty ? "(Ctrl-C again, Ctrl-D or quit to leave)\n" : "") << std::flush;
      continue;
    }
    empty_interrupts = 0;
    // A binary or oversized line is refused and not kept.
    if (!text.empty() && runtime::Session::storable(text)) {
      add_history(text.c_str());
      write_history(history.c_str());
    }
    std::string out;
    {
      // Quiet only just before the run: handle() first drops a Ctrl-C from
      // before it (one for the prompt), so the sooner keys are quiet, the
      // longer a Ctrl-C typed after them could be dropped.
      QuietKeys quiet;
      out = session.handle(text);
    }
    std::cout << out << std::flush;
  }
  std::cout << "\n";
  sigaction(SIGINT, &old, nullptr);
  g_session = nullptr;
  return 0;
}

int run_piped(runtime::Session& session) {
  // POSIX getline on the C stream: std::getline on std::cin reads a character
  // at a time, seconds for a 50 MB line the session refuses at once.
  char* buf = nullptr;
  std::size_t cap = 0;
  ssize_t n = 0;
  bool any_failed = false;
  while (!session.quit() && (n = ::getline(&buf, &cap, stdin)) >= 0) {
    std::string_view line(buf, static_cast<std::size_t>(n));
    if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
    const std::string out = session.handle(line);
    // What a failed line printed (the reply saying why) goes to stderr.
    (session.failed() ? std::cerr : std::cout) << out << std::flush;
    any_failed = any_failed || session.failed();
  }
  std::free(buf);
  return any_failed ? 1 : 0;
}

}  // namespace vh::app
