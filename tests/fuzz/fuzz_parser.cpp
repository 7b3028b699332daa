// Fuzz target: vh::parser::Parser::parse on the default scene. The input is
// split into lines, each parsed in turn by one Parser, so the dialogue state
// (pending questions, "it") is exercised too. parse() never throws on user
// text, so any exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vh/parser/parser.h"
#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace {

const vh::parser::Context& context() {
  static const vh::world::World world(vh::world::default_scene());
  static const vh::parser::Context ctx = [] {
    vh::parser::Context c;
    c.world = &world;
    for (const auto& a : vh::world::default_scene().agents) c.agents.push_back(a.name);
    c.addressee = c.agents.empty() ? std::string() : c.agents.front();
    return c;
  }();
  return ctx;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  vh::parser::Parser parser;
  // A leading byte 0x01 parses without a scene (--no-world).
  vh::parser::Context no_world;
  const vh::parser::Context* ctx = &context();
  if (!text.empty() && text.front() == '\x01') {
    no_world.agents = ctx->agents;
    no_world.addressee = ctx->addressee;
    ctx = &no_world;
    text.remove_prefix(1);
  }
  while (true) {
    std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    vh::parser::ParseResult r = parser.parse(line, *ctx);
    for (const auto& d : r.diagnostics)
      if (d.begin > d.end || d.end > line.size()) __builtin_trap();  // spans must lie in the input
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return 0;
}
