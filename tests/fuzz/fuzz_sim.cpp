// Fuzz target: a scene and a story, built into a World, a navigation mesh, a
// ray scene and a Simulation, run for a few ticks (vh::runtime::run_story
// with no outputs). The input is the scene's JSON, a line "---", then the
// story; with no such line, the whole input is a story on the default scene.
// A malformed scene or story throws vh::InputError; anything else escaping,
// or a crash, is a finding (a scene thinner than a navigation cell crashed
// Recast; a point at 1e20 made Embree abort).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "vh/base/diagnostic.h"
#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"
#include "vh/world/scene.h"

namespace {

// Ticks run per input: enough for cues at 0 to fire, a path to be planned and
// walked a little, a navmesh rebuilt after a removal; few enough that an
// input takes well under the 1 s libFuzzer allows.
constexpr std::uint64_t kTicks = 12;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find("\n---\n");
  try {
    // The scene names no file of its own: an OBJ mesh path would resolve
    // against the working folder, and is refused if it leaves it.
    const vh::world::SceneDesc scene = cut == std::string_view::npos
                                           ? vh::world::default_scene()
                                           : vh::world::parse_scene(input.substr(0, cut), "fuzz.json");
    const std::string_view story_text = cut == std::string_view::npos ? input : input.substr(cut + 5);
    vh::runtime::Story story = vh::runtime::parse_story(story_text, "fuzz.story");
    // A story's own `scene` line would read a file: the fuzzed scene is used.
    vh::runtime::RunOptions o;
    o.scene_desc = &scene;
    o.write_outputs = false;
    o.max_ticks = kTicks;
    (void)vh::runtime::run_story(story, o);
  } catch (const vh::InputError&) {
  }
  return 0;
}
