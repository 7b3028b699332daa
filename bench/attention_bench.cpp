// GazeNet costs (docs/attention.md, "Performance"):
//  - BM_Crowd: one 60 Hz tick of 200 agents, each a GazeNet sensing a room
//    with 20 candidate objects in view (4 of them balls moving every tick)
//    through RayScene, while tracking a ball, monitoring a crossing light and
//    walking to the door. Counters: agent_step (CPU time per agent per tick) and x_realtime (simulated
//    seconds per CPU second).
//  - BM_IdleCrowd: 200 idle agents looking spontaneously for 10 s.
//  - BM_SpontaneousView: the idle view, a 1000 × 400 RayScene render plus the
//    conspicuity pass; BM_Conspicuity the pass alone; BM_BareEmbreeView a bare
//    rtcIntersect1 loop over the same pixel-centre rays on a flat Embree scene
//    of the same primitives, the baseline the view is compared with.
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include "vh/attention/gaze_net.h"
#include "vh/attention/spontaneous_looking.h"
#include "vh/world/ray_scene.h"

namespace {

using namespace vh;
using vh::attention::GazeNet;

constexpr double kDt = 1.0 / 60.0;
constexpr int kAgents = 200;

world::ObjectDesc box(const std::string& name, glm::vec3 size, glm::vec3 pos, glm::vec3 color) {
  world::ObjectDesc d;
  d.name = name;
  d.category = name;
  d.shape.size = size;
  d.position = pos;
  d.color = color;
  return d;
}

// A 10 × 8 m room; 16 boxes and 4 balls spread across the north half, in
// view of agents standing in the south half and facing north.
struct Room {
  world::World world;
  std::vector<world::ObjectId> balls;
  world::ObjectId light, door;

  Room() {
    world.add(box("floor", {10.2f, 0.1f, 8.2f}, {0, -0.1f, 0}, {0.3f, 0.27f, 0.24f}));
    world.add(box("wall_n", {10.2f, 2.6f, 0.1f}, {0, 0, 4.05f}, {0.78f, 0.76f, 0.72f}));
    world.add(box("wall_s", {10.2f, 2.6f, 0.1f}, {0, 0, -4.05f}, {0.78f, 0.76f, 0.72f}));
    world.add(box("wall_e", {0.1f, 2.6f, 8.0f}, {5.05f, 0, 0}, {0.78f, 0.76f, 0.72f}));
    world.add(box("wall_w", {0.1f, 2.6f, 8.0f}, {-5.05f, 0, 0}, {0.78f, 0.76f, 0.72f}));
    door = world.add(box("door", {0.9f, 2.0f, 0.05f}, {3.0f, 0, 3.97f}, {0.4f, 0.2f, 0.1f}));
    world::ObjectDesc l = box("crossing_light", {0.3f, 2.2f, 0.25f}, {-3.5f, 0, 3.6f}, {0.05f, 0.05f, 0.05f});
    l.state = world::ObjectState{"light", {"green", "yellow", "red"}, "yellow"};
    light = world.add(l);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> x(-4.2f, 4.2f), z(0.5f, 3.5f), s(0.2f, 0.8f), c(0.05f, 0.95f);
    for (int i = 0; i < 14; ++i)
      world.add(box("thing" + std::to_string(i), {s(rng), s(rng), s(rng)}, {x(rng), 0, z(rng)},
                    {c(rng), c(rng), c(rng)}));
    for (int i = 0; i < 4; ++i) {
      world::ObjectDesc b;
      b.name = "ball" + std::to_string(i);
      b.shape.kind = world::ShapeKind::Sphere;
      b.shape.size = glm::vec3(0.22f);
      b.position = {-3.0f + 2.0f * static_cast<float>(i), 0.0f, 2.0f};
      b.flags = world::kMovable | world::kGraspable;
      b.color = {1.0f, 0.25f, 0.02f};
      balls.push_back(world.add(b));
    }
  }

  void move_balls(std::uint64_t tick) {
    double t = static_cast<double>(tick) * kDt;
    for (std::size_t i = 0; i < balls.size(); ++i) {
      float a = static_cast<float>(t * 0.8 + static_cast<double>(i));
      glm::vec3 p{-3.0f + 2.0f * static_cast<float>(i) + 0.6f * std::cos(a), 0.0f, 2.0f + 0.6f * std::sin(a)};
      world.set_transform(balls[i], p, 0.0f, tick);
    }
  }
};

attention::GazeTarget object(const world::World& w, world::ObjectId id) {
  attention::GazeTarget t;
  t.kind = attention::GazeTarget::Kind::Object;
  t.object = id;
  t.name = w.get(id)->desc.name;
  return t;
}

void BM_Crowd(benchmark::State& state) {
  Room room;
  world::RayScene rays(room.world);
  std::vector<GazeNet> nets(kAgents);
  std::vector<attention::BodyFrame> bodies(kAgents);
  std::vector<vh::Random> rngs;
  for (int i = 0; i < kAgents; ++i) {
    float x = -4.0f + 8.0f * static_cast<float>(i % 20) / 19.0f;
    float z = -3.5f + 2.5f * static_cast<float>(i / 20) / 9.0f;
    bodies[static_cast<std::size_t>(i)] = {{x, 1.6f, z}, 0.3f * std::sin(static_cast<float>(i))};
    rngs.emplace_back(static_cast<std::uint64_t>(i) + 1);
    GazeNet& n = nets[static_cast<std::size_t>(i)];
    attention::AttentionRequest track{attention::Behavior::Track, object(room.world, room.balls[static_cast<std::size_t>(i) % 4]), 5};
    attention::AttentionRequest monitor{attention::Behavior::Monitor, object(room.world, room.light), 3};
    attention::AttentionRequest walk{attention::Behavior::Locomotion, object(room.world, room.door), 1};
    n.post(track, 0.0);
    n.post(monitor, 0.0);
    n.post(walk, 0.0);
  }
  std::uint64_t tick = 0;
  std::size_t shifts = 0, captures = 0;
  for (auto _ : state) {
    ++tick;
    room.move_balls(tick);
    rays.update(room.world);
    double now = static_cast<double>(tick) * kDt;
    for (std::size_t i = 0; i < nets.size(); ++i) {
      nets[i].update(now, static_cast<float>(kDt), bodies[i],
                     attention::Perception{room.world, &rays, -1, tick, &rngs[i]});
      shifts += nets[i].take_shifts().size();
      captures += nets[i].take_captures().size();
    }
  }
  benchmark::DoNotOptimize(shifts);
  double ticks = static_cast<double>(state.iterations());
  state.counters["agent_step"] = benchmark::Counter(ticks * kAgents,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["x_realtime"] = benchmark::Counter(ticks * kDt, benchmark::Counter::kIsRate);
  state.counters["shifts_per_agent_s"] = static_cast<double>(shifts) / (ticks * kDt * kAgents);
  state.counters["captures_per_agent_s"] = static_cast<double>(captures) / (ticks * kDt * kAgents);
}
BENCHMARK(BM_Crowd)->Unit(benchmark::kMillisecond);

// 200 agents with nothing to do: spontaneous looking. Each renders its view
// when it starts idling; nothing moves, so 600 ticks (10 s) hold that one
// render per agent and then idle looks from the points kept.
void BM_IdleCrowd(benchmark::State& state) {
  Room room;
  world::RayScene rays(room.world);
  std::vector<GazeNet> nets(kAgents);
  std::vector<attention::BodyFrame> bodies(kAgents);
  std::vector<vh::Random> rngs;
  for (int i = 0; i < kAgents; ++i) {
    float x = -4.0f + 8.0f * static_cast<float>(i % 20) / 19.0f;
    float z = -3.5f + 2.5f * static_cast<float>(i / 20) / 9.0f;
    bodies[static_cast<std::size_t>(i)] = {{x, 1.6f, z}, 0.3f * std::sin(static_cast<float>(i))};
    rngs.emplace_back(static_cast<std::uint64_t>(i) + 1);
  }
  std::uint64_t tick = 0, views = 0;
  for (auto _ : state) {
    ++tick;
    double now = static_cast<double>(tick) * kDt;
    for (std::size_t i = 0; i < nets.size(); ++i) {
      nets[i].update(now, static_cast<float>(kDt), bodies[i],
                     attention::Perception{room.world, &rays, -1, tick, &rngs[i]});
      nets[i].take_shifts();
    }
  }
  for (const GazeNet& n : nets) views += n.views_rendered();
  double ticks = static_cast<double>(state.iterations());
  state.counters["x_realtime"] = benchmark::Counter(ticks * kDt, benchmark::Counter::kIsRate);
  state.counters["views_per_agent"] = static_cast<double>(views) / kAgents;
}
BENCHMARK(BM_IdleCrowd)->Iterations(600)->Unit(benchmark::kMillisecond);

world::Camera view_camera() {
  world::Camera cam;
  cam.position = {0.0f, 1.6f, -3.0f};
  cam.target = cam.position + glm::vec3(0.0f, -std::sin(0.1745f), std::cos(0.1745f));
  cam.vfov = 40.0f * 3.14159265f / 180.0f;
  return cam;
}

void BM_SpontaneousView(benchmark::State& state) {
  Room room;
  world::RayScene rays(room.world);
  world::ViewBuffers view;
  std::vector<float> scratch;
  world::Camera cam = view_camera();
  for (auto _ : state) {
    rays.render(cam, 1000, 400, view);
    auto pts = attention::conspicuous_points(view, cam.position, 12, 40, 24.0f, scratch);
    benchmark::DoNotOptimize(pts.data());
  }
}
BENCHMARK(BM_SpontaneousView)->Unit(benchmark::kMillisecond);

void BM_Conspicuity(benchmark::State& state) {
  Room room;
  world::RayScene rays(room.world);
  world::ViewBuffers view;
  std::vector<float> scratch;
  world::Camera cam = view_camera();
  rays.render(cam, 1000, 400, view);
  for (auto _ : state) {
    auto pts = attention::conspicuous_points(view, cam.position, 12, 40, 24.0f, scratch);
    benchmark::DoNotOptimize(pts.data());
  }
}
BENCHMARK(BM_Conspicuity)->Unit(benchmark::kMillisecond);

// The same room as flat Embree geometry: boxes as 12 triangles, balls as
// sphere points, no instances, no shading.
class BareScene {
 public:
  explicit BareScene(const world::World& w) : device_(rtcNewDevice(nullptr)), scene_(rtcNewScene(device_)) {
    w.for_each([&](const world::Object& o) {
      world::Aabb b = w.bounds(o.id);
      if (o.desc.shape.kind == world::ShapeKind::Sphere) {
        glm::vec3 c = b.center();
        spheres_.insert(spheres_.end(), {c.x, c.y, c.z, 0.5f * (b.max.x - b.min.x)});
        return;
      }
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 8));
      for (int i = 0; i < 8; ++i) {
        v[3 * i + 0] = (i & 1) ? b.max.x : b.min.x;
        v[3 * i + 1] = (i & 2) ? b.max.y : b.min.y;
        v[3 * i + 2] = (i & 4) ? b.max.z : b.min.z;
      }
      static const unsigned kFaces[36] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
      auto* idx = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 12));
      for (int i = 0; i < 36; ++i) idx[i] = kFaces[i];
      attach(g);
    });
    if (!spheres_.empty()) {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, spheres_.data(), 0,
                                 4 * sizeof(float), spheres_.size() / 4);
      attach(g);
    }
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
  std::vector<float> spheres_;
};

void BM_BareEmbreeView(benchmark::State& state) {
  Room room;
  BareScene bare(room.world);
  world::Camera cam = view_camera();
  const int w = 1000, h = 400;
  glm::vec3 fwd = glm::normalize(cam.target - cam.position);
  glm::vec3 right = glm::normalize(glm::cross(fwd, cam.up));
  glm::vec3 up = glm::cross(right, fwd);
  float ty = std::tan(cam.vfov * 0.5f), tx = ty * static_cast<float>(w) / static_cast<float>(h);
  std::vector<unsigned> ids(static_cast<std::size_t>(w * h));
  std::vector<float> depth(static_cast<std::size_t>(w * h));
  for (auto _ : state) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        float sx = (2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(w) - 1.0f) * tx;
        float sy = (1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(h)) * ty;
        glm::vec3 d = glm::normalize(fwd + right * sx + up * sy);
        RTCRayHit rh{};
        rh.ray.org_x = cam.position.x;
        rh.ray.org_y = cam.position.y;
        rh.ray.org_z = cam.position.z;
        rh.ray.dir_x = d.x;
        rh.ray.dir_y = d.y;
        rh.ray.dir_z = d.z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = 1e30f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(bare.scene(), &ctx, &rh);
        std::size_t i = static_cast<std::size_t>(y * w + x);
        ids[i] = rh.hit.geomID;
        depth[i] = rh.ray.tfar;
      }
    }
    benchmark::DoNotOptimize(ids.data());
    benchmark::DoNotOptimize(depth.data());
  }
}
BENCHMARK(BM_BareEmbreeView)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
