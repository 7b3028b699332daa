#include "bml_command.h"

#include <charconv>
#include <cstdio>
#include <iostream>

#include "vh/io/output_folder.h"
#include "vh/runtime/bml.h"
#include "vh/runtime/simulation.h"
#include "vh/world/scene.h"

namespace vh::app {
namespace {

constexpr int kRefused = 1;
constexpr int kUsageError = 2;

// Warnings after which a block did not run as asked.
bool refusal(const io::BmlFeedback& f) {
  return f.kind == io::BmlFeedback::Kind::Warning &&
         (f.type == "failed" || f.type == "constraint" || f.type == "unknown_character" ||
          f.type == "duplicate_block" || f.type == "required");
}

}  // namespace

std::unique_ptr<BmlCommand> add_bml_command(CLI::App& app) {
  auto c = std::make_unique<BmlCommand>();
  c->sub = app.add_subcommand("bml", "realize BML 1.0 blocks and print their feedback");
  c->sub->add_option("files", c->files, "BML files (.xml), each one <bml> block, posted in order at 0 s")
      ->required()
      ->check(CLI::ExistingFile);
  c->sub->add_option("--out", c->out, "also write trace.json and each speaker's AGENT.wav into this folder (created if missing)");
  c->sub->add_option("--scene", c->scene, "scene JSON file (default: the built-in room)")->check(CLI::ExistingFile);
  c->sub->add_option("--character", c->character, "the agent of blocks with no characterId (default: the first)");
  c->sub->add_option("--fps", c->fps, "simulation rate, ticks per second")->check(CLI::Range(1, 1000));
  c->sub->add_option("--seed", c->seed, "random seed");
  return c;
}

int run_bml_command(const BmlCommand& c, const std::string& global_scene) {
  std::uint64_t seed = 0;
  auto [p, ec] = std::from_chars(c.seed.data(), c.seed.data() + c.seed.size(), seed);
  if (c.seed.empty() || ec != std::errc() || p != c.seed.data() + c.seed.size())
    throw InputError({"--seed"}, "expected a whole number from 0 to 18446744073709551615, got '" + c.seed + "'");
  // Every file is read before anything runs; all their errors are printed.
  std::vector<runtime::BmlBlock> blocks;
  bool malformed = false;
  for (const std::string& f : c.files) {
    try {
      blocks.push_back(runtime::load_bml_file(f));
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      malformed = true;
    }
  }
  if (malformed) return kUsageError;
  const std::string scene_path = c.scene.empty() ? global_scene : c.scene;
  world::SceneDesc scene = scene_path.empty() ? world::default_scene() : world::load_scene_file(scene_path);
  std::optional<io::OutputFolder> folder;
  if (!c.out.empty()) folder.emplace(c.out);
  runtime::SimOptions o;
  o.fps = c.fps;
  o.seed = seed;
  runtime::Simulation sim(scene, o);
  if (!c.character.empty() && !sim.agent(c.character))
    throw InputError({"--character"}, "no agent named '" + c.character + "' in the scene");
  runtime::BmlRealizer& bml = sim.bml();
  std::size_t printed = 0;
  auto print = [&] {
    for (; printed < bml.feedback().size(); ++printed) std::cout << io::to_xml(bml.feedback()[printed]) << "\n";
  };
  for (runtime::BmlBlock& b : blocks) bml.post(std::move(b), c.character);
  print();
  // Blocks start at the first tick; the run ends when every agent is idle.
  do {
    sim.step();
    print();
  } while (!sim.idle() && sim.time() < c.limit_s);
  bool refused = false;
  for (const io::BmlFeedback& f : bml.feedback()) refused = refused || refusal(f);
  if (folder) {
    sim.write_trace(folder->path("trace.json"));
    // Each speaker's voice, from 0 s to the end of the last line.
    for (const auto& [agent, samples] : bml.audio())
      runtime::BmlRealizer::write_wav(folder->path(agent + ".wav"), bml.audio_rate(), samples);
    folder->commit();
    std::cout << "wrote " << c.out << "/trace.json\n";
    for (const auto& [agent, samples] : bml.audio()) std::cout << "wrote " << c.out << "/" << agent << ".wav\n";
  }
  std::cout << std::flush;
  return refused ? kRefused : 0;
}

}  // namespace vh::app
