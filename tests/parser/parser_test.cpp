#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_scene.h"
#include "vh/parser/parser.h"
#include "vh/world/scene.h"

namespace vh::parser {
namespace {

using Severity = Diagnostic::Severity;

class ParserTest : public ::testing::Test {
 protected:
  ParserTest() : world_(testing::test_scene()) {
    ctx_.world = &world_;
    ctx_.agents = {"ava", "ben"};
    ctx_.addressee = "ava";
  }
  ParseResult parse(std::string_view text) { return parser_.parse(text, ctx_); }
  static bool has(const ParseResult& r, Severity s) {
    for (const Diagnostic& d : r.diagnostics)
      if (d.severity == s) return true;
    return false;
  }
  world::World world_;
  Context ctx_;
  Parser parser_;
};

TEST_F(ParserTest, WalkToTheTable) {
  ParseResult r = parse("walk to the table");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  const par::Par& p = r.pars[0];
  EXPECT_EQ(p.action, "walk");
  EXPECT_EQ(p.agent, "ava");
  ASSERT_NE(p.object(par::Role::Destination), nullptr);
  EXPECT_EQ(p.object(par::Role::Destination)->resolved, "table");
  EXPECT_EQ(p.object(par::Role::Destination)->text, "the table");
  EXPECT_EQ(p.mapping, "lexicon");
  EXPECT_FALSE(p.queued);
}

TEST_F(ParserTest, VocativeWithComma) {
  ParseResult r = parse("Ava, look at the red cup");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  EXPECT_EQ(r.pars[0].action, "look_at");
  EXPECT_EQ(r.pars[0].agent, "ava");
  const par::ObjectRef* t = r.pars[0].object(par::Role::Theme);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->resolved, "red_cup");
  EXPECT_EQ(t->category, "cup");
  EXPECT_EQ(t->adjectives, std::vector<std::string>{"red"});
}

TEST_F(ParserTest, VocativeWithColonAndManner) {
  ParseResult r = parse("ben: go to the door slowly");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  const par::Par& p = r.pars[0];
  EXPECT_EQ(p.agent, "ben");
  EXPECT_EQ(p.action, "go");
  EXPECT_EQ(p.object(par::Role::Destination)->resolved, "door");
  EXPECT_EQ(p.manner.words, std::vector<std::string>{"slowly"});
  EXPECT_LT(p.manner.speed, 1.0f);
  // Slow motion is Bound, not Sustained.
  EXPECT_GT(p.manner.effort.flow, std::fabs(p.manner.effort.time));
}

TEST_F(ParserTest, ThenQueuesTheSecondAction) {
  ParseResult r = parse("look at the ball and then walk to the chair");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 2u);
  EXPECT_EQ(r.pars[0].action, "look_at");
  EXPECT_EQ(r.pars[0].object(par::Role::Theme)->resolved, "ball");
  EXPECT_FALSE(r.pars[0].queued);
  EXPECT_EQ(r.pars[1].action, "walk");
  EXPECT_EQ(r.pars[1].object(par::Role::Destination)->resolved, "chair");
  EXPECT_TRUE(r.pars[1].queued);
  ParseResult r2 = parse("pick up the ball. after that, go to the door");
  ASSERT_EQ(r2.pars.size(), 2u);
  EXPECT_TRUE(r2.pars[1].queued);
}

TEST_F(ParserTest, PlainAndQueuesOnlyWhenResourcesOverlap) {
  ParseResult a = parse("walk to the door and watch the ball");
  ASSERT_EQ(a.pars.size(), 2u);
  EXPECT_FALSE(a.pars[1].queued);  // legs vs attention
  ParseResult b = parse("walk to the table and sit down");
  ASSERT_EQ(b.pars.size(), 2u);
  EXPECT_TRUE(b.pars[1].queued);  // both need the legs
}

TEST_F(ParserTest, QuestionsBecomeAnswerPars) {
  struct Case {
    const char* text;
    const char* kind;
    const char* theme;
  };
  for (const Case& c : {Case{"where is the red cup?", "where", "red_cup"},
                        Case{"what are you doing?", "what_doing", ""},
                        Case{"what are you looking at?", "what_looking_at", ""},
                        Case{"what are you holding?", "what_holding", ""},
                        Case{"what do you have?", "what_holding", ""},
                        Case{"what do you see?", "what_see", ""},
                        Case{"can you reach the keys?", "can_reach", "keys"},
                        Case{"who is there?", "who_is_there", ""}}) {
    ParseResult r = parse(c.text);
    ASSERT_TRUE(r.ok()) << c.text;
    ASSERT_EQ(r.pars.size(), 1u) << c.text;
    EXPECT_EQ(r.pars[0].action, "answer") << c.text;
    EXPECT_EQ(r.pars[0].purpose, c.kind) << c.text;
    if (*c.theme) {
      ASSERT_NE(r.pars[0].object(par::Role::Theme), nullptr) << c.text;
      EXPECT_EQ(r.pars[0].object(par::Role::Theme)->resolved, c.theme) << c.text;
    }
  }
}

TEST_F(ParserTest, AmbiguityAsksAndTheAnswerResolvesThePendingInstruction) {
  ParseResult q = parse("pick up the cup");
  EXPECT_FALSE(q.ok());
  EXPECT_TRUE(q.pars.empty());
  ASSERT_TRUE(has(q, Severity::Question));
  EXPECT_EQ(q.diagnostics.back().message, "Which cup: the red cup or the blue cup?");
  EXPECT_EQ(q.diagnostics.back().begin, 8u);  // "the cup"
  EXPECT_EQ(q.diagnostics.back().end, 15u);
  EXPECT_TRUE(parser_.pending());
  ParseResult a = parse("the red one");
  ASSERT_TRUE(a.ok());
  ASSERT_EQ(a.pars.size(), 1u);
  EXPECT_EQ(a.pars[0].action, "pick_up");
  EXPECT_EQ(a.pars[0].object(par::Role::Theme)->resolved, "red_cup");
  EXPECT_FALSE(parser_.pending());
  // "it" now refers to the red cup, "the other one" to the blue one.
  ParseResult it = parse("put it on the shelf");
  ASSERT_TRUE(it.ok());
  EXPECT_EQ(it.pars[0].object(par::Role::Theme)->resolved, "red_cup");
  ParseResult other = parse("look at the other one");
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other.pars[0].object(par::Role::Theme)->resolved, "blue_cup");
}

TEST_F(ParserTest, UnknownWordsAndMissingObjectsAreErrorsWithSuggestions) {
  ParseResult v = parse("wlak to the table");
  EXPECT_FALSE(v.ok());
  ASSERT_FALSE(v.diagnostics.empty());
  EXPECT_NE(v.diagnostics[0].message.find("'walk'"), std::string::npos) << v.diagnostics[0].message;
  EXPECT_EQ(v.diagnostics[0].begin, 0u);
  EXPECT_EQ(v.diagnostics[0].end, 4u);
  ParseResult n = parse("walk to the tabel");
  EXPECT_FALSE(n.ok());
  EXPECT_NE(n.diagnostics[0].message.find("'table'"), std::string::npos) << n.diagnostics[0].message;
  EXPECT_EQ(n.diagnostics[0].begin, 8u);
  ParseResult m = parse("pick up the green cup");
  EXPECT_FALSE(m.ok());
  EXPECT_NE(m.diagnostics[0].message.find("no green cup"), std::string::npos);
}

TEST_F(ParserTest, WithoutAWorldNothingIsResolved) {
  Context bare;
  Parser p;
  ParseResult r = p.parse("walk to the table", bare);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 1u);
  EXPECT_EQ(r.pars[0].object(par::Role::Destination)->category, "table");
  EXPECT_TRUE(r.pars[0].object(par::Role::Destination)->resolved.empty());
}

TEST_F(ParserTest, JsonOutputShape) {
  const std::string input = "walk to the tabel";
  const nlohmann::json j = to_json(parse(input), input);
  EXPECT_EQ(j["input"], input);
  ASSERT_TRUE(j["pars"].is_array());
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["severity"], "error");
  EXPECT_EQ(j["diagnostics"][0]["span"][0], 8);
  EXPECT_EQ(j["diagnostics"][0]["span"][1], 17);
}


TEST(DefaultScene, MilestoneSentences) {
  world::World w(world::default_scene());
  Context ctx;
  ctx.world = &w;
  ctx.agents = {"ava", "ben"};
  ctx.addressee = "ava";
  Parser p;
  struct Case {
    const char* text;
    const char* action;
    par::Role role;
    const char* object;
  };
  for (const Case& c : {Case{"walk to the table", "walk", par::Role::Destination, "table"},
                        Case{"Ava, look at the red cup", "look_at", par::Role::Theme, "red_cup"},
                        Case{"ben: go to the door slowly", "go", par::Role::Destination, "door"},
                        Case{"look at the traffic light", "look_at", par::Role::Theme, "crossing_light"},
                        Case{"watch the light", "watch", par::Role::Theme, "crossing_light"},
                        Case{"turn on the floor lamp", "turn_on", par::Role::Theme, "lamp"},
                        Case{"look at the picture", "look_at", par::Role::Theme, "painting"},
                        Case{"walk to the rug", "walk", par::Role::Destination, "rug"},
                        Case{"pick up the gold keys", "pick_up", par::Role::Theme, "keys"},
                        Case{"kick the football", "", par::Role::Theme, ""}}) {
    ParseResult r = p.parse(c.text, ctx);
    if (!*c.action) {
      EXPECT_FALSE(r.ok()) << c.text;
      continue;
    }
    ASSERT_TRUE(r.ok()) << c.text << (r.diagnostics.empty() ? "" : ": " + r.diagnostics[0].message);
    ASSERT_EQ(r.pars.size(), 1u) << c.text;
    EXPECT_EQ(r.pars[0].action, c.action) << c.text;
    ASSERT_NE(r.pars[0].object(c.role), nullptr) << c.text;
    EXPECT_EQ(r.pars[0].object(c.role)->resolved, c.object) << c.text;
  }
  ParseResult both = p.parse("look at the ball and then walk to the chair", ctx);
  ASSERT_EQ(both.pars.size(), 2u);
  EXPECT_TRUE(both.pars[1].queued);
}

TEST(Nearest, UsesTheAgentsBody) {
  world::SceneDesc scene = testing::test_scene();
  scene.objects.push_back(testing::object("armchair", "chair", {4.0f, 0.0f, 4.0f}, {0.8f, 0.9f, 0.8f}, {"soft"}));
  world::World w(scene);
  const int body = w.add_body("ava");
  const world::Capsule c{{3.5f, 0.2f, 3.5f}, {3.5f, 1.6f, 3.5f}, 0.2f};
  w.set_body(body, std::span<const world::Capsule>(&c, 1), 0);
  Context ctx;
  ctx.world = &w;
  ctx.agents = {"ava", "ben"};
  ctx.addressee = "ava";
  Parser p;
  ParseResult near = p.parse("walk to the nearest chair", ctx);
  ASSERT_TRUE(near.ok());
  EXPECT_EQ(near.pars[0].object(par::Role::Destination)->resolved, "armchair");
  ParseResult far = p.parse("walk to the farthest chair", ctx);
  ASSERT_TRUE(far.ok());
  EXPECT_EQ(far.pars[0].object(par::Role::Destination)->resolved, "chair");
  // Without a body, from where the scene puts the agent (as `vhuman parse`
  // reads a scene the REPL's agents have not moved in yet): ben starts at
  // (2, 0, 0), nearer the armchair once it is moved closer.
  scene.objects.back().position = {3.0f, 0.0f, 1.0f};
  world::World w2(scene);
  ctx.world = &w2;
  ParseResult ben = p.parse("ben, walk to the closest chair", ctx);
  ASSERT_TRUE(ben.ok());
  EXPECT_EQ(ben.pars[0].object(par::Role::Destination)->resolved, "armchair");
  // With neither a body nor a place in the scene, "nearest" cannot decide: ask.
  ctx.agents.push_back("cleo");
  ParseResult cleo = p.parse("cleo, walk to the closest chair", ctx);
  ASSERT_FALSE(cleo.ok());
  EXPECT_EQ(cleo.diagnostics.back().severity, Severity::Question);
  EXPECT_NE(cleo.diagnostics.back().message.find("Which chair"), std::string::npos);
}

TEST_F(ParserTest, StatesActAsAdjectives) {
  ParseResult r = parse("look at the red light");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.pars[0].object(par::Role::Theme)->resolved, "crossing_light");
}

TEST_F(ParserTest, CompletionsOfferVerbsAgentsAndObjects) {
  const std::vector<std::string> c = parser_.completions("b", ctx_);
  EXPECT_NE(std::find(c.begin(), c.end(), "ben"), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), "ball"), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), "blue cup"), c.end());
  const std::vector<std::string> p = parser_.completions("pick", ctx_);
  EXPECT_NE(std::find(p.begin(), p.end(), "pick up"), p.end());
  EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
}

TEST_F(ParserTest, SpansPointAtTheWordsAtFault) {
  const std::string text = "Ava, pick up the purple ball and wave";
  ParseResult r = parse(text);
  ASSERT_FALSE(r.ok());
  const Diagnostic& d = r.diagnostics[0];
  EXPECT_EQ(text.substr(d.begin, d.end - d.begin), "the purple ball");
}

TEST_F(ParserTest, ConditionsNameTheirSubjectAndState) {
  ParseResult r = parse("wait until the crossing light turns green and then cross the street");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.pars.size(), 2u);
  ASSERT_EQ(r.pars[0].conditions.size(), 1u);
  const par::Condition& c = r.pars[0].conditions[0];
  EXPECT_EQ(c.kind, par::ConditionKind::Until);
  EXPECT_EQ(c.text, "the crossing light turns green");
  EXPECT_EQ(c.subject, "crossing_light");
  EXPECT_EQ(c.value, "green");
  // Of the two lights (the lamp is also "light"), only one can turn green.
  ParseResult g = parse("cross the street when the light turns green");
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g.pars[0].conditions[0].subject, "crossing_light");
  EXPECT_EQ(g.pars[0].conditions[0].value, "green");
  ParseResult w = parse("when ben sits down, wave");
  ASSERT_TRUE(w.ok());
  ASSERT_EQ(w.pars[0].conditions.size(), 1u);
  EXPECT_EQ(w.pars[0].conditions[0].subject, "ben");
  EXPECT_TRUE(w.pars[0].conditions[0].value.empty());
  ParseResult u = parse("walk forward until you reach the door");
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u.pars[0].conditions[0].subject, "door");
  const nlohmann::json j = r.pars[0];
  EXPECT_EQ(j["conditions"][0]["subject"], "crossing_light");
  EXPECT_EQ(j["conditions"][0]["value"], "green");
}

}  // namespace
}  // namespace vh::parser

namespace vh::parser {
namespace {

// The first diagnostic's kind for each way an instruction can go wrong, so a
// caller can act on the kind instead of the message.
class DiagnosticCodes : public ::testing::Test {
 protected:
  DiagnosticCodes() : world_(testing::test_scene()) {
    ctx_.world = &world_;
    ctx_.agents = {"ava", "ben"};
    ctx_.addressee = "ava";
  }
  DiagnosticCode first(std::string_view text) {
    Parser parser;
    ParseResult r = parser.parse(text, ctx_);
    return r.diagnostics.empty() ? DiagnosticCode::Other : r.diagnostics.front().code;
  }
  world::World world_;
  Context ctx_;
};

TEST_F(DiagnosticCodes, NameTheKindOfEachProblem) {
  EXPECT_EQ(first("florb the table"), DiagnosticCode::UnknownWord);
  EXPECT_EQ(first("walk 5000 metres forward"), DiagnosticCode::Range);
  EXPECT_EQ(first("pick up the unicorn"), DiagnosticCode::Reference);
  EXPECT_EQ(first("pick up the cup"), DiagnosticCode::Ambiguous);  // a red and a blue cup
  EXPECT_EQ(first("zed, walk to the table"), DiagnosticCode::UnknownAgent);
  EXPECT_EQ(first("walk to the table or the lamp"), DiagnosticCode::Syntax);
  EXPECT_EQ(first("turn 30"), DiagnosticCode::Assumed);
  EXPECT_EQ(first(std::string(kMaxInputBytes + 1, 'a')), DiagnosticCode::Limit);
}

TEST_F(DiagnosticCodes, OnlyReferencesAndAmbiguityDependOnTheWorld) {
  EXPECT_TRUE(depends_on_world(DiagnosticCode::Reference));
  EXPECT_TRUE(depends_on_world(DiagnosticCode::Ambiguous));
  for (DiagnosticCode c : {DiagnosticCode::Syntax, DiagnosticCode::UnknownWord, DiagnosticCode::UnknownAgent,
                           DiagnosticCode::Range, DiagnosticCode::Limit, DiagnosticCode::Unsupported})
    EXPECT_FALSE(depends_on_world(c)) << to_string(c);
}

TEST_F(DiagnosticCodes, AppearInTheJson) {
  Parser parser;
  const std::string text = "florb the table";
  nlohmann::json j = to_json(parser.parse(text, ctx_), text);
  ASSERT_FALSE(j["diagnostics"].empty());
  EXPECT_EQ(j["diagnostics"][0]["code"], "unknown_word");
}

}  // namespace
}  // namespace vh::parser
