#include "vh/motion/gesture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/diagnostic.h"

namespace vh::motion {
namespace {

const Skeleton& skel() {
  static const Skeleton s = Skeleton::humanoid(1.75f);
  return s;
}

InputError parse_error(const std::string& text) {
  try {
    GestureLibrary::parse(text, "g.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError(SourceLoc{}, "");
}

TEST(GestureLibrary, ReportsMalformedFilesWithLocations) {
  const InputError syntax = parse_error("{\n  \"format\": \"vhuman-gestures\",\n  \"gestures\": [ { ] }");
  EXPECT_EQ(syntax.loc().file, "g.json");
  EXPECT_EQ(syntax.loc().line, 3);
  EXPECT_GT(syntax.loc().column, 10);

  const InputError format = parse_error(R"({"gestures": []})");
  EXPECT_NE(format.message().find("vhuman-gestures"), std::string::npos);

  const std::string few =
      "{\"format\": \"vhuman-gestures\", \"gestures\": [\n"
      "  {\"name\": \"wave\", \"keypoints\": [{\"p\": [0, 0, 0.3]}, {\"p\": [0, 0, 0.4]}]},\n"
      "  {\"name\": \"nod\", \"keypoints\": [{\"p\": [0, 0, 0.3]}]}\n"
      "]}";
  const InputError e = parse_error(few);
  EXPECT_EQ(e.loc().line, 3);  // at the offending gesture
  EXPECT_NE(e.message().find("\"nod\""), std::string::npos);
  EXPECT_NE(e.message().find("at least two"), std::string::npos);

  // Field errors point at the offending value.
  const std::string line2 = "  {\"name\": \"x\", \"keypoints\": [{\"p\": [0, 0, 0.3]}, {\"pos\": [0, 0, 0.4]}]}]}";
  const InputError field = parse_error("{\"format\": \"vhuman-gestures\", \"gestures\": [\n" + line2);
  EXPECT_NE(field.message().find("unknown field \"pos\""), std::string::npos);
  EXPECT_NE(field.message().find("keypoint 2"), std::string::npos);
  EXPECT_EQ(field.loc().line, 2);
  EXPECT_EQ(field.loc().column, static_cast<int>(line2.find("[0, 0, 0.4]")) + 1);

  const std::string bad_line = "  {\"name\": \"x\", \"keypoints\": [{\"p\": [0, \"up\", 1]}, {\"p\": [0, 0, 0.4]}]}]}";
  const InputError bad_p = parse_error("{\"format\": \"vhuman-gestures\", \"gestures\": [\n" + bad_line);
  EXPECT_NE(bad_p.message().find("three numbers"), std::string::npos);
  EXPECT_EQ(bad_p.loc().column, static_cast<int>(bad_line.find("\"up\"")) + 1);

  const InputError short_p = parse_error(
      "{\"format\": \"vhuman-gestures\", \"gestures\": [\n"
      "  {\"name\": \"x\", \"keypoints\": [{\"p\": [0, 0]}, {\"p\": [0, 0, 0.4]}]}]}");
  EXPECT_NE(short_p.message().find("[x, y, z]"), std::string::npos);

  const std::string arm_line = "  {\"name\": \"x\", \"arm\": \"middle\", \"keypoints\": []}]}";
  const InputError arm = parse_error("{\"format\": \"vhuman-gestures\", \"gestures\": [\n" + arm_line);
  EXPECT_EQ(arm.loc().column, static_cast<int>(arm_line.find("\"middle\"")) + 1);

  const InputError dup = parse_error(
      "{\"format\": \"vhuman-gestures\", \"gestures\": [\n"
      "  {\"name\": \"x\", \"keypoints\": [{\"p\": [0, 0, 0.3]}, {\"p\": [0, 0, 0.4]}]},\n"
      "  {\"name\": \"x\", \"keypoints\": [{\"p\": [0, 0, 0.3]}, {\"p\": [0, 0, 0.4]}]}]}");
  EXPECT_EQ(dup.loc().line, 3);
  EXPECT_NE(dup.message().find("twice"), std::string::npos);

  const InputError via = parse_error(
      "{\"format\": \"vhuman-gestures\", \"gestures\": [\n"
      "  {\"name\": \"x\", \"keypoints\": [{\"p\": [0, 0, 0.3]}, {\"p\": [0, 0, 0.4], \"goal\": false}]}]}");
  EXPECT_NE(via.message().find("goals"), std::string::npos);
}

TEST(GestureLibrary, BuiltinHasTheGestures) {
  const GestureLibrary& lib = GestureLibrary::builtin();
  for (const char* name :
       {"wave", "point_at", "beckon", "shrug", "reach_forward", "push", "punch", "stir", "emote_demo"}) {
    EXPECT_NE(lib.find(name), nullptr) << name;
  }
  EXPECT_EQ(lib.find("juggle"), nullptr);
  EXPECT_TRUE(lib.find("point_at")->needs_target);
  EXPECT_TRUE(lib.find("shrug")->both_arms);
  EXPECT_EQ(lib.find("emote_demo")->keys.size(), 5u);
}

TEST(Gesture, EveryGestureRunsOnBothArmsUnderEveryEffort) {
  const GestureLibrary& lib = GestureLibrary::builtin();
  const par::Effort efforts[] = {{}, {1, 1, 1, 1}, {-1, -1, -1, -1}, {0, 1, 1, 0}, {-1, 0, 0, -1}};
  for (const Gesture& g : lib.gestures()) {
    for (Side side : {Side::Left, Side::Right}) {
      const float out = side == Side::Left ? 1.0f : -1.0f;
      const glm::vec3 target(out * 0.6f, 0.2f, 2.0f);
      for (const par::Effort& e : efforts) {
        const ArmMotion m(skel(), gesture_motion(g, skel(), side, e, target));
        const ArmJoints j = arm_joints(side);
        for (int i = 0; i <= m.segment_count(); ++i) {
          const ArmSample s = m.evaluate(m.segment_start(i));
          EXPECT_EQ(s.ik, IkStatus::Reached) << g.name << " goal " << i;
        }
        for (float t = 0.0f; t <= m.duration(); t += 1.0f / 60.0f) {
          const ArmSample s = m.evaluate(t);
          ASSERT_TRUE(within_limits(s.arm.upper, skel().limits[index(j.shoulder)])) << g.name << " " << t;
          ASSERT_TRUE(within_limits(s.arm.lower, skel().limits[index(j.elbow)])) << g.name << " " << t;
        }
      }
    }
  }
}

TEST(Gesture, PointAtAimsTheArmAtTheTarget) {
  const Gesture& g = *GestureLibrary::builtin().find("point_at");
  EXPECT_THROW(gesture_motion(g, skel(), Side::Right, {}), std::invalid_argument);
  for (glm::vec3 target : {glm::vec3(-1.0f, 0.0f, 2.0f), glm::vec3(-0.3f, -0.8f, 1.0f), glm::vec3(-2.0f, 0.5f, 0.5f)}) {
    const ArmMotion m(skel(), gesture_motion(g, skel(), Side::Right, {}, target));
    const ArmSample held = m.evaluate(m.segment_start(2));
    const float cosang = glm::dot(glm::normalize(held.wrist), glm::normalize(target));
    EXPECT_GT(cosang, std::cos(3.0f * 3.14159265f / 180.0f));
    // Returns to rest.
    EXPECT_LT(glm::length(m.evaluate(m.duration()).wrist - m.keypoints().back().position), 0.01f);
  }
}

TEST(Gesture, WaveRaisesTheHandAndSwingsIt) {
  const Gesture& g = *GestureLibrary::builtin().find("wave");
  const ArmMotion m(skel(), gesture_motion(g, skel(), Side::Right, {}));
  int reversals = 0;
  float last_dx = 0.0f;
  glm::vec3 prev = m.evaluate(m.segment_start(1)).wrist;
  for (float t = m.segment_start(1); t <= m.segment_start(6); t += 1.0f / 60.0f) {
    const glm::vec3 w = m.evaluate(t).wrist;
    EXPECT_GT(w.y, 0.1f);  // above the shoulder
    const float dx = w.x - prev.x;
    if (std::abs(dx) > 1e-4f) {
      if (last_dx != 0.0f && (dx > 0) != (last_dx > 0)) ++reversals;
      last_dx = dx;
    }
    prev = w;
  }
  EXPECT_GE(reversals, 3);
}

TEST(Gesture, ScalesWithTheBodyAndStartsWhereTheHandIs) {
  const Gesture& g = *GestureLibrary::builtin().find("push");
  const Skeleton child = Skeleton::humanoid(1.2f);
  const ArmMotionDef big = gesture_motion(g, skel(), Side::Right, {});
  const ArmMotionDef small = gesture_motion(g, child, Side::Right, {});
  EXPECT_NEAR(small.keypoints[2].position.z, big.keypoints[2].position.z * 1.2f / 1.75f, 1e-5f);
  EXPECT_LT(big.keypoints[2].position.x, 0.0f);  // x outward for the right arm is -X
  const glm::vec3 here(-0.1f, -0.3f, 0.3f);
  const ArmMotionDef from = gesture_motion(g, skel(), Side::Right, {}, std::nullopt, here);
  EXPECT_EQ(from.keypoints.front().position, here);
  const glm::vec3 rest = rest_wrist(child, Side::Left);
  LimbRotations r;
  EXPECT_TRUE(solve_arm_local(child, Side::Left, rest, kDefaultSwivel, 0.0f, r).reached());
  EXPECT_GT(rest.x, 0.0f);
  EXPECT_LT(rest.y, -0.3f);
}

}  // namespace
}  // namespace vh::motion
