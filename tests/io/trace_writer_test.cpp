// trace.json layout and atomic writing.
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

}  // namespace
}  // namespace vh::io
