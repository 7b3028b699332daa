// vhuman: the command line. Exit codes: 0 success, 1 a failure while running
// (an output that could not be written), 2 a usage or input error.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "repl.h"
#include "vh/data/embedded.h"
#include "vh/parser/parser.h"
#include "vh/runtime/session.h"
#include "vh/runtime/story_runner.h"
#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace {

constexpr int kUsageError = 2;
constexpr int kRunError = 1;

vh::world::SceneDesc scene_from(const std::string& path) {
  return path.empty() ? vh::world::default_scene() : vh::world::load_scene_file(path);
}

int cmd_repl(const std::string& scene_path, int fps, std::uint64_t seed) {
  vh::runtime::SimOptions o;
  o.fps = fps;
  o.seed = seed;
  vh::runtime::Session session(scene_from(scene_path), o);
  return isatty(STDIN_FILENO) ? vh::app::run_interactive(session) : vh::app::run_piped(session);
}

int cmd_run(const std::string& story_path, const std::string& scene, const std::string& out,
            std::optional<int> fps, std::optional<std::uint64_t> seed, int frames_every) {
  vh::runtime::Story story =
      story_path.empty() ? vh::runtime::demo_story() : vh::runtime::load_story_file(story_path);
  vh::runtime::RunOptions o;
  o.scene = scene;
  o.out_dir = out;
  o.fps = fps;
  o.seed = seed;
  o.frames_every = frames_every;
  o.on_narration = [](const vh::runtime::Narration& n) {
    std::cout << vh::runtime::format_narration(n) << "\n";
  };
  vh::runtime::RunSummary s = vh::runtime::run_story(story, o);
  std::printf("\n%.2f s simulated; tasks: %d done, %d failed; gaze shifts: %d deliberate, "
              "%d exogenous, %d idle\n",
              s.duration, s.stats.tasks_done, s.stats.tasks_failed, s.stats.gaze_shifts[0],
              s.stats.gaze_shifts[1], s.stats.gaze_shifts[2]);
  std::size_t frames = 0;
  for (const std::string& f : s.files) {
    if (f.find("/frames/") != std::string::npos) {
      ++frames;
      continue;
    }
    std::printf("wrote %s\n", f.c_str());
  }
  if (frames) std::printf("wrote %zu frames in %s/frames\n", frames, out.c_str());
  return 0;
}

int cmd_parse(const std::vector<std::string>& words, bool json, bool no_world,
              const std::string& scene_path) {
  std::optional<vh::world::World> world;
  vh::parser::Context ctx;
  vh::world::SceneDesc scene = scene_from(scene_path);
  for (const auto& a : scene.agents) ctx.agents.push_back(a.name);
  if (!ctx.agents.empty()) ctx.addressee = ctx.agents.front();
  if (!no_world) {
    world.emplace(scene);
    ctx.world = &*world;
  }
  vh::parser::Parser parser;
  bool any_error = false;
  auto one = [&](const std::string& text) {
    vh::parser::ParseResult r = parser.parse(text, ctx);
    nlohmann::json j = vh::parser::to_json(r, text);
    std::cout << (json ? j.dump() : j.dump(2)) << "\n";
    any_error = any_error || !r.ok();
  };
  if (!words.empty()) {
    std::string text;
    for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
    one(text);
  } else {
    std::string line;
    while (std::getline(std::cin, line)) one(line);
  }
  return any_error && !words.empty() ? kUsageError : 0;
}

int cmd_scene(const std::string& path) {
  vh::world::SceneDesc scene = scene_from(path);
  std::printf("scene '%s' (%s): %zu objects, %zu agents\n", scene.name.c_str(), scene.file.c_str(),
              scene.objects.size(), scene.agents.size());
  for (const auto& o : scene.objects)
    std::printf("  object %-16s %-10s %s\n", o.name.c_str(), o.category.c_str(),
                vh::world::to_string(o.shape.kind));
  for (const auto& a : scene.agents)
    std::printf("  agent  %-16s %.2f m tall at (%.2f, %.2f)\n", a.name.c_str(), a.height,
                a.position.x, a.position.z);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vhuman: virtual humans that take instructions in plain English.\n"
               "With no command, starts the REPL on the default scene (or reads one instruction\n"
               "per line when standard input is not a terminal)."};
  app.set_version_flag("--version", std::string("vhuman ") + VH_VERSION);
  std::string scene;
  int fps = 60;
  std::uint64_t seed = 1;
  app.add_option("--scene", scene, "scene JSON file (default: the built-in room)")->check(CLI::ExistingFile);
  app.add_option("--fps", fps, "simulation rate, ticks per second")->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed, "random seed");
  std::string data_dir;
  app.add_option("--data", data_dir,
                 "folder whose files replace the built-in data of the same name "
                 "(default_scene.json, lexicon.json, actions.json, gestures.json, demo.story)")
      ->check(CLI::ExistingDirectory);

  auto* run = app.add_subcommand("run", "run a storyboard (the built-in demo when none is given)");
  std::string story, out = "out";
  std::optional<int> run_fps;
  std::optional<std::uint64_t> run_seed;
  std::string run_scene;
  run->add_option("story", story, "storyboard file (.story)")->check(CLI::ExistingFile);
  run->add_option("--scene", run_scene, "scene JSON file, overriding the story's")->check(CLI::ExistingFile);
  run->add_option("--out", out, "output folder (created if missing)");
  run->add_option("--fps", run_fps, "simulation rate, overriding the story's")->check(CLI::Range(1, 1000));
  run->add_option("--seed", run_seed, "random seed, overriding the story's");
  int frames_every = 0;
  run->add_option("--frames", frames_every, "also write a PNG frame every N ticks into OUT/frames")
      ->check(CLI::Range(1, 1000000));

  auto* parse = app.add_subcommand("parse", "print the PARs for an instruction (or each stdin line)");
  std::vector<std::string> words;
  bool json = false, no_world = false;
  std::string parse_scene;
  parse->add_option("text", words, "the instruction");
  parse->add_flag("--json", json, "one JSON object per input line");
  parse->add_flag("--no-world", no_world, "parse without a scene; objects stay unresolved");
  parse->add_option("--scene", parse_scene, "scene to resolve objects in")->check(CLI::ExistingFile);

  auto* scene_cmd = app.add_subcommand("scene", "validate a scene file and print a summary");
  std::string scene_file;
  scene_cmd->add_option("file", scene_file, "scene JSON file (default: the built-in room)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return e.get_exit_code() == 0 ? code : kUsageError;
  }

  try {
    if (!data_dir.empty()) vh::data::set_override_dir(data_dir);
    if (*run) return cmd_run(story, run_scene.empty() ? scene : run_scene, out, run_fps, run_seed,
                                frames_every);
    if (*parse) return cmd_parse(words, json, no_world, parse_scene.empty() ? scene : parse_scene);
    if (*scene_cmd) return cmd_scene(scene_file.empty() ? scene : scene_file);
    return cmd_repl(scene, fps, seed);
  } catch (const vh::InputError& e) {
    std::cerr << e.what() << "\n";
    return kUsageError;
  } catch (const std::exception& e) {
    std::cerr << "vhuman: " << e.what() << "\n";
    return kRunError;
  }
}
