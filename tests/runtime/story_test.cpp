// The storyboard loader: good lines, and each kind of bad line located.
#include <gtest/gtest.h>

#include "vh/runtime/story.h"

namespace vh::runtime {
namespace {

void expect_error(const std::string& text, int line, int column, const std::string& words) {
  try {
    parse_story(text, "s.story");
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, line) << e.what();
    EXPECT_EQ(e.loc().column, column) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("s.story:", 0), 0u) << e.what();
  }
}

TEST(Story, BadLinesAreLocated) {
  expect_error("frobnicate 3\n", 1, 1, "unknown statement 'frobnicate'");
  expect_error("seed x\n", 1, 6, "whole number");
  expect_error("seed -1\n", 1, 6, "whole number");
  expect_error("fps 0\n", 1, 5, "frame rate");
  expect_error("end soon\n", 1, 5, "time in seconds");
  expect_error("end nan\n", 1, 5, "time in seconds");
  expect_error("end 1e400\n", 1, 5, "time in seconds");
  expect_error("# ok\n  at 2 ava, walk\n", 2, 6, "missing ':'");
  expect_error("at two: ava, walk\n", 1, 4, "time in seconds after 'at'");
  expect_error("at 1: ava walk to the table\n", 1, 7, "AGENT, INSTRUCTION");
  expect_error("at 1: , walk\n", 1, 7, "AGENT, INSTRUCTION");
  expect_error("at 1:\n", 1, 6, "AGENT, INSTRUCTION");
  expect_error("scene\n", 1, 6, "expected a scene");
}

TEST(Story, EveryBadLineIsReported) {
  try {
    parse_story("seed x\nat 1: ava, walk\nfps 0\n", "s.story");
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("s.story:1:6"), std::string::npos) << m;
    EXPECT_NE(m.find("s.story:3:5"), std::string::npos) << m;
  }
}

TEST(Story, BinaryAndEmptyInputDoNotCrash) {
  EXPECT_NO_THROW(parse_story("", "s.story"));
  std::string junk("\x00\xff\xfe at \x01", 9);
  EXPECT_THROW(parse_story(junk, "s.story"), InputError);
}

TEST(Story, ParsesSettingsAndCuesSortedByTime) {
  Story s = parse_story(
      "scene default   # the room\n"
      "seed 42\nfps 30\nend 12.5s\n"
      "at 3: ben, look at the ball\n"
      "at 1.5s: ava, walk to the table, slowly\n",
      "s.story");
  EXPECT_EQ(s.scene, "default");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.fps, 30);
  EXPECT_DOUBLE_EQ(*s.end, 12.5);
  ASSERT_EQ(s.cues.size(), 2u);
  EXPECT_DOUBLE_EQ(s.cues[0].t, 1.5);
  EXPECT_EQ(s.cues[0].agent, "ava");
  EXPECT_EQ(s.cues[0].instruction, "walk to the table, slowly");
  EXPECT_EQ(s.cues[0].loc.line, 6);
  EXPECT_EQ(s.cues[1].agent, "ben");
}

TEST(Story, DemoStoryIsValid) {
  Story s = demo_story();
  EXPECT_FALSE(s.cues.empty());
}

}  // namespace
}  // namespace vh::runtime
