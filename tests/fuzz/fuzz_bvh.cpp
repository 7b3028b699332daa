// Fuzz target: vh::io::parse_bvh. Malformed BVH throws vh::InputError;
// anything else escaping is a finding. A file that parses is written back with
// bvh_text, which must accept whatever the reader produced.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vh/io/bvh.h"
#include "vh/base/diagnostic.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    vh::io::BvhMotion m = vh::io::parse_bvh(text, "fuzz.bvh");
    if (m.fps > 0.0f) (void)vh::io::bvh_text(m.skeleton, m.frames, m.fps);
  } catch (const vh::InputError&) {
  }
  return 0;
}
