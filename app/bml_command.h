#pragma once
// `vhuman bml FILE.xml... [--out DIR]`: realizes BML 1.0 blocks on a scene and
// prints their feedback (docs/bml.md).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vh::app {

struct BmlCommand {
  CLI::App* sub = nullptr;
  std::vector<std::string> files;
  std::string out;        // empty: write nothing
  std::string scene;      // empty: the built-in room (or the global --scene)
  std::string character;  // for blocks without a characterId; empty: the scene's first agent
  int fps = 60;
  std::string seed = "1";
  double limit_s = 600.0;  // simulated seconds at most, waiting for the blocks to end
};

// Registers the subcommand on `app`; the options land in the returned object.
std::unique_ptr<BmlCommand> add_bml_command(CLI::App& app);
// Runs it: exit 0 when every block ended, 1 when one was refused or failed
// (its warningFeedback says why), 2 for a malformed file (each located) or
// bad options. global_scene: the top-level --scene, used when none is given.
int run_bml_command(const BmlCommand& c, const std::string& global_scene);

}  // namespace vh::app
