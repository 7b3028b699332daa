#include "vh/io/output_folder.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "vh/io/file_output.h"
#include "vh/base/diagnostic.h"

namespace vh::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("vh_out_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string get(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Entries of `dir` whose names start with the staging prefix.
int staging_folders(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(".vhuman-out-", 0) == 0) ++n;
  return n;
}

TEST(OutputNames, RefusesWhatIsNotOneFileName) {
  OutputNames names;
  EXPECT_EQ(names.claim("ava.bvh"), "");
  EXPECT_NE(names.claim("").find("empty"), std::string::npos);
  EXPECT_NE(names.claim("..").find("names a folder"), std::string::npos);
  EXPECT_NE(names.claim("../../victim/keep.bvh").find("has a '/'"), std::string::npos);
  EXPECT_NE(names.claim("a\\b.bvh").find("has a '\\'"), std::string::npos);
  EXPECT_NE(names.claim("a\nb.bvh").find("control character 0x0A"), std::string::npos);
  EXPECT_NE(names.claim(std::string(252, 'a') + ".bvh").find("256 bytes long"), std::string::npos);
  EXPECT_EQ(names.claim(std::string(251, 'a') + ".bvh"), "");
}

TEST(OutputNames, RefusesNamesThatDifferOnlyInCase) {
  OutputNames names;
  EXPECT_EQ(names.claim("Ava.bvh"), "");
  EXPECT_NE(names.claim("ava.bvh").find("differ only in case"), std::string::npos);
  EXPECT_EQ(names.claim("ben.bvh"), "");
}

TEST(OutputFolder, ANewFolderAppearsOnlyOnCommit) {
  const fs::path dir = fresh("new");
  const fs::path out = dir / "out";
  {
    OutputFolder f(out.string());
    put(f.path("trace.json"), "new");
    EXPECT_FALSE(fs::exists(out));
    f.commit();
  }
  EXPECT_EQ(get(out / "trace.json"), "new");
  EXPECT_EQ(staging_folders(dir), 0);
}

TEST(OutputFolder, ReplacesThePreviousSetWhole) {
  const fs::path dir = fresh("replace");
  const fs::path out = dir / "out";
  put(out / "trace.json", "old");
  put(out / "ben.bvh", "old");
  put(out / "frames" / "frame_00000.png", "old");
  {
    OutputFolder f(out.string());
    put(f.path("trace.json"), "new");
    put(f.path("ava.bvh"), "new");
    f.commit();
  }
  EXPECT_EQ(get(out / "trace.json"), "new");
  EXPECT_EQ(get(out / "ava.bvh"), "new");
  EXPECT_FALSE(fs::exists(out / "ben.bvh"));  // not a mix of two runs
  EXPECT_FALSE(fs::exists(out / "frames"));   // no stale frames
  EXPECT_EQ(staging_folders(dir), 0);
}

TEST(OutputFolder, AFailedRunLeavesThePreviousSet) {
  const fs::path dir = fresh("failed");
  const fs::path out = dir / "out";
  put(out / "trace.json", "old");
  {
    OutputFolder f(out.string());
    put(f.path("trace.json"), "half");
  }  // no commit: the run failed
  EXPECT_EQ(get(out / "trace.json"), "old");
  EXPECT_EQ(staging_folders(dir), 0);
}

TEST(OutputFolder, RefusesAFolderHoldingAnythingElse) {
  const fs::path dir = fresh("foreign");
  put(dir / "out" / "notes.txt", "mine");
  try {
    OutputFolder f((dir / "out").string());
    FAIL() << "accepted a folder with notes.txt";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 'notes.txt'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(get(dir / "out" / "notes.txt"), "mine");
  EXPECT_EQ(staging_folders(dir), 0);
}

TEST(OutputFolder, RefusesALinkToNothing) {
  const fs::path dir = fresh("dangling");
  fs::create_symlink("nowhere", dir / "out");
  EXPECT_THROW(OutputFolder((dir / "out").string()), InputError);
}

TEST(OutputFolder, FollowsALinkToAFolder) {
  const fs::path dir = fresh("link");
  fs::create_directories(dir / "real");
  fs::create_symlink("real", dir / "out");
  {
    OutputFolder f((dir / "out").string());
    put(f.path("trace.json"), "new");
    f.commit();
  }
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
  EXPECT_EQ(get(dir / "real" / "trace.json"), "new");
}

TEST(OutputFolder, RemovesStagingOfKilledRunsButNotOfLiveOnes) {
  const fs::path dir = fresh("stale");
  put(dir / ".vhuman-out-killed" / "trace.json", "left by a killed run");
  OutputFolder live((dir / "a").string());
  EXPECT_FALSE(fs::exists(dir / ".vhuman-out-killed"));
  EXPECT_EQ(staging_folders(dir), 1);  // live's own
  OutputFolder other((dir / "b").string());
  EXPECT_EQ(staging_folders(dir), 2);  // live's is locked, so kept
}

TEST(FileOutput, RefusesATemporaryLinkAndLeavesItsTargetAlone) {
  const fs::path dir = fresh("tmplink");
  put(dir / "victim", "keep");
  fs::create_symlink(dir / "victim", dir / "trace.json.tmp");
  EXPECT_THROW(write_file_atomic((dir / "trace.json").string(), "{}"), std::runtime_error);
  EXPECT_EQ(get(dir / "victim"), "keep");
  EXPECT_FALSE(fs::exists(dir / "trace.json"));
}

}  // namespace
}  // namespace vh::io
