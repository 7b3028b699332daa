// Expectations: parsing, and each predicate decided by what the simulation did.
#include <gtest/gtest.h>

#include "vh/runtime/expectation.h"
#include "vh/runtime/simulation.h"
#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"

namespace vh::runtime {
namespace {

RunSummary run(const std::string& text) {
  Story s = parse_story(text, "e.story");
  RunOptions o;
  o.write_outputs = false;
  return run_story(s, o);
}

TEST(Expectation, ParsesWindowsModesAndPredicates) {
  SourceLoc at{"e.story", 3, 8};
  Expectation e = parse_expectation("between 4 and 6.5s: ava never looks at the red cup", at);
  EXPECT_EQ(e.window, Expectation::Window::Between);
  EXPECT_DOUBLE_EQ(e.t1, 4.0);
  EXPECT_DOUBLE_EQ(e.t2, 6.5);
  EXPECT_EQ(e.predicate.kind, Predicate::Kind::LooksAt);
  EXPECT_EQ(e.predicate.mode, Predicate::Mode::Never);
  EXPECT_EQ(e.predicate.subject, "ava");
  EXPECT_EQ(e.predicate.object, "the red cup");
  EXPECT_EQ(e.predicate.object_loc.str(), "e.story:3:47");

  e = parse_expectation("by 9: the red cup is on the table", at);
  EXPECT_EQ(e.window, Expectation::Window::By);
  EXPECT_DOUBLE_EQ(e.t1, 0.0);
  EXPECT_EQ(e.predicate.kind, Predicate::Kind::On);
  EXPECT_EQ(e.predicate.subject, "the red cup");
  EXPECT_EQ(e.predicate.object, "the table");

  e = parse_expectation("at 2: ben is always doing look at", at);
  EXPECT_EQ(e.predicate.kind, Predicate::Kind::Doing);
  EXPECT_EQ(e.predicate.mode, Predicate::Mode::Always);
  EXPECT_EQ(e.predicate.object, "look at");
  EXPECT_EQ(parse_expectation("at 2: ben reaches the door", at).predicate.kind, Predicate::Kind::Near);
  EXPECT_EQ(parse_expectation("at 2: ben says \"Hello\"", at).predicate.text, "Hello");
  EXPECT_EQ(parse_expectation("at 2: ben is idle", at).predicate.kind, Predicate::Kind::Idle);
  EXPECT_EQ(parse_expectation("at 2: ben sees ava", at).predicate.kind, Predicate::Kind::Sees);
}

TEST(Expectation, SuggestsOnlyPlausibleMisspellings) {
  EXPECT_EQ(suggest("naer", {"near", "doing", "idle"}), "near");  // a swap is one edit
  EXPECT_EQ(suggest("tabel", {"table", "lamp"}), "table");
  EXPECT_EQ(suggest("xyzzy", {"table", "lamp"}), "");
  EXPECT_EQ(suggest("table", {"table"}), "");  // nothing to suggest for a correct word
  EXPECT_EQ(suggest("Ava", {"ava", "ben"}), "ava");
}

TEST(Expectation, GazeWalkAndIdleAreMeasured) {
  // ava walks to the table (2.5 m away) looking at it; she is not near it at
  // once, is by 5 s, and then idles. The lamp is far off her gaze throughout.
  RunSummary r = run(
      "at 0: ava, walk to the table\n"
      "expect at 0.1: ava is near the table\n"          // fails: 2.5 m away
      "expect by 5: ava reaches the table\n"
      "expect by 1: ava looks at the table\n"
      "expect between 0 and 2: ava never looks at the lamp\n"
      "expect at 0.5: ava is doing walking\n"
      "expect by 8: ava is idle\n"
      "expect between 0 and 1: ava always looks at the lamp\n");  // fails
  ASSERT_EQ(r.expectations.size(), 7u);
  EXPECT_FALSE(r.expectations[0].passed);
  EXPECT_NE(r.expectations[0].happened.find("m from the table"), std::string::npos) << r.expectations[0].happened;
  for (int i : {1, 2, 3, 4, 5}) EXPECT_TRUE(r.expectations[static_cast<std::size_t>(i)].passed)
      << format_failure(r.expectations[static_cast<std::size_t>(i)]);
  EXPECT_FALSE(r.expectations[6].passed);
  EXPECT_NE(r.expectations[6].happened.find("deg from the lamp"), std::string::npos) << r.expectations[6].happened;
  EXPECT_EQ(r.passed(), 5);
  EXPECT_EQ(r.failed(), 2);
}

TEST(Expectation, RepliesAreMatchedBySubstringInTheirWindow) {
  RunSummary r = run(
      "at 1: ava, where is the ball?\n"
      "expect by 2: ava says \"FLOOR\"\n"               // case-insensitive
      "expect between 1.5 and 3: ava says \"floor\"\n"  // said at 1 s: outside the window
      "expect by 2: ben says \"floor\"\n");             // ben said nothing
  ASSERT_EQ(r.expectations.size(), 3u);
  EXPECT_TRUE(r.expectations[0].passed) << format_failure(r.expectations[0]);
  EXPECT_FALSE(r.expectations[1].passed);
  EXPECT_FALSE(r.expectations[2].passed);
  EXPECT_NE(r.expectations[2].happened.find("ben said nothing"), std::string::npos);
}

TEST(Expectation, SeeingNeedsALineOfSightInTheVisualField) {
  // ava (facing +Z) sees the table ahead; the painting hangs on the far wall
  // ahead; ben stands behind the table to her right. The door lies behind her.
  RunSummary r = run(
      "expect at 0: ava sees the table\n"
      "expect at 0: ava sees the door\n"     // behind her: outside the field
      "expect at 0: the red cup is on the table\n"
      "expect at 0: ava holds the red cup\n");
  ASSERT_EQ(r.expectations.size(), 4u);
  EXPECT_TRUE(r.expectations[0].passed) << format_failure(r.expectations[0]);
  EXPECT_FALSE(r.expectations[1].passed);
  EXPECT_NE(r.expectations[1].happened.find("deg from the gaze"), std::string::npos);
  EXPECT_TRUE(r.expectations[2].passed) << format_failure(r.expectations[2]);
  EXPECT_FALSE(r.expectations[3].passed);
  EXPECT_NE(r.expectations[3].happened.find("holding nothing"), std::string::npos);
}

TEST(Expectation, AnExpectationPastTheEndFails) {
  RunSummary r = run("end 2\nexpect at 5: ava is idle\n");
  ASSERT_EQ(r.expectations.size(), 1u);
  EXPECT_FALSE(r.expectations[0].passed);
  EXPECT_NE(r.expectations[0].happened.find("the story ended at 2.00 s"), std::string::npos);
}

}  // namespace
}  // namespace vh::runtime
