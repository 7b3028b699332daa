#include "vh/world/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace vh::world {
namespace {

const std::string kData = std::string(VH_SOURCE_DIR) + "/tests/world/data/";

// A scene whose only object (or agent) is `json`, alone on line 3 from column 1,
// so a value's column is its index in `json` plus one.
std::string one_object(const std::string& json) { return "{\n  \"objects\": [\n" + json + "\n  ]\n}\n"; }
std::string one_agent(const std::string& json) { return "{\n  \"agents\": [\n" + json + "\n  ]\n}\n"; }

struct BadScene {
  const char* name;
  std::string text;
  int line;
  int column;
  const char* expected;  // part of the message
};

void PrintTo(const BadScene& s, std::ostream* os) { *os << s.name; }

// Runs parse_scene on `text` and checks it throws InputError at line:column
// with a message containing `expected`.
void expect_error_at(const std::string& text, int line, int column, const std::string& expected) {
  try {
    parse_scene(text, "bad.json");
    ADD_FAILURE() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, "bad.json");
    EXPECT_EQ(e.loc().line, line) << e.what();
    EXPECT_EQ(e.loc().column, column) << e.what();
    EXPECT_NE(e.message().find(expected), std::string::npos) << e.what() << "\nwanted: " << expected;
    EXPECT_EQ(std::string(e.what()), e.loc().str() + ": error: " + e.message());
  }
}

// ---- Invalid inputs first -------------------------------------------------

const BadScene kBadScenes[] = {
  {"UnknownShape", one_object(R"json({"name": "crate", "shape": "cube", "size": [1, 1, 1], "position": [0, 0, 0]})json"), 3, 28,
   "unknown shape \"cube\"; expected \"box\", \"sphere\", \"cylinder\", \"capsule\" or \"mesh\""},
  {"MisspelledShapeSuggests", one_object(R"json({"name": "crate", "shape": "sphre", "size": [1, 1, 1], "position": [0, 0, 0]})json"), 3, 28,
   "unknown shape \"sphre\" (did you mean \"sphere\"?)"},
  {"NegativeSize", one_object(R"json({"name": "crate", "shape": "box", "size": [1, -0.5, 1], "position": [0, 0, 0]})json"), 3, 47,
   "expected a positive number for \"size\"[1], got -0.5"},
  {"ZeroSize", one_object(R"json({"name": "crate", "shape": "box", "size": [0, 1, 1], "position": [0, 0, 0]})json"), 3, 44,
   "expected a positive number for \"size\"[0], got 0"},
  {"HugeSize", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 5000], "position": [0, 0, 0]})json"), 3, 50,
   "expected a positive number of at most 1000 (metres) for \"size\"[2], got 5000"},
  {"NegativeSphereDiameter", one_object(R"json({"name": "crate", "shape": "sphere", "size": -1, "position": [0, 0, 0]})json"), 3, 46,
   "expected a positive number for \"size\", got -1"},
  {"OneNumberSizeOnlyForSpheres", one_object(R"json({"name": "crate", "shape": "box", "size": 2, "position": [0, 0, 0]})json"), 3, 43,
   "expected an array of 3 numbers [x, y, z] for \"size\", got 2"},
  {"SizeWithTwoNumbers", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 2], "position": [0, 0, 0]})json"), 3, 43,
   "expected 3 numbers [x, y, z] for \"size\", got 2"},
  {"UnequalSphereAxes", one_object(R"json({"name": "crate", "shape": "sphere", "size": [0.2, 0.3, 0.2], "position": [0, 0, 0]})json"), 3, 52,
   "expected the same diameter as \"size\"[0] for a sphere for \"size\"[1], got 0.3"},
  {"CylinderNotRound", one_object(R"json({"name": "crate", "shape": "cylinder", "size": [0.2, 1, 0.3], "position": [0, 0, 0]})json"), 3, 57,
   "for \"size\"[2], got 0.3"},
  {"CapsuleShorterThanWide", one_object(R"json({"name": "crate", "shape": "capsule", "size": [0.4, 0.3, 0.4], "position": [0, 0, 0]})json"), 3, 53,
   "expected a capsule height of at least its diameter \"size\"[0] for \"size\"[1], got 0.3"},
  {"StringWhereNumberExpected", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "yaw": "90"})json"), 3, 84,
   "expected a number for \"yaw\", got \"90\""},
  {"BooleanWhereNumberExpected", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, true, 0]})json"), 3, 70,
   "expected a number for \"position\"[1], got true"},
  {"YawOutOfRange", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "yaw": 720})json"), 3, 84,
   "expected an angle between -360 and 360 (degrees) for \"yaw\", got 720"},
  {"NumberTooLargeForAFloat", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 1e300, 0]})json"), 3, 70,
   "expected a number between -10000 and 10000 (metres) for \"position\"[1], got 1e300"},
  {"NumberThatOverflowsToInfinity", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 1e999]})json"), 3, 73,
   "expected a finite number, got 1e999"},
  {"NegativeInfinity", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "yaw": -1e999})json"), 3, 84,
   "expected a finite number, got -1e999"},
  {"ArrayWhereStringListExpected", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "synonyms": "mug"})json"), 3, 89,
   "expected an array for \"synonyms\", got \"mug\""},
  {"NumberWhereStringExpected", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "category": 7})json"), 3, 89,
   "expected a string for \"category\", got 7"},
  {"ObjectWhereStringExpected", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "adjectives": [{"red": 1}]})json"), 3, 92,
   "expected a string for \"adjectives\"[0], got an object"},
  {"NameWithSpace", one_object(R"json({"name": "red crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0]})json"), 3, 10,
   "expected a name of letters, digits and '_' that starts with a letter for \"name\", got \"red crate\""},
  {"UnknownKeySuggests", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "colour": "red"})json"), 3, 77,
   "unknown key \"colour\" in object \"crate\" (did you mean \"color\"?)"},
  {"UnknownKeyListsKeys", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "weight": 3})json"), 3, 77,
   "unknown key \"weight\" in object \"crate\"; expected one of \"name\", \"category\""},
  {"MissingRequiredKey", one_object(R"json({"name": "crate", "size": [1, 1, 1], "position": [0, 0, 0]})json"), 3, 1,
   "missing required key \"shape\" in object \"crate\""},
  {"MissingName", one_object(R"json({"shape": "box", "size": [1, 1, 1], "position": [0, 0, 0]})json"), 3, 1,
   "missing required key \"name\" in \"objects\"[0]"},
  {"StateValueNotAmongValues", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "state": {"name": "power", "values": ["off", "on"], "value": "dim"}})json"), 3, 138,
   "expected one of \"off\" or \"on\" for \"state\".\"value\", got \"dim\""},
  {"StateWithoutValues", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "state": {"name": "power", "values": []}})json"), 3, 114,
   "expected a non-empty array of state values for \"state\".\"values\""},
  {"StateValueTwice", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "state": {"name": "power", "values": ["off", "on", "off"]}})json"), 3, 128,
   "duplicate state value \"off\""},
  {"UnknownFlagSuggests", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "flags": ["movable", "grabbable"]})json"), 3, 98,
   "unknown flag \"grabbable\" for \"flags\"[1] (did you mean \"graspable\"?)"},
  {"StaticAndMovable", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "flags": ["static", "movable"]})json"), 3, 97,
   "flag \"movable\" contradicts"},
  {"FlagTwice", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "flags": ["support", "support"]})json"), 3, 98,
   "duplicate flag \"support\""},
  {"UnknownColourSuggests", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "color": "redd"})json"), 3, 86,
   "unknown colour \"redd\" for \"color\" (did you mean \"red\"?)"},
  {"ColourComponentOutOfRange", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "color": [1.2, 0, 0]})json"), 3, 87,
   "expected a number in [0, 1] for \"color\"[0], got 1.2"},
  {"MeshKeyOnABox", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "mesh": "chair.obj"})json"), 3, 77,
   "unexpected key \"mesh\" in object \"crate\": shape is \"box\""},
  {"MeshShapeWithoutFile", one_object(R"json({"name": "crate", "shape": "mesh", "size": [1, 1, 1], "position": [0, 0, 0]})json"), 3, 1,
   "missing required key \"mesh\" in object \"crate\""},
  {"UnreadableMesh", one_object(R"json({"name": "crate", "shape": "mesh", "size": [1, 1, 1], "position": [0, 0, 0], "mesh": "no_such_mesh.obj"})json"), 3, 86,
   "cannot use mesh \"no_such_mesh.obj\""},
  {"ReservedSiteName", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "sites": {"grasp": [0, 1, 0], "centre": [0, 0.5, 0]}})json"), 3, 107,
   "site name \"centre\" is reserved"},
  {"SiteNotAPoint", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "sites": {"grasp": 1}})json"), 3, 96,
   "expected an array of 3 numbers [x, y, z] for \"sites\".\"grasp\", got 1"},
  {"KeyGivenTwice", one_object(R"json({"name": "crate", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0], "name": "box2"})json"), 3, 77,
   "duplicate key \"name\" (first given at bad.json:3:2)"},
  {"AgentTooTall", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "height": 3})json"), 3, 50,
   "expected a height in metres strictly between 0.5 and 2.5 for \"height\", got 3"},
  {"AgentHeightLowerBoundIsExclusive", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "height": 0.5})json"), 3, 50,
   "strictly between 0.5 and 2.5 for \"height\", got 0.5"},
  {"AgentHeightUpperBoundIsExclusive", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "height": 2.5})json"), 3, 50,
   "strictly between 0.5 and 2.5 for \"height\", got 2.5"},
  {"EffortOutOfRange", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "effort": {"space": 0.5, "time": 1.5}})json"), 3, 73,
   "expected a number in [-1, 1] for \"effort\".\"time\", got 1.5"},
  {"EffortBelowRange", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "effort": {"weight": -1.01}})json"), 3, 61,
   "expected a number in [-1, 1] for \"effort\".\"weight\", got -1.01"},
  {"UnknownEffortFactorSuggests", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "effort": {"spaec": 0.5}})json"), 3, 51,
   "unknown key \"spaec\" in \"effort\" (did you mean \"space\"?)"},
  {"ParamNotANumber", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "params": {"distractibility": "high"}})json"), 3, 70,
   "expected a number for \"params\".\"distractibility\", got \"high\""},
  {"HeadingNotANumber", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "heading": [90]})json"), 3, 51,
   "expected a number for \"heading\", got an array"},
  {"AgentMissingPosition", one_agent(R"json({"name": "ava", "height": 1.7})json"), 3, 1,
   "missing required key \"position\" in agent \"ava\""},
  {"UnknownAgentKeySuggests", one_agent(R"json({"name": "ava", "position": [0, 0, 0], "hieght": 1.7})json"), 3, 40,
   "unknown key \"hieght\" in agent \"ava\" (did you mean \"height\"?)"},
};

class BadSceneTest : public testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, ThrowsAtTheOffendingValue) {
  const BadScene& s = GetParam();
  expect_error_at(s.text, s.line, s.column, s.expected);
}

INSTANTIATE_TEST_SUITE_P(Scene, BadSceneTest, testing::ValuesIn(kBadScenes),
                         [](const testing::TestParamInfo<BadScene>& info) { return info.param.name; });

TEST(SceneSyntax, MissingCommaPointsAtTheNextKey) {
  expect_error_at("{\n  \"name\": \"x\"\n  \"objects\": []\n}\n", 3, 3,
                  "invalid JSON: syntax error while parsing object - unexpected string literal; expected '}'");
}

TEST(SceneSyntax, TrailingCommaPointsAtTheBracket) {
  expect_error_at("{\n  \"objects\": [\n    {\"name\": \"a\"},\n  ]\n}\n", 4, 3, "invalid JSON");
}

TEST(SceneSyntax, TruncatedFilePointsAtTheEnd) {
  expect_error_at("{\n  \"objects\": [", 2, 15, "unexpected end of input");
}

TEST(SceneSyntax, EmptyFile) { expect_error_at("", 1, 1, "unexpected end of input"); }

TEST(SceneSyntax, BadEscapePointsAtTheEscape) {
  expect_error_at("{\"name\": \"a\\qb\"}", 1, 13, "forbidden character after backslash");
}

TEST(SceneSyntax, BadLiteralPointsWhereItWentWrong) {
  expect_error_at("{\n  \"name\": tru\n}", 2, 14, "invalid literal");
}

TEST(SceneSyntax, TopLevelMustBeAnObject) {
  expect_error_at("[1, 2]", 1, 1, "expected an object for the scene file, got an array");
}

TEST(SceneSyntax, UnknownTopLevelKeySuggests) {
  expect_error_at("{\n  \"objets\": []\n}", 2, 3, "unknown key \"objets\" in the scene (did you mean \"objects\"?)");
}

TEST(SceneSyntax, ObjectsMustBeAnArray) {
  expect_error_at("{\n  \"objects\": {}\n}", 2, 14, "expected an array for \"objects\", got an object");
}

TEST(SceneSyntax, DeepNestingIsRefusedNotRecursedInto) {
  // Valid JSON, but 301 levels deep. The scene object is level 0 and the n-th
  // '[' (level n) is at byte 11 + n, so level 257 is refused at column 269.
  std::string text = "{\"objects\": " + std::string(300, '[') + std::string(300, ']') + "}";
  expect_error_at(text, 1, 269, "expected at most 256 nested arrays or objects");
}

// Corrupting the default scene one edit at a time must only ever produce a scene
// or an InputError placed inside the text: never a crash or another exception.
TEST(SceneSyntax, CorruptedFilesGiveLocatedErrorsOnly) {
  std::ifstream in(std::string(VH_SOURCE_DIR) + "/data/default_scene.json");
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(original.size(), 1000u);
  const std::string alphabet = "{}[],:\"-.0123456789eE \ntruefalsnl\\x";
  std::mt19937 rng(20261212);
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = original;
    std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1);
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    switch (trial % 3) {
      case 0: text.erase(pos(rng), 1); break;
      case 1: text.insert(pos(rng), 1, alphabet[pick(rng)]); break;
      default: text[pos(rng)] = alphabet[pick(rng)]; break;
    }
    try {
      parse_scene(text, "fuzz.json");
    } catch (const InputError& e) {
      ++errors;
      SourceLoc end = locate("fuzz.json", text, text.size());
      ASSERT_GE(e.loc().line, 1) << e.what();
      ASSERT_LE(e.loc().line, end.line) << e.what();
      ASSERT_GE(e.loc().column, 1) << e.what();
      bool says_what_was_expected = e.message().find("expected") != std::string::npos ||
                                    e.message().find("did you mean") != std::string::npos;
      ASSERT_TRUE(says_what_was_expected) << e.what();
    }
  }
  // Most single edits break a hand-written file; some (a digit changed) do not.
  EXPECT_GT(errors, 1500);
  EXPECT_LT(errors, 3000);
}

TEST(SceneSyntax, LongBadValuesAreShortenedBetweenCharacters) {
  // The 40-byte cut would fall inside the two-byte "\xC3\xA9": it backs off.
  std::string name = std::string(38, 'a') + "\xC3\xA9 b";
  std::string text = one_object(R"({"name": ")" + name + R"(", "shape": "box", "size": [1, 1, 1], "position": [0, 0, 0]})");
  expect_error_at(text, 3, 10, "got \"" + std::string(38, 'a') + "...");
}

TEST(SceneNames, DuplicateObjectNameIsReportedAtTheSecond) {
  std::string text =
      "{\n  \"objects\": [\n"
      "    {\"name\": \"crate\", \"shape\": \"box\", \"size\": [1, 1, 1], \"position\": [0, 0, 0]},\n"
      "    {\"name\": \"crate\", \"shape\": \"box\", \"size\": [1, 1, 1], \"position\": [3, 0, 0]}\n"
      "  ]\n}\n";
  expect_error_at(text, 4, 14, "duplicate name \"crate\" (already used at bad.json:3:14)");
}

TEST(SceneNames, AgentMayNotShareAnObjectsName) {
  std::string text =
      "{\n  \"objects\": [\n"
      "    {\"name\": \"ava\", \"shape\": \"box\", \"size\": [1, 1, 1], \"position\": [0, 0, 0]}\n"
      "  ],\n  \"agents\": [\n"
      "    {\"name\": \"ava\", \"position\": [2, 0, 0]}\n"
      "  ]\n}\n";
  expect_error_at(text, 6, 14, "duplicate name \"ava\"");
}

TEST(SceneFile, MissingFileNamesThePath) {
  std::string path = kData + "no_such_scene.json";
  try {
    load_scene_file(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, path);
    EXPECT_EQ(e.loc().line, 0);
    EXPECT_NE(e.message().find("cannot open the scene file"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, ErrorNamesTheFileLineAndColumn) {
  std::string path = kData + "bad_size.json";
  try {
    load_scene_file(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ":7:19: error: expected a positive number for \"size\"[1], got -0.5");
  }
}

TEST(SceneFile, UnusableMeshIsReportedAtTheMeshValue) {
  std::string path = kData + "bad_mesh.json";
  try {
    load_scene_file(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, path);
    EXPECT_EQ(e.loc().line, 4);
    EXPECT_EQ(e.loc().column, 14);
    EXPECT_NE(e.message().find("cannot use mesh \"broken.obj\""), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("expected a readable OBJ file"), std::string::npos) << e.what();
  }
}

// ---- Valid scenes ------------------------------------------------------------

float deg(float radians) { return radians * 180.0f / std::numbers::pi_v<float>; }

TEST(SceneFile, GoodSceneKeepsEveryField) {
  SceneDesc s = load_scene_file(kData + "good_scene.json");
  EXPECT_EQ(s.name, "kitchen");
  EXPECT_EQ(s.file, kData + "good_scene.json");
  ASSERT_EQ(s.objects.size(), 5u);
  ASSERT_EQ(s.agents.size(), 2u);

  const ObjectDesc& counter = s.objects[0];
  EXPECT_EQ(counter.name, "counter");
  EXPECT_EQ(counter.category, "counter");
  EXPECT_EQ(counter.synonyms, (std::vector<std::string>{"worktop", "bench"}));
  EXPECT_EQ(counter.adjectives, (std::vector<std::string>{"white", "long"}));
  EXPECT_EQ(counter.shape.kind, ShapeKind::Box);
  EXPECT_EQ(counter.shape.size, glm::vec3(2.0f, 0.9f, 0.6f));
  EXPECT_EQ(counter.position, glm::vec3(1.0f, 0.0f, -2.0f));
  EXPECT_NEAR(counter.yaw, std::numbers::pi / 2, 1e-6);
  EXPECT_EQ(counter.flags, kStatic | kSupport);
  ASSERT_EQ(counter.sites.size(), 2u);
  EXPECT_EQ(counter.sites[0].name, "top");  // file order
  EXPECT_EQ(counter.sites[0].offset, glm::vec3(0.0f, 0.9f, 0.0f));
  EXPECT_EQ(counter.sites[1].name, "front");
  EXPECT_EQ(counter.sites[1].offset, glm::vec3(0.0f, 0.5f, 0.3f));
  EXPECT_FALSE(counter.state.has_value());
  EXPECT_EQ(counter.color, glm::vec3(1.0f));  // "white"
  EXPECT_EQ(counter.loc.str(), kData + "good_scene.json:4:5");

  const ObjectDesc& apple = s.objects[1];
  EXPECT_EQ(apple.category, "fruit");
  EXPECT_EQ(apple.shape.kind, ShapeKind::Sphere);
  EXPECT_EQ(apple.shape.size, glm::vec3(0.08f));  // one number = diameter
  EXPECT_EQ(apple.flags, kGraspable | kMovable);   // graspable implies movable
  EXPECT_EQ(apple.color, glm::vec3(0.1f, 0.6f, 0.05f));
  EXPECT_EQ(apple.yaw, 0.0f);

  const ObjectDesc& bin = s.objects[2];
  EXPECT_EQ(bin.category, "bin");  // defaults to the name
  EXPECT_TRUE(bin.synonyms.empty());
  EXPECT_EQ(bin.shape.kind, ShapeKind::Cylinder);
  EXPECT_EQ(bin.flags, kMovable | kContainer);
  ASSERT_TRUE(bin.state.has_value());
  EXPECT_EQ(bin.state->name, "lid");
  EXPECT_EQ(bin.state->values, (std::vector<std::string>{"closed", "open"}));
  EXPECT_EQ(bin.state->value, "closed");  // defaults to the first value
  EXPECT_EQ(bin.color, glm::vec3(0.7f));   // default grey

  const ObjectDesc& radio = s.objects[3];
  EXPECT_EQ(radio.shape.kind, ShapeKind::Capsule);
  EXPECT_EQ(radio.flags, 0u);  // an explicit empty list: no flags at all
  EXPECT_NEAR(deg(radio.yaw), -45.5f, 1e-4);
  EXPECT_EQ(radio.state->value, "on");

  const ObjectDesc& wedge = s.objects[4];
  EXPECT_EQ(wedge.shape.kind, ShapeKind::Mesh);
  EXPECT_EQ(wedge.flags, kStatic);  // the default
  // Relative to the scene file's folder, whatever the working directory.
  EXPECT_TRUE(std::filesystem::equivalent(wedge.shape.mesh, kData + "wedge.obj")) << wedge.shape.mesh;

  const AgentDesc& cleo = s.agents[0];
  EXPECT_EQ(cleo.name, "cleo");
  EXPECT_EQ(cleo.position, glm::vec3(0.0f, 0.0f, 1.5f));
  EXPECT_NEAR(cleo.heading, std::numbers::pi / 2, 1e-6);
  EXPECT_FLOAT_EQ(cleo.height, 1.62f);
  EXPECT_EQ(cleo.effort, (par::Effort{0.5f, -0.25f, 1.0f, -1.0f}));
  EXPECT_NEAR(cleo.color.g, 0.2158f, 1e-3);  // CSS teal (0, 128, 128), linearised
  EXPECT_EQ(cleo.color.r, 0.0f);
  ASSERT_EQ(cleo.params.size(), 2u);
  EXPECT_DOUBLE_EQ(cleo.params.at("distractibility").value, 0.8);
  EXPECT_DOUBLE_EQ(cleo.params.at("saccade_gain").value, 1.1);
  EXPECT_EQ(cleo.params.at("distractibility").loc.str(), kData + "good_scene.json:21:53");
  EXPECT_EQ(cleo.params.at("distractibility").name_loc.str(), kData + "good_scene.json:21:34");
  EXPECT_EQ(cleo.loc.str(), kData + "good_scene.json:19:5");

  const AgentDesc& dan = s.agents[1];
  EXPECT_EQ(dan.heading, 0.0f);
  EXPECT_FLOAT_EQ(dan.height, 1.75f);
  EXPECT_EQ(dan.effort, par::Effort{});
  EXPECT_TRUE(dan.params.empty());
}

TEST(SceneParse, EmptySceneTakesItsNameFromTheFile) {
  SceneDesc s = parse_scene("{}", "scenes/empty.json");
  EXPECT_EQ(s.name, "empty");
  EXPECT_TRUE(s.objects.empty());
  EXPECT_TRUE(s.agents.empty());
}

TEST(SceneParse, AgentHeightJustInsideTheLimitsIsAccepted) {
  SceneDesc s = parse_scene(one_agent(R"({"name": "tiny", "position": [0, 0, 0], "height": 0.51})"), "a.json");
  EXPECT_FLOAT_EQ(s.agents[0].height, 0.51f);
  s = parse_scene(one_agent(R"({"name": "tall", "position": [0, 0, 0], "height": 2.49})"), "a.json");
  EXPECT_FLOAT_EQ(s.agents[0].height, 2.49f);
}

TEST(SceneParse, EscapedKeysAndByteOrderMarkAreLocatedExactly) {
  // "\u006eame" is "name": the error must still land on the value after it.
  std::string text = "\xEF\xBB\xBF{\"objects\": [{\"\\u006eame\": \"crate\", \"shape\": \"box\", "
                     "\"size\": [1, -2, 1], \"position\": [0, 0, 0]}]}";
  expect_error_at(text, 1, text.find("-2") + 1, "expected a positive number for \"size\"[1], got -2");
}

TEST(ShapeKind, NamesMatchTheFileFormat) {
  EXPECT_STREQ(to_string(ShapeKind::Box), "box");
  EXPECT_STREQ(to_string(ShapeKind::Sphere), "sphere");
  EXPECT_STREQ(to_string(ShapeKind::Cylinder), "cylinder");
  EXPECT_STREQ(to_string(ShapeKind::Capsule), "capsule");
  EXPECT_STREQ(to_string(ShapeKind::Mesh), "mesh");
}

// ---- The default scene ----------------------------------------------------------

struct Box3 {
  glm::vec3 min, max;
};

Box3 bounds_of(const ObjectDesc& d) {
  glm::vec3 h = d.shape.size * 0.5f;
  float c = std::abs(std::cos(d.yaw)), s = std::abs(std::sin(d.yaw));
  glm::vec3 e{c * h.x + s * h.z, h.y, s * h.x + c * h.z};
  glm::vec3 centre = d.position + glm::vec3(0.0f, h.y, 0.0f);
  return {centre - e, centre + e};
}

constexpr float kEps = 1e-4f;  // metres: what the hand-written file rounds to

const ObjectDesc& named(const SceneDesc& s, const std::string& name) {
  auto it = std::find_if(s.objects.begin(), s.objects.end(), [&](const ObjectDesc& d) { return d.name == name; });
  if (it == s.objects.end()) throw std::runtime_error("no object " + name);
  return *it;
}

bool is_structure(const ObjectDesc& d) { return d.category == "wall" || d.category == "floor"; }

// The room's inside: between the walls' inner faces.
Box3 interior(const SceneDesc& s) {
  Box3 r{glm::vec3(-1e9f), glm::vec3(1e9f)};
  for (const ObjectDesc& d : s.objects) {
    if (d.category != "wall") continue;
    Box3 b = bounds_of(d);
    glm::vec3 size = b.max - b.min;
    if (size.x < size.z) {  // runs along Z: an east or west wall
      if (b.min.x > 0) r.max.x = std::min(r.max.x, b.min.x);
      else r.min.x = std::max(r.min.x, b.max.x);
    } else {
      if (b.min.z > 0) r.max.z = std::min(r.max.z, b.min.z);
      else r.min.z = std::max(r.min.z, b.max.z);
    }
  }
  return r;
}

TEST(DefaultScene, LoadsWithUniqueNames) {
  SceneDesc s = default_scene();
  EXPECT_EQ(s.file, "<default>");
  EXPECT_GE(s.objects.size(), 15u);
  std::set<std::string> names;
  for (const ObjectDesc& d : s.objects) EXPECT_TRUE(names.insert(d.name).second) << d.name;
  for (const AgentDesc& a : s.agents) EXPECT_TRUE(names.insert(a.name).second) << a.name;
  for (const char* n : {"floor", "door", "table", "red_cup", "blue_cup", "shelf", "keys", "chair", "lamp",
                        "ball", "crossing_light", "cabinet"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(DefaultScene, RoomIsAboutTenByEightMetres) {
  SceneDesc s = default_scene();
  Box3 r = interior(s);
  EXPECT_NEAR(r.max.x - r.min.x, 10.0f, 0.5f);
  EXPECT_NEAR(r.max.z - r.min.z, 8.0f, 0.5f);
  Box3 floor = bounds_of(named(s, "floor"));
  EXPECT_NEAR(floor.max.y, 0.0f, kEps);  // the floor's top is y = 0
  EXPECT_LE(floor.min.x, r.min.x);
  EXPECT_GE(floor.max.x, r.max.x);
  EXPECT_LE(floor.min.z, r.min.z);
  EXPECT_GE(floor.max.z, r.max.z);
}

TEST(DefaultScene, OneWallHasAOneMetreDoorwayWithTheDoorAtIt) {
  SceneDesc s = default_scene();
  Box3 r = interior(s);
  // Wall pieces along the south side (z = r.min.z), sorted west to east.
  std::vector<Box3> south;
  for (const ObjectDesc& d : s.objects) {
    Box3 b = bounds_of(d);
    if (d.category == "wall" && std::abs(b.max.z - r.min.z) < kEps) south.push_back(b);
  }
  ASSERT_EQ(south.size(), 2u);
  std::sort(south.begin(), south.end(), [](const Box3& a, const Box3& b) { return a.min.x < b.min.x; });
  float gap_min = south[0].max.x, gap_max = south[1].min.x;
  EXPECT_NEAR(gap_max - gap_min, 1.0f, kEps);
  // Nothing stands in the doorway.
  for (const ObjectDesc& d : s.objects) {
    if (is_structure(d)) continue;
    Box3 b = bounds_of(d);
    bool blocks = b.max.x > gap_min + kEps && b.min.x < gap_max - kEps && b.min.z < r.min.z + 0.5f;
    EXPECT_FALSE(blocks) << d.name << " blocks the doorway";
  }
  // The door is at the doorway: within half a metre of the gap's mouth.
  Box3 door = bounds_of(named(s, "door"));
  glm::vec3 mouth{(gap_min + gap_max) / 2, 0.0f, r.min.z};
  float dx = std::max({door.min.x - mouth.x, 0.0f, mouth.x - door.max.x});
  float dz = std::max({door.min.z - mouth.z, 0.0f, mouth.z - door.max.z});
  EXPECT_LE(std::hypot(dx, dz), 0.55f);
  EXPECT_GT(door.max.y - door.min.y, 1.9f);  // door height
}

TEST(DefaultScene, EverythingIsInsideTheWalls) {
  SceneDesc s = default_scene();
  Box3 r = interior(s);
  for (const ObjectDesc& d : s.objects) {
    if (is_structure(d)) continue;
    Box3 b = bounds_of(d);
    EXPECT_GE(b.min.x, r.min.x - kEps) << d.name;
    EXPECT_LE(b.max.x, r.max.x + kEps) << d.name;
    EXPECT_GE(b.min.z, r.min.z - kEps) << d.name;
    EXPECT_LE(b.max.z, r.max.z + kEps) << d.name;
    EXPECT_GE(b.min.y, -kEps) << d.name;
    EXPECT_LE(b.max.y, 2.6f) << d.name;  // under the top of the walls
  }
}

TEST(DefaultScene, NothingInterpenetrates) {
  SceneDesc s = default_scene();
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    for (std::size_t j = i + 1; j < s.objects.size(); ++j) {
      Box3 a = bounds_of(s.objects[i]), b = bounds_of(s.objects[j]);
      glm::vec3 overlap = glm::min(a.max, b.max) - glm::max(a.min, b.min);
      bool penetrates = overlap.x > kEps && overlap.y > kEps && overlap.z > kEps;
      EXPECT_FALSE(penetrates) << s.objects[i].name << " and " << s.objects[j].name;
    }
  }
}

// Resting on the floor or on a support's top (centre over it), or hanging flush
// against a wall: no object floats.
TEST(DefaultScene, EveryObjectRestsOnSomething) {
  SceneDesc s = default_scene();
  for (const ObjectDesc& d : s.objects) {
    if (d.category == "floor") continue;
    Box3 b = bounds_of(d);
    glm::vec3 c = (b.min + b.max) * 0.5f;
    bool supported = false;
    for (const ObjectDesc& other : s.objects) {
      if (&other == &d) continue;
      Box3 o = bounds_of(other);
      bool over = c.x >= o.min.x && c.x <= o.max.x && c.z >= o.min.z && c.z <= o.max.z;
      if ((other.flags & kSupport) && over && std::abs(b.min.y - o.max.y) < kEps) supported = true;
      bool flush_z = std::abs(b.max.z - o.min.z) < kEps || std::abs(b.min.z - o.max.z) < kEps;
      bool flush_x = std::abs(b.max.x - o.min.x) < kEps || std::abs(b.min.x - o.max.x) < kEps;
      if (other.category == "wall" && (flush_z || flush_x) && b.min.y > 0.5f) supported = true;
    }
    EXPECT_TRUE(supported) << d.name << " floats";
  }
}

TEST(DefaultScene, CupsStandOnTheTableTop) {
  SceneDesc s = default_scene();
  Box3 table = bounds_of(named(s, "table"));
  for (const char* name : {"red_cup", "blue_cup"}) {
    const ObjectDesc& cup = named(s, name);
    Box3 b = bounds_of(cup);
    EXPECT_NEAR(b.min.y, table.max.y, kEps) << name;  // bottom of cup = top of table
    EXPECT_GE(b.min.x, table.min.x) << name;
    EXPECT_LE(b.max.x, table.max.x) << name;
    EXPECT_GE(b.min.z, table.min.z) << name;
    EXPECT_LE(b.max.z, table.max.z) << name;
    EXPECT_EQ(cup.category, "cup");
    EXPECT_NE(std::find(cup.synonyms.begin(), cup.synonyms.end(), "mug"), cup.synonyms.end());
    EXPECT_EQ(cup.flags & (kGraspable | kMovable), kGraspable | kMovable);
    auto grasp = std::find_if(cup.sites.begin(), cup.sites.end(), [](const Site& x) { return x.name == "grasp"; });
    ASSERT_NE(grasp, cup.sites.end()) << name;
    EXPECT_GT(grasp->offset.y, 0.0f);
    EXPECT_LT(grasp->offset.y, cup.shape.size.y);
  }
  EXPECT_NE(named(s, "red_cup").color, named(s, "blue_cup").color);
  EXPECT_TRUE(named(s, "table").flags & kSupport);
}

TEST(DefaultScene, KeysLieOnTheShelf) {
  SceneDesc s = default_scene();
  Box3 shelf = bounds_of(named(s, "shelf"));
  const ObjectDesc& keys = named(s, "keys");
  Box3 k = bounds_of(keys);
  EXPECT_NEAR(k.min.y, shelf.max.y, kEps);
  EXPECT_TRUE(keys.flags & kGraspable);
  EXPECT_TRUE(named(s, "shelf").flags & kSupport);
  EXPECT_LT(std::max({keys.shape.size.x, keys.shape.size.y, keys.shape.size.z}), 0.15f);  // small
}

TEST(DefaultScene, StatesOfLampAndCrossingLight) {
  SceneDesc s = default_scene();
  const ObjectDesc& lamp = named(s, "lamp");
  ASSERT_TRUE(lamp.state.has_value());
  EXPECT_EQ(lamp.state->name, "power");
  EXPECT_EQ(lamp.state->values, (std::vector<std::string>{"off", "on"}));
  const ObjectDesc& light = named(s, "crossing_light");
  EXPECT_EQ(light.category, "light");
  EXPECT_NE(std::find(light.synonyms.begin(), light.synonyms.end(), "traffic light"), light.synonyms.end());
  ASSERT_TRUE(light.state.has_value());
  EXPECT_EQ(light.state->values, (std::vector<std::string>{"green", "yellow", "red"}));
  // Near the door: within 2 m of it.
  Box3 l = bounds_of(light), d = bounds_of(named(s, "door"));
  glm::vec3 gap = glm::max(glm::vec3(0.0f), glm::max(l.min - d.max, d.min - l.max));
  EXPECT_LT(glm::length(gap), 2.0f);
}

TEST(DefaultScene, TallCabinetCanHideTheBall) {
  SceneDesc s = default_scene();
  Box3 cab = bounds_of(named(s, "cabinet"));
  EXPECT_NEAR(cab.max.y - cab.min.y, 2.0f, 0.2f);
  const ObjectDesc& ball = named(s, "ball");
  EXPECT_EQ(ball.category, "ball");
  EXPECT_EQ(ball.shape.kind, ShapeKind::Sphere);
  EXPECT_EQ(ball.flags & (kGraspable | kMovable), kGraspable | kMovable);
  // Behind the cabinet (between it and the nearest wall) there is room for the ball.
  Box3 r = interior(s);
  float behind = std::max(r.max.z - cab.max.z, cab.min.z - r.min.z);
  EXPECT_GT(behind, ball.shape.size.x + 0.1f);
  EXPECT_GT(cab.max.x - cab.min.x, ball.shape.size.x * 2);
}

TEST(DefaultScene, AgentsStandApartOnTheFloorClearOfFurniture) {
  SceneDesc s = default_scene();
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[0].name, "ava");
  EXPECT_FLOAT_EQ(s.agents[0].height, 1.68f);
  EXPECT_EQ(s.agents[1].name, "ben");
  EXPECT_FLOAT_EQ(s.agents[1].height, 1.80f);
  EXPECT_GT(glm::length(s.agents[0].position - s.agents[1].position), 2.0f);
  Box3 r = interior(s);
  constexpr float kBodyRadius = 0.3f;  // metres, shoulders and elbows
  for (const AgentDesc& a : s.agents) {
    EXPECT_EQ(a.effort, par::Effort{}) << a.name;  // neutral
    EXPECT_TRUE(a.params.count("distractibility")) << a.name;
    EXPECT_NEAR(a.position.y, 0.0f, kEps) << a.name;
    EXPECT_GT(a.position.x - kBodyRadius, r.min.x);
    EXPECT_LT(a.position.x + kBodyRadius, r.max.x);
    EXPECT_GT(a.position.z - kBodyRadius, r.min.z);
    EXPECT_LT(a.position.z + kBodyRadius, r.max.z);
    for (const ObjectDesc& d : s.objects) {
      Box3 b = bounds_of(d);
      if (is_structure(d) || b.max.y < 0.05f) continue;  // rugs are walked on
      float dx = std::max({b.min.x - a.position.x, 0.0f, a.position.x - b.max.x});
      float dz = std::max({b.min.z - a.position.z, 0.0f, a.position.z - b.max.z});
      EXPECT_GT(std::hypot(dx, dz), kBodyRadius) << a.name << " stands in " << d.name;
    }
  }
}

// Spontaneous looking is drawn by contrast: no two furnishings share a colour.
TEST(DefaultScene, FurnishingsHaveDistinctColours) {
  SceneDesc s = default_scene();
  std::vector<const ObjectDesc*> items;
  for (const ObjectDesc& d : s.objects)
    if (!is_structure(d)) items.push_back(&d);
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = i + 1; j < items.size(); ++j)
      EXPECT_GT(glm::length(items[i]->color - items[j]->color), 0.05f) << items[i]->name << " " << items[j]->name;
}

}  // namespace
}  // namespace vh::world
