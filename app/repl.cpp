#include "repl.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>

#include <readline/history.h>
#include <readline/readline.h>

namespace vh::app {
namespace {

// readline's completion callbacks are plain C functions; this is the session
// they complete against while run_interactive runs.
runtime::Session* g_session = nullptr;
std::vector<std::string> g_matches;

char* next_match(const char* text, int state) {
  if (state == 0) g_matches = g_session->completions(text);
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
  // ':' starts commands; keep it part of the word being completed.
  rl_basic_word_break_characters = const_cast<char*>(" \t\n\"',;?!");
  const std::string history = history_path();
  read_history(history.c_str());
  std::cout << "vhuman — type an instruction, or :help. Ctrl-D to leave.\n";
  while (!session.quit()) {
    char* line = readline("vhuman> ");
    if (!line) break;
    std::string text(line);
    std::free(line);
    if (!text.empty()) {
      add_history(text.c_str());
      write_history(history.c_str());
    }
    std::cout << session.handle(text) << std::flush;
  }
  std::cout << "\n";
  g_session = nullptr;
  return 0;
}

int run_piped(runtime::Session& session) {
  // POSIX getline on the C stream: std::getline on std::cin reads a character
  // at a time, seconds for a 50 MB line the session refuses at once.
  char* buf = nullptr;
  std::size_t cap = 0;
  ssize_t n = 0;
  while (!session.quit() && (n = ::getline(&buf, &cap, stdin)) >= 0) {
    std::string_view line(buf, static_cast<std::size_t>(n));
    if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
    std::cout << session.handle(line) << std::flush;
  }
  std::free(buf);
  return 0;
}

}  // namespace vh::app
