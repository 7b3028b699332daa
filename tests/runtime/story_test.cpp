// The storyboard loader: good lines, and each kind of bad line located.
#include <gtest/gtest.h>

#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"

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


TEST(Story, NewStatementsAreLocatedWithSuggestions) {
  expect_error("sed 3\n", 1, 1, "did you mean 'seed'?");
  expect_error("at 1: world, mvoe the ball to 1 0 1\n", 1, 14, "did you mean 'move'?");
  expect_error("at 1: world, move the ball to 1 x 1\n", 1, 33, "expected a number");
  expect_error("at 1: world, move the ball to 1 0 1 over soon\n", 1, 42, "duration in seconds");
  expect_error("at 1: world, move the ball 1 0 1\n", 1, 33, "missing 'to'");
  expect_error("at 1: world, bring in cleo\n", 1, 27, "'at PLACE'");
  expect_error("after ava finshes: ava, wave\n", 1, 11, "did you mean 'finishes'?");
  expect_error("when ava sess the ball: ava, wave\n", 1, 10, "did you mean 'sees'?");
  expect_error("when ava sees: ava, wave\n", 1, 14, "expected what ava sees");
  expect_error("ava effort lihgt\n", 1, 12, "did you mean 'light'?");
  expect_error("ava effort light 2\n", 1, 18, "amount in (0, 1]");
  expect_error("camera 0 3 -6 looking at 0 1\n", 1, 29, "three numbers");
  expect_error("camera 0 3 -6 towards 0 1 1\n", 1, 15, "looking at");
  expect_error("expect sometime: ava is idle\n", 1, 8, "expect at T:");
  expect_error("expect by 3: ava is naer the table\n", 1, 21, "did you mean 'near'?");
  expect_error("expect by 3: ava lokos at the table\n", 1, 18, "did you mean 'looks'?");
  expect_error("expect by 3: ava says hello\n", 1, 23, "double quotes");
  expect_error("expect between 5 and 2: ava is idle\n", 1, 22, "after the first");
}

TEST(Story, ParsesTriggersWorldEventsSettingsAndCamera) {
  Story s = parse_story(
      "camera 0 3.5 -6 looking at 0 1 1\n"
      "ava distractibility 0.8\n"
      "ava effort light free 0.5\n"
      "at 4: world, move the ball to (2, 0, 3) over 1.5s\n"
      "at 6: world, set the light to Yellow\n"
      "at 9: world, bring in cleo at the door\n"
      "at 10: world, remove the ball\n"
      "after ava finishes: ava, wave\n"
      "when ben reaches the door: ben, wave\n"
      "when ben sees the red cup: world, remove the red cup\n"
      "expect by 9: ava says \"table # not a comment\"  # a comment\n",
      "s.story");
  ASSERT_TRUE(s.camera);
  EXPECT_FLOAT_EQ(s.camera->position.z, -6.0f);
  EXPECT_FLOAT_EQ(s.camera->target.y, 1.0f);
  ASSERT_EQ(s.settings.size(), 1u);
  EXPECT_DOUBLE_EQ(s.settings[0].params.at("distractibility"), 0.8);
  EXPECT_EQ(s.settings[0].param_locs.at("distractibility").str(), "s.story:2:21");
  ASSERT_TRUE(s.settings[0].effort);
  EXPECT_FLOAT_EQ(s.settings[0].effort->weight, -1.0f);
  EXPECT_FLOAT_EQ(s.settings[0].effort->flow, -0.5f);
  EXPECT_FLOAT_EQ(s.settings[0].effort->space, 0.0f);
  ASSERT_EQ(s.cues.size(), 4u);
  ASSERT_TRUE(s.cues[0].world);
  EXPECT_EQ(s.cues[0].world->kind, WorldEvent::Kind::Move);
  EXPECT_EQ(s.cues[0].world->object, "the ball");
  EXPECT_EQ(s.cues[0].world->object_loc.column, 19);
  EXPECT_FLOAT_EQ(s.cues[0].world->to.x, 2.0f);
  EXPECT_FLOAT_EQ(s.cues[0].world->to.z, 3.0f);
  EXPECT_DOUBLE_EQ(s.cues[0].world->over_s, 1.5);
  EXPECT_EQ(s.cues[1].world->kind, WorldEvent::Kind::SetState);
  EXPECT_EQ(s.cues[1].world->value, "yellow");
  EXPECT_EQ(s.cues[2].world->kind, WorldEvent::Kind::BringIn);
  EXPECT_EQ(s.cues[2].world->value, "cleo");
  EXPECT_EQ(s.cues[2].world->object, "the door");
  EXPECT_EQ(s.cues[3].world->kind, WorldEvent::Kind::Remove);
  ASSERT_EQ(s.reactions.size(), 3u);
  EXPECT_EQ(s.reactions[0].when.kind, Trigger::Kind::AfterFinishes);
  EXPECT_EQ(s.reactions[1].when.kind, Trigger::Kind::WhenReaches);
  EXPECT_EQ(s.reactions[1].when.target, "the door");
  EXPECT_EQ(s.reactions[2].when.kind, Trigger::Kind::WhenSees);
  EXPECT_TRUE(s.reactions[2].world);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].predicate.text, "table # not a comment");
  EXPECT_EQ(s.newcomers(), std::vector<std::string>{"cleo"});
}

TEST(Story, EveryTruncationAndCorruptionIsAnErrorOrAStory) {
  // Cut a story that uses every statement at every byte, and flip bytes with a
  // seeded stream: parsing must either succeed or throw InputError.
  const std::string text =
      "scene default\nseed 7\nfps 30\nend 9\ncamera 0 3 -6 looking at 0 1 1\n"
      "ava distractibility 0.8\nava effort light 0.5 free\n"
      "at 1: world, move the ball to (2, 0, 3) over 1.5s\nat 2: world, set the light to red\n"
      "at 3: world, bring in cleo at the door\nat 4: world, remove the ball\n"
      "after ava finishes: ava, wave\nwhen ava reaches the lamp: ben, wave\nwhen ben sees ava: ben, wave\n"
      "expect between 1 and 2: ava never looks at the ball\nexpect by 3: the red cup is on the table\n"
      "expect at 2: ben says \"hi\"\nexpect at 2: ben is always doing walk\n";
  auto parses_or_reports = [](const std::string& t) {
    try {
      parse_story(t, "s.story");
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("s.story:", 0), 0u) << e.what();
    }
  };
  for (std::size_t n = 0; n <= text.size(); ++n) parses_or_reports(text.substr(0, n));
  std::uint64_t state = 12345;
  for (int round = 0; round < 300; ++round) {
    std::string t = text;
    for (int k = 0; k < 3; ++k) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      t[(state >> 33) % t.size()] = static_cast<char>((state >> 17) & 0xff);
    }
    parses_or_reports(t);
  }
}

// Runs a story headless and returns its summary.
RunSummary run(const Story& s) {
  RunOptions o;
  o.write_outputs = false;
  return run_story(s, o);
}

TEST(StoryRun, NamesAreCheckedAgainstTheSceneBeforeRunning) {
  Story s = parse_story(
      "at 1: eva, wave\n"
      "at 2: world, set the light to purple\n"
      "at 2: world, move the table to 1 0 1\n"
      "at 3: world, remove the cup\n"
      "when ava sees the bal: ava, wave\n",
      "s.story");
  try {
    run(s);
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_EQ(e.loc().line, 1) << m;
    EXPECT_NE(m.find("s.story:1:7: error: no agent named 'eva' in the scene (did you mean 'ava'?)"), std::string::npos) << m;
    EXPECT_NE(m.find("s.story:2:31: error: expected one of the crossing light's light values (green, yellow, red)"), std::string::npos) << m;
    EXPECT_NE(m.find("s.story:3:19: error: the table is fixed in place"), std::string::npos) << m;
    EXPECT_NE(m.find("s.story:4:21: error: 'the cup' could be any of: the red cup, the blue cup"), std::string::npos) << m;
    EXPECT_NE(m.find("s.story:5:15: error: nothing called 'the bal' in the scene (did you mean 'ball'?)"), std::string::npos) << m;
  }
}

TEST(StoryRun, WorldEventsChangeTheWorldOnTime) {
  Story s = parse_story(
      "end 6\n"
      "at 1: world, move the ball to 1 0 -1 over 2s\n"
      "at 2: world, set the light to red\n"
      "at 4: world, bring in cleo at the door\n"
      "at 5: world, remove the blue cup\n"
      "expect at 1: the ball is on the floor\n"
      "expect at 2: ben is idle\n"
      "expect at 5.5: cleo is near the door\n"
      "expect at 3.5: cleo is idle\n",  // not there yet: fails
      "s.story");
  RunSummary r = run(s);
  ASSERT_EQ(r.expectations.size(), 4u);
  EXPECT_TRUE(r.expectations[0].passed) << format_failure(r.expectations[0]);
  EXPECT_TRUE(r.expectations[1].passed) << format_failure(r.expectations[1]);
  EXPECT_TRUE(r.expectations[2].passed) << format_failure(r.expectations[2]);
  EXPECT_FALSE(r.expectations[3].passed);
  EXPECT_NE(r.expectations[3].happened.find("cleo is not in the scene"), std::string::npos);
  EXPECT_EQ(r.passed(), 3);
  EXPECT_EQ(r.failed(), 1);
}

TEST(StoryRun, ReactionsFireOnFinishingReachingAndSeeing) {
  // ava walks to the table; when she finishes she is told to go to the lamp;
  // when she reaches the lamp the light turns red; "after" lines take turns.
  Story s = parse_story(
      "at 0: ava, walk to the table\n"
      "after ava finishes: ava, walk to the lamp\n"
      "after ava finishes: ava, what are you looking at?\n"
      "when ava reaches the lamp: world, set the light to red\n"
      "expect by 4: ava is near the table\n"
      "expect between 0 and 3: ava never is near the lamp\n"
      "expect by 15: ava is near the lamp\n"
      "expect by 20: ava says \"looking at\"\n",
      "s.story");
  RunSummary r = run(s);
  for (const auto& e : r.expectations) EXPECT_TRUE(e.passed) << format_failure(e);
}

TEST(StoryRun, SameStoryGivesTheSameResults) {
  Story s = parse_story("seed 4\nat 0: ben, walk to the shelf\nexpect by 3: ben is near the shelf\n", "s.story");
  RunSummary a = run(s), b = run(s);
  ASSERT_EQ(a.expectations.size(), 1u);
  EXPECT_EQ(a.expectations[0].happened, b.expectations[0].happened);
  EXPECT_DOUBLE_EQ(a.duration, b.duration);
}

}  // namespace
}  // namespace vh::runtime
