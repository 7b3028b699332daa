#include "vh/motion/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "vh/base/angles.h"
#include "vh/motion/pose_job.h"

namespace vh::motion {
namespace {

float weight_of(const BodyMesh& m, std::size_t v, Joint j) {
  for (std::size_t k = 0; k < 4; ++k)
    if (m.joints[v][k] == index(j)) return m.weights[v][static_cast<int>(k)];
  return 0.0f;
}

// Vertices bound to one joint alone, in a region.
std::vector<std::size_t> bound_to(const BodyMesh& m, Joint j, BodyRegion r) {
  std::set<std::size_t> out;
  for (std::uint32_t v : m.triangles[static_cast<std::size_t>(r)])
    if (weight_of(m, v, j) > 0.999f) out.insert(v);
  return {out.begin(), out.end()};
}

struct Posed {
  Skeleton skeleton = Skeleton::humanoid(1.75f);
  Gait gait{skeleton};
  Pose pose;
  WorldPose world;
  BodyMesh mesh = body_mesh(skeleton);
  std::vector<glm::vec3> skinned;
  Posed() { gait.reset({0, 0, 0}, 0.0f); }
  void run(float eye_yaw, float eye_pitch, float lid_close, float jaw_open) {
    PoseJob j;
    j.skeleton = &skeleton;
    j.gait = &gait;
    j.pose = &pose;
    j.world_pose = &world;
    j.eye_yaw = eye_yaw;
    j.eye_pitch = eye_pitch;
    j.lid_close = lid_close;
    j.jaw_open = jaw_open;
    ASSERT_TRUE(j.Run());
    skin_vertices(mesh, world, skinned);
  }
  glm::vec3 centroid(const std::vector<std::size_t>& vs) const {
    glm::vec3 c{0.0f};
    for (std::size_t v : vs) c += skinned[v];
    return c / static_cast<float>(vs.size());
  }
};

TEST(BodyMesh, WeightsAreNormalisedOverDistinctJoints) {
  const BodyMesh m = body_mesh(Skeleton::humanoid(1.68f));
  ASSERT_GT(m.position.size(), 2000u);
  ASSERT_EQ(m.weights.size(), m.position.size());
  for (std::size_t v = 0; v < m.position.size(); ++v) {
    const glm::vec4 w = m.weights[v];
    EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f) << v;
    std::set<int> used;
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(w[k], 0.0f);
      ASSERT_LT(m.joints[v][static_cast<std::size_t>(k)], kJointCount);
      if (w[k] > 0.0f) {
        EXPECT_TRUE(used.insert(m.joints[v][static_cast<std::size_t>(k)]).second) << v;
      }
    }
    EXPECT_NEAR(glm::length(m.normal[v]), 1.0f, 1e-4f);
  }
  for (const auto& tri : m.triangles) {
    EXPECT_EQ(tri.size() % 3, 0u);
    for (std::uint32_t i : tri) EXPECT_LT(i, m.position.size());
  }
  for (std::size_t r = 0; r < kBodyRegionCount; ++r) EXPECT_FALSE(m.triangles[r].empty()) << r;
}

// The mesh is as tall as the agent (crown to soles) and spans its arms'
// reach to the fingertips, for a short and a tall person.
TEST(BodyMesh, BoundingBoxMatchesHeightAndArmSpan) {
  for (float h : {1.55f, 1.68f, 1.90f}) {
    const Skeleton s = Skeleton::humanoid(h);
    const BodyMesh m = body_mesh(s);
    glm::vec3 lo{1e9f}, hi{-1e9f};
    for (const glm::vec3& p : m.position) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    EXPECT_NEAR(hi.y, h, 0.01f) << h;
    EXPECT_NEAR(lo.y, 0.0f, 0.005f) << h;
    const float reach = m.bind[index(Joint::LeftHand)].x + s.hand_length;
    EXPECT_NEAR(hi.x, reach, 0.015f) << h;
    EXPECT_NEAR(lo.x, -reach, 0.015f) << h;
    // Depth: toe tip forward, the heel and the buttocks back.
    EXPECT_GT(hi.z, m.bind[index(Joint::LeftToeBase)].z + 0.5f * s.toe_length);
    EXPECT_LT(lo.z, -0.05f * h);
  }
}

// Across the elbow, knee and spine the weights blend two joints (not a rigid
// bone each): some vertices are shared about evenly.
TEST(BodyMesh, WeightsBlendAcrossJoints) {
  const BodyMesh m = body_mesh(Skeleton::humanoid(1.75f));
  auto shared = [&](Joint a, Joint b) {
    int n = 0;
    for (std::size_t v = 0; v < m.position.size(); ++v) {
      const float wa = weight_of(m, v, a), wb = weight_of(m, v, b);
      if (wa > 0.25f && wb > 0.25f) ++n;
    }
    return n;
  };
  EXPECT_GE(shared(Joint::LeftArm, Joint::LeftForeArm), 20);
  EXPECT_GE(shared(Joint::RightUpLeg, Joint::RightLeg), 20);
  EXPECT_GE(shared(Joint::Spine1, Joint::Spine2), 20);
  EXPECT_GE(shared(Joint::LeftForeArm, Joint::LeftHand), 20);
  EXPECT_GE(shared(Joint::Head, Joint::Jaw), 20);
}

// Skinning carries the hands with the wrists and keeps a bent elbow's
// surface near the bones (no collapse).
TEST(BodyMesh, SkinFollowsTheJoints) {
  Posed p;
  p.run(0.0f, 0.0f, 0.0f, 0.0f);
  const auto hand = bound_to(p.mesh, Joint::LeftHand, BodyRegion::Skin);
  ASSERT_GT(hand.size(), 100u);
  const glm::vec3 wrist = p.world.position[index(Joint::LeftHand)];
  const glm::vec3 bind = p.mesh.bind[index(Joint::LeftHand)];
  for (std::size_t v : hand)
    EXPECT_NEAR(glm::length(p.skinned[v] - wrist), glm::length(p.mesh.position[v] - bind), 1e-4f);
  // The relaxed arms hang: the fingertips (lowest hand vertex) near the
  // thigh, well below the hips.
  float tip = 1e9f;
  for (std::size_t v : hand) tip = std::min(tip, p.skinned[v].y);
  EXPECT_LT(tip, p.world.position[index(Joint::Hips)].y - 0.1f);
  const glm::vec3 e = p.world.position[index(Joint::LeftForeArm)], w = wrist;
  for (std::size_t v = 0; v < p.mesh.position.size(); ++v) {
    if (weight_of(p.mesh, v, Joint::LeftForeArm) < 0.5f) continue;
    const float t = std::clamp(glm::dot(p.skinned[v] - e, w - e) / glm::dot(w - e, w - e), 0.0f, 1.0f);
    EXPECT_LT(glm::length(p.skinned[v] - (e + t * (w - e))), 0.06f) << v;
  }
}

// The eyeballs turn with the gaze: the pupil's centre, measured from the
// skinned mesh, lies along the eye's direction.
TEST(BodyMesh, PupilsFollowTheEyes) {
  for (float yaw : {-0.4f, 0.0f, 0.35f}) {
    Posed p;
    p.run(yaw, 0.15f, 0.0f, 0.0f);
    for (Joint eye : {Joint::LeftEye, Joint::RightEye}) {
      const glm::vec3 c = p.world.position[index(eye)];
      const glm::vec3 pupil = p.centroid(bound_to(p.mesh, eye, BodyRegion::Pupil)) - c;
      const glm::vec3 head_fwd = p.world.orientation[index(Joint::Head)] * glm::vec3(0, 0, 1);
      const float measured = std::atan2(pupil.x, pupil.z) - std::atan2(head_fwd.x, head_fwd.z);
      EXPECT_NEAR(measured, yaw, 0.03f);
      EXPECT_GT(pupil.y, 0.0f);  // looking up
    }
  }
}

// The upper lid uncovers the pupil when open and comes down over the whole
// iris when shut: its lowest edge, from the skinned mesh, against the eye.
TEST(BodyMesh, LidsCoverTheIrisWhenShut) {
  auto lid_edge_below_centre = [](float close) {
    Posed p;
    p.run(0.0f, 0.0f, close, 0.0f);
    const glm::vec3 c = p.world.position[index(Joint::LeftEye)];
    float lowest = 1e9f;
    for (std::size_t v : bound_to(p.mesh, Joint::LeftEyelid, BodyRegion::Skin))
      if (p.skinned[v].z > c.z) lowest = std::min(lowest, p.skinned[v].y - c.y);
    return lowest / p.skeleton.eye_radius;  // in eye radii, negative below the centre
  };
  EXPECT_GT(lid_edge_below_centre(0.0f), 0.3f);               // above the pupil (0.17 R)
  EXPECT_LT(lid_edge_below_centre(1.0f), -0.6f);              // below the iris (0.53 R)
  EXPECT_GT(lid_edge_below_centre(0.5f), lid_edge_below_centre(1.0f));
}

// The jaw drops the chin by about 3–4 cm at jaw_open = 1 and leaves the
// crown where it was.
TEST(BodyMesh, JawOpensTheMouth) {
  auto extent = [](float jaw) {
    Posed p;
    p.run(0.0f, 0.0f, 0.0f, jaw);
    float chin = 1e9f, crown = -1e9f;
    for (std::uint32_t v : p.mesh.triangles[static_cast<std::size_t>(BodyRegion::Skin)]) {
      if (weight_of(p.mesh, v, Joint::Jaw) > 0.9f) chin = std::min(chin, p.skinned[v].y);
      crown = std::max(crown, p.skinned[v].y);
    }
    return std::pair{chin, crown};
  };
  const auto shut = extent(0.0f), open = extent(1.0f);
  EXPECT_GT(shut.first - open.first, 0.015f);
  EXPECT_LT(shut.first - open.first, 0.05f);
  EXPECT_NEAR(shut.second, open.second, 1e-4f);
}

TEST(BodyMesh, SameSkeletonSameMesh) {
  const BodyMesh a = body_mesh(Skeleton::humanoid(1.7f)), b = body_mesh(Skeleton::humanoid(1.7f));
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.triangles, b.triangles);
}

}  // namespace
}  // namespace vh::motion
