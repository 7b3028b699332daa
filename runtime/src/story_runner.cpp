#include "vh/runtime/story_runner.h"

#include <algorithm>
#include <cmath>

#include <cstdio>

#include "vh/io/file_output.h"
#include "vh/io/frame_renderer.h"

namespace vh::runtime {

world::SceneDesc load_story_scene(const std::string& scene) {
  if (scene.empty() || scene == "default") return world::default_scene();
  return world::load_scene_file(scene);
}

RunSummary run_story(const Story& story, const RunOptions& options) {
  world::SceneDesc scene = load_story_scene(options.scene.empty() ? story.scene : options.scene);
  for (const Cue& c : story.cues) {
    bool known = std::any_of(scene.agents.begin(), scene.agents.end(),
                             [&](const world::AgentDesc& a) { return a.name == c.agent; });
    if (!known) {
      std::string names;
      for (const auto& a : scene.agents) names += (names.empty() ? "" : ", ") + a.name;
      throw InputError(c.loc, "no agent named '" + c.agent + "' in the scene; it has: " + names);
    }
  }

  SimOptions so;
  so.fps = options.fps.value_or(story.fps.value_or(60));
  so.seed = options.seed.value_or(story.seed.value_or(1));
  so.trace_every = options.trace_every;
  Simulation sim(scene, so);

  // Frames go to their own folder, created once the story has proved valid.
  const std::string frames_dir = options.out_dir + "/frames";
  world::Aabb room = io::scene_bounds(sim.world());
  world::ViewBuffers view;
  RunSummary summary;
  auto render_frame = [&] {
    std::vector<glm::vec3> heads;
    for (const auto& a : sim.agents()) heads.push_back(a->body.eye());
    float aspect = static_cast<float>(options.frame_width) / static_cast<float>(options.frame_height);
    sim.rays().render(io::auto_camera(room, heads, aspect), options.frame_width,
                      options.frame_height, view);
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05llu.png", static_cast<unsigned long long>(sim.tick()));
    io::write_png(frames_dir + name, view);
    summary.files.push_back(frames_dir + name);
  };
  if (options.frames_every > 0) io::ensure_directory(frames_dir);

  auto flush = [&] {
    for (const Narration& n : sim.take_narration())
      if (options.on_narration) options.on_narration(n);
  };
  const double last_cue = story.cues.empty() ? 0.0 : story.cues.back().t;
  const double half_tick = 0.5 / so.fps;
  std::size_t next = 0;
  while (true) {
    while (next < story.cues.size() && story.cues[next].t <= sim.time() + half_tick) {
      sim.instruct(story.cues[next].instruction, story.cues[next].agent);
      ++next;
    }
    flush();
    if (story.end) {
      if (sim.time() + half_tick >= *story.end) break;
    } else if (next == story.cues.size() && sim.idle() && sim.time() >= last_cue) {
      break;
    } else if (next == story.cues.size() && sim.time() > last_cue + options.idle_limit_s) {
      break;
    }
    if (options.frames_every > 0 && sim.tick() % static_cast<std::uint64_t>(options.frames_every) == 0)
      render_frame();
    sim.step();
  }
  flush();

  io::ensure_directory(options.out_dir);
  summary.duration = sim.time();
  summary.stats = sim.stats();
  std::string trace = options.out_dir + "/trace.json";
  sim.write_trace(trace);
  summary.files.push_back(trace);
  return summary;
}

}  // namespace vh::runtime
