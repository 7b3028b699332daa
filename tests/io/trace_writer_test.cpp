// trace.json layout and atomic writing.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/io/file_output.h"
#include "vh/io/trace_writer.h"

namespace vh::io {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("vh_io_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

TEST(FileOutput, UnwritablePathThrowsAndLeavesNothing) {
  auto dir = temp_dir("unwritable");
  std::string path = (dir / "missing" / "x.json").string();
  EXPECT_THROW(write_file_atomic(path, "{}"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

// A file written in pieces: appended text gathered past the 1 MiB buffer,
// bytes placed at offsets past the end and over appended ones; until commit
// the old file stays, and an AtomicFile dropped uncommitted leaves nothing.
TEST(FileOutput, PiecewiseFileCommitsOrLeavesTheOldOne) {
  auto dir = temp_dir("pieces");
  std::string path = (dir / "p.bin").string();
  write_file_atomic(path, "old");
  const std::string big(std::size_t{3} << 19, 'x');  // 1.5 MiB
  {
    AtomicFile f(path);
    f.write("head:");
    f.write(big);
    f.write_at(big.size() + 10, "end", 3);
    f.write_at(0, "H", 1);
    std::ifstream still(path);
    std::stringstream ss;
    ss << still.rdbuf();
    EXPECT_EQ(ss.str(), "old");
    f.commit();
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string got = ss.str();
  ASSERT_EQ(got.size(), big.size() + 13);
  EXPECT_EQ(got.substr(0, 6), "Head:x");
  EXPECT_EQ(got.substr(got.size() - 3), "end");
  EXPECT_EQ(got[big.size() + 4], 'x');   // the last appended byte
  EXPECT_EQ(got[big.size() + 7], '\0');  // never written: zero
  { AtomicFile dropped(path); dropped.write("never"); }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ifstream again(path, std::ios::binary);
  std::stringstream s2;
  s2 << again.rdbuf();
  EXPECT_EQ(s2.str(), got);
}

TEST(FileOutput, WritesAndReplacesAtomically) {
  auto dir = temp_dir("atomic");
  std::string path = (dir / "a.txt").string();
  write_file_atomic(path, "one");
  write_file_atomic(path, "two");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "two");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(TraceWriter, HeaderEventsAndFramesParseBack) {
  TraceWriter w(60, 7);
  w.add_agent({{"name", "ava"}, {"height", 1.68}});
  w.add_event({{"t", 0.5}, {"agent", "ava"}, {"type", "say"}, {"text", "hello"}});
  w.add_frame({{"t", 0.0167}, {"agents", nlohmann::ordered_json::object()}});
  nlohmann::json j = nlohmann::json::parse(w.str(1.25));
  EXPECT_EQ(j["format"], "vhuman-trace");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["fps"], 60);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_DOUBLE_EQ(j["duration"].get<double>(), 1.25);
  ASSERT_EQ(j["agents"].size(), 1u);
  ASSERT_EQ(j["events"].size(), 1u);
  EXPECT_EQ(j["events"][0]["text"], "hello");
  ASSERT_EQ(j["frames"].size(), 1u);
  EXPECT_EQ(w.event_count(), 1u);
  EXPECT_EQ(w.frame_count(), 1u);
}

TEST(TraceWriter, OneEventPerLineAndKeyOrderKept) {
  TraceWriter w(30, 1);
  w.add_event({{"t", 0}, {"agent", "a"}, {"type", "x"}});
  w.add_event({{"t", 1}, {"agent", "b"}, {"type", "y"}});
  std::string s = w.str(1.0);
  EXPECT_NE(s.find("\n  {\"t\":0,\"agent\":\"a\",\"type\":\"x\"},\n  {\"t\":1,"), std::string::npos);
}

TEST(TraceWriter, EmptyTraceIsValidJson) {
  TraceWriter w(60, 1);
  nlohmann::json j = nlohmann::json::parse(w.str(0.0));
  EXPECT_TRUE(j["events"].empty());
  EXPECT_TRUE(j["frames"].empty());
}

// A trace with both lists, odd text and numbers, for comparing writers.
void fill(TraceWriter& w, int n) {
  w.add_agent({{"name", "ava"}, {"height", 1.68}});
  for (int i = 0; i < n; ++i) {
    w.add_event({{"t", i * 0.0167}, {"agent", i % 2 ? "ava" : "bo"}, {"type", "say"},
                 {"text", "caf\u00e9 \"quoted\" line " + std::to_string(i)}});
    if (i % 7 == 0) w.add_frame({{"t", i * 0.0167}, {"agents", {{"ava", {{"root", {i, 0.5, -i}}}}}}});
  }
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TraceWriter, SpilledTraceIsByteIdenticalToInMemory) {
  TraceWriter kept(60, 3, std::size_t{1} << 30), spilled(60, 3, 0);
  fill(kept, 500);
  fill(spilled, 500);
  EXPECT_EQ(kept.spilled_bytes(), 0u);
  EXPECT_GT(kept.buffered_bytes(), 0u);
  EXPECT_EQ(spilled.buffered_bytes(), 0u);  // a bound of 0 moves every line to the file
  EXPECT_EQ(spilled.spilled_bytes(), kept.buffered_bytes());
  EXPECT_EQ(spilled.event_count(), 500u);
  EXPECT_EQ(spilled.frame_count(), 72u);
  std::string text = kept.str(8.35);
  EXPECT_EQ(spilled.str(8.35), text);
  nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["events"].size(), 500u);
  EXPECT_EQ(j["events"][499]["text"], "caf\u00e9 \"quoted\" line 499");
  EXPECT_EQ(j["frames"].size(), 72u);

  auto dir = temp_dir("spilled");
  std::string path = (dir / "trace.json").string();
  spilled.write(path, 8.35);
  EXPECT_EQ(read_all(path), text);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(TraceWriter, MemoryStaysWithinTheBound) {
  const std::size_t bound = 2000;
  TraceWriter w(60, 1, bound);
  std::size_t most = 0;
  for (int i = 0; i < 20000; ++i) {
    w.add_event({{"t", i}, {"agent", "ava"}, {"type", "gaze_shift"}, {"n", i * 3}});
    most = std::max(most, w.buffered_bytes());
  }
  EXPECT_LE(most, bound);  // each add that passes the bound moves the text out
  EXPECT_GT(w.spilled_bytes(), 100 * bound);
  std::string text = w.str(1.0);
  // Every byte comes back: the empty trace's frame, the list's text, and "\n]" for "]".
  EXPECT_EQ(text.size(), TraceWriter(60, 1).str(1.0).size() + w.spilled_bytes() + w.buffered_bytes() + 1);
  EXPECT_EQ(nlohmann::json::parse(text)["events"].size(), 20000u);
}

TEST(TraceWriter, ReadingBackMidRunThenAddingMoreKeepsOrder) {
  TraceWriter kept(30, 9, std::size_t{1} << 30), spilled(30, 9, 64);
  for (TraceWriter* w : {&kept, &spilled}) {
    for (int i = 0; i < 50; ++i) w->add_event({{"t", i}, {"agent", "a"}, {"type", "x"}});
    (void)w->str(1.0);  // reads the file back: later lines must still follow the earlier ones
    for (int i = 50; i < 100; ++i) w->add_event({{"t", i}, {"agent", "a"}, {"type", "x"}});
  }
  EXPECT_GT(spilled.spilled_bytes(), 0u);
  std::string text = kept.str(2.0);
  EXPECT_EQ(spilled.str(2.0), text);
  nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_EQ(j["events"].size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(j["events"][i]["t"], i);
  EXPECT_TRUE(j["frames"].empty());
}

}  // namespace
}  // namespace vh::io
