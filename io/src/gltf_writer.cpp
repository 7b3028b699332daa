#include "vh/io/gltf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "vh/base/angles.h"
#include "vh/io/file_output.h"

namespace vh::io {
namespace {

using motion::Joint;
using motion::index;
// Facets around a round shape, and rings from pole to pole of a sphere.
constexpr int kAround = 24;
constexpr int kRings = 12;
// Body segment radii (metres) for a 1.75 m person, scaled by height: close to
// motion::body_capsules, so the mesh matches what rays see.
float segment_radius(Joint j) {
  switch (j) {
    case Joint::Hips: case Joint::Spine: case Joint::Spine1: return 0.12f;
    case Joint::Spine2: return 0.13f;
    case Joint::Neck: return 0.05f;
    case Joint::Head: return 0.095f;
    case Joint::LeftShoulder: case Joint::RightShoulder: return 0.05f;
    case Joint::LeftArm: case Joint::RightArm: return 0.045f;
    case Joint::LeftForeArm: case Joint::RightForeArm: return 0.038f;
    case Joint::LeftHand: case Joint::RightHand: return 0.03f;
    case Joint::LeftUpLeg: case Joint::RightUpLeg: return 0.07f;
    case Joint::LeftLeg: case Joint::RightLeg: return 0.05f;
    case Joint::LeftFoot: case Joint::RightFoot: return 0.04f;
    case Joint::LeftToeBase: case Joint::RightToeBase: return 0.035f;
    default: return 0.0f;  // eyes: inside the head
  }
}

struct MeshData {
  std::vector<float> position, normal;  // xyz each
  std::vector<std::uint32_t> index;
};

// A profile point of a lathe: radius r at height y, with the profile's normal
// (nr outward, ny up). A strip runs from the bottom / inside to the top /
// outside so that triangles wind counter-clockwise seen from outside.
struct ProfilePoint {
  float r, y, nr, ny;
};

// Revolves strips about +Y; sx, sz scale the radius along X and Z (ellipses).
void lathe(MeshData& m, const std::vector<std::vector<ProfilePoint>>& strips, float sx, float sz) {
  for (const auto& strip : strips) {
    std::uint32_t base = static_cast<std::uint32_t>(m.position.size() / 3);
    for (const ProfilePoint& p : strip)
      for (int j = 0; j <= kAround; ++j) {
        float th = 2.0f * kPi * static_cast<float>(j % kAround) / kAround;
        float c = std::cos(th), s = -std::sin(th);
        m.position.insert(m.position.end(), {p.r * c * sx, p.y, p.r * s * sz});
        glm::vec3 n = glm::normalize(glm::vec3(p.nr * c / sx, p.ny, p.nr * s / sz));
        m.normal.insert(m.normal.end(), {n.x, n.y, n.z});
      }
    const std::uint32_t row = kAround + 1;
    for (std::size_t i = 0; i + 1 < strip.size(); ++i)
      for (std::uint32_t j = 0; j < kAround; ++j) {
        std::uint32_t a = base + static_cast<std::uint32_t>(i) * row + j, b = a + 1, c = a + row, d = c + 1;
        // Skip the triangles that collapse at a pole.
        if (strip[i].r > 0.0f) m.index.insert(m.index.end(), {a, b, c});
        if (strip[i + 1].r > 0.0f) m.index.insert(m.index.end(), {b, d, c});
      }
  }
}

// Half a sphere profile from angle a0 to a1 (radians from the south pole),
// centred at height cy.
void arc(std::vector<ProfilePoint>& out, float radius, float cy, float a0, float a1, int steps) {
  for (int k = 0; k <= steps; ++k) {
    float a = a0 + (a1 - a0) * static_cast<float>(k) / steps;
    float nr = std::sin(a), ny = -std::cos(a);
    out.push_back({radius * nr, cy + radius * ny, nr, ny});
  }
  out.front().r = a0 == 0.0f ? 0.0f : out.front().r;
  if (a1 == kPi) out.back().r = 0.0f;
}

// y from 0 to size.y: the object's base centre at the origin.
MeshData box_mesh(const glm::vec3& size) {
  MeshData m;
  glm::vec3 h = size * 0.5f;
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    // Two axes across the face with u × v = n, so the corners below run
    // counter-clockwise seen from outside.
    glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    glm::vec3 v = glm::cross(n, u);
    std::uint32_t base = static_cast<std::uint32_t>(m.position.size() / 3);
    for (auto [su, sv] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}}) {
      glm::vec3 p = (n + u * su + v * sv) * h + glm::vec3(0, h.y, 0);
      m.position.insert(m.position.end(), {p.x, p.y, p.z});
      m.normal.insert(m.normal.end(), {n.x, n.y, n.z});
    }
    m.index.insert(m.index.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

MeshData shape_mesh(const world::Shape& s) {
  MeshData m;
  const glm::vec3 z = s.size;
  switch (s.kind) {
    case world::ShapeKind::Sphere: {
      std::vector<ProfilePoint> p;
      arc(p, 0.5f * z.y, 0.5f * z.y, 0.0f, kPi, kRings);
      lathe(m, {p}, z.x / z.y, z.z / z.y);
      return m;
    }
    case world::ShapeKind::Cylinder: {
      float r = 0.5f;
      lathe(m, {{{0, 0, 0, -1}, {r, 0, 0, -1}}, {{r, 0, 1, 0}, {r, z.y, 1, 0}}, {{r, z.y, 0, 1}, {0, z.y, 0, 1}}},
            z.x, z.z);
      return m;
    }
    case world::ShapeKind::Capsule: {
      float r = 0.5f * std::min(z.x, z.z);
      std::vector<ProfilePoint> p;
      arc(p, r, r, 0.0f, 0.5f * kPi, kRings / 2);
      std::vector<ProfilePoint> top;
      arc(top, r, std::max(r, z.y - r), 0.5f * kPi, kPi, kRings / 2);
      p.insert(p.end(), top.begin(), top.end());
      lathe(m, {p}, z.x / (2 * r), z.z / (2 * r));
      return m;
    }
    case world::ShapeKind::Box:
    case world::ShapeKind::Mesh: return box_mesh(z);
  }
  return m;
}

// A capsule from the origin to `to` (joint-local), radius r.
MeshData segment_mesh(const glm::vec3& to, float r) {
  MeshData m;
  float len = glm::length(to);
  std::vector<ProfilePoint> p;
  arc(p, r, 0.0f, 0.0f, 0.5f * kPi, kRings / 2);
  std::vector<ProfilePoint> top;
  arc(top, r, len, 0.5f * kPi, kPi, kRings / 2);
  p.insert(p.end(), top.begin(), top.end());
  lathe(m, {p}, 1.0f, 1.0f);
  // Turn +Y onto the bone.
  glm::vec3 d = len > 1e-6f ? to / len : glm::vec3(0, 1, 0);
  glm::quat q = d.y < -0.9999f ? glm::angleAxis(kPi, glm::vec3(1, 0, 0))
                               : glm::angleAxis(std::acos(std::clamp(d.y, -1.0f, 1.0f)),
                                                glm::length(glm::cross(glm::vec3(0, 1, 0), d)) < 1e-6f
                                                    ? glm::vec3(1, 0, 0)
                                                    : glm::normalize(glm::cross(glm::vec3(0, 1, 0), d)));
  for (std::size_t i = 0; i < m.position.size(); i += 3) {
    glm::vec3 pp = q * glm::vec3(m.position[i], m.position[i + 1], m.position[i + 2]);
    glm::vec3 nn = q * glm::vec3(m.normal[i], m.normal[i + 1], m.normal[i + 2]);
    std::memcpy(&m.position[i], &pp, sizeof(float) * 3);
    std::memcpy(&m.normal[i], &nn, sizeof(float) * 3);
  }
  return m;
}

class ModelBuilder {
 public:
  ModelBuilder() {
    model.asset.version = "2.0";
    model.asset.generator = "vhuman";
    model.buffers.emplace_back();
  }

  int view(const void* data, std::size_t bytes, int target) {
    auto& buf = model.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  // Float accessor of `comps` components (1, 3 or 4); min/max when asked.
  int floats(const std::vector<float>& data, int comps, int target, bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(float), target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = data.size() / static_cast<std::size_t>(comps);
    a.type = comps == 1 ? TINYGLTF_TYPE_SCALAR : comps == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
    if (bounds) {
      a.minValues.assign(static_cast<std::size_t>(comps), 1e30);
      a.maxValues.assign(static_cast<std::size_t>(comps), -1e30);
      for (std::size_t i = 0; i < data.size(); ++i) {
        std::size_t c = i % static_cast<std::size_t>(comps);
        a.minValues[c] = std::min(a.minValues[c], static_cast<double>(data[i]));
        a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(data[i]));
      }
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  int material(const std::string& name, const glm::vec3& color) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f),
                                              std::clamp(color.b, 0.0f, 1.0f), 1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.8;
    model.materials.push_back(m);
    return static_cast<int>(model.materials.size()) - 1;
  }

  int mesh(const std::string& name, const MeshData& d, int material) {
    tinygltf::Primitive p;
    p.attributes["POSITION"] = floats(d.position, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    p.attributes["NORMAL"] = floats(d.normal, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    tinygltf::Accessor ia;
    ia.bufferView = view(d.index.data(), d.index.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    ia.count = d.index.size();
    ia.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(ia);
    p.indices = static_cast<int>(model.accessors.size()) - 1;
    p.material = material;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(p);
    model.meshes.push_back(m);
    return static_cast<int>(model.meshes.size()) - 1;
  }

  int node(const std::string& name, int parent) {
    tinygltf::Node n;
    n.name = name;
    model.nodes.push_back(n);
    int id = static_cast<int>(model.nodes.size()) - 1;
    if (parent >= 0) model.nodes[static_cast<std::size_t>(parent)].children.push_back(id);
    else model.scenes[0].nodes.push_back(id);
    return id;
  }

  void channel(tinygltf::Animation& anim, int node, const char* path, int input, int output, const char* interp) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = interp;
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  }

  tinygltf::Model model;
};

std::vector<double> vec(const glm::vec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> quat(const glm::quat& q) {
  glm::quat n = glm::normalize(q);
  return {n.x, n.y, n.z, n.w};
}

}  // namespace

struct GltfRecorder::Impl {
  struct ObjectTrack {
    world::ObjectId id;
    world::ObjectDesc desc;  // as captured
    std::vector<glm::vec3> position;
    std::vector<float> yaw;
    std::vector<bool> present;
  };
  struct AgentTrack {
    std::string name;
    motion::Skeleton skeleton;
    glm::vec3 color;
    std::size_t first = 0;  // frame index of the first pose
    std::vector<motion::Pose> poses;
  };
  float fps;
  std::size_t frames = 0;
  std::vector<ObjectTrack> objects;
  std::vector<AgentTrack> agents;
};

GltfRecorder::GltfRecorder(const world::World& world, float fps) : impl_(std::make_unique<Impl>()) {
  if (!(fps > 0.0f)) throw std::invalid_argument("GltfRecorder: fps must be > 0");
  impl_->fps = fps;
  world.for_each([&](const world::Object& o) { impl_->objects.push_back({o.id, o.desc, {}, {}, {}}); });
}

GltfRecorder::~GltfRecorder() = default;

std::size_t GltfRecorder::frame_count() const { return impl_->frames; }

std::span<const motion::Pose> GltfRecorder::poses(const std::string& name) const {
  for (const Impl::AgentTrack& t : impl_->agents)
    if (t.name == name) return t.poses;
  return {};
}

void GltfRecorder::sample(const world::World& world, std::span<const GltfAgentFrame> agents) {
  for (auto& t : impl_->objects) {
    const world::Object* o = world.get(t.id);
    t.present.push_back(o != nullptr);
    t.position.push_back(o ? o->desc.position : (t.position.empty() ? t.desc.position : t.position.back()));
    t.yaw.push_back(o ? o->desc.yaw : (t.yaw.empty() ? t.desc.yaw : t.yaw.back()));
  }
  for (const GltfAgentFrame& a : agents) {
    auto it = std::find_if(impl_->agents.begin(), impl_->agents.end(),
                           [&](const Impl::AgentTrack& t) { return t.name == a.name; });
    if (it == impl_->agents.end()) {
      impl_->agents.push_back({a.name, *a.skeleton, a.color, impl_->frames, {}});
      it = impl_->agents.end() - 1;
    }
    it->poses.push_back(*a.pose);
  }
  ++impl_->frames;
}

std::vector<std::uint8_t> GltfRecorder::glb() const {
  const std::string bytes = glb_bytes();
  return {bytes.begin(), bytes.end()};
}

// The GLB as one string. The model (all samples as floats) is freed before
// the bytes are taken from the stream, and they are moved out, not copied:
// at the peak a run holds the model and the stream, not four copies of the
// samples (a 1-hour run's are about 190 MB each).
std::string GltfRecorder::glb_bytes() const {
  std::ostringstream os;
  serialise(os);
  return std::move(os).str();
}

void GltfRecorder::serialise(std::ostream& os) const {
  const Impl& im = *impl_;
  ModelBuilder b;
  b.model.scenes.emplace_back();
  b.model.scenes[0].name = "vhuman";
  b.model.defaultScene = 0;
  tinygltf::Animation anim;
  anim.name = "run";

  // Sample times, shared by every channel that covers the whole run.
  auto times_from = [&](std::size_t first, std::size_t count) {
    std::vector<float> t(count);
    for (std::size_t i = 0; i < count; ++i) t[i] = static_cast<float>(first + i) / im.fps;
    return b.floats(t, 1, 0, true);
  };
  int all_times = im.frames > 0 ? times_from(0, im.frames) : -1;

  for (const auto& t : im.objects) {
    const world::ObjectDesc& d = t.desc;
    int node = b.node(d.name, -1);
    b.model.nodes[static_cast<std::size_t>(node)].mesh = b.mesh(d.name, shape_mesh(d.shape), b.material(d.name, d.color));
    glm::vec3 p0 = t.position.empty() ? d.position : t.position.front();
    float y0 = t.yaw.empty() ? d.yaw : t.yaw.front();
    b.model.nodes[static_cast<std::size_t>(node)].translation = vec(p0);
    b.model.nodes[static_cast<std::size_t>(node)].rotation = quat(glm::angleAxis(y0, glm::vec3(0, 1, 0)));
    if (im.frames == 0) continue;
    bool moves = std::any_of(t.position.begin(), t.position.end(), [&](const glm::vec3& p) { return p != p0; }) ||
                 std::any_of(t.yaw.begin(), t.yaw.end(), [&](float y) { return y != y0; });
    if (moves) {
      std::vector<float> pos, rot;
      for (std::size_t i = 0; i < im.frames; ++i) {
        pos.insert(pos.end(), {t.position[i].x, t.position[i].y, t.position[i].z});
        glm::quat q = glm::angleAxis(t.yaw[i], glm::vec3(0, 1, 0));
        rot.insert(rot.end(), {q.x, q.y, q.z, q.w});
      }
      b.channel(anim, node, "translation", all_times, b.floats(pos, 3, 0, false), "LINEAR");
      b.channel(anim, node, "rotation", all_times, b.floats(rot, 4, 0, false), "LINEAR");
    }
    auto gone = std::find(t.present.begin(), t.present.end(), false);
    if (gone != t.present.end()) {
      // Shown until removed, then at scale 0 (a STEP key at the removal).
      std::size_t k = static_cast<std::size_t>(gone - t.present.begin());
      std::vector<float> times = {0.0f, static_cast<float>(k) / im.fps};
      if (k == 0) times = {0.0f};
      std::vector<float> scale = k == 0 ? std::vector<float>{0, 0, 0} : std::vector<float>{1, 1, 1, 0, 0, 0};
      b.channel(anim, node, "scale", b.floats(times, 1, 0, true), b.floats(scale, 3, 0, false), "STEP");
    }
  }

  for (const auto& a : im.agents) {
    int root = b.node(a.name, -1);
    int mat = b.material(a.name, a.color);
    const float s = a.skeleton.height / 1.75f;
    std::array<int, motion::kJointCount> nodes{};
    for (std::size_t j = 0; j < motion::kJointCount; ++j) {
      int parent = a.skeleton.parent[j] < 0 ? root : nodes[static_cast<std::size_t>(a.skeleton.parent[j])];
      nodes[j] = b.node(motion::joint_name(static_cast<Joint>(j)), parent);
      b.model.nodes[static_cast<std::size_t>(nodes[j])].translation =
          vec(j == index(Joint::Hips) ? a.poses.front().root : a.skeleton.offset[j]);
    }
    // One segment per bone, to each child (leaves: to the end of the hand,
    // head and toe).
    for (std::size_t j = 0; j < motion::kJointCount; ++j) {
      float r = segment_radius(static_cast<Joint>(j)) * s;
      if (r <= 0.0f) continue;
      std::vector<glm::vec3> ends;
      for (std::size_t c = 0; c < motion::kJointCount; ++c)
        if (a.skeleton.parent[c] == static_cast<int>(j)) ends.push_back(a.skeleton.offset[c]);
      // Eyes are the head's children but not its bone: the head's segment goes up.
      if (static_cast<Joint>(j) == Joint::Head) ends = {glm::vec3(0, a.skeleton.head_length - r, 0)};
      if (ends.empty()) {
        Joint jj = static_cast<Joint>(j);
        if (jj == Joint::LeftHand) ends = {glm::vec3(a.skeleton.hand_length - r, 0, 0)};
        else if (jj == Joint::RightHand) ends = {glm::vec3(-(a.skeleton.hand_length - r), 0, 0)};
        else ends = {glm::vec3(0, 0, a.skeleton.toe_length - r)};
      }
      for (std::size_t e = 0; e < ends.size(); ++e) {
        std::string name = a.name + "_" + motion::joint_name(static_cast<Joint>(j)) + "_segment" +
                           (ends.size() > 1 ? std::to_string(e + 1) : std::string());
        int seg = b.node(name, nodes[j]);
        b.model.nodes[static_cast<std::size_t>(seg)].mesh = b.mesh(name, segment_mesh(ends[e], r), mat);
      }
    }
    if (a.poses.empty()) continue;
    int times = a.first == 0 && a.poses.size() == im.frames ? all_times : times_from(a.first, a.poses.size());
    std::vector<float> root_pos;
    for (const auto& p : a.poses) root_pos.insert(root_pos.end(), {p.root.x, p.root.y, p.root.z});
    b.channel(anim, nodes[index(Joint::Hips)], "translation", times, b.floats(root_pos, 3, 0, false), "LINEAR");
    for (std::size_t j = 0; j < motion::kJointCount; ++j) {
      std::vector<float> rot;
      for (const auto& p : a.poses) {
        glm::quat q = glm::normalize(p.rotation[j]);
        rot.insert(rot.end(), {q.x, q.y, q.z, q.w});
      }
      b.channel(anim, nodes[j], "rotation", times, b.floats(rot, 4, 0, false), "LINEAR");
    }
    if (a.first > 0) {
      // Not there until entering.
      std::vector<float> t = {0.0f, static_cast<float>(a.first) / im.fps};
      b.channel(anim, root, "scale", b.floats(t, 1, 0, true), b.floats({0, 0, 0, 1, 1, 1}, 3, 0, false), "STEP");
    }
  }
  if (!anim.channels.empty()) b.model.animations.push_back(anim);

  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&b.model, os, false, true))
    throw std::runtime_error("glTF: tinygltf could not serialise the scene");
}

void GltfRecorder::write(const std::string& path) const { write_file_atomic(path, glb_bytes()); }

}  // namespace vh::io
