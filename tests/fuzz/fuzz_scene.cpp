// Fuzz target: vh::world::parse_scene. Malformed scene files throw
// vh::InputError; anything else escaping is a finding. The scene is only
// parsed and validated: building a World could read OBJ files the input names.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vh/base/diagnostic.h"
#include "vh/world/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)vh::world::parse_scene(text, "fuzz.json");
  } catch (const vh::InputError&) {
  }
  return 0;
}
