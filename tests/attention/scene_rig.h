#pragma once
// A world sensed through a RayScene and one agent's GazeNet stepped at 60 Hz,
// with the boxes and balls the attention tests build their scenes from.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "vh/attention/gaze_net.h"
#include "vh/base/angles.h"
#include "vh/world/ray_scene.h"

namespace vh::attention {

inline constexpr float kDeg = kDegToRad;
inline constexpr double kDt = 1.0 / 60.0;

inline world::ObjectDesc box(const std::string& name, glm::vec3 size, glm::vec3 pos, glm::vec3 color,
                             std::uint32_t flags = world::kStatic) {
  world::ObjectDesc d;
  d.name = name;
  d.category = name;
  d.shape.kind = world::ShapeKind::Box;
  d.shape.size = size;
  d.position = pos;
  d.color = color;
  d.flags = flags;
  return d;
}

inline world::ObjectDesc sphere(const std::string& name, float diameter, glm::vec3 pos) {
  world::ObjectDesc d;
  d.name = name;
  d.category = name;
  d.shape.kind = world::ShapeKind::Sphere;
  d.shape.size = glm::vec3(diameter);
  d.position = pos;
  d.color = {1.0f, 0.25f, 0.02f};
  d.flags = world::kMovable | world::kGraspable;
  return d;
}

// A world sensed through a RayScene, and an agent's GazeNet stepped at 60 Hz.
struct Rig {
  world::World world;
  std::unique_ptr<world::RayScene> rays;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  Random rng{7};
  std::uint64_t tick = 0;
  double now = 0.0;
  std::vector<GazeShift> shifts;
  std::vector<CaptureEvent> captures;
  bool sense = true;
  int self_body = -1;

  explicit Rig(world::World w, GazeParams p = {}) : world(std::move(w)), net(p) {}
  void build() { rays = std::make_unique<world::RayScene>(world); }
  // Objects moved before step() must use next_tick().
  std::uint64_t next_tick() const { return tick + 1; }
  void step() {
    ++tick;
    now += kDt;
    rays->update(world);
    net.update(now, static_cast<float>(kDt), body,
               Perception{world, sense ? rays.get() : nullptr, self_body, tick, &rng});
    for (auto& s : net.take_shifts()) shifts.push_back(s);
    for (auto& c : net.take_captures()) captures.push_back(c);
  }
  void run(double seconds) {
    for (double end = now + seconds - 1e-9; now < end;) step();
  }
  GazeTarget object(const std::string& name) {
    GazeTarget t;
    t.kind = GazeTarget::Kind::Object;
    t.object = *world.find_by_name(name);
    t.name = name;
    return t;
  }
  int post(Behavior behavior, const GazeTarget& t, int priority = 5) {
    AttentionRequest r;
    r.behavior = behavior;
    r.target = t;
    r.priority = priority;
    return net.post(r, now);
  }
  // Angle between the gaze and the direction to p, degrees.
  float gaze_error(const glm::vec3& p) const {
    glm::vec3 d = glm::normalize(p - body.eye);
    return std::acos(std::clamp(glm::dot(d, net.state().direction), -1.0f, 1.0f)) / kDeg;
  }
};

}  // namespace vh::attention
