// The REPL's logic without a terminal (issue #14 part 6): bare commands,
// comments, what counts as a failed line, what the history keeps, Tab
// completion by context, and Ctrl-C stopping the running instruction.
#include <algorithm>
#include <atomic>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "vh/runtime/session.h"

namespace vh::runtime {
namespace {

bool has(const std::vector<std::string>& v, const std::string& w) { return std::find(v.begin(), v.end(), w) != v.end(); }

TEST(Session, RefusedLinesFailAndAreNotKept) {
  Session s(world::default_scene(), SimOptions{});
  EXPECT_FALSE(Session::storable(std::string("walk\0to", 7)));
  EXPECT_FALSE(Session::storable(std::string(20000, 'a')));
  EXPECT_TRUE(Session::storable("walk to the table"));
  s.handle(std::string("walk\x01 to", 8));
  EXPECT_TRUE(s.failed());
  EXPECT_NE(s.handle(":frobnicate").find("unknown command"), std::string::npos);
  EXPECT_TRUE(s.failed());
  EXPECT_NE(s.handle("ava, walk to the tabel").find("Did you mean 'table'"), std::string::npos);
  EXPECT_TRUE(s.failed());
  // A question waits for its answer: not a failure.
  s.handle("ava, pick up the cup");
  EXPECT_FALSE(s.failed());
}

TEST(Session, CommentsAndBareCommands) {
  Session s(world::default_scene(), SimOptions{});
  EXPECT_EQ(s.handle("# ava, walk to the table"), "");
  EXPECT_FALSE(s.failed());
  EXPECT_NE(s.handle("help").find("Commands:"), std::string::npos);
  EXPECT_FALSE(s.quit());
  s.handle("Exit.");
  EXPECT_TRUE(s.quit());
  Session t(world::default_scene(), SimOptions{});
  t.handle("quit");
  EXPECT_TRUE(t.quit());
}

TEST(Session, CompletionFollowsTheLine) {
  Session s(world::default_scene(), SimOptions{});
  // At the start: agents and verbs and the bare commands.
  EXPECT_TRUE(has(s.completions("", "a"), "ava"));
  EXPECT_TRUE(has(s.completions("", "wa"), "walk"));
  EXPECT_TRUE(has(s.completions("", "qu"), "quit"));
  EXPECT_TRUE(has(s.completions("", ":q"), ":quit"));
  // After a name, verbs, not objects.
  EXPECT_TRUE(has(s.completions("ava, ", "wa"), "walk"));
  EXPECT_FALSE(has(s.completions("ava, ", "ta"), "table"));
  // After a verb, objects and their adjectives, not verbs.
  EXPECT_TRUE(has(s.completions("ava, walk to the ", "ta"), "table"));
  EXPECT_TRUE(has(s.completions("ava, pick up the ", "r"), "red"));
  EXPECT_FALSE(has(s.completions("ava, walk to the ", "wa"), "walk"));
  // A command only at the start of the line.
  EXPECT_TRUE(s.completions("walk ", ":q").empty());
}

TEST(Session, InterruptStopsTheRunningInstruction) {
  SimOptions o;
  o.fps = 30;
  Session s(world::default_scene(), o, 20.0);
  s.interrupt();  // Ctrl-C before the line: it is for the prompt, not this run
  s.interrupt();
  const std::string out = s.handle("ava, walk to the door");
  // An interrupt left over from before the line does not cut it short.
  EXPECT_EQ(out.find("interrupted"), std::string::npos);
  EXPECT_NE(out.find("done: walk to the door"), std::string::npos);

  // Ctrl-C while it runs (the handler calls interrupt() from another context):
  // the walk is stopped, not finished, and the prompt comes back.
  std::atomic<bool> returned{false};
  std::thread ctrl_c([&] {
    while (!returned.load()) {
      s.interrupt();
      std::this_thread::yield();
    }
  });
  const std::string cut = s.handle("ava, walk to the table");
  returned = true;
  ctrl_c.join();
  EXPECT_NE(cut.find("interrupted"), std::string::npos) << cut;
  EXPECT_EQ(cut.find("done: walk to the table"), std::string::npos) << cut;
  EXPECT_NE(s.handle(":agents").find("ava at"), std::string::npos);
}

}  // namespace
}  // namespace vh::runtime
