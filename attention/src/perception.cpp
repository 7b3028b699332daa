#include "perception.h"

namespace vh::attention {

std::optional<glm::vec3> target_point(const GazeTarget& t, const world::World& w) {
  switch (t.kind) {
    case GazeTarget::Kind::Point: return t.point;
    case GazeTarget::Kind::Object: {
      if (!w.get(t.object)) return std::nullopt;
      return w.bounds(t.object).center();
    }
    case GazeTarget::Kind::Body: {
      const auto& bodies = w.bodies();
      if (t.body < 0 || t.body >= static_cast<int>(bodies.size())) return std::nullopt;
      const world::Body& b = bodies[static_cast<std::size_t>(t.body)];
      if (b.capsules.empty()) return std::nullopt;
      return b.top;  // the head
    }
  }
  return std::nullopt;
}

std::optional<glm::vec3> site_point(const world::World& w, const GazeTarget& t, const std::string& site) {
  if (site.empty() || t.kind != GazeTarget::Kind::Object) return std::nullopt;
  return w.site(t.object, site);
}

bool in_field(const YawPitch& d, const GazeState& s, const GazeParams& p) {
  return std::abs(wrap_angle(d.yaw - s.head_yaw)) <= p.field_half_width_deg * kDeg &&
         std::abs(d.pitch - s.head_pitch) <= p.field_half_height_deg * kDeg;
}

bool target_visible(const GazeTarget& t, const Perception& p, const glm::vec3& eye, float enough,
                    bool glance) {
  if (!p.rays) return true;
  switch (t.kind) {
    case GazeTarget::Kind::Object:
      return p.rays->visibility(eye, t.object, p.self_body, enough, glance) >= enough;
    case GazeTarget::Kind::Body:
      return p.rays->body_visibility(eye, t.body, p.self_body, enough, glance) >= enough;
    case GazeTarget::Kind::Point: return true;
  }
  return false;
}

void sample(double now, const glm::vec3& pos, float smoothing, Percept& pc) {
  if (pc.valid && now > pc.sampled) {
    glm::vec3 v = (pos - pc.position) / static_cast<float>(now - pc.sampled);
    pc.velocity = pc.velocity + (v - pc.velocity) * smoothing;
  } else if (!pc.valid) {
    pc.velocity = glm::vec3(0.0f);
  }
  pc.position = pos;
  pc.sampled = now;
  pc.valid = true;
}

}  // namespace vh::attention
