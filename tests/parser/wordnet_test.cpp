// WordNet 3.0 fallbacks: unknown verbs reach Actionary actions through
// synonyms, glosses and hypernyms (keeping the manner their gloss names);
// unknown nouns reach scene categories.

#include <gtest/gtest.h>

#include "test_scene.h"
#include "vh/parser/parser.h"

namespace vh::parser {
namespace {

class WordNetTest : public ::testing::Test {
 protected:
  WordNetTest() : world_(testing::test_scene()) {
    ctx_.world = &world_;
    ctx_.agents = {"ava", "ben"};
    ctx_.addressee = "ava";
  }
  par::Par one(const std::string& text) {
    ParseResult r = parser_.parse(text, ctx_);
    EXPECT_TRUE(r.ok()) << text;
    EXPECT_EQ(r.pars.size(), 1u) << text;
    return r.pars.empty() ? par::Par{} : r.pars[0];
  }
  world::World world_;
  Context ctx_;
  Parser parser_;
};

TEST_F(WordNetTest, LeisurelyWalks) {
  for (const char* verb : {"stroll", "saunter", "amble"}) {
    const par::Par p = one(std::string(verb) + " to the door");
    EXPECT_EQ(p.action, "walk") << verb;
    EXPECT_EQ(p.mapping.rfind(std::string("wordnet:") + verb, 0), 0u) << p.mapping;
    EXPECT_LT(p.manner.effort.time, 0.0f) << verb;    // leisurely: sustained
    EXPECT_LT(p.manner.effort.weight, 0.0f) << verb;  // and light
    EXPECT_LT(p.manner.speed, 1.0f) << verb;
  }
}

TEST_F(WordNetTest, DashIsASuddenRun) {
  const par::Par p = one("dash to the chair");
  EXPECT_EQ(p.action, "run");
  EXPECT_GT(p.manner.effort.time, 0.3f);
  EXPECT_GT(p.manner.speed, 1.0f);
  EXPECT_EQ(p.object(par::Role::Destination)->resolved, "chair");
}

TEST_F(WordNetTest, GrabAndSnatchPickUp) {
  EXPECT_EQ(one("grab the ball").action, "pick_up");
  const par::Par s = one("snatch the ball");
  EXPECT_EQ(s.action, "pick_up");
  EXPECT_NE(s.mapping.find("wordnet:snatch"), std::string::npos);
  EXPECT_GT(s.manner.effort.time, 0.0f);  // "to grasp hastily"
}

TEST_F(WordNetTest, LookingVerbs) {
  EXPECT_EQ(one("glance at the lamp").action, "glance_at");
  for (const char* verb : {"peer", "stare", "gaze"}) {
    const par::Par p = one(std::string(verb) + " at the lamp");
    EXPECT_EQ(p.action, "look_at") << verb;
    EXPECT_EQ(p.object(par::Role::Theme)->resolved, "lamp") << verb;
    EXPECT_NE(p.mapping.find("wordnet"), std::string::npos) << verb;
  }
}

TEST_F(WordNetTest, InflectedUnknownVerbs) {
  EXPECT_EQ(one("ava strolled to the door").action, "walk");
  EXPECT_EQ(one("ben sprints to the door").action, "run");
}

TEST_F(WordNetTest, NounsReachSceneCategories) {
  // A scene with no synonyms, so only WordNet can bridge the words.
  world::SceneDesc scene = testing::test_scene();
  for (world::ObjectDesc& d : scene.objects) d.synonyms.clear();
  world::World bare(scene);
  Context ctx = ctx_;
  ctx.world = &bare;
  Parser p;
  ParseResult desk = p.parse("walk to the desk", ctx);
  ASSERT_TRUE(desk.ok());
  EXPECT_EQ(desk.pars[0].object(par::Role::Destination)->resolved, "table");
  EXPECT_NE(desk.pars[0].mapping.find("wordnet:desk→table"), std::string::npos);
  ParseResult beaker = p.parse("look at the red beaker", ctx);
  ASSERT_TRUE(beaker.ok());
  EXPECT_EQ(beaker.pars[0].object(par::Role::Theme)->resolved, "red_cup");
  ParseResult nothing = p.parse("look at the elephant", ctx);
  EXPECT_FALSE(nothing.ok());
}

TEST_F(WordNetTest, MugIsACup) {
  // The scene's own synonym.
  const par::Par p = one("pick up the blue mug");
  EXPECT_EQ(p.object(par::Role::Theme)->resolved, "blue_cup");
  EXPECT_EQ(p.object(par::Role::Theme)->category, "cup");
}

TEST_F(WordNetTest, UnrelatedVerbsStayUnknown) {
  for (const char* verb : {"photosynthesize the cup", "xyzzy the ball", "touch the lamp"}) {
    ParseResult r = parser_.parse(verb, ctx_);
    EXPECT_FALSE(r.ok()) << verb;
  }
}

// A cold start (under CTest each test runs in its own process) opens the
// database and maps on the first parse; how long that takes is
// bench_parser's BM_WordNetLoad, not a test's.
TEST_F(WordNetTest, FirstUseMapsOnAColdStart) {
  ParseResult r = parser_.parse("saunter to the lamp", ctx_);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  EXPECT_EQ(r.pars[0].action, "walk");
}

}  // namespace
}  // namespace vh::parser
