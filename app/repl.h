#pragma once
// The interactive front end: readline editing, persistent history, tab
// completion, over a runtime::Session.
#include <string>

#include "vh/runtime/session.h"

namespace vh::app {

// Reads lines until quit or end of input; returns the exit code. Ctrl-C stops
// the running instruction; twice at an empty prompt it leaves.
int run_interactive(runtime::Session& session);
// Non-terminal input: one instruction per line, same narration, no prompt.
// A line that could not be carried out prints to stderr; the exit status is
// then 1 (0 when every line was carried out).
int run_piped(runtime::Session& session);
// Where the REPL keeps its history: ~/.vhuman_history.
std::string history_path();

}  // namespace vh::app
