// Manner words → Effort and speed (docs/manner.md).
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_scene.h"
#include "vh/parser/parser.h"

namespace vh::parser {
namespace {

TEST(Manner, UnknownWordsAreNeutral) {
  const par::Manner m = parse_manner("flibbertigibbet");
  EXPECT_TRUE(m.words.empty());
  EXPECT_EQ(m.effort, par::Effort{});
  EXPECT_FLOAT_EQ(m.speed, 1.0f);
}

TEST(Manner, SlowIsBoundNotSustained) {
  const par::Manner m = parse_manner("slowly");
  EXPECT_LT(m.speed, 1.0f);
  EXPECT_GT(m.effort.flow, 0.0f);
  EXPECT_GT(m.effort.flow, std::fabs(m.effort.time));
}

TEST(Manner, IntensifiersScale) {
  const float plain = parse_manner("slowly").speed;
  const float very = parse_manner("very slowly").speed;
  const float bit = parse_manner("a bit slowly").speed;
  const float very_very = parse_manner("very very slowly").speed;
  EXPECT_LT(very, plain);
  EXPECT_LT(very_very, very);
  EXPECT_GT(bit, plain);
  EXPECT_LT(bit, 1.0f);
  EXPECT_GT(parse_manner("very quickly").effort.time, parse_manner("quickly").effort.time);
  EXPECT_EQ(parse_manner("very slowly").words, std::vector<std::string>{"very slowly"});
}

TEST(Manner, CombinationAddsShiftsAndMultipliesSpeeds) {
  const par::Manner a = parse_manner("slowly");
  const par::Manner b = parse_manner("carefully");
  const par::Manner ab = parse_manner("slowly and carefully");
  EXPECT_EQ(ab.words, (std::vector<std::string>{"slowly", "carefully"}));
  EXPECT_NEAR(ab.effort.flow, std::min(1.0f, a.effort.flow + b.effort.flow), 1e-5f);
  EXPECT_NEAR(ab.effort.time, a.effort.time + b.effort.time, 1e-5f);
  EXPECT_NEAR(ab.speed, a.speed * b.speed, 1e-5f);
  // Opposites cancel.
  const par::Manner opp = parse_manner("slowly quickly");
  EXPECT_LT(std::fabs(opp.effort.time), std::fabs(parse_manner("quickly").effort.time));
}

TEST(Manner, LmaExamplesFromTheSeed) {
  // A playful child: free, indirect abandon.
  const par::Effort play = parse_manner("playfully").effort;
  EXPECT_LT(play.flow, -0.5f);
  EXPECT_LT(play.space, -0.5f);
  // An aggressor: strong, direct, sudden.
  const par::Effort aggr = parse_manner("aggressively").effort;
  EXPECT_GT(aggr.weight, 0.5f);
  EXPECT_GT(aggr.space, 0.5f);
  EXPECT_GT(aggr.time, 0.5f);
  EXPECT_EQ(par::describe(aggr), "Direct Strong Sudden");
  // A soldier: bound, sustained strides.
  const par::Effort soldier = parse_manner("like a soldier").effort;
  EXPECT_GT(soldier.flow, 0.5f);
  EXPECT_LT(soldier.time, -0.25f);
  // Leisurely: light and sustained.
  const par::Effort leisure = parse_manner("leisurely").effort;
  EXPECT_LT(leisure.time, 0.0f);
  EXPECT_LT(leisure.weight, 0.0f);
}

TEST(Manner, EffortWordsAndPhrases) {
  EXPECT_GT(parse_manner("with strong weight").effort.weight, 0.5f);
  EXPECT_LT(parse_manner("with a light touch").effort.weight, -0.5f);
  EXPECT_GT(parse_manner("with sudden time").effort.time, 0.5f);
  EXPECT_LT(parse_manner("with free flow").effort.flow, -0.5f);
  EXPECT_GT(parse_manner("in a careful way").effort.flow, 0.5f);
  EXPECT_LT(parse_manner("in a lazy manner").effort.time, 0.0f);
  EXPECT_GT(parse_manner("as fast as you can").speed, 1.9f);
}

TEST(Manner, DefaultEffortIsTheBase) {
  const par::Effort base{0.5f, 0.5f, 0.0f, -0.2f};
  const par::Manner m = parse_manner("lightly", base);
  EXPECT_NEAR(m.effort.space, 0.5f, 1e-5f);
  EXPECT_NEAR(m.effort.weight, 0.5f - 0.8f, 1e-5f);
  EXPECT_NEAR(m.effort.flow, -0.2f, 1e-5f);
  EXPECT_EQ(parse_manner("", base).effort, base);
  // Through the parser: the agent's personality shifted by the words.
  world::World w(testing::test_scene());
  Context ctx;
  ctx.world = &w;
  ctx.agents = {"ava", "ben"};
  ctx.agent_effort["ben"] = {0.0f, 0.6f, 0.3f, 0.0f};
  Parser p;
  ParseResult r = p.parse("ben, walk gently to the door", ctx);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  EXPECT_NEAR(r.pars[0].manner.effort.weight, 0.6f - 0.7f, 1e-5f);
  EXPECT_NEAR(r.pars[0].manner.effort.time, 0.3f - 0.4f, 1e-5f);
  ParseResult plain = p.parse("ben, wave", ctx);
  EXPECT_EQ(plain.pars[0].manner.effort, ctx.agent_effort["ben"]);
}

TEST(Manner, TableIsLargeAndInRange) {
  std::ifstream in(std::string(VH_SOURCE_DIR) + "/data/lexicon.json");
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const nlohmann::json lex = nlohmann::json::parse(ss.str());
  ASSERT_GE(lex["manner"].size(), 60u);
  for (const nlohmann::json& m : lex["manner"]) {
    const std::string phrase = m["phrase"];
    for (const char* f : {"space", "weight", "time", "flow"}) {
      const float v = m["effort"].value(f, 0.0f);
      EXPECT_GE(v, -1.0f) << phrase;
      EXPECT_LE(v, 1.0f) << phrase;
    }
    EXPECT_GT(m["speed"].get<float>(), 0.0f) << phrase;
    EXPECT_LE(m["speed"].get<float>(), 3.0f) << phrase;
    // Every entry is reachable by its own words.
    EXPECT_FALSE(parse_manner(phrase).words.empty()) << phrase;
  }
  // Every documented phrase is in docs/manner.md.
  std::ifstream doc(std::string(VH_SOURCE_DIR) + "/docs/manner.md");
  ASSERT_TRUE(doc);
  std::stringstream ds;
  ds << doc.rdbuf();
  for (const nlohmann::json& m : lex["manner"])
    EXPECT_NE(ds.str().find("| " + m["phrase"].get<std::string>() + " |"), std::string::npos) << m["phrase"];
}

}  // namespace
}  // namespace vh::parser
