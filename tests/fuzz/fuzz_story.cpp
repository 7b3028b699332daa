// Fuzz target: vh::runtime::parse_story. Malformed storyboards throw
// vh::InputError; anything else escaping (another exception, a crash, a
// sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vh/base/diagnostic.h"
#include "vh/runtime/story.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    vh::runtime::Story story = vh::runtime::parse_story(text, "fuzz.story");
    (void)story.newcomers();
  } catch (const vh::InputError&) {
  }
  return 0;
}
