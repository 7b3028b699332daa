// The world's ray queries on a furnished room: visibility queries per second,
// a 1000 × 400 view render, a per-tick update, and — for the render's
// overhead — a bare Embree loop (rtcIntersect1 over the same camera rays on a
// flat scene of the same primitives, no project code in the loop).
// Run: build/bench/bench_world; docs/performance.md records the figures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include "vh/world/ray_scene.h"
// The bare loop's scene is built from the same tessellations RayScene uses.
#include "../world/src/mesh.h"

namespace {

using namespace vh::world;

constexpr int kWidth = 1000;
constexpr int kHeight = 400;

ObjectDesc object(const char* name, ShapeKind kind, glm::vec3 size, glm::vec3 pos,
                  std::uint32_t flags = kStatic, float yaw = 0.0f) {
  ObjectDesc d;
  d.name = name;
  d.category = name;
  d.shape.kind = kind;
  d.shape.size = size;
  d.position = pos;
  d.yaw = yaw;
  d.flags = flags;
  return d;
}

// Fifteen capsules in roughly human proportions, standing at (x, z).
std::vector<Capsule> body_at(float x, float z) {
  const auto p = [&](float bx, float by) { return glm::vec3(x + bx, by, z); };
  return {
      {p(0, 0.95f), p(0, 1.25f), 0.14f},       {p(0, 1.25f), p(0, 1.45f), 0.16f},
      {p(0, 1.5f), p(0, 1.62f), 0.05f},        {p(0, 1.65f), p(0, 1.78f), 0.1f},
      {p(-0.2f, 1.42f), p(-0.25f, 1.15f), 0.05f}, {p(-0.25f, 1.15f), p(-0.27f, 0.9f), 0.04f},
      {p(-0.27f, 0.9f), p(-0.28f, 0.8f), 0.04f}, {p(0.2f, 1.42f), p(0.25f, 1.15f), 0.05f},
      {p(0.25f, 1.15f), p(0.27f, 0.9f), 0.04f},  {p(0.27f, 0.9f), p(0.28f, 0.8f), 0.04f},
      {p(-0.1f, 0.92f), p(-0.1f, 0.5f), 0.07f},  {p(-0.1f, 0.5f), p(-0.1f, 0.1f), 0.05f},
      {p(0.1f, 0.92f), p(0.1f, 0.5f), 0.07f},    {p(0.1f, 0.5f), p(0.1f, 0.1f), 0.05f},
      {p(0, 0.95f), p(0, 0.95f), 0.15f},
  };
}

struct Room {
  World world;
  std::vector<ObjectId> objects;
  std::vector<ObjectId> movable;
  Camera camera;

  Room() {
    const auto add = [&](ObjectDesc d) {
      const ObjectId id = world.add(std::move(d));
      objects.push_back(id);
      if (world.get(id)->desc.flags & kMovable) movable.push_back(id);
    };
    add(object("floor", ShapeKind::Box, {8, 0.1f, 8}, {0, -0.1f, 0}));
    add(object("wall_n", ShapeKind::Box, {8, 3, 0.1f}, {0, 0, 4}));
    add(object("wall_s", ShapeKind::Box, {8, 3, 0.1f}, {0, 0, -4}));
    add(object("wall_e", ShapeKind::Box, {0.1f, 3, 8}, {4, 0, 0}));
    add(object("wall_w", ShapeKind::Box, {0.1f, 3, 8}, {-4, 0, 0}));
    add(object("table", ShapeKind::Box, {1.6f, 0.75f, 0.9f}, {0, 0, 1.5f}));
    add(object("desk", ShapeKind::Box, {1.2f, 0.72f, 0.6f}, {-2.8f, 0, 2.5f}, kStatic, 0.4f));
    add(object("shelf", ShapeKind::Box, {0.4f, 1.8f, 1.6f}, {3.6f, 0, 1}));
    add(object("chair1", ShapeKind::Box, {0.45f, 0.9f, 0.45f}, {-0.6f, 0, 0.7f}, kMovable));
    add(object("chair2", ShapeKind::Box, {0.45f, 0.9f, 0.45f}, {0.6f, 0, 0.7f}, kMovable, 0.2f));
    add(object("crate", ShapeKind::Box, {0.5f, 0.5f, 0.5f}, {2.5f, 0, -2}, kMovable, 0.7f));
    add(object("column", ShapeKind::Cylinder, {0.4f, 3, 0.4f}, {-2, 0, -1}));
    add(object("lamp", ShapeKind::Cylinder, {0.3f, 1.6f, 0.3f}, {3, 0, 3}));
    add(object("bin", ShapeKind::Cylinder, {0.35f, 0.45f, 0.35f}, {-3.3f, 0, -3}));
    add(object("cup", ShapeKind::Cylinder, {0.08f, 0.1f, 0.08f}, {0.3f, 0.75f, 1.4f}, kMovable));
    add(object("vase", ShapeKind::Cylinder, {0.15f, 0.3f, 0.15f}, {-0.4f, 0.75f, 1.6f}));
    add(object("ball", ShapeKind::Sphere, glm::vec3(0.22f), {1.5f, 0, 0}, kMovable));
    add(object("globe", ShapeKind::Sphere, glm::vec3(0.3f), {-2.8f, 0.72f, 2.5f}));
    add(object("orange", ShapeKind::Sphere, glm::vec3(0.08f), {0.1f, 0.75f, 1.7f}, kMovable));
    add(object("boulder", ShapeKind::Sphere, glm::vec3(0.6f), {2.8f, 0, -3}));
    add(object("pouf", ShapeKind::Sphere, glm::vec3(0.5f), {-1.5f, 0, 3}, kMovable));
    add(object("bottle", ShapeKind::Capsule, {0.08f, 0.3f, 0.08f}, {0.5f, 0.75f, 1.7f}, kMovable));
    add(object("bollard", ShapeKind::Capsule, {0.25f, 1, 0.25f}, {1.8f, 0, 3.2f}));
    add(object("box", ShapeKind::Box, {0.3f, 0.2f, 0.4f}, {3.6f, 1.8f, 1}, kMovable));
    for (const auto& [x, z] : {std::pair{-1.0f, -0.5f}, std::pair{1.2f, 2.6f}}) {
      const int b = world.add_body(x < 0 ? "ava" : "bob");
      const auto caps = body_at(x, z);
      world.set_body(b, caps, 0);
    }
    camera.position = {0.3f, 1.6f, -3.5f};
    camera.target = {0, 0.9f, 2};
    camera.vfov = 0.9f;
  }
};

void BM_Visibility(benchmark::State& state) {
  const Room room;
  const RayScene scene(room.world);
  const glm::vec3 eye(-1.0f, 1.7f, -0.5f);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.visibility(eye, room.objects[i], 0));
    i = (i + 1) % room.objects.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Visibility);

void BM_Render(benchmark::State& state) {
  const Room room;
  const RayScene scene(room.world);
  ViewBuffers out;
  for (auto _ : state) {
    scene.render(room.camera, kWidth, kHeight, out);
    benchmark::DoNotOptimize(out.rgb.data());
  }
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);

// One tick: every movable object and both bodies move, then update().
void BM_Update(benchmark::State& state) {
  Room room;
  RayScene scene(room.world);
  std::uint64_t tick = 0;
  for (auto _ : state) {
    ++tick;
    const float dx = 0.001f * static_cast<float>(tick % 100);
    for (const ObjectId id : room.movable) {
      const Object* o = room.world.get(id);
      room.world.set_transform(id, o->desc.position + glm::vec3(tick % 2 ? dx : -dx, 0, 0),
                               o->desc.yaw, tick);
    }
    for (int b = 0; b < 2; ++b) room.world.set_body(b, body_at(-1.0f + 2.2f * b + dx, -0.5f + 3.1f * b), tick);
    scene.update(room.world);
  }
}
BENCHMARK(BM_Update)->Unit(benchmark::kMicrosecond);

// A crowd's bodies all moving a little, then update(): the cost of following
// N people in the ray scene (a refit, or every kRefitsPerBuild-th time a
// rebuild), per update.
void BM_UpdateCrowd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  World world;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(n))));
  for (int b = 0; b < n; ++b) world.add_body("p" + std::to_string(b));
  const auto place = [&](float dx, std::uint64_t tick) {
    for (int b = 0; b < n; ++b)
      world.set_body(b, body_at(1.8f * static_cast<float>(b % side) + dx, 1.8f * static_cast<float>(b / side)), tick);
  };
  place(0.0f, 1);
  RayScene scene(world);
  std::uint64_t tick = 1;
  for (auto _ : state) {
    ++tick;
    place(0.01f * static_cast<float>(tick % 50), tick);
    scene.update(world);
  }
}
BENCHMARK(BM_UpdateCrowd)->Arg(100)->Arg(500)->Unit(benchmark::kMicrosecond);

// The baseline: the room's primitives in one flat Embree scene (world-space
// triangles, sphere points, capsule curves and end spheres), and
// rtcIntersect1 over the same pixel-centre rays.
class BareScene {
 public:
  explicit BareScene(const Room& room) : device_(rtcNewDevice(nullptr)), scene_(rtcNewScene(device_)) {
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    room.world.for_each([&](const Object& o) {
      const Shape& s = o.desc.shape;
      const float c = std::cos(o.desc.yaw), sn = std::sin(o.desc.yaw);
      const auto to_world = [&](const glm::vec3& v) {
        return o.desc.position + glm::vec3(c * v.x + sn * v.z, v.y, -sn * v.x + c * v.z);
      };
      if (s.kind == ShapeKind::Sphere) {
        const glm::vec3 p = to_world({0, s.size.y * 0.5f, 0});
        points_.insert(points_.end(), {p.x, p.y, p.z, s.size.x * 0.5f});
      } else if (s.kind == ShapeKind::Capsule) {
        const float r = s.size.x * 0.5f;
        capsules_.push_back({to_world({0, r, 0}), to_world({0, s.size.y - r, 0}), r});
      } else {
        const TriangleMesh m = tessellate(s);
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              12, m.vertices.size()));
        for (std::size_t i = 0; i < m.vertices.size(); ++i) {
          const glm::vec3 p = to_world(m.vertices[i]);
          v[3 * i] = p.x, v[3 * i + 1] = p.y, v[3 * i + 2] = p.z;
        }
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   12, m.indices.size() / 3));
        std::copy(m.indices.begin(), m.indices.end(), idx);
        attach(g);
      }
    });
    for (const Body& b : room.world.bodies()) capsules_.insert(capsules_.end(), b.capsules.begin(), b.capsules.end());
    for (const Capsule& c : capsules_) {
      curve_.insert(curve_.end(), {c.a.x, c.a.y, c.a.z, c.radius, c.b.x, c.b.y, c.b.z, c.radius});
    }
    points_.insert(points_.end(), curve_.begin(), curve_.end());

    RTCGeometry sph = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetSharedGeometryBuffer(sph, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, points_.data(), 0, 16,
                               points_.size() / 4);
    attach(sph);
    RTCGeometry cur = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    rtcSetSharedGeometryBuffer(cur, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, curve_.data(), 0, 16,
                               curve_.size() / 4);
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(cur, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, 4, capsules_.size()));
    for (std::size_t k = 0; k < capsules_.size(); ++k) idx[k] = static_cast<unsigned>(2 * k);
    attach(cur);
    rtcCommitScene(scene_);
  }
  ~BareScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  BareScene(const BareScene&) = delete;
  BareScene& operator=(const BareScene&) = delete;
  RTCScene scene() const { return scene_; }

 private:
  void attach(RTCGeometry g) {
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  RTCDevice device_;
  RTCScene scene_;
  std::vector<Capsule> capsules_;
  std::vector<float> curve_;
  std::vector<float> points_;
};

void BM_BareEmbreeLoop(benchmark::State& state) {
  const Room room;
  const BareScene bare(room);
  const Camera& cam = room.camera;
  const glm::vec3 forward = glm::normalize(cam.target - cam.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, cam.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float half_h = std::tan(cam.vfov * 0.5f);
  const float half_w = half_h * kWidth / kHeight;
  for (auto _ : state) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    unsigned hits = 0;
    for (int y = 0; y < kHeight; ++y) {
      const float sy = (1.0f - 2.0f * (y + 0.5f) / kHeight) * half_h;
      for (int x = 0; x < kWidth; ++x) {
        const float sx = (2.0f * (x + 0.5f) / kWidth - 1.0f) * half_w;
        const glm::vec3 d = forward + up * sy + right * sx;
        RTCRayHit rh;
        rh.ray.org_x = cam.position.x, rh.ray.org_y = cam.position.y, rh.ray.org_z = cam.position.z;
        rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = INFINITY;
        rh.ray.time = 0.0f;
        rh.ray.mask = UINT32_MAX;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(bare.scene(), &ctx, &rh);
        hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
}
BENCHMARK(BM_BareEmbreeLoop)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
