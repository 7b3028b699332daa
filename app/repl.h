#pragma once
// The interactive front end: readline editing, persistent history, tab
// completion, over a runtime::Session.
#include <string>

#include "vh/runtime/session.h"

namespace vh::app {

// Reads lines until :quit or end of input; returns the exit code.
int run_interactive(runtime::Session& session);
// Non-terminal input: one instruction per line, same narration, no prompt.
int run_piped(runtime::Session& session);
// Where the REPL keeps its history: ~/.vhuman_history.
std::string history_path();

}  // namespace vh::app
