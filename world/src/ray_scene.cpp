#include "vh/world/ray_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include <embree3/rtcore.h>
#include <glm/common.hpp>
#include <glm/ext/vector_float4.hpp>
#include <glm/geometric.hpp>

#include "mesh.h"
#include "ray_geometry.h"

namespace vh::world {
namespace {

using namespace rays;

constexpr unsigned kInvalid = RTC_INVALID_GEOMETRY_ID;
// The bodies' BVH is refitted as they move, and built afresh this often (updates).
constexpr int kRefitsPerBuild = 30;

// Sample points sit this fraction of the way from the bounds' centre to the
// surface, so they never touch what the object rests on.
constexpr float kSampleInset = 0.9f;

// Shading: a fixed key light from above and in front, plus ambient.
const glm::vec3 kLightDir = glm::normalize(glm::vec3(0.35f, 1.0f, 0.25f));
constexpr float kAmbient = 0.3f;
constexpr float kDiffuse = 0.7f;
const glm::vec3 kDefaultBodyColor = AgentDesc{}.color;

// 4096 steps of linear intensity to 8-bit sRGB: finer than the output's
// quantisation in the darks, and no pow() per pixel.
constexpr int kSrgbSteps = 4096;
const std::array<std::uint8_t, kSrgbSteps + 1>& srgb_table() {
  static const auto table = [] {
    std::array<std::uint8_t, kSrgbSteps + 1> t{};
    for (int i = 0; i <= kSrgbSteps; ++i) {
      const double l = static_cast<double>(i) / kSrgbSteps;
      const double e = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
      t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(e * 255.0));
    }
    return t;
  }();
  return table;
}

std::uint8_t to_srgb(float linear, const std::array<std::uint8_t, kSrgbSteps + 1>& table) {
  const float v = std::clamp(linear, 0.0f, 1.0f);
  return table[static_cast<std::size_t>(v * kSrgbSteps + 0.5f)];
}

// What a top-level geometry id stands for.
struct TopEntry {
  enum class Kind : std::uint8_t { Statics, Object, Body };
  Kind kind = Kind::Statics;
  std::uint32_t index = 0;  // slot for Object (Body: every body is in one geometry)
};

}  // namespace

struct RayScene::Impl {
  struct SlotRecord {
    bool live = false;
    bool movable = false;
    std::uint32_t generation = 0;
    glm::vec3 position{0.0f};
    float yaw = 0.0f;
    Pose pose;
    glm::vec3 color{0.7f};
    std::vector<glm::vec3> samples;  // object frame
    std::vector<float> capsule_vertices;  // for a capsule shape drawn as one
    RTCScene child = nullptr;        // movable objects only
    RTCGeometry instance = nullptr;  // movable objects only
  };
  struct BodyRecord {
    std::size_t first = 0;  // its capsules in body_capsules
    std::size_t count = 0;
  };

  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  RTCScene statics = nullptr;
  std::uint64_t layout_version = 0;
  std::uint64_t builds = 0;
  std::vector<SlotRecord> slots;            // by ObjectId::index
  std::vector<std::uint32_t> static_slots;  // static child geometry id -> slot
  std::vector<TopEntry> top_entries;        // top-level geometry id -> what it is
  std::vector<BodyRecord> bodies;
  // Every body's capsules in one user geometry: the capsules themselves and
  // which body each is.
  std::vector<Capsule> body_capsules;
  std::vector<std::uint32_t> capsule_body;
  std::vector<glm::vec4> body_spheres;
  BodyGeometry body_user{&body_capsules, &capsule_body, &body_spheres};
  RTCGeometry body_geometry = nullptr;
  int refits = 0;  // since the bodies' BVH was last built
  std::vector<glm::vec3> body_colors;
  // Tessellations and sample points by shape, so rebuilding after an object
  // is added does not re-read every OBJ file.
  struct ShapeData {
    TriangleMesh mesh;
    std::vector<glm::vec3> samples;  // object frame
  };
  std::map<std::tuple<int, float, float, float, std::string>, ShapeData> shapes;

  std::mutex error_mutex;
  std::string error;

  Impl() {
    // One thread: the simulation's step is single-threaded by design, and
    // the per-tick BVH updates are small enough that a thread pool's
    // hand-offs (and, on a busy machine, its spinning) cost more than they save.
    device = rtcNewDevice("threads=1");
    if (!device) {
      throw std::runtime_error("Embree: cannot create a device (error " +
                               std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
    }
    rtcSetDeviceErrorFunction(device, &Impl::on_error, this);
  }
  ~Impl() {
    release();
    rtcReleaseDevice(device);
  }

  static void on_error(void* user, RTCError code, const char* message) {
    auto* self = static_cast<Impl*>(user);
    const std::lock_guard lock(self->error_mutex);
    if (self->error.empty()) {
      self->error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                    (message ? message : "(no message)");
    }
  }
  // Embree reports through the callback; the error becomes an exception here,
  // outside Embree's own frames.
  void check() {
    const std::lock_guard lock(error_mutex);
    if (!error.empty()) {
      std::string e;
      e.swap(error);
      throw std::runtime_error(e);
    }
  }

  void release() {
    for (auto& s : slots) {
      if (s.instance) rtcReleaseGeometry(s.instance);
      if (s.child) rtcReleaseScene(s.child);
    }
    if (body_geometry) rtcReleaseGeometry(body_geometry);
    body_geometry = nullptr;
    if (statics) rtcReleaseScene(statics);
    if (top) rtcReleaseScene(top);
    slots.clear();
    bodies.clear();
    body_capsules.clear();
    body_spheres.clear();
    capsule_body.clear();
    static_slots.clear();
    top_entries.clear();
    statics = nullptr;
    top = nullptr;
  }

  const ShapeData& shape_data(const Shape& shape) {
    auto key = std::make_tuple(static_cast<int>(shape.kind), shape.size.x, shape.size.y,
                               shape.size.z, shape.kind == ShapeKind::Mesh ? shape.mesh : "");
    auto it = shapes.find(key);
    if (it == shapes.end()) {
      TriangleMesh m = tessellate(shape);
      std::vector<glm::vec3> samples = samples_of(m);
      it = shapes.emplace(std::move(key), ShapeData{std::move(m), std::move(samples)}).first;
    }
    return it->second;
  }

  // The 27 sample points: the bounds' centre and, towards each of the 26
  // face, edge and corner directions of the bounds, the mean of the surface
  // vertices furthest along it, pulled in towards the centre.
  static std::vector<glm::vec3> samples_of(const TriangleMesh& m) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& v : m.vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float tie = 1e-4f * std::max(1e-3f, glm::length(hi - lo));
    // The 8 corner directions first (a coarse look takes only those), then
    // the centre, then the 18 face and edge directions.
    const auto toward = [&](const glm::vec3& dir) {
      const glm::vec3 d = glm::normalize(dir);
      float best = -INFINITY;
      for (const auto& v : m.vertices) best = std::max(best, glm::dot(v - centre, d));
      glm::vec3 sum(0.0f);
      int n = 0;
      for (const auto& v : m.vertices) {
        if (glm::dot(v - centre, d) >= best - tie) sum += v, ++n;
      }
      return centre + (sum / static_cast<float>(n) - centre) * kSampleInset;
    };
    std::vector<glm::vec3> out;
    for (const bool corners : {true, false}) {
      if (!corners) out.push_back(centre);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            if ((dx != 0 || dy != 0 || dz != 0) && (dx != 0 && dy != 0 && dz != 0) == corners)
              out.push_back(toward(glm::vec3(dx, dy, dz)));
    }
    return out;
  }


  // Adds one object's geometry to scene, its points mapped by pose (the
  // identity for a movable object's own child scene).
  // Returns how many geometries it attached.
  int add_object_geometry(RTCScene scene, SlotRecord& record, const Shape& shape, const Pose& pose,
                          std::uint32_t slot) {
    const glm::vec3& s = shape.size;
    RTCGeometry g = nullptr;
    const bool round_xz = nearly_equal(s.x, s.z);
    if (shape.kind == ShapeKind::Sphere && round_xz && nearly_equal(s.x, s.y)) {
      g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
      const glm::vec3 c = pose.apply({0.0f, s.y * 0.5f, 0.0f});
      v[0] = c.x, v[1] = c.y, v[2] = c.z, v[3] = s.x * 0.5f;
    } else if (shape.kind == ShapeKind::Capsule && round_xz && s.y > s.x) {
      const float r = s.x * 0.5f;
      record.capsule_vertices.assign(8, 0.0f);
      write_capsule_vertices({pose.apply({0.0f, r, 0.0f}), pose.apply({0.0f, s.y - r, 0.0f}), r},
                             record.capsule_vertices.data());
      const CapsuleGeometry c(device, record.capsule_vertices.data(), 1, encode(slot), encode(slot), nullptr,
                              &object_occlusion_filter);
      rtcAttachGeometry(scene, c.sides);
      rtcAttachGeometry(scene, c.ends);
      c.release();
      return 2;
    } else {
      const TriangleMesh& m = shape_data(shape).mesh;
      g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
      for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const glm::vec3 p = pose.apply(m.vertices[i]);
        v[3 * i] = p.x, v[3 * i + 1] = p.y, v[3 * i + 2] = p.z;
      }
      auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.indices.size() / 3));
      std::copy(m.indices.begin(), m.indices.end(), idx);
    }
    rtcSetGeometryUserData(g, encode(slot));
    rtcSetGeometryOccludedFilterFunction(g, &object_occlusion_filter);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    return 1;
  }

  void build(const World& world) {
    // Every shape is tessellated (and every OBJ read) before the old scene is
    // let go, so a bad mesh leaves the previous scene usable.
    world.for_each([&](const Object& o) { shape_data(o.desc.shape); });
    release();
    layout_version = world.layout_version();
    top = rtcNewScene(device);
    rtcSetSceneBuildQuality(top, RTC_BUILD_QUALITY_LOW);
    rtcSetSceneFlags(top, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
    statics = rtcNewScene(device);
    rtcSetSceneFlags(statics, RTC_SCENE_FLAG_ROBUST);

    world.for_each([&](const Object& o) {
      const std::uint32_t slot = o.id.index;
      if (slot >= slots.size()) slots.resize(slot + 1);
      SlotRecord& r = slots[slot];
      r.live = true;
      r.movable = (o.desc.flags & kMovable) != 0 || o.held_by >= 0;
      r.generation = o.id.generation;
      r.position = o.desc.position;
      r.yaw = o.desc.yaw;
      r.pose = Pose::of(o.desc.position, o.desc.yaw);
      r.color = o.desc.color;
      r.samples = shape_data(o.desc.shape).samples;
      if (r.movable) {
        r.child = rtcNewScene(device);
        rtcSetSceneFlags(r.child, RTC_SCENE_FLAG_ROBUST);
        add_object_geometry(r.child, r, o.desc.shape, Pose{}, slot);
        rtcCommitScene(r.child);
        r.instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(r.instance, r.child);
        const auto xf = r.pose.matrix();
        rtcSetGeometryTransform(r.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xf.data());
        rtcCommitGeometry(r.instance);
        attach_top(r.instance, {TopEntry::Kind::Object, slot});
      } else {
        const int n = add_object_geometry(statics, r, o.desc.shape, r.pose, slot);
        static_slots.insert(static_slots.end(), static_cast<std::size_t>(n), slot);
      }
    });
    rtcCommitScene(statics);
    RTCGeometry inst = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, statics);
    rtcCommitGeometry(inst);
    attach_top(inst, {TopEntry::Kind::Statics, 0});
    rtcReleaseGeometry(inst);

    const auto& bs = world.bodies();
    for (std::size_t i = 0; i < bs.size(); ++i) {
      const auto& caps = bs[i].capsules;
      bodies.push_back({body_capsules.size(), caps.size()});
      body_capsules.insert(body_capsules.end(), caps.begin(), caps.end());
      for (const Capsule& c : caps) body_spheres.push_back(bounding_sphere(c));
      capsule_body.insert(capsule_body.end(), caps.size(), static_cast<std::uint32_t>(i));
    }
    if (!body_capsules.empty()) {
      body_geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(body_geometry, static_cast<unsigned>(body_capsules.size()));
      rtcSetGeometryUserData(body_geometry, &body_user);
      rtcSetGeometryBoundsFunction(body_geometry, &body_bounds, nullptr);
      rtcSetGeometryIntersectFunction(body_geometry, &body_intersect);
      rtcSetGeometryOccludedFunction(body_geometry, &body_occluded);
      rtcSetGeometryBuildQuality(body_geometry, RTC_BUILD_QUALITY_LOW);
      rtcCommitGeometry(body_geometry);
      attach_top(body_geometry, {TopEntry::Kind::Body, 0});
    }
    refits = 0;
    rtcCommitScene(top);
    ++builds;
    check();
  }

  void attach_top(RTCGeometry g, TopEntry e) {
    const unsigned id = rtcAttachGeometry(top, g);
    if (id >= top_entries.size()) top_entries.resize(id + 1);
    top_entries[id] = e;
  }

  // Moves instances and bodies in place; false when the change needs a rebuild.
  bool refresh(const World& world) {
    if (world.layout_version() != layout_version) return false;
    bool ok = true;
    bool dirty = false;
    world.for_each([&](const Object& o) {
      if (!ok) return;
      const std::uint32_t slot = o.id.index;
      if (slot >= slots.size() || !slots[slot].live || slots[slot].generation != o.id.generation) {
        ok = false;
        return;
      }
      SlotRecord& r = slots[slot];
      r.color = o.desc.color;
      const bool movable = (o.desc.flags & kMovable) != 0 || o.held_by >= 0;
      const bool moved = o.desc.position != r.position || o.desc.yaw != r.yaw;
      if (movable != r.movable || (moved && !r.movable)) {
        ok = false;
        return;
      }
      if (moved) {
        r.position = o.desc.position;
        r.yaw = o.desc.yaw;
        r.pose = Pose::of(o.desc.position, o.desc.yaw);
        const auto xf = r.pose.matrix();
        rtcSetGeometryTransform(r.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xf.data());
        rtcCommitGeometry(r.instance);
        dirty = true;
      }
    });
    if (!ok) return false;

    const auto& bs = world.bodies();
    if (bs.size() != bodies.size()) return false;
    bool bodies_moved = false;
    for (std::size_t i = 0; i < bs.size(); ++i) {
      const BodyRecord& b = bodies[i];
      const auto& caps = bs[i].capsules;
      if (caps.size() != b.count) return false;
      for (std::size_t k = 0; k < caps.size(); ++k) {
        Capsule& mine = body_capsules[b.first + k];
        if (caps[k].a == mine.a && caps[k].b == mine.b && caps[k].radius == mine.radius) continue;
        mine = caps[k];
        body_spheres[b.first + k] = bounding_sphere(mine);
        bodies_moved = true;
      }
    }
    if (bodies_moved) {
      // Refitting is cheap but loosens the BVH as people walk about; a fresh
      // one every kRefitsPerBuild updates keeps rays through a crowd fast.
      const bool rebuild = ++refits >= kRefitsPerBuild;
      if (rebuild) refits = 0;
      rtcSetGeometryBuildQuality(body_geometry, rebuild ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_REFIT);
      rtcCommitGeometry(body_geometry);
      dirty = true;
    }
    if (dirty) rtcCommitScene(top);
    check();
    return true;
  }

  // Decodes Embree's hit into the world: what was hit and its world normal
  // (unit, facing the ray).
  struct Decoded {
    RayHit::Kind kind = RayHit::Kind::None;
    std::uint32_t index = 0;  // slot or body
    glm::vec3 normal{0.0f};
  };
  Decoded decode_hit(const RTCHit& h, const glm::vec3& point, const glm::vec3& dir) const {
    Decoded d;
    if (h.geomID == kInvalid) return d;
    const unsigned top_id = h.instID[0] != kInvalid ? h.instID[0] : h.geomID;
    const TopEntry& e = top_entries[top_id];
    glm::vec3 n(h.Ng_x, h.Ng_y, h.Ng_z);
    switch (e.kind) {
      case TopEntry::Kind::Statics:
        d.kind = RayHit::Kind::Object;
        d.index = static_slots[h.geomID];
        break;
      case TopEntry::Kind::Object:
        d.kind = RayHit::Kind::Object;
        d.index = e.index;
        n = slots[e.index].pose.rotate(n);  // Embree gives Ng in the instance's frame
        break;
      case TopEntry::Kind::Body: {
        d.kind = RayHit::Kind::Body;
        d.index = capsule_body[h.primID];
        const Capsule& c = body_capsules[h.primID];
        const glm::vec3 radial = point - closest_on_segment(c.a, c.b, point);
        if (glm::dot(radial, radial) > 0.0f) n = radial;
        break;
      }
    }
    const float len = glm::length(n);
    d.normal = len > 0.0f ? n / len : -dir;
    if (glm::dot(d.normal, dir) > 0.0f) d.normal = -d.normal;
    return d;
  }

  // Fraction of points whose segment from eye is unblocked, in packets of 8
  // (rays from one eye to one object's points are coherent).
  float fraction_visible(const glm::vec3& eye, const std::vector<glm::vec3>& points, QueryContext& ctx,
                         float enough) const {
    if (points.empty()) return 0.0f;
    // Packets are traced until `enough` of the points are known to be visible.
    const float needed = std::max(1.0f, std::ceil(enough * static_cast<float>(points.size())));
    int visible = 0;
    for (std::size_t first = 0; first < points.size() && static_cast<float>(visible) < needed; first += 8) {
      alignas(32) int valid[8];
      alignas(32) RTCRay8 ray;
      for (std::size_t k = 0; k < 8; ++k) {
        const std::size_t i = first + k;
        const glm::vec3 d = i < points.size() ? points[i] - eye : glm::vec3(0.0f);
        valid[k] = 0;
        if (i < points.size()) {
          if (glm::dot(d, d) < 1e-12f) {
            ++visible;  // the eye is at the point
          } else {
            valid[k] = -1;
          }
        }
        ray.org_x[k] = eye.x, ray.org_y[k] = eye.y, ray.org_z[k] = eye.z;
        ray.dir_x[k] = d.x, ray.dir_y[k] = d.y, ray.dir_z[k] = d.z;
        ray.tnear[k] = 0.0f;
        ray.tfar[k] = 1.0f;  // the segment ends at the point
        ray.time[k] = 0.0f;
        ray.mask[k] = UINT32_MAX;
        ray.id[k] = static_cast<unsigned>(k);
        ray.flags[k] = 0;
      }
      rtcOccluded8(valid, top, &ctx.base, &ray);
      for (int k = 0; k < 8; ++k) {
        if (valid[k] && ray.tfar[k] >= 0.0f) ++visible;  // Embree sets tfar to -inf when blocked
      }
    }
    return static_cast<float>(visible) / static_cast<float>(points.size());
  }
};

RayScene::RayScene(const World& world) : impl_(std::make_unique<Impl>()) { impl_->build(world); }

RayScene::~RayScene() = default;

void RayScene::update(const World& world) {
  if (!impl_->refresh(world)) impl_->build(world);
}

std::uint64_t RayScene::build_count() const { return impl_->builds; }

void RayScene::set_body_color(int body, const glm::vec3& linear_rgb) {
  if (body < 0) return;
  auto& colors = impl_->body_colors;
  if (static_cast<std::size_t>(body) >= colors.size()) {
    colors.resize(static_cast<std::size_t>(body) + 1, kDefaultBodyColor);
  }
  colors[static_cast<std::size_t>(body)] = linear_rgb;
}

RayHit RayScene::intersect(const glm::vec3& origin, const glm::vec3& dir, float max_distance,
                           int ignore_body) const {
  RayHit out;
  const float len = glm::length(dir);
  if (!(len > 0.0f) || !(max_distance > 0.0f)) return out;
  const glm::vec3 d = dir / len;
  QueryContext ctx = make_context(ignore_body);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
  rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = max_distance;
  rh.ray.mask = UINT32_MAX;
  rh.hit.geomID = kInvalid;
  rh.hit.instID[0] = kInvalid;
  rtcIntersect1(impl_->top, &ctx.base, &rh);
  if (rh.hit.geomID == kInvalid) return out;
  const glm::vec3 point = origin + d * rh.ray.tfar;
  const Impl::Decoded h = impl_->decode_hit(rh.hit, point, d);
  out.kind = h.kind;
  out.distance = rh.ray.tfar;
  out.point = point;
  out.normal = h.normal;
  if (h.kind == RayHit::Kind::Object) {
    out.object = ObjectId{h.index, impl_->slots[h.index].generation};
  } else {
    out.body = static_cast<int>(h.index);
  }
  return out;
}

float RayScene::visibility(const glm::vec3& eye, ObjectId object, int ignore_body, float enough,
                           bool coarse) const {
  const auto& slots = impl_->slots;
  if (!object.valid() || object.index >= slots.size()) return 0.0f;
  const Impl::SlotRecord& r = slots[object.index];
  if (!r.live || r.generation != object.generation) return 0.0f;
  const std::size_t n = coarse ? std::min<std::size_t>(kCoarseObjectPoints, r.samples.size()) : r.samples.size();
  std::vector<glm::vec3> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) points.push_back(r.pose.apply(r.samples[i]));
  QueryContext ctx = make_context(ignore_body, -1, object.index);
  return impl_->fraction_visible(eye, points, ctx, enough);
}

float RayScene::body_visibility(const glm::vec3& eye, int body, int ignore_body, float enough,
                                bool coarse) const {
  if (body < 0 || static_cast<std::size_t>(body) >= impl_->bodies.size()) return 0.0f;
  const Impl::BodyRecord& b = impl_->bodies[static_cast<std::size_t>(body)];
  std::vector<glm::vec3> points;
  points.reserve(3 * b.count);
  if (coarse) {
    // Bodies list trunk and head before the limbs, so an even spread over the
    // list samples all of them.
    const std::size_t n = std::min(b.count, kCoarseBodyPoints);
    for (std::size_t j = 0; j < n; ++j) {
      const Capsule& c = impl_->body_capsules[b.first + j * b.count / n];
      points.push_back((c.a + c.b) * 0.5f);
    }
  } else {
    for (std::size_t k = b.first; k < b.first + b.count; ++k) {
      const Capsule& c = impl_->body_capsules[k];
      points.insert(points.end(), {c.a, (c.a + c.b) * 0.5f, c.b});
    }
  }
  QueryContext ctx = make_context(body, ignore_body);
  return impl_->fraction_visible(eye, points, ctx, enough);
}

void RayScene::render(const Camera& camera, int width, int height, ViewBuffers& out,
                      int ignore_body) const {
  const SourceLoc where{"<camera>", 0, 0};
  if (width < 1 || width > 8192 || height < 1 || height > 8192) {
    throw InputError(where, "view size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is out of range (expected 1 to 8192 pixels each way)");
  }
  if (!(camera.vfov > 0.0f && camera.vfov < 3.14159265f)) {
    throw InputError(where, "vertical field of view must be in (0, pi) radians");
  }
  const glm::vec3 forward_raw = camera.target - camera.position;
  if (!(glm::dot(forward_raw, forward_raw) > 0.0f)) {
    throw InputError(where, "camera target equals its position");
  }
  const glm::vec3 forward = glm::normalize(forward_raw);
  glm::vec3 right = glm::cross(forward, camera.up);
  if (glm::dot(right, right) < 1e-12f) {
    // Looking along up: any perpendicular will do, picked deterministically.
    right = glm::cross(forward, std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1));
  }
  right = glm::normalize(right);
  const glm::vec3 up = glm::cross(right, forward);
  const float half_h = std::tan(camera.vfov * 0.5f);
  const float half_w = half_h * static_cast<float>(width) / static_cast<float>(height);

  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.width = width;
  out.height = height;
  // Every pixel is written below (sky included), so a buffer of the right
  // size is reused as it is: clearing 7.6 MB per 1000 × 400 view was a tenth
  // of a short story's run time.
  out.rgb.resize(3 * n);
  out.id.resize(n);
  out.position.resize(n);

  const Impl& im = *impl_;
  const auto& table = srgb_table();
  QueryContext ctx = make_context(ignore_body);
  ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const glm::vec3& o = camera.position;
  // Sky: a vertical gradient by row, so the background is deterministic too.
  std::vector<std::array<std::uint8_t, 3>> sky(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const float l = 0.55f + 0.25f * (1.0f - static_cast<float>(y) / static_cast<float>(height));
    sky[static_cast<std::size_t>(y)] = {to_srgb(l * 0.8f, table), to_srgb(l * 0.9f, table),
                                        to_srgb(l, table)};
  }
  const auto ray_dir = [&](int x, int y) {
    const float sx = (2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 1.0f) * half_w;
    const float sy = (1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(height)) * half_h;
    return forward + up * sy + right * sx;
  };
  const auto shade = [&](int x, int y, const glm::vec3& d, float t, const RTCHit& hit) {
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                          static_cast<std::size_t>(x);
    std::uint8_t* px = &out.rgb[3 * i];
    if (hit.geomID == kInvalid) {
      const auto& s = sky[static_cast<std::size_t>(y)];
      px[0] = s[0], px[1] = s[1], px[2] = s[2];
      out.id[i] = -1;
      out.position[i] = glm::vec3(0.0f);
      return;
    }
    const glm::vec3 p = o + d * t;
    const Impl::Decoded h = im.decode_hit(hit, p, d);
    glm::vec3 color;
    if (h.kind == RayHit::Kind::Object) {
      out.id[i] = static_cast<std::int32_t>(h.index);
      color = im.slots[h.index].color;
    } else {
      out.id[i] = -2 - static_cast<std::int32_t>(h.index);
      color = h.index < im.body_colors.size() ? im.body_colors[h.index] : kDefaultBodyColor;
    }
    out.position[i] = p;
    const float lit = kAmbient + kDiffuse * std::max(0.0f, glm::dot(h.normal, kLightDir));
    px[0] = to_srgb(color.r * lit, table);
    px[1] = to_srgb(color.g * lit, table);
    px[2] = to_srgb(color.b * lit, table);
  };

  // Coherent 4 × 2 pixel packets: neighbouring primary rays share most of
  // their traversal. Hits agree with single-ray queries up to float rounding.
  constexpr int kTileW = 4, kTileH = 2;
  for (int y0 = 0; y0 < height; y0 += kTileH) {
    for (int x0 = 0; x0 < width; x0 += kTileW) {
      alignas(32) int valid[8];
      alignas(32) RTCRayHit8 rh;
      glm::vec3 dirs[8];
      for (int k = 0; k < 8; ++k) {
        const int x = x0 + k % kTileW, y = y0 + k / kTileW;
        valid[k] = x < width && y < height ? -1 : 0;
        dirs[k] = ray_dir(std::min(x, width - 1), std::min(y, height - 1));
        rh.ray.org_x[k] = o.x, rh.ray.org_y[k] = o.y, rh.ray.org_z[k] = o.z;
        rh.ray.dir_x[k] = dirs[k].x, rh.ray.dir_y[k] = dirs[k].y, rh.ray.dir_z[k] = dirs[k].z;
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = INFINITY;
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = UINT32_MAX;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = kInvalid;
        rh.hit.instID[0][k] = kInvalid;
      }
      rtcIntersect8(valid, im.top, &ctx.base, &rh);
      for (int k = 0; k < 8; ++k) {
        if (!valid[k]) continue;
        RTCHit hit;
        hit.Ng_x = rh.hit.Ng_x[k], hit.Ng_y = rh.hit.Ng_y[k], hit.Ng_z = rh.hit.Ng_z[k];
        hit.primID = rh.hit.primID[k];
        hit.geomID = rh.hit.geomID[k];
        hit.instID[0] = rh.hit.instID[0][k];
        shade(x0 + k % kTileW, y0 + k / kTileW, dirs[k], rh.ray.tfar[k], hit);
      }
    }
  }
}

}  // namespace vh::world
