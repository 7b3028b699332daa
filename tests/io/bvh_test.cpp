#include "vh/io/bvh.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/diagnostic.h"

namespace vh::io {
namespace {

using motion::Joint;
using motion::kJointCount;

// Deterministic poses spanning each joint's range, with a moving root.
std::vector<motion::Pose> sample_poses(const motion::Skeleton& s, int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<motion::Pose> out;
  for (int f = 0; f < n; ++f) {
    motion::Pose p = motion::rest_pose(s);
    p.root += glm::vec3(0.01f * f, 0.02f * std::sin(0.3f * f), -0.015f * f);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const auto& l = s.limits[j];
      const glm::vec3 a = l.min + (l.max - l.min) * glm::vec3(u(rng), u(rng), u(rng));
      p.rotation[j] = motion::from_joint_angles(a);
    }
    out.push_back(p);
  }
  return out;
}

// Rotation angle between two orientations (radians), accurate near zero
// (acos of a float dot product would resolve only ~1e-3 rad).
float angle_between(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d = glm::conjugate(glm::dquat(glm::normalize(a))) * glm::dquat(glm::normalize(b));
  return static_cast<float>(2.0 * std::asin(std::min(1.0, glm::length(glm::dvec3(d.x, d.y, d.z)))));
}

InputError parse_error(const std::string& text) {
  try {
    parse_bvh(text, "a.bvh");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError(SourceLoc{}, "");
}

std::string valid_text() {
  const motion::Skeleton s = motion::Skeleton::humanoid(1.75f);
  return bvh_text(s, sample_poses(s, 2), 30.0f);
}

TEST(Bvh, RejectsMalformedFilesWithLineAndColumn) {
  const InputError empty = parse_error("");
  EXPECT_NE(empty.message().find("HIERARCHY"), std::string::npos);

  const InputError head = parse_error("HIERARCHY\nROOT Pelvis\n{\n");
  EXPECT_EQ(head.loc().file, "a.bvh");
  EXPECT_EQ(head.loc().line, 2);
  EXPECT_EQ(head.loc().column, 6);
  EXPECT_NE(head.message().find("unknown joint \"Pelvis\""), std::string::npos);

  std::string text = valid_text();
  // A corrupted number in the first frame.
  const std::size_t motion_at = text.find("Frame Time:");
  const std::size_t line_end = text.find('\n', motion_at);
  std::string bad = text;
  bad.replace(line_end + 1, 8, "abc     ");
  const InputError num = parse_error(bad);
  EXPECT_NE(num.message().find("frame 1"), std::string::npos);
  EXPECT_EQ(num.loc().column, 1);
  EXPECT_GT(num.loc().line, 100);

  // Truncated: the last frame is short.
  const InputError cut = parse_error(text.substr(0, text.rfind(' ')));
  EXPECT_NE(cut.message().find("end of the file"), std::string::npos);
  // Trailing garbage.
  const InputError extra = parse_error(text + "1 2 3\n");
  EXPECT_NE(extra.message().find("after 2 frames"), std::string::npos);
  // A bad channel name, and a position channel below the root.
  std::string chan = text;
  chan.replace(chan.find("Zrotation Xrotation Yrotation\n    JOINT"), 9, "Qrotation");
  EXPECT_NE(parse_error(chan).message().find("channel name"), std::string::npos);
  std::string pos = text;
  const std::size_t spine = pos.find("CHANNELS 3 Zrotation", pos.find("JOINT Spine"));
  pos.replace(spine + 11, 9, "Xposition");
  EXPECT_NE(parse_error(pos).message().find("only supported on the root"), std::string::npos);
  // A joint under the wrong parent, and a missing joint.
  std::string moved = text;
  moved.replace(moved.find("JOINT LeftEye"), 13, "JOINT LeftArm");
  EXPECT_NE(parse_error(moved).message().find("must be a child of"), std::string::npos);
  // Bad frame time.
  std::string ft = text;
  ft.replace(ft.find("Frame Time: ") + 12, 1, "-");
  EXPECT_NE(parse_error(ft).message().find("frame time"), std::string::npos);
  EXPECT_THROW(read_bvh("/nonexistent/x.bvh"), InputError);
}

TEST(Bvh, WritesEveryJointWithDocumentedChannels) {
  const motion::Skeleton s = motion::Skeleton::humanoid(1.75f);
  const std::string text = bvh_text(s, sample_poses(s, 3), 60.0f);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_NE(text.find(std::string(j == 0 ? "ROOT " : "JOINT ") + motion::joint_name(static_cast<Joint>(j)) + "\n"),
              std::string::npos);
  }
  EXPECT_NE(text.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"), std::string::npos);
  EXPECT_NE(text.find("Frames: 3\nFrame Time: 0.0166666667"), std::string::npos);
  std::size_t sites = 0;
  for (std::size_t at = text.find("End Site"); at != std::string::npos; at = text.find("End Site", at + 1)) ++sites;
  EXPECT_EQ(sites, 10u);  // eyes, lids, jaw, hands, toes, head top
  EXPECT_THROW(bvh_text(s, {}, 0.0f), std::invalid_argument);
}

// The file's figure is as tall as the agent: floor to the HeadTop End Site,
// summed from the file's own offsets (a 1.68 m agent measured 1.57 m, the
// Head joint's chin level plus nothing, before the head top).
TEST(Bvh, HeadTopEndSiteIsAtTheAgentsHeight) {
  for (float height : {1.68f, 1.9f}) {
    const motion::Skeleton s = motion::Skeleton::humanoid(height);
    const std::string text = bvh_text(s, sample_poses(s, 2), 30.0f);
    const BvhMotion back = parse_bvh(text, "h.bvh");
    float y = 0.0f;
    for (int j = static_cast<int>(motion::index(Joint::Head)); j >= 0; j = back.skeleton.parent[static_cast<std::size_t>(j)])
      y += back.skeleton.offset[static_cast<std::size_t>(j)].y;
    const std::size_t top = text.find("JOINT HeadTop");
    ASSERT_NE(top, std::string::npos);
    float x0, y0, z0, x1, y1, z1;
    ASSERT_EQ(std::sscanf(text.c_str() + text.find("OFFSET", top), "OFFSET %f %f %f", &x0, &y0, &z0), 3);
    ASSERT_EQ(std::sscanf(text.c_str() + text.find("OFFSET", text.find("End Site", top)), "OFFSET %f %f %f", &x1, &y1, &z1), 3);
    EXPECT_NEAR(y + y0 + y1, height, 0.01f) << height;
    EXPECT_NEAR(back.skeleton.height, height, 1e-3f);
  }
}

TEST(Bvh, RoundTripsWithin1e4Radians) {
  for (float height : {1.75f, 1.3f}) {
    const motion::Skeleton s = motion::Skeleton::humanoid(height);
    const auto poses = sample_poses(s, 40);
    const BvhMotion back = parse_bvh(bvh_text(s, poses, 60.0f), "mem.bvh");
    ASSERT_EQ(back.frames.size(), poses.size());
    EXPECT_NEAR(back.fps, 60.0f, 1e-3f);
    EXPECT_NEAR(back.skeleton.height, height, 1e-3f);
    EXPECT_NEAR(back.skeleton.hand_length, s.hand_length, 1e-5f);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(back.skeleton.parent[j], s.parent[j]);
      EXPECT_LT(glm::length(back.skeleton.offset[j] - s.offset[j]), 2e-6f);
    }
    float worst = 0.0f;
    for (std::size_t f = 0; f < poses.size(); ++f) {
      EXPECT_LT(glm::length(back.frames[f].root - poses[f].root), 2e-6f);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        worst = std::max(worst, angle_between(back.frames[f].rotation[j], poses[f].rotation[j]));
      }
    }
    EXPECT_LT(worst, 1e-4f);
    // FK agrees too.
    motion::WorldPose a, b;
    motion::forward_kinematics(s, poses[5], a);
    motion::forward_kinematics(back.skeleton, back.frames[5], b);
    for (std::size_t j = 0; j < kJointCount; ++j) EXPECT_LT(glm::length(a.position[j] - b.position[j]), 1e-4f);
  }
}

TEST(Bvh, RoundTripsAtGimbalLock) {
  const motion::Skeleton s = motion::Skeleton::humanoid(1.75f);
  motion::Pose p = motion::rest_pose(s);
  // X = ±90° is the ZXY singularity.
  p.rotation[motion::index(Joint::LeftArm)] =
      glm::angleAxis(0.4f, glm::vec3(0, 0, 1)) * glm::angleAxis(1.5707963f, glm::vec3(1, 0, 0)) *
      glm::angleAxis(0.3f, glm::vec3(0, 1, 0));
  p.rotation[motion::index(Joint::RightArm)] = glm::angleAxis(-1.5707963f, glm::vec3(1, 0, 0));
  const std::vector<motion::Pose> one{p};
  const BvhMotion back = parse_bvh(bvh_text(s, one, 24.0f), "g.bvh");
  for (Joint j : {Joint::LeftArm, Joint::RightArm}) {
    EXPECT_LT(angle_between(back.frames[0].rotation[motion::index(j)], p.rotation[motion::index(j)]), 1e-4f);
  }
}

TEST(Bvh, WritesAtomicallyAndReadsTheFileBack) {
  const motion::Skeleton s = motion::Skeleton::humanoid(1.75f);
  const auto poses = sample_poses(s, 5);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vh_bvh_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "ava.bvh").string();
  write_bvh(path, s, poses, 60.0f);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const BvhMotion back = read_bvh(path);
  EXPECT_EQ(back.frames.size(), 5u);
  EXPECT_THROW(write_bvh((dir / "missing" / "x.bvh").string(), s, poses, 60.0f), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vh::io
