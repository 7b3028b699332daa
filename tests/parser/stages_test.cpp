// The stages of issue #14 on their own: normalised tokens, phrases ("X of the
// Y", part nouns, "the next room", compounds, rooms), clauses (purpose,
// verbless continuation, sentence-initial place phrases, third person) and the
// refusals (unsupported verbs, prompts, words that do not fit).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../parser/src/lexicon.h"
#include "../../parser/src/normalize.h"
#include "test_scene.h"
#include "vh/parser/parser.h"

namespace vh::parser {
namespace {

std::vector<std::string> normalized(const std::string& text) {
  std::vector<std::string> out;
  for (const Token& t : normalize(tokenize(text).tokens, Lexicon::builtin())) out.push_back(t.text);
  return out;
}

TEST(Normalize, DropsFillersAndSplitsRunTogetherVerbs) {
  EXPECT_EQ(normalized("um, pickup the cup, thank you"),
            (std::vector<std::string>{",", "pick", "up", "the", "cup", ","}));
  EXPECT_EQ(normalized("goto the door"), (std::vector<std::string>{"go", "to", "the", "door"}));
  // A split word keeps the typed word's span, so diagnostics still point at it.
  const std::vector<Token> t = normalize(tokenize("pickup it").tokens, Lexicon::builtin());
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].begin, 0u);
  EXPECT_EQ(t[1].end, 6u);
}

class Stages : public ::testing::Test {
 protected:
  Stages() : world_(testing::test_scene()) {
    ctx_.world = &world_;
    ctx_.agents = {"ava", "ben"};
    ctx_.addressee = "ava";
  }
  ParseResult parse(const std::string& text) { return parser_.parse(text, ctx_); }
  static bool says(const ParseResult& r, const std::string& part) {
    for (const Diagnostic& d : r.diagnostics)
      if (d.message.find(part) != std::string::npos) return true;
    return false;
  }
  world::World world_;
  Context ctx_;
  Parser parser_;
};

TEST_F(Stages, OfPhrasesNameTheWholeOrRefineThePart) {
  ParseResult r = parse("put the blue cup on the top of the shelf");
  ASSERT_TRUE(r.ok()) << r.diagnostics.size();
  EXPECT_EQ(r.pars[0].object(par::Role::Destination)->resolved, "shelf");
  r = parse("pick up the keys of the shelf");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pars[0].object(par::Role::Theme)->resolved, "keys");
}

TEST_F(Stages, RoomsAndTheNextRoomArePlaces) {
  ParseResult r = parse("enter the next room");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pars[0].action, "go");
  EXPECT_EQ(r.pars[0].object(par::Role::Destination)->category, "place");
  r = parse("turn on the lamp in the living room");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pars[0].object(par::Role::Theme)->resolved, "lamp");
}

TEST_F(Stages, LocomotionVerbsAndTurnIdioms) {
  ParseResult r = parse("exit the room and take a sharp right");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 2u);
  EXPECT_EQ(r.pars[0].action, "go");
  EXPECT_NE(r.pars[0].object(par::Role::Source), nullptr);
  EXPECT_EQ(r.pars[1].action, "turn");
  EXPECT_EQ(r.pars[1].direction, "right");
  ASSERT_TRUE(r.pars[1].angle_rad);
  EXPECT_LT(*r.pars[1].angle_rad, 0.0f);
  r = parse("take three steps back");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pars[0].action, "walk");
  EXPECT_EQ(r.pars[0].direction, "back");
  ASSERT_TRUE(r.pars[0].distance_m);
}

TEST_F(Stages, PurposeContinuationAndLeadingPlace) {
  ParseResult r = parse("walk to the table to pick up the red cup");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 2u);
  EXPECT_EQ(r.pars[1].action, "pick_up");
  EXPECT_TRUE(r.pars[1].queued);
  r = parse("go around the chair and through the door");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 2u);
  EXPECT_EQ(r.pars[1].action, "go");
  EXPECT_EQ(r.pars[1].object(par::Role::Path)->resolved, "door");
  r = parse("At the door, turn left.");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pars[0].object(par::Role::Destination)->resolved, "door");
}

TEST_F(Stages, ThirdPersonMotionDescriptionsGoToTheAddressee) {
  ParseResult r = parser_.parse("a person walks forward and waves", ctx_);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 2u);
  EXPECT_EQ(r.pars[0].agent, "ava");
  EXPECT_EQ(r.pars[0].action, "walk");
  EXPECT_EQ(r.pars[1].action, "wave");
}

TEST_F(Stages, MannerTemplatesAndComparatives) {
  ParseResult r = parse("faster");
  EXPECT_FALSE(r.ok());  // nothing asked before
  r = parse("walk like an old man to the door");
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.pars[0].manner.speed, 1.0f);
  r = parse("walk to the door");
  ASSERT_TRUE(r.ok());
  r = parse("a bit faster");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  EXPECT_EQ(r.pars[0].action, "walk");
  EXPECT_TRUE(r.pars[0].instead);
  EXPECT_GT(r.pars[0].manner.speed, 1.0f);
}

TEST_F(Stages, RefusalsNameTheWord) {
  ParseResult r = parse("slice the ball");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(says(r, "I know how to say 'slice' but I can't do it yet"));
  r = parse("Generate a motion of a person walking");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(says(r, "'Generate' reads like a prompt"));
  r = parse("walk to the door to the chair");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(says(r, "I understood 'walk to the door' but not 'to the chair'"));
  r = parse("walk to the tabel");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(says(r, "Did you mean 'table'?"));
  ASSERT_EQ(r.absent.size(), 1u);
  r = parse("heat the cup");
  EXPECT_FALSE(says(r, "'head'"));  // not a suggestion across word classes
}

}  // namespace
}  // namespace vh::parser
