#include "serve.h"

#include <poll.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <mutex>
#include <stdexcept>

#include <readline/history.h>
#include <readline/readline.h>

#include "live.h"
#include "replay.h"
#include "repl.h"
#include "vh/parser/parser.h"
#include "vh/runtime/story_runner.h"
#include "web_server.h"

namespace vh::app {
namespace {

// Terminal lines waiting for the main thread, which alone writes to the
// terminal (readline owns it). Past kMaxQueued the oldest go, with a note.
class TerminalQueue {
 public:
  static constexpr std::size_t kMaxQueued = 4096;
  TerminalQueue() : fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
  }
  ~TerminalQueue() { close(fd_); }
  TerminalQueue(const TerminalQueue&) = delete;
  TerminalQueue& operator=(const TerminalQueue&) = delete;

  void push(std::string line) {
    {
      std::lock_guard lock(mu_);
      lines_.push_back(std::move(line));
      if (lines_.size() > kMaxQueued) {
        lines_.pop_front();
        ++dropped_;
      }
    }
    std::uint64_t one = 1;
    (void)!write(fd_, &one, sizeof one);
  }
  std::deque<std::string> take() {
    std::uint64_t n;
    (void)!read(fd_, &n, sizeof n);
    std::lock_guard lock(mu_);
    std::deque<std::string> out;
    out.swap(lines_);
    if (dropped_ > 0) out.push_front("(" + std::to_string(dropped_) + " lines not shown: the terminal was behind)");
    dropped_ = 0;
    return out;
  }
  int fd() const { return fd_; }

 private:
  int fd_;
  std::mutex mu_;
  std::deque<std::string> lines_;
  std::size_t dropped_ = 0;
};

// readline's callbacks are plain C functions; this is what they work on
// while the terminal loop runs.
LiveRun* g_live = nullptr;
bool g_eof = false;
std::vector<std::string> g_matches;

char* next_match(const char* text, int state) {
  if (state == 0) g_matches = g_live->completions(text);
  if (static_cast<std::size_t>(state) >= g_matches.size()) return nullptr;
  return strdup(g_matches[static_cast<std::size_t>(state)].c_str());
}

char** complete(const char* text, int, int) {
  rl_attempted_completion_over = 1;  // no file-name fallback
  return rl_completion_matches(text, next_match);
}

void print_reply(const std::string& reply) {
  if (!reply.empty()) std::cout << reply << std::flush;
}

std::string ask(LiveRun& live, const std::string& line) {
  std::future<std::string> reply = live.post(line, "", Origin::Terminal);
  try {
    return reply.get();
  } catch (const std::future_error&) {
    return "error: the simulation has stopped\n";
  }
}

void on_line(char* raw) {
  if (!raw) {
    // Ctrl-D: no new prompt after this one.
    rl_callback_handler_remove();
    g_eof = true;
    return;
  }
  std::string line(raw);
  std::free(raw);
  if (!line.empty()) {
    add_history(line.c_str());
    write_history(history_path().c_str());
  }
  print_reply(ask(*g_live, line));
}

// Lines read from a pipe or file: split at newlines, each at most
// parser::kMaxInputBytes (a longer one is refused, not held).
class LineReader {
 public:
  // Reads what is there; calls fn for each whole line. false at end of input.
  template <class Fn>
  bool read_some(int fd, Fn&& fn) {
    char buf[4096];
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) return errno == EINTR || errno == EAGAIN;
    if (n == 0) return false;
    for (ssize_t i = 0; i < n; ++i) {
      if (buf[i] == '\n') {
        if (skipping_)
          std::cout << "error: the line is over " << parser::kMaxInputBytes << " bytes long; expected at most "
                    << parser::kMaxInputBytes << " (split it into shorter instructions)\n";
        else fn(line_);
        line_.clear();
        skipping_ = false;
      } else if (!skipping_) {
        line_ += buf[i];
        if (line_.size() > parser::kMaxInputBytes) {
          skipping_ = true;
          line_.clear();
        }
      }
    }
    return true;
  }

 private:
  std::string line_;
  bool skipping_ = false;
};

bool loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

// Blocks SIGINT and SIGTERM in this thread and every thread started after,
// and returns a descriptor they arrive on as readable bytes.
int stop_signal_fd() {
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  int fd = signalfd(-1, &stop_signals, SFD_CLOEXEC);
  if (fd < 0) throw std::runtime_error(std::string("signalfd: ") + std::strerror(errno));
  // A viewer that goes away mid-write must not end the process.
  signal(SIGPIPE, SIG_IGN);
  return fd;
}

void announce(const WebServer& web, const std::string& host, int port, const char* what) {
  for (const std::string& m : web.missing_assets())
    std::cerr << "vhuman: warning: " << m << " is missing; the page cannot draw without three.js "
              << "(run scripts/setup.sh, or give --three DIR)\n";
  if (!loopback(host))
    std::cerr << "vhuman: warning: serving on " << host << ", not only this machine: anyone who can reach "
              << "port " << port << " can watch" << (std::strcmp(what, "replay") ? " and instruct the agents" : "")
              << "\n";
  const std::string shown = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  std::cout << "vhuman: " << what << " on http://" << shown << ":" << port << "/ (Ctrl-C to stop)" << std::endl;
}

int serve_replay(const ServeOptions& so) {
  Replay replay = load_replay(so.replay);
  int sig_fd = stop_signal_fd();
  WebOptions wo;
  wo.host = so.host;
  wo.port = so.port;
  wo.three_dir = so.three_dir;
  WebServer web(nullptr, std::move(replay.glb), wo, std::move(replay.run));
  announce(web, so.host, web.start(), "replay");
  pollfd fd = {sig_fd, POLLIN, 0};
  // Until Ctrl-C or SIGTERM.
  while (poll(&fd, 1, -1) < 0 && errno == EINTR) continue;
  std::cout << "vhuman: stopping" << std::endl;
  web.stop();
  close(sig_fd);
  return 0;
}

}  // namespace

int run_serve(const ServeOptions& so) {
  if (!so.replay.empty()) return serve_replay(so);
  LiveOptions lo;
  if (so.demo) lo.story = runtime::demo_story();
  else if (!so.story.empty()) lo.story = runtime::load_story_file(so.story);
  lo.scene = runtime::load_story_scene(so.scene.empty() ? lo.story.scene : so.scene);
  lo.fps = so.fps;
  lo.seed = so.seed;
  auto terminal = std::make_shared<TerminalQueue>();
  lo.on_terminal = [terminal](const std::string& line) { terminal->push(line); };

  // Ctrl-C and SIGTERM arrive on a descriptor the terminal loop polls, on no
  // thread in particular (blocked before any is started).
  int sig_fd = stop_signal_fd();

  LiveRun live(std::move(lo));
  std::vector<std::uint8_t> glb = live.start();
  live.set_speed(so.speed);
  live.set_paused(so.paused);
  WebOptions wo;
  wo.host = so.host;
  wo.port = so.port;
  wo.three_dir = so.three_dir;
  WebServer web(&live, std::move(glb), wo);
  announce(web, so.host, web.start(), "live view");

  const bool tty = isatty(STDIN_FILENO) != 0;
  bool stdin_open = true;
  g_live = &live;
  if (tty) {
    rl_catch_signals = 0;
    rl_attempted_completion_function = complete;
    rl_basic_word_break_characters = const_cast<char*>(" \t\n\"',;?!");
    read_history(history_path().c_str());
    std::cout << "vhuman — type an instruction, or :help. Ctrl-D or Ctrl-C to stop.\n";
    rl_callback_handler_install("vhuman> ", on_line);
  }
  LineReader piped;
  while (!live.finished() && !g_eof) {
    pollfd fds[3] = {{sig_fd, POLLIN, 0}, {terminal->fd(), POLLIN, 0}, {stdin_open ? STDIN_FILENO : -1, POLLIN, 0}};
    // Woken now and then to see whether the run has ended (:quit, an error).
    if (poll(fds, 3, 200) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (fds[0].revents & POLLIN) break;
    if (fds[1].revents & POLLIN) {
      std::deque<std::string> lines = terminal->take();
      if (tty) rl_clear_visible_line();
      for (const std::string& l : lines) std::cout << l << "\n";
      std::cout << std::flush;
      if (tty) {
        rl_on_new_line();
        rl_redisplay();
      }
    }
    if (fds[2].revents & (POLLIN | POLLHUP | POLLERR)) {
      if (tty) rl_callback_read_char();
      // End of piped input leaves the server running: the page may go on.
      else stdin_open = piped.read_some(STDIN_FILENO, [&](const std::string& l) { print_reply(ask(live, l)); });
    }
  }
  if (tty) {
    if (!g_eof) rl_callback_handler_remove();
    std::cout << "\n";
  }
  g_live = nullptr;
  std::cout << "vhuman: stopping" << std::endl;
  web.stop();
  live.stop();
  for (const std::string& l : terminal->take()) std::cout << l << "\n";
  close(sig_fd);
  return 0;
}

}  // namespace vh::app
