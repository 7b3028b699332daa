// vhuman: the command line. Exit codes: 0 success, 1 a failure while running
// (an output that could not be written), 2 a usage or input error.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bml_command.h"
#include "repl.h"
#include "live.h"
#include "serve.h"
#include "vh/data/embedded.h"
#include "vh/io/output_folder.h"
#include "vh/motion/gesture.h"
#include "vh/par/actionary.h"
#include "vh/parser/parser.h"
#include "vh/runtime/session.h"
#include "vh/runtime/story_runner.h"
#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace {

constexpr int kUsageError = 2;
constexpr int kRunError = 1;
// `vhuman test`: an expectation failed.
constexpr int kTestFailed = 1;

// A --seed value: CLI11 would wrap "-1" and saturate a number past 2^64 into
// a different seed without a word, so the text is read here, whole or refused.
std::uint64_t seed_value(const std::string& text) {
  std::uint64_t v = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || p != text.data() + text.size())
    throw vh::InputError({"--seed"}, "expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
  return v;
}

// --out is checked before the run, not when the outputs are written at its
// end: an empty path, or a file where a folder must be, is a usage error.
void check_out_dir(const std::string& out) {
  namespace fs = std::filesystem;
  if (out.empty()) throw vh::InputError({"--out"}, "expected a folder to write the outputs into, got ''");
  std::error_code ec;
  for (fs::path p = fs::path(out).lexically_normal(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      throw vh::InputError({"--out"}, "'" + p.string() + "' is a file; expected a folder (created if missing)" +
                                          (p == fs::path(out).lexically_normal() ? "" : " for '" + out + "'"));
    if (p == p.parent_path()) break;
  }
}

// Each file `--data DIR` replaces is loaded by its owner now, so a bad one is
// refused before anything runs (and before a REPL session is under way; the
// gestures, say, would otherwise be read at the first gesture).
void check_data_overrides() {
  for (std::string_view name : vh::data::names()) {
    if (vh::data::origin(name) == name) continue;  // not replaced
    if (name == "default_scene.json") vh::world::default_scene();
    else if (name == "demo.story") vh::runtime::demo_story();
    else if (name == "lexicon.json") vh::parser::load_lexicon();
    else if (name == "actions.json") vh::par::Actionary::builtin();
    else if (name == "gestures.json") vh::motion::GestureLibrary::builtin();
  }
}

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

// A progress bar on standard error, only on a terminal and only once a run has
// taken more than a second of wall time (it never reaches the outputs).
class Progress {
 public:
  Progress() : on_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
  void update(double t, double end) {
    if (!on_) return;
    auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    constexpr int kWidth = 30;
    double f = end > 0.0 ? std::clamp(t / end, 0.0, 1.0) : 0.0;
    int filled = static_cast<int>(f * kWidth);
    std::fprintf(stderr, "\r[%s%s] %6.1f / %.1f s", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), t, std::max(t, end));
    std::fflush(stderr);
    shown_ = true;
  }
  // Clears the bar before other output goes to the terminal.
  void clear() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  bool on_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
};

struct RunFlags {
  std::string scene, out = "out";
  std::optional<int> fps;
  std::optional<std::uint64_t> seed;
  int frames_every = 0;
  int sheet_every = 0;
};

vh::runtime::Story story_from(const std::string& path) {
  return path.empty() ? vh::runtime::demo_story() : vh::runtime::load_story_file(path);
}

int cmd_run(const std::string& story_path, const RunFlags& f) {
  check_out_dir(f.out);
  vh::runtime::Story story = story_from(story_path);
  vh::runtime::RunOptions o;
  o.scene = f.scene;
  o.out_dir = f.out;
  o.fps = f.fps;
  o.seed = f.seed;
  o.frames_every = f.frames_every;
  o.sheet_every = f.sheet_every;
  Progress progress;
  o.on_narration = [&](const vh::runtime::Narration& n) {
    progress.clear();
    std::cout << vh::runtime::format_narration(n) << std::endl;
  };
  o.on_progress = [&](double t, double end) { progress.update(t, end); };
  vh::runtime::RunSummary s = vh::runtime::run_story(story, o);
  progress.clear();
  std::printf("\n%.2f s simulated; tasks: %d done, %d failed; gaze shifts: %d deliberate, "
              "%d exogenous, %d idle\n",
              s.duration, s.stats.tasks_done, s.stats.tasks_failed, s.stats.gaze_shifts[0],
              s.stats.gaze_shifts[1], s.stats.gaze_shifts[2]);
  if (!s.expectations.empty()) {
    for (const auto& r : s.expectations)
      if (!r.passed) std::printf("%s\n", vh::runtime::format_failure(r).c_str());
    std::printf("expectations: %d passed, %d failed\n", s.passed(), s.failed());
  }
  std::size_t frames = 0;
  for (const std::string& file : s.files) {
    if (file.find("/frames/") != std::string::npos) {
      ++frames;
      continue;
    }
    std::printf("wrote %s\n", file.c_str());
  }
  if (frames) std::printf("wrote %zu frames in %s/frames\n", frames, f.out.c_str());
  return 0;
}

// Runs each story headless; prints every failed expectation, then one closing
// line. Exit 0 when none failed, 1 when one did, 2 when a story is malformed.
int cmd_test(const std::vector<std::string>& stories, const RunFlags& f) {
  int passed = 0, failed = 0;
  bool malformed = false;
  Progress progress;
  for (const std::string& path : stories) {
    try {
      vh::runtime::Story story = vh::runtime::load_story_file(path);
      vh::runtime::RunOptions o;
      o.scene = f.scene;
      o.fps = f.fps;
      o.seed = f.seed;
      o.write_outputs = false;
      o.on_progress = [&](double t, double end) { progress.update(t, end); };
      vh::runtime::RunSummary s = vh::runtime::run_story(story, o);
      progress.clear();
      for (const auto& r : s.expectations)
        if (!r.passed) {
          // Where to watch it: the page's replay opens at the time in its address.
          std::printf("%s\n  watch it: vhuman run %s --out OUT && vhuman serve --replay OUT, then "
                      "http://127.0.0.1:%d/#t=%.2f\n",
                      vh::runtime::format_failure(r).c_str(), path.c_str(), vh::app::kDefaultPort, r.at);
        }
      if (s.expectations.empty()) std::printf("%s: no expectations\n", path.c_str());
      passed += s.passed();
      failed += s.failed();
    } catch (const vh::InputError& e) {
      // On standard error, as every command reports bad input; the closing
      // line stays on standard output.
      progress.clear();
      std::fflush(stdout);
      std::fprintf(stderr, "%s\n", e.what());
      malformed = true;
    }
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  std::fflush(stdout);
  if (malformed) return kUsageError;
  return failed > 0 ? kTestFailed : 0;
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
  // What only a running scene checks (agent parameters, owned by the modules
  // that use them) is checked too: a scene this accepts, `run` accepts.
  vh::runtime::Simulation check(scene, vh::runtime::SimOptions{});
  // And the names `run` writes agents' motion under (AGENT.bvh).
  vh::io::OutputNames files;
  for (const auto& a : scene.agents)
    if (std::string problem = files.claim(a.name + ".bvh"); !problem.empty())
      throw vh::InputError(a.loc, "the agent cannot be written to its .bvh file: " + problem +
                                      "; expected a name unique in any case");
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
  std::string seed = "1";
  app.add_option("--scene", scene, "scene JSON file (default: the built-in room)")->check(CLI::ExistingFile);
  app.add_option("--fps", fps, "simulation rate, ticks per second")->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed, "random seed");
  std::string data_dir;
  app.add_option("--data", data_dir,
                 "folder whose files replace the built-in data of the same name "
                 "(default_scene.json, lexicon.json, actions.json, gestures.json, demo.story)")
      ->check(CLI::ExistingDirectory);

  auto* run = app.add_subcommand("run", "run a storyboard (the built-in demo when none is given)");
  std::string story;
  RunFlags rf;
  std::string run_scene;
  run->add_option("story", story, "storyboard file (.story)")->check(CLI::ExistingFile);
  run->add_option("--scene", run_scene, "scene JSON file, overriding the story's")->check(CLI::ExistingFile);
  run->add_option("--out", rf.out, "output folder (created if missing)");
  run->add_option("--fps", rf.fps, "simulation rate, overriding the story's")->check(CLI::Range(1, 1000));
  std::optional<std::string> run_seed, test_seed;
  run->add_option("--seed", run_seed, "random seed, overriding the story's");
  run->add_option("--frames", rf.frames_every, "also write a PNG frame every N ticks into OUT/frames")
      ->check(CLI::Range(1, 1000000));
  run->add_option("--sheet", rf.sheet_every, "also write OUT/sheet.png: a frame every N ticks, tiled")
      ->check(CLI::Range(1, 1000000));

  auto* test = app.add_subcommand("test", "run storyboards headless and check their expect lines");
  std::vector<std::string> test_stories;
  RunFlags tf;
  std::string test_scene;
  test->add_option("stories", test_stories, "storyboard files (.story)")->required()->check(CLI::ExistingFile);
  test->add_option("--scene", test_scene, "scene JSON file, overriding the stories'")->check(CLI::ExistingFile);
  test->add_option("--fps", tf.fps, "simulation rate, overriding the stories'")->check(CLI::Range(1, 1000));
  test->add_option("--seed", test_seed, "random seed, overriding the stories'");

  auto* parse = app.add_subcommand("parse", "print the PARs for an instruction (or each stdin line)");
  std::vector<std::string> words;
  bool json = false, no_world = false;
  std::string parse_scene;
  parse->add_option("text", words, "the instruction");
  parse->add_flag("--json", json, "one JSON object per input line");
  parse->add_flag("--no-world", no_world, "parse without a scene; objects stay unresolved");
  parse->add_option("--scene", parse_scene, "scene to resolve objects in")->check(CLI::ExistingFile);

  auto* serve = app.add_subcommand("serve", "the live 3D view: run a storyboard (or nothing scripted) in real time "
                                           "and serve it to a browser; the REPL stays on the terminal");
  vh::app::ServeOptions so;
  std::optional<std::string> serve_seed;
  std::string serve_scene;
  auto* serve_story =
      serve->add_option("story", so.story, "storyboard file (.story) to play; default: none")->check(CLI::ExistingFile);
  auto* serve_demo = serve->add_flag("--demo", so.demo, "play the built-in demo storyboard")->excludes(serve_story);
  serve->add_option("--replay", so.replay, "play back a finished run: the folder `vhuman run --out` wrote")
      ->check(CLI::ExistingDirectory)
      ->excludes(serve_story)
      ->excludes(serve_demo);
  serve->add_option("--scene", serve_scene, "scene JSON file, overriding the story's")->check(CLI::ExistingFile);
  serve->add_option("--port", so.port, "TCP port (default " + std::to_string(vh::app::kDefaultPort) + "; 0: any free one)")
      ->check(CLI::Range(0, 65535));
  serve->add_option("--host", so.host,
                    "address to listen on (default 127.0.0.1, this machine only; another is warned about)");
  serve->add_option("--fps", so.fps, "simulation rate, overriding the story's")->check(CLI::Range(1, 1000));
  serve->add_option("--seed", serve_seed, "random seed, overriding the story's");
  serve->add_option("--speed", so.speed, "simulated seconds per second, 0.25 to 4 (default 1)")
      ->check(CLI::Range(vh::app::kMinSpeed, vh::app::kMaxSpeed));
  serve->add_flag("--paused", so.paused, "start paused");
  so.three_dir = VH_THREE_DIR;
  serve->add_option("--three", so.three_dir, "folder of the npm package three (default: the build's, " VH_THREE_DIR ")");

  auto* scene_cmd = app.add_subcommand("scene", "validate a scene file and print a summary");
  std::string scene_file;
  scene_cmd->add_option("file", scene_file, "scene JSON file (default: the built-in room)");

  auto bml = vh::app::add_bml_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return e.get_exit_code() == 0 ? code : kUsageError;
  }

  try {
    if (run_seed) rf.seed = seed_value(*run_seed);
    if (test_seed) tf.seed = seed_value(*test_seed);
    const std::uint64_t repl_seed = seed_value(seed);
    if (!data_dir.empty()) {
      try {
        vh::data::set_override_dir(data_dir);
      } catch (const vh::data::DataFileError& e) {
        throw vh::InputError(vh::SourceLoc{e.path}, e.what());
      }
      check_data_overrides();
    }
    if (*run) {
      rf.scene = run_scene.empty() ? scene : run_scene;
      return cmd_run(story, rf);
    }
    if (*test) {
      tf.scene = test_scene.empty() ? scene : test_scene;
      return cmd_test(test_stories, tf);
    }
    if (*parse) return cmd_parse(words, json, no_world, parse_scene.empty() ? scene : parse_scene);
    if (*scene_cmd) return cmd_scene(scene_file.empty() ? scene : scene_file);
    if (*serve) {
      if (serve_seed) so.seed = seed_value(*serve_seed);
      so.scene = serve_scene.empty() ? scene : serve_scene;
      return vh::app::run_serve(so);
    }
    if (*bml->sub) return vh::app::run_bml_command(*bml, scene);
    return cmd_repl(scene, fps, repl_seed);
  } catch (const vh::InputError& e) {
    std::cerr << e.what() << "\n";
    return kUsageError;
  } catch (const std::exception& e) {
    std::cerr << "vhuman: " << e.what() << "\n";
    return kRunError;
  }
}
