// Instruction lines read before a story runs: what no world could make
// readable is an InputError at its line and column; what depends on the world
// when the line runs (an object removed, an agent not yet in, two cups to
// choose from, a question) loads and is answered during the run.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"

namespace vh::runtime {
namespace {

namespace fs = std::filesystem;

// Runs `text` as s.story headless; the narration's lines ("agent: text") go
// into `said` when given.
RunSummary run(const std::string& text, std::vector<std::string>* said = nullptr) {
  Story s = parse_story(text, "s.story");
  RunOptions o;
  o.write_outputs = false;
  if (said) o.on_narration = [said](const Narration& n) { said->push_back(n.agent + ": " + n.text); };
  return run_story(s, o);
}

// The InputError `text` throws, or a failure if it throws none.
InputError error_of(const std::string& text) {
  try {
    run(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError({}, "none");
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(StoryCheck, AnUnknownVerbIsAnErrorAtItsLineAndColumn) {
  //                           1234567890123
  InputError e = error_of("seed 3\n\nat 1: ben, florb the cup\nat 2: ava, wave\n");
  EXPECT_EQ(e.loc().file, "s.story");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 12) << e.what();  // the 'f' of "florb"
  EXPECT_EQ(std::string(e.what()).rfind("s.story:3:12: error: ", 0), 0u) << e.what();
  EXPECT_TRUE(contains(e.what(), "instruction to ben")) << e.what();
  EXPECT_TRUE(contains(e.what(), "'florb'")) << e.what();
}

TEST(StoryCheck, ANounThatNamesNothingInTheSceneIsAnErrorWithASuggestion) {
  // No object is called anything like "tabel" and stories bring in agents,
  // not objects: the line can never be carried out, so the story must not load.
  //                           12345678901234567890
  InputError e = error_of("at 1: ava, walk to the tabel\n");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 20) << e.what();  // "the tabel"
  EXPECT_TRUE(contains(e.what(), "'table'")) << e.what();
  // An object that is there, even if removed before the line runs, loads.
  EXPECT_NO_THROW(run("end 0.5\nat 0.1: world, remove the ball\nat 0.2: ava, pick up the ball\n"));
}

TEST(StoryCheck, TheColumnIsTheWordAtFaultInsideTheInstruction) {
  // "or" is 5 bytes into "walk or run to the door", which starts at column 16
  // (after "at 0.5:  ava,  ", spaces kept as written).
  InputError e = error_of("at 0.5:  ava,  walk or run to the door\n");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 21) << e.what();
  EXPECT_TRUE(contains(e.what(), "'or'")) << e.what();
}

TEST(StoryCheck, EveryUnreadableLineIsReportedTriggeredOnesToo) {
  InputError e = error_of(
      "at 1: ava, walk to the table\n"
      "at 3: ava, walk 5000 m\n"                       // out of range, line 2
      "after ava finishes: ben, frobnicate\n"          // line 3, column 26
      "when ava reaches the table: ben, wave 20 times\n");  // line 4, "20 times" at 39
  const std::string m = e.what();
  EXPECT_EQ(e.loc().line, 2) << m;
  EXPECT_EQ(e.loc().column, 17) << m;  // "5000 m"
  EXPECT_TRUE(contains(m, "s.story:3:26: error: ")) << m;
  EXPECT_TRUE(contains(m, "s.story:4:39: error: ")) << m;
  EXPECT_FALSE(contains(m, "s.story:1:")) << m;
}

TEST(StoryCheck, UnreadableInstructionsAreReportedWithBadNamesInLineOrder) {
  InputError e = error_of("at 2: ava, florb\nat 1: zed, wave\n");
  const std::string m = e.what();
  EXPECT_EQ(e.loc().line, 1) << m;
  const auto verb = m.find("'florb'"), agent = m.find("s.story:2:7: error: no agent named 'zed'");
  ASSERT_NE(verb, std::string::npos) << m;
  ASSERT_NE(agent, std::string::npos) << m;
  EXPECT_LT(verb, agent) << m;
}

TEST(StoryCheck, ReadingStopsAfterTwentyUnreadableLines) {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "at 1: ava, xyzzyq\n";
  const std::string m = error_of(text).what();
  EXPECT_TRUE(contains(m, "s.story:20:12: error: ")) << m;
  EXPECT_FALSE(contains(m, "s.story:21:12: error: ")) << m;
  EXPECT_TRUE(contains(m, "stopped after 20 instructions that cannot be read; the rest, from line 21")) << m;
}

TEST(StoryCheck, AnAnswerLoadsOnlyWhenTheLineToldJustBeforeAsks) {
  // "pick up the cup" asks which cup, but only at 2 s: nothing asks before 1 s.
  InputError e = error_of("at 1: ava, the red one\nat 2: ava, pick up the cup\n");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 12) << e.what();
  // The agents share one dialogue: ben's line, told in between, drops the
  // question, so the answer has nothing to answer.
  e = error_of("at 1: ava, pick up the cup\nat 1.5: ben, wave\nat 2: ava, the red one\n");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 12) << e.what();
  // Told at the same time, in file order: the question is the line just before.
  EXPECT_NO_THROW(run("end 0.5\nat 0: ava, pick up the cup\nat 0: ava, the blue one\n"));
  // A triggered line may be heard at any time, just before the answer too.
  EXPECT_NO_THROW(
      run("end 0.5\nat 0: ava, wave\nwhen ava sees the door: ben, pick up the cup\nat 0.2: ben, the red one\n"));
}

TEST(StoryCheck, WhatDependsOnTheWorldLoadsAndIsAnsweredDuringTheRun) {
  std::vector<std::string> said;
  RunSummary r;
  ASSERT_NO_THROW(r = run(
                      "end 1.5\n"
                      "at 0.1: ava, look at cleo\n"           // cleo comes in at 0.3
                      "at 0.3: world, bring in cleo at the door\n"
                      "at 1.0: cleo, wave\n"
                      "at 0.2: world, remove the ball\n"
                      "at 0.4: ava, pick up the ball\n"       // removed by then
                      "at 0.5: ben, pick up the cup\n"        // two cups: he asks which
                      "at 0.7: ben, the red one\n"            // the answer, the next line heard
                      "at 0.8: ava, where is the lamp?\n"
                      "expect by 1.5: cleo is doing wave\n"
                      "expect by 1.5: ben is doing walk\n",
                      &said));
  auto heard = [&](const std::string& line) {
    for (const std::string& s : said)
      if (contains(s, line)) return true;
    return false;
  };
  EXPECT_TRUE(heard("ava: \"I don't see a cleo here.")) << testing::PrintToString(said);
  EXPECT_TRUE(heard("ava: \"I don't see a ball here.")) << testing::PrintToString(said);
  EXPECT_TRUE(heard("ben: \"Which cup")) << testing::PrintToString(said);
  EXPECT_TRUE(heard("ben: starts to walk to the red cup")) << testing::PrintToString(said);
  EXPECT_TRUE(heard("ava: \"The lamp is")) << testing::PrintToString(said);
  ASSERT_EQ(r.expectations.size(), 2u);
  EXPECT_TRUE(r.expectations[0].passed) << r.expectations[0].happened;  // cleo was told once she was in
  EXPECT_TRUE(r.expectations[1].passed) << r.expectations[1].happened;  // on his way to the red cup
}

TEST(StoryCheck, NothingIsWrittenForAnUnreadableLine) {
  const fs::path out = fs::path(testing::TempDir()) / "story_check_unreadable";
  fs::remove_all(out);
  Story s = parse_story("at 0: ava, walk to the table\nat 1: ava, walk or run\n", "s.story");
  RunOptions o;
  o.out_dir = out.string();
  EXPECT_THROW(run_story(s, o), InputError);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace vh::runtime
