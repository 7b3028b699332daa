// The face in the outputs: the eyelid joints of the BVH shut during the
// blinks of the trace and are open between them; its Jaw joint opens with
// the trace's jaw while the agent speaks.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/base/angles.h"
#include "vh/io/bvh.h"
#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"

namespace vh::runtime {
namespace {

using nlohmann::json;
using motion::Joint;
using motion::index;

// The lid's turn down about the eye (degrees) in a BVH frame: its pitch
// relative to the head (+ closes).
float lid_deg(const motion::Pose& p, Joint lid) {
  const glm::vec3 fwd = p.rotation[index(lid)] * glm::vec3(0, 0, 1);
  return std::atan2(-fwd.y, fwd.z) * kRadToDeg;
}

TEST(Face, EyelidsShutDuringTheTracesBlinks) {
  const std::string text = "scene default\nseed 4\nend 8\n";
  Story story = parse_story(text, "blinks.story");
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / "vh_face_blinks").string();
  RunSummary r = run_story(story, o);
  ASSERT_EQ(r.failed(), 0);
  std::ifstream in(o.out_dir + "/trace.json");
  const json t = json::parse(in);
  const io::BvhMotion bvh = io::read_bvh(o.out_dir + "/ava.bvh");
  const double fps = bvh.fps;
  int blinks = 0;
  float open_worst = 0.0f;
  std::vector<bool> in_blink(bvh.frames.size(), false);
  for (const json& e : t["events"]) {
    if (e["type"] != "blink" || e["agent"] != "ava") continue;
    const double start = e["t"].get<double>(), shut = start + e["close_s"].get<double>();
    const double end = start + e["duration_s"].get<double>();
    const double closed = e["closed_s"].get<double>();
    // Mid-way through the shut phase, or the frame nearest the end of the closing.
    const auto mid = static_cast<std::size_t>(std::lround((shut + 0.5 * closed) * fps));
    if (mid >= bvh.frames.size()) continue;
    ++blinks;
    for (Joint lid : {Joint::LeftEyelid, Joint::RightEyelid}) EXPECT_GT(lid_deg(bvh.frames[mid], lid), 70.0f) << start;
    for (std::size_t f = static_cast<std::size_t>(std::max(0.0, std::floor(start * fps)));
         f <= static_cast<std::size_t>(std::ceil(end * fps)) + 1 && f < in_blink.size(); ++f)
      in_blink[f] = true;
  }
  EXPECT_GE(blinks, 1);
  for (std::size_t f = 0; f < bvh.frames.size(); ++f)
    if (!in_blink[f]) open_worst = std::max(open_worst, lid_deg(bvh.frames[f], Joint::LeftEyelid));
  // Open, the lid only follows the eye's vertical turn (≤ 0.8 × ~20°).
  EXPECT_LT(open_worst, 25.0f);
}

// The jaw opens 25° at jaw 1 (motion/src/pose_job.cpp): the BVH's Jaw turn
// is that times the trace's jaw in every frame, and speech opens it.
TEST(Face, TheBvhJawFollowsTheTracesJawWhileSpeaking) {
  const std::string text = "scene default\nseed 4\nat 0.5: ava, say \"Hello there, how are you today?\"\nend 3\n";
  Story story = parse_story(text, "jaw.story");
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / "vh_face_jaw").string();
  RunSummary r = run_story(story, o);
  ASSERT_EQ(r.failed(), 0);
  std::ifstream in(o.out_dir + "/trace.json");
  const json t = json::parse(in);
  const io::BvhMotion bvh = io::read_bvh(o.out_dir + "/ava.bvh");
  int open = 0, compared = 0;
  float worst = 0.0f;
  for (const json& f : t["frames"]) {
    const auto k = static_cast<std::size_t>(std::lround(f["t"].get<double>() * bvh.fps));
    if (k >= bvh.frames.size()) continue;
    const float jaw = f["agents"]["ava"]["jaw"].get<float>();
    const float deg = glm::angle(bvh.frames[k].rotation[index(Joint::Jaw)]) * kRadToDeg;
    worst = std::max(worst, std::abs(deg - 25.0f * jaw));
    ++compared;
    if (deg > 7.5f) ++open;  // jaw above 0.3
  }
  EXPECT_GT(compared, 150);
  EXPECT_LT(worst, 0.05f);
  EXPECT_GE(open, 10);  // a 1.5 s line opens it wide in many frames
}

}  // namespace
}  // namespace vh::runtime
