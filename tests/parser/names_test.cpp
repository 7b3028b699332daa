// Scene names typed as `:objects` lists them ("red_cup") name that object.
#include <gtest/gtest.h>

#include "vh/parser/parser.h"
#include "vh/world/scene.h"

namespace vh::parser {
namespace {

TEST(SceneNames, UnderscoredNamesResolveToTheirObject) {
  world::World w(world::default_scene());
  Context ctx;
  ctx.world = &w;
  ctx.agents = {"ava", "ben"};
  ctx.addressee = "ava";
  Parser p;
  for (const char* name : {"red_cup", "blue_cup", "crossing_light"}) {
    ParseResult r = p.parse(std::string("walk to the ") + name, ctx);
    ASSERT_TRUE(r.ok()) << name;
    ASSERT_EQ(r.pars.size(), 1u) << name;
    const par::ObjectRef* d = r.pars[0].object(par::Role::Destination);
    ASSERT_NE(d, nullptr) << name;
    EXPECT_EQ(d->resolved, name);
  }
  // A stray underscore is not a name.
  ParseResult r = p.parse("walk to the _ table", ctx);
  EXPECT_TRUE(r.pars.empty() || r.pars[0].object(par::Role::Destination) == nullptr ||
              r.pars[0].object(par::Role::Destination)->resolved == "table");
}

}  // namespace
}  // namespace vh::parser
