#include "vh/io/gltf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <type_traits>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "vh/base/angles.h"
#include "vh/io/file_output.h"
#include "vh/motion/body_mesh.h"
#include "spool.h"

namespace vh::io {
namespace {

using motion::Joint;
using motion::index;
// Facets around a round shape, and rings from pole to pole of a sphere.
constexpr int kAround = 24;
constexpr int kRings = 12;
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

// What the glb's binary chunk holds, in order: small pieces (meshes, a few
// keys) kept as bytes, and the per-tick channels, which only reserve their
// place here and are filled from the recorder's spools when the file is
// written (GltfRecorder::serialise).
class ModelBuilder {
 public:
  ModelBuilder() {
    model.asset.version = "2.0";
    model.asset.generator = "vhuman";
    model.buffers.emplace_back();
  }

  struct Piece {
    std::uint64_t offset;
    std::vector<unsigned char> bytes;
  };

  // A buffer view of `bytes` at the next 4-byte boundary; returns its index,
  // and its offset in the binary chunk through `offset`.
  int reserve(std::size_t bytes, int target, std::uint64_t* offset = nullptr) {
    size = (size + 3) / 4 * 4;
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = static_cast<std::size_t>(size);
    v.byteLength = bytes;
    v.target = target;
    if (offset) *offset = size;
    size += bytes;
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  int view(const void* data, std::size_t bytes, int target) {
    std::uint64_t at = 0;
    int v = reserve(bytes, target, &at);
    const auto* p = static_cast<const unsigned char*>(data);
    pieces.push_back({at, {p, p + bytes}});
    return v;
  }

  // comps: 1, 3, 4 or 16 (a 4×4 matrix).
  int accessor(int view, std::size_t count, int comps, int component = TINYGLTF_COMPONENT_TYPE_FLOAT) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.count = count;
    a.type = comps == 1    ? TINYGLTF_TYPE_SCALAR
             : comps == 3  ? TINYGLTF_TYPE_VEC3
             : comps == 16 ? TINYGLTF_TYPE_MAT4
                           : TINYGLTF_TYPE_VEC4;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  // Float accessor of `comps` components (1, 3 or 4); min/max when asked.
  int floats(const std::vector<float>& data, int comps, int target, bool bounds) {
    int a = accessor(view(data.data(), data.size() * sizeof(float), target), data.size() / static_cast<std::size_t>(comps),
                     comps);
    if (bounds) {
      tinygltf::Accessor& acc = model.accessors.back();
      acc.minValues.assign(static_cast<std::size_t>(comps), 1e30);
      acc.maxValues.assign(static_cast<std::size_t>(comps), -1e30);
      for (std::size_t i = 0; i < data.size(); ++i) {
        std::size_t c = i % static_cast<std::size_t>(comps);
        acc.minValues[c] = std::min(acc.minValues[c], static_cast<double>(data[i]));
        acc.maxValues[c] = std::max(acc.maxValues[c], static_cast<double>(data[i]));
      }
    }
    return a;
  }

  // A float accessor whose `count` values of `comps` components are written
  // later at `offset`.
  int deferred(std::size_t count, int comps, std::uint64_t& offset) {
    return accessor(reserve(count * static_cast<std::size_t>(comps) * sizeof(float), 0, &offset), count, comps);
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

  // The agent's skinned body: one primitive per region with triangles, all
  // sharing the vertex attributes; materials[r] is region r's.
  int skinned_mesh(const std::string& name, const motion::BodyMesh& d,
                   const std::array<int, motion::kBodyRegionCount>& materials) {
    std::vector<float> position, normal, weight;
    for (std::size_t v = 0; v < d.position.size(); ++v) {
      position.insert(position.end(), {d.position[v].x, d.position[v].y, d.position[v].z});
      normal.insert(normal.end(), {d.normal[v].x, d.normal[v].y, d.normal[v].z});
      weight.insert(weight.end(), {d.weights[v].x, d.weights[v].y, d.weights[v].z, d.weights[v].w});
    }
    const int pos = floats(position, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    const int nor = floats(normal, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    const int joints = accessor(view(d.joints.data(), d.joints.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                d.joints.size(), 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
    const int weights = floats(weight, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    tinygltf::Mesh m;
    m.name = name;
    for (std::size_t r = 0; r < motion::kBodyRegionCount; ++r) {
      const auto& tri = d.triangles[r];
      if (tri.empty()) continue;
      tinygltf::Primitive p;
      p.attributes = {{"POSITION", pos}, {"NORMAL", nor}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}};
      p.indices = accessor(view(tri.data(), tri.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                           tri.size(), 1, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
      p.material = materials[r];
      p.mode = TINYGLTF_MODE_TRIANGLES;
      m.primitives.push_back(p);
    }
    model.meshes.push_back(m);
    return static_cast<int>(model.meshes.size()) - 1;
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
  std::vector<Piece> pieces;
  std::uint64_t size = 0;  // bytes of the binary chunk laid out so far
};

std::vector<double> vec(const glm::vec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> quat(const glm::quat& q) {
  glm::quat n = glm::normalize(q);
  return {n.x, n.y, n.z, n.w};
}

}  // namespace

namespace {
struct Layout;
}  // namespace

// Per-tick samples wait in spools (spool.h), a few MiB in memory and the rest
// in temporary files, so a run's memory does not grow with its length; the glb
// is written from them channel by channel.
struct GltfRecorder::Impl {
  // One object's sample at one tick: where it is (or was last, once removed).
  struct ObjectSample {
    glm::vec3 position;
    float yaw;
  };
  struct ObjectTrack {
    world::ObjectId id;
    world::ObjectDesc desc;  // as captured
    ObjectSample first{}, last{};
    bool moves = false;                // a sample differs from the first
    std::optional<std::size_t> gone;  // the first tick it was absent
  };
  struct AgentTrack {
    std::string name;
    motion::Skeleton skeleton;
    glm::vec3 color;
    std::size_t first = 0;  // frame index of the first pose
    motion::Pose first_pose;
    std::vector<std::uint64_t> at;  // where each pose is in `poses`
  };
  static_assert(std::is_trivially_copyable_v<motion::Pose> && std::is_trivially_copyable_v<ObjectSample>);

  float fps;
  std::size_t frames = 0;
  std::vector<ObjectTrack> objects;
  std::vector<AgentTrack> agents;
  Spool object_samples{kSpoolMemoryBytes};  // every object each tick, in `objects` order
  Spool poses{kSpoolMemoryBytes};

  // Samples kept in memory per spool before they go to its temporary file.
  static constexpr std::size_t kSpoolMemoryBytes = std::size_t{4} << 20;

  void lay_out_objects(Layout& l) const;
  void lay_out_agents(Layout& l) const;
  void fill_channels(const Layout& l, std::uint64_t base, const Output& out) const;

  motion::Pose pose(const AgentTrack& t, std::size_t i) const {
    motion::Pose p;
    poses.read(t.at[i], &p, sizeof p);
    return p;
  }
};

GltfRecorder::GltfRecorder(const world::World& world, float fps) : impl_(std::make_unique<Impl>()) {
  if (!(fps > 0.0f)) throw std::invalid_argument("GltfRecorder: fps must be > 0");
  impl_->fps = fps;
  world.for_each([&](const world::Object& o) {
    Impl::ObjectSample now{o.desc.position, o.desc.yaw};
    impl_->objects.push_back({o.id, o.desc, now, now, false, std::nullopt});
  });
}

GltfRecorder::~GltfRecorder() = default;

std::size_t GltfRecorder::frame_count() const { return impl_->frames; }

std::size_t GltfRecorder::pose_count(const std::string& name) const {
  for (const Impl::AgentTrack& t : impl_->agents)
    if (t.name == name) return t.at.size();
  return 0;
}

void GltfRecorder::read_poses(const std::string& name, std::size_t first, std::span<motion::Pose> out) const {
  for (const Impl::AgentTrack& t : impl_->agents)
    if (t.name == name) {
      if (first + out.size() > t.at.size()) break;
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = impl_->pose(t, first + i);
      return;
    }
  throw std::out_of_range("GltfRecorder::read_poses: no such poses of " + name);
}

void GltfRecorder::sample(const world::World& world, std::span<const GltfAgentFrame> agents) {
  Impl& im = *impl_;
  for (auto& t : im.objects) {
    const world::Object* o = world.get(t.id);
    if (o) t.last = {o->desc.position, o->desc.yaw};
    else if (!t.gone) t.gone = im.frames;
    if (im.frames == 0) t.first = t.last;
    else if (t.last.position != t.first.position || t.last.yaw != t.first.yaw) t.moves = true;
    im.object_samples.append(&t.last, sizeof t.last);
  }
  for (const GltfAgentFrame& a : agents) {
    auto it = std::find_if(im.agents.begin(), im.agents.end(),
                           [&](const Impl::AgentTrack& t) { return t.name == a.name; });
    if (it == im.agents.end()) {
      im.agents.push_back({a.name, *a.skeleton, a.color, im.frames, *a.pose, {}});
      it = im.agents.end() - 1;
    }
    it->at.push_back(im.poses.append(a.pose, sizeof(motion::Pose)));
  }
  ++im.frames;
}

std::vector<std::uint8_t> GltfRecorder::glb() const {
  std::vector<std::uint8_t> bytes;
  serialise([&](std::uint64_t offset, const void* data, std::size_t n) {
    if (bytes.size() < offset + n) bytes.resize(static_cast<std::size_t>(offset + n));
    std::memcpy(bytes.data() + offset, data, n);
  });
  return bytes;
}

void GltfRecorder::write(const std::string& path) const {
  AtomicFile file(path);
  serialise([&](std::uint64_t offset, const void* data, std::size_t n) { file.write_at(offset, data, n); });
  file.commit();
}

namespace {

// Channels filled after the layout is known: where each goes in the binary
// chunk.
struct TimeFill {
  std::uint64_t offset;
  std::size_t first, count;
};
struct ObjectFill {
  std::size_t object;
  std::uint64_t translation, rotation;
};
struct AgentFill {
  std::size_t agent;
  std::uint64_t translation;
  std::array<std::uint64_t, motion::kJointCount> rotation;
};

// The model with every view placed, and what the per-tick views await.
struct Layout {
  explicit Layout(float fps_) : fps(fps_) {
    b.model.scenes.emplace_back();
    b.model.scenes[0].name = "vhuman";
    b.model.defaultScene = 0;
    objects_anim.name = "objects";
  }

  // Sample times of `count` ticks from `first`; the bounds are the first and
  // last (the times rise).
  int times_from(std::size_t first, std::size_t count) {
    TimeFill f{0, first, count};
    int a = b.deferred(count, 1, f.offset);
    b.model.accessors.back().minValues = {static_cast<double>(static_cast<float>(first) / fps)};
    b.model.accessors.back().maxValues = {static_cast<double>(static_cast<float>(first + count - 1) / fps)};
    times.push_back(f);
    return a;
  }

  float fps;
  ModelBuilder b;
  // One animation per agent (named after it, every channel of its body) and
  // one for the objects that move or go.
  std::vector<tinygltf::Animation> agent_anims;
  tinygltf::Animation objects_anim;
  int all_times = -1;  // shared by every channel that covers the whole run
  std::vector<TimeFill> times;
  std::vector<ObjectFill> objects;
  std::vector<AgentFill> agents;
};

// Little-endian 32-bit words of the GLB header and chunk headers.
void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

// Per-tick channel values are produced this many ticks at a time.
constexpr std::size_t kBlock = 2048;

}  // namespace

void GltfRecorder::Impl::lay_out_objects(Layout& l) const {
  ModelBuilder& b = l.b;
  tinygltf::Animation& anim = l.objects_anim;
  const Impl& im = *this;
  const int all_times = l.all_times;
  for (std::size_t k = 0; k < im.objects.size(); ++k) {
    const auto& t = im.objects[k];
    const world::ObjectDesc& d = t.desc;
    int node = b.node(d.name, -1);
    b.model.nodes[static_cast<std::size_t>(node)].mesh = b.mesh(d.name, shape_mesh(d.shape), b.material(d.name, d.color));
    b.model.nodes[static_cast<std::size_t>(node)].translation = vec(t.first.position);
    b.model.nodes[static_cast<std::size_t>(node)].rotation = quat(glm::angleAxis(t.first.yaw, glm::vec3(0, 1, 0)));
    if (im.frames == 0) continue;
    if (t.moves) {
      ObjectFill f{k, 0, 0};
      b.channel(anim, node, "translation", all_times, b.deferred(im.frames, 3, f.translation), "LINEAR");
      b.channel(anim, node, "rotation", all_times, b.deferred(im.frames, 4, f.rotation), "LINEAR");
      l.objects.push_back(f);
    }
    if (t.gone) {
      // Shown until removed, then at scale 0 (a STEP key at the removal).
      std::size_t g = *t.gone;
      std::vector<float> times = {0.0f, static_cast<float>(g) / im.fps};
      if (g == 0) times = {0.0f};
      std::vector<float> scale = g == 0 ? std::vector<float>{0, 0, 0} : std::vector<float>{1, 1, 1, 0, 0, 0};
      b.channel(anim, node, "scale", b.floats(times, 1, 0, true), b.floats(scale, 3, 0, false), "STEP");
    }
  }

}

namespace {

// Surface colours (linear RGB) of what is not the agent's own colour.
glm::vec3 region_color(motion::BodyRegion r, const glm::vec3& clothes) {
  switch (r) {
    case motion::BodyRegion::Skin: return {0.56f, 0.36f, 0.26f};
    case motion::BodyRegion::Shoes: return {0.04f, 0.035f, 0.03f};
    case motion::BodyRegion::Sclera: return {0.85f, 0.84f, 0.80f};
    case motion::BodyRegion::Iris: return {0.12f, 0.07f, 0.03f};
    case motion::BodyRegion::Pupil: return {0.01f, 0.01f, 0.01f};
    default: return clothes;
  }
}

// The skin's inverse bind matrices: every joint's rest orientation is the
// identity, so each undoes its rest position (column-major 4×4).
std::vector<float> inverse_binds(const motion::BodyMesh& m) {
  std::vector<float> out;
  for (const glm::vec3& p : m.bind) out.insert(out.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x, -p.y, -p.z, 1});
  return out;
}

}  // namespace

void GltfRecorder::Impl::lay_out_agents(Layout& l) const {
  ModelBuilder& b = l.b;
  const Impl& im = *this;
  for (std::size_t k = 0; k < im.agents.size(); ++k) {
    const auto& a = im.agents[k];
    tinygltf::Animation anim;
    anim.name = a.name;
    int root = b.node(a.name, -1);
    std::array<int, motion::kJointCount> nodes{};
    for (std::size_t j = 0; j < motion::kJointCount; ++j) {
      int parent = a.skeleton.parent[j] < 0 ? root : nodes[static_cast<std::size_t>(a.skeleton.parent[j])];
      nodes[j] = b.node(motion::joint_name(static_cast<Joint>(j)), parent);
      b.model.nodes[static_cast<std::size_t>(nodes[j])].translation =
          vec(j == index(Joint::Hips) ? a.first_pose.root : a.skeleton.offset[j]);
    }
    // The body: a skinned mesh at the scene's root (glTF ignores a skinned
    // mesh node's own transform; the joints place it).
    const motion::BodyMesh body = motion::body_mesh(a.skeleton);
    std::array<int, motion::kBodyRegionCount> mats{};
    for (std::size_t r = 0; r < motion::kBodyRegionCount; ++r) {
      const auto region = static_cast<motion::BodyRegion>(r);
      mats[r] = b.material(a.name + "_" + motion::region_name(region), region_color(region, a.color));
    }
    tinygltf::Skin skin;
    skin.name = a.name;
    skin.skeleton = root;
    skin.joints.assign(nodes.begin(), nodes.end());
    const std::vector<float> ibm = inverse_binds(body);
    skin.inverseBindMatrices =
        b.accessor(b.view(ibm.data(), ibm.size() * sizeof(float), 0), motion::kJointCount, 16);
    b.model.skins.push_back(skin);
    const int mesh_node = b.node(a.name + "_body", -1);
    b.model.nodes[static_cast<std::size_t>(mesh_node)].mesh = b.skinned_mesh(a.name + "_body", body, mats);
    b.model.nodes[static_cast<std::size_t>(mesh_node)].skin = static_cast<int>(b.model.skins.size()) - 1;

    const std::size_t n = a.at.size();
    int times = a.first == 0 && n == im.frames ? l.all_times : l.times_from(a.first, n);
    AgentFill f{k, 0, {}};
    b.channel(anim, nodes[index(Joint::Hips)], "translation", times, b.deferred(n, 3, f.translation), "LINEAR");
    for (std::size_t j = 0; j < motion::kJointCount; ++j)
      b.channel(anim, nodes[j], "rotation", times, b.deferred(n, 4, f.rotation[j]), "LINEAR");
    l.agents.push_back(f);
    if (a.first > 0) {
      // Not there until entering.
      std::vector<float> t = {0.0f, static_cast<float>(a.first) / im.fps};
      b.channel(anim, root, "scale", b.floats(t, 1, 0, true), b.floats({0, 0, 0, 1, 1, 1}, 3, 0, false), "STEP");
    }
    l.agent_anims.push_back(std::move(anim));
  }
}

// The per-tick channels, from the spools a block of ticks at a time; `base`
// is where the binary chunk's bytes start.
void GltfRecorder::Impl::fill_channels(const Layout& l, std::uint64_t base, const Output& out) const {
  const Impl& im = *this;
  std::vector<float> values;
  auto put_floats = [&](std::uint64_t offset, std::size_t first, std::size_t comps) {
    out(base + offset + first * comps * sizeof(float), values.data(), values.size() * sizeof(float));
  };
  for (const TimeFill& f : l.times)
    for (std::size_t i = 0; i < f.count; i += kBlock) {
      values.clear();
      for (std::size_t k = i; k < std::min(f.count, i + kBlock); ++k)
        values.push_back(static_cast<float>(f.first + k) / im.fps);
      put_floats(f.offset, i, 1);
    }

  if (!l.objects.empty()) {
    std::vector<Impl::ObjectSample> block;
    const std::size_t per_tick = im.objects.size();
    for (std::size_t i = 0; i < im.frames; i += kBlock) {
      const std::size_t n = std::min(kBlock, im.frames - i);
      block.resize(n * per_tick);
      im.object_samples.read(i * per_tick * sizeof(Impl::ObjectSample), block.data(),
                             block.size() * sizeof(Impl::ObjectSample));
      for (const ObjectFill& f : l.objects) {
        values.clear();
        for (std::size_t t = 0; t < n; ++t) {
          const glm::vec3& p = block[t * per_tick + f.object].position;
          values.insert(values.end(), {p.x, p.y, p.z});
        }
        put_floats(f.translation, i, 3);
        values.clear();
        for (std::size_t t = 0; t < n; ++t) {
          glm::quat q = glm::angleAxis(block[t * per_tick + f.object].yaw, glm::vec3(0, 1, 0));
          values.insert(values.end(), {q.x, q.y, q.z, q.w});
        }
        put_floats(f.rotation, i, 4);
      }
    }
  }

  std::vector<motion::Pose> block;
  for (const AgentFill& f : l.agents) {
    const Impl::AgentTrack& a = im.agents[f.agent];
    for (std::size_t i = 0; i < a.at.size(); i += kBlock) {
      block.resize(std::min(kBlock, a.at.size() - i));
      for (std::size_t t = 0; t < block.size(); ++t) block[t] = im.pose(a, i + t);
      values.clear();
      for (const motion::Pose& p : block) values.insert(values.end(), {p.root.x, p.root.y, p.root.z});
      put_floats(f.translation, i, 3);
      for (std::size_t j = 0; j < motion::kJointCount; ++j) {
        values.clear();
        for (const motion::Pose& p : block) {
          glm::quat q = glm::normalize(p.rotation[j]);
          values.insert(values.end(), {q.x, q.y, q.z, q.w});
        }
        put_floats(f.rotation[j], i, 4);
      }
    }
  }
}

void GltfRecorder::serialise(const Output& out) const {
  const Impl& im = *impl_;
  Layout l(im.fps);
  if (im.frames > 0) l.all_times = l.times_from(0, im.frames);
  im.lay_out_objects(l);
  im.lay_out_agents(l);
  ModelBuilder& b = l.b;
  for (const tinygltf::Animation& a : l.agent_anims) b.model.animations.push_back(a);
  if (!l.objects_anim.channels.empty()) b.model.animations.push_back(l.objects_anim);
  // tinygltf writes the JSON (the buffer left empty); the buffer's length is
  // then set to the laid-out size, since the bytes are written here.
  std::ostringstream json_text;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&b.model, json_text, false, false))
    throw std::runtime_error("glTF: tinygltf could not serialise the scene");
  nlohmann::json doc = nlohmann::json::parse(json_text.str());
  const std::uint64_t bin = (b.size + 3) / 4 * 4;
  doc["buffers"][0] = {{"byteLength", b.size}};
  // glTF has no frame range of its own: the run's, for importers and
  // scripts (docs/outputs.md: Blender keeps its default 1–250 otherwise).
  if (im.frames > 0)
    doc["scenes"][0]["extras"] = {{"fps", im.fps}, {"frames", im.frames},
                                  {"duration_s", static_cast<double>(im.frames - 1) / im.fps}};
  std::string content = doc.dump();
  content.resize((content.size() + 3) / 4 * 4, ' ');
  if (bin + content.size() + 28 > UINT32_MAX)
    throw std::runtime_error("glTF: the scene is past the 4 GiB a glb can hold");

  std::vector<unsigned char> head;
  put_u32(head, 0x46546C67);  // "glTF"
  put_u32(head, 2);
  put_u32(head, static_cast<std::uint32_t>(12 + 8 + content.size() + (bin ? 8 + bin : 0)));
  put_u32(head, static_cast<std::uint32_t>(content.size()));
  put_u32(head, 0x4E4F534A);  // "JSON"
  head.insert(head.end(), content.begin(), content.end());
  if (bin) {
    put_u32(head, static_cast<std::uint32_t>(bin));
    put_u32(head, 0x004E4942);  // "BIN"
  }
  out(0, head.data(), head.size());
  if (!bin) return;
  const std::uint64_t base = head.size();
  if (bin > b.size) {
    const std::uint32_t zero = 0;
    out(base + b.size, &zero, static_cast<std::size_t>(bin - b.size));
  }
  for (const ModelBuilder::Piece& p : b.pieces) out(base + p.offset, p.bytes.data(), p.bytes.size());
  im.fill_channels(l, base, out);
}

}  // namespace vh::io
