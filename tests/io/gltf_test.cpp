// glTF export: read the GLB back with tinygltf and check what it says about
// the scene, the agents' skeletons and the animation against what was recorded.
#include "vh/io/gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "vh/io/contact_sheet.h"
#include "vh/motion/body_mesh.h"

namespace vh::io {
namespace {

using motion::Joint;
using motion::index;

const tinygltf::Node* node(const tinygltf::Model& m, const std::string& name, int* id = nullptr) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) {
      if (id) *id = static_cast<int>(i);
      return &m.nodes[i];
    }
  return nullptr;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  int comps = a.type == TINYGLTF_TYPE_SCALAR ? 1 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : a.type == TINYGLTF_TYPE_MAT4 ? 16 : 4;
  std::vector<float> out(a.count * static_cast<std::size_t>(comps));
  std::memcpy(out.data(), m.buffers[0].data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
  return out;
}

// The sampler output of the channel animating node `id`'s `path`, or empty.
std::vector<float> channel(const tinygltf::Model& m, int id, const std::string& path, std::string* interp = nullptr,
                           std::vector<float>* times = nullptr) {
  for (const auto& anim : m.animations)
    for (const auto& c : anim.channels)
      if (c.target_node == id && c.target_path == path) {
        const auto& s = anim.samplers[static_cast<std::size_t>(c.sampler)];
        if (interp) *interp = s.interpolation;
        if (times) *times = floats(m, s.input);
        return floats(m, s.output);
      }
  return {};
}

class Gltf : public ::testing::Test {
 protected:
  void SetUp() override {
    world::ObjectDesc table;
    table.name = "table";
    table.category = "table";
    table.shape = {world::ShapeKind::Box, {1.6f, 0.75f, 0.9f}, {}};
    table.position = {0.0f, 0.0f, 1.0f};
    table.color = {0.5f, 0.3f, 0.1f};
    world::ObjectDesc ball;
    ball.name = "ball";
    ball.category = "ball";
    ball.shape = {world::ShapeKind::Sphere, glm::vec3(0.22f), {}};
    ball.flags = world::kMovable | world::kGraspable;
    world::ObjectDesc cup = ball;
    cup.name = "cup";
    cup.shape = {world::ShapeKind::Cylinder, {0.08f, 0.1f, 0.08f}, {}};
    cup.position = {0.3f, 0.75f, 1.0f};
    table_ = world_.add(table);
    ball_ = world_.add(ball);
    cup_ = world_.add(cup);
    skeleton_ = motion::Skeleton::humanoid(1.7f);
  }

  // 10 frames at 10 fps: ava walks along +Z from the start, the ball rolls, the
  // cup disappears at frame 5, ben enters at frame 4.
  tinygltf::Model record(std::vector<std::uint8_t>* bytes = nullptr) {
    GltfRecorder rec(world_, 10.0f);
    for (int f = 0; f < 10; ++f) {
      motion::Pose ava = motion::rest_pose(skeleton_);
      ava.root += glm::vec3(0.0f, 0.0f, 0.1f * f);
      ava.rotation[index(Joint::Head)] = glm::angleAxis(0.05f * f, glm::vec3(0, 1, 0));
      poses_.push_back(ava);
      world_.set_transform(ball_, {0.2f * f, 0.0f, 0.0f}, 0.0f, static_cast<std::uint64_t>(f));
      if (f == 5) world_.remove(cup_);
      motion::Pose ben = motion::rest_pose(skeleton_);
      std::vector<GltfAgentFrame> agents = {{"ava", &skeleton_, &poses_.back(), {0.5f, 0.1f, 0.3f}}};
      if (f >= 4) agents.push_back({"ben", &skeleton_, &ben, {0.1f, 0.3f, 0.6f}});
      rec.sample(world_, agents);
    }
    EXPECT_EQ(rec.frame_count(), 10u);
    std::vector<std::uint8_t> glb = rec.glb();
    EXPECT_EQ(glb, rec.glb());  // the same samples give the same bytes
    if (bytes) *bytes = glb;
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, glb.data(), static_cast<unsigned>(glb.size())))
        << err;
    EXPECT_TRUE(err.empty()) << err;
    return m;
  }

  world::World world_;
  world::ObjectId table_, ball_, cup_;
  motion::Skeleton skeleton_;
  std::vector<motion::Pose> poses_;
};

TEST_F(Gltf, ZeroFramesPerSecondIsRejected) {
  EXPECT_THROW(GltfRecorder(world_, 0.0f), std::invalid_argument);
}

TEST_F(Gltf, ObjectsAreMeshesOfTheirShapeAtTheirPlace) {
  tinygltf::Model m = record();
  EXPECT_EQ(m.asset.version, "2.0");
  const tinygltf::Node* t = node(m, "table");
  ASSERT_TRUE(t);
  ASSERT_EQ(t->translation.size(), 3u);
  EXPECT_DOUBLE_EQ(t->translation[2], 1.0);
  const auto& prim = m.meshes[static_cast<std::size_t>(t->mesh)].primitives[0];
  const auto& pos = m.accessors[static_cast<std::size_t>(prim.attributes.at("POSITION"))];
  EXPECT_NEAR(pos.minValues[0], -0.8, 1e-6);
  EXPECT_NEAR(pos.maxValues[0], 0.8, 1e-6);
  EXPECT_NEAR(pos.minValues[1], 0.0, 1e-6);  // base centre at the node's origin
  EXPECT_NEAR(pos.maxValues[1], 0.75, 1e-6);
  EXPECT_NEAR(pos.maxValues[2], 0.45, 1e-6);
  const auto& mat = m.materials[static_cast<std::size_t>(prim.material)];
  EXPECT_NEAR(mat.pbrMetallicRoughness.baseColorFactor[0], 0.5, 1e-6);
  // The sphere spans its diameter; the static table is not animated.
  const tinygltf::Node* b = node(m, "ball");
  const auto& bpos = m.accessors[static_cast<std::size_t>(
      m.meshes[static_cast<std::size_t>(b->mesh)].primitives[0].attributes.at("POSITION"))];
  EXPECT_NEAR(bpos.maxValues[1] - bpos.minValues[1], 0.22, 1e-4);
  int table_id = -1;
  node(m, "table", &table_id);
  EXPECT_TRUE(channel(m, table_id, "translation").empty());
}

TEST_F(Gltf, MovedAndRemovedObjectsAreAnimated) {
  tinygltf::Model m = record();
  int ball = -1, cup = -1;
  node(m, "ball", &ball);
  node(m, "cup", &cup);
  std::vector<float> tr = channel(m, ball, "translation");
  ASSERT_EQ(tr.size(), 30u);
  EXPECT_NEAR(tr[27], 1.8f, 1e-6);  // frame 9: x = 0.2 · 9
  std::string interp;
  std::vector<float> times;
  std::vector<float> scale = channel(m, cup, "scale", &interp, &times);
  EXPECT_EQ(interp, "STEP");
  ASSERT_EQ(scale.size(), 6u);
  EXPECT_FLOAT_EQ(scale[0], 1.0f);
  EXPECT_FLOAT_EQ(scale[3], 0.0f);
  ASSERT_EQ(times.size(), 2u);
  EXPECT_FLOAT_EQ(times[1], 0.5f);  // removed at frame 5 of 10 fps
}

TEST_F(Gltf, AgentsAreSkinnedSkeletonsWithAnAnimationEach) {
  tinygltf::Model m = record();
  int ava = -1, hips = -1;
  const tinygltf::Node* a = node(m, "ava", &ava);
  ASSERT_TRUE(a);
  ASSERT_EQ(a->children.size(), 1u);
  hips = a->children[0];
  EXPECT_EQ(m.nodes[static_cast<std::size_t>(hips)].name, "Hips");
  // Every joint is a node, named as in the BVH.
  for (std::size_t j = 0; j < motion::kJointCount; ++j)
    EXPECT_TRUE(node(m, motion::joint_name(static_cast<Joint>(j)))) << motion::joint_name(static_cast<Joint>(j));
  // The root follows the recorded root, at the recorded times.
  std::vector<float> times;
  std::vector<float> root = channel(m, hips, "translation", nullptr, &times);
  ASSERT_EQ(root.size(), 30u);
  EXPECT_NEAR(root[29], poses_[9].root.z, 1e-6);
  EXPECT_NEAR(times.back(), 0.9f, 1e-6);
  // The head turns as recorded (glTF quaternions are x, y, z, w).
  int head = -1;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == "Head") { head = static_cast<int>(i); break; }
  std::vector<float> rot = channel(m, head, "rotation");
  ASSERT_EQ(rot.size(), 40u);
  glm::quat q9 = poses_[9].rotation[index(Joint::Head)];
  EXPECT_NEAR(rot[36 + 1], q9.y, 1e-6);
  EXPECT_NEAR(rot[36 + 3], q9.w, 1e-6);
  // The body is a skinned mesh at the scene's root, bound to every joint.
  int body = -1;
  const tinygltf::Node* b = node(m, "ava_body", &body);
  ASSERT_TRUE(b);
  ASSERT_GE(b->skin, 0);
  const tinygltf::Skin& skin = m.skins[static_cast<std::size_t>(b->skin)];
  EXPECT_EQ(skin.skeleton, ava);
  ASSERT_EQ(skin.joints.size(), motion::kJointCount);
  EXPECT_EQ(skin.joints[0], hips);
  // Inverse bind matrices undo the rest pose's joint positions.
  motion::WorldPose rest;
  motion::forward_kinematics(skeleton_, motion::rest_pose(skeleton_), rest);
  const std::vector<float> ibm = floats(m, skin.inverseBindMatrices);
  ASSERT_EQ(ibm.size(), 16 * motion::kJointCount);
  const std::size_t elbow = index(Joint::LeftForeArm);
  EXPECT_NEAR(ibm[16 * elbow + 12], -rest.position[elbow].x, 1e-6);
  EXPECT_NEAR(ibm[16 * elbow + 13], -rest.position[elbow].y, 1e-6);
  const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(b->mesh)];
  EXPECT_EQ(mesh.primitives.size(), motion::kBodyRegionCount);
  for (const auto& p : mesh.primitives) {
    EXPECT_TRUE(p.attributes.count("JOINTS_0") && p.attributes.count("WEIGHTS_0"));
    const auto& pos = m.accessors[static_cast<std::size_t>(p.attributes.at("POSITION"))];
    EXPECT_NEAR(pos.maxValues[1], 1.7, 0.01);  // the crown at the agent's height
    EXPECT_NEAR(pos.minValues[1], 0.0, 0.005);  // the soles on the floor
  }
  // One animation per agent with all its channels, and one for the objects.
  ASSERT_EQ(m.animations.size(), 3u);
  EXPECT_EQ(m.animations[0].name, "ava");
  EXPECT_EQ(m.animations[1].name, "ben");
  EXPECT_EQ(m.animations[2].name, "objects");
  EXPECT_EQ(m.animations[0].channels.size(), motion::kJointCount + 1);
  EXPECT_EQ(m.animations[1].channels.size(), motion::kJointCount + 2);  // and its entry
  for (const auto& c : m.animations[0].channels) {
    int n = c.target_node;
    while (n >= 0 && n != ava) {
      int parent = -1;
      for (std::size_t i = 0; i < m.nodes.size(); ++i)
        for (int ch : m.nodes[i].children)
          if (ch == n) parent = static_cast<int>(i);
      n = parent;
    }
    EXPECT_EQ(n, ava) << "a channel of ava's animation drives a node outside her";
  }
  // The frame range is the scene's extras.
  ASSERT_TRUE(m.scenes[0].extras.Has("frames"));
  EXPECT_EQ(m.scenes[0].extras.Get("frames").GetNumberAsInt(), 10);
  // ben enters at frame 4: scale 0 until 0.4 s.
  int ben = -1;
  ASSERT_TRUE(node(m, "ben", &ben));
  std::string interp;
  std::vector<float> st;
  std::vector<float> scale = channel(m, ben, "scale", &interp, &st);
  ASSERT_EQ(scale.size(), 6u);
  EXPECT_FLOAT_EQ(scale[0], 0.0f);
  EXPECT_FLOAT_EQ(scale[3], 1.0f);
  EXPECT_FLOAT_EQ(st[1], 0.4f);
  EXPECT_EQ(interp, "STEP");
  int ben_hips = m.nodes[static_cast<std::size_t>(ben)].children[0];
  std::vector<float> ben_times;
  channel(m, ben_hips, "translation", nullptr, &ben_times);
  ASSERT_EQ(ben_times.size(), 6u);
  EXPECT_NEAR(ben_times.front(), 0.4f, 1e-6);
}

TEST(ContactSheet, TilesFramesInRowsWithLabels) {
  ContactSheet sheet(2, 4);
  world::ViewBuffers v;
  v.width = 40;
  v.height = 20;
  for (int k = 0; k < 3; ++k) {
    v.rgb.assign(40 * 20 * 3, static_cast<std::uint8_t>(50 * (k + 1)));
    sheet.add(v, 0.5 * k);
  }
  world::ViewBuffers s = sheet.compose();
  EXPECT_EQ(s.width, 4 + 2 * (40 + 4));
  EXPECT_EQ(s.height, 4 + 2 * (20 + 4));
  auto px = [&](int x, int y) { return s.rgb[(static_cast<std::size_t>(y) * s.width + x) * 3]; };
  EXPECT_EQ(px(30, 21), 50);        // first tile, below its label
  EXPECT_EQ(px(48 + 30, 21), 100);  // second tile, same row
  EXPECT_EQ(px(30, 45), 150);  // third tile, next row
  EXPECT_EQ(px(48 + 30, 45), 255);  // no fourth tile: background
  EXPECT_EQ(px(46, 6), 255);             // the label stops at its tile's edge
  EXPECT_EQ(px(2, 2), 255);              // the gap
  // The label "0.00s" is drawn: black pixels in the first tile's corner.
  int black = 0;
  for (int y = 4; y < 18; ++y)
    for (int x = 4; x < 50; ++x) black += px(x, y) == 0;
  EXPECT_GT(black, 20);
  world::ViewBuffers other;
  other.width = 10;
  other.height = 10;
  other.rgb.assign(300, 0);
  EXPECT_THROW(sheet.add(other, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace vh::io

namespace vh::io {
namespace {

// A run long enough that the samples go to the recorder's temporary files
// (past 4 MiB of poses): the file written by streaming is the glb() bytes, the
// animation carries every tick's pose, and the poses read back are the ones
// recorded (the BVH's input).
TEST(GltfLongRun, StreamedSamplesComeBackExactly) {
  world::World w;
  world::ObjectDesc ball;
  ball.name = "ball";
  ball.category = "ball";
  ball.shape = {world::ShapeKind::Sphere, glm::vec3(0.22f), {}};
  ball.flags = world::kMovable;
  const world::ObjectId id = w.add(ball);
  const motion::Skeleton skeleton = motion::Skeleton::humanoid(1.7f);
  const std::size_t frames = 12000;  // 12000 poses of ~400 B: past the 4 MiB kept in memory
  auto pose_at = [&](std::size_t f) {
    motion::Pose p = motion::rest_pose(skeleton);
    p.root.z += 0.001f * static_cast<float>(f);
    p.rotation[index(Joint::LeftArm)] = glm::angleAxis(1e-4f * static_cast<float>(f), glm::vec3(0, 0, 1));
    return p;
  };
  GltfRecorder rec(w, 60.0f);
  for (std::size_t f = 0; f < frames; ++f) {
    w.set_transform(id, {0.0f, 0.0f, 0.0005f * static_cast<float>(f)}, 0.0f, f);
    const motion::Pose p = pose_at(f);
    const GltfAgentFrame a{"ava", &skeleton, &p, {0.5f, 0.1f, 0.3f}};
    rec.sample(w, std::span<const GltfAgentFrame>(&a, 1));
  }
  ASSERT_EQ(rec.pose_count("ava"), frames);
  EXPECT_EQ(rec.pose_count("nobody"), 0u);
  std::vector<motion::Pose> back(3);
  rec.read_poses("ava", 11000, back);
  EXPECT_EQ(back[2].root, pose_at(11002).root);
  EXPECT_EQ(back[0].rotation[index(Joint::LeftArm)], pose_at(11000).rotation[index(Joint::LeftArm)]);
  EXPECT_THROW(rec.read_poses("ava", frames - 1, back), std::out_of_range);

  const std::vector<std::uint8_t> glb = rec.glb();
  const auto dir = std::filesystem::temp_directory_path() / "vh_io_gltf_long";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scene.glb").string();
  rec.write(path);
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(file == glb);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, glb.data(), static_cast<unsigned>(glb.size()))) << err;
  int hips = -1, arm = -1, ball_node = -1;
  node(m, "Hips", &hips);
  node(m, "LeftArm", &arm);
  node(m, "ball", &ball_node);
  std::vector<float> times;
  const std::vector<float> root = channel(m, hips, "translation", nullptr, &times);
  ASSERT_EQ(root.size(), 3 * frames);
  ASSERT_EQ(times.size(), frames);
  EXPECT_FLOAT_EQ(times[9000], 9000.0f / 60.0f);
  for (std::size_t f : {std::size_t{0}, std::size_t{2047}, std::size_t{2048}, std::size_t{9999}, frames - 1})
    EXPECT_EQ(root[3 * f + 2], pose_at(f).root.z) << f;
  const std::vector<float> rot = channel(m, arm, "rotation");
  ASSERT_EQ(rot.size(), 4 * frames);
  EXPECT_NEAR(rot[4 * 11999 + 2], glm::normalize(pose_at(11999).rotation[index(Joint::LeftArm)]).z, 1e-7);
  const std::vector<float> ball_at = channel(m, ball_node, "translation");
  ASSERT_EQ(ball_at.size(), 3 * frames);
  EXPECT_EQ(ball_at[3 * 7000 + 2], 0.0005f * 7000.0f);
}

}  // namespace
}  // namespace vh::io
