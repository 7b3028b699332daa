#pragma once
// The ray scene's Embree geometry and callbacks (private to world/): every
// body's capsules as one user geometry with exact capsule intersection, the
// round curves and sphere points a capsule-shaped object is drawn with, the
// object frame, and the query context the filter functions read. Kept apart
// from RayScene's bookkeeping so the hot intersection code reads on its own.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/ext/vector_float4.hpp>
#include <glm/geometric.hpp>

#include "vh/world/world.h"

namespace vh::world::rays {

inline constexpr std::uint32_t kNoSlot = UINT32_MAX;

// The context every query passes: Embree hands it to the filter functions,
// which reject hits on the ignored bodies (any query) and on the ignored object
// (occlusion queries only, so rendering pays nothing for it).
struct QueryContext {
  RTCIntersectContext base;  // first, so Embree's pointer converts back
  int ignore_body = -1;
  int ignore_body2 = -1;
  std::uint32_t ignore_slot = kNoSlot;
};

inline QueryContext make_context(int ignore_body, int ignore_body2 = -1, std::uint32_t ignore_slot = kNoSlot) {
  QueryContext c;
  rtcInitIntersectContext(&c.base);
  c.ignore_body = ignore_body;
  c.ignore_body2 = ignore_body2;
  c.ignore_slot = ignore_slot;
  return c;
}

inline void* encode(std::uint32_t v) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(v)); }
inline std::uint32_t decode(void* p) {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(p));
}

// Filter functions: reject every hit; reject hits on the query's ignored object.
void reject_all(const RTCFilterFunctionNArguments* args);
void object_occlusion_filter(const RTCFilterFunctionNArguments* args);

// Rotation about +Y by yaw, then translation: the object frame to the world.
struct Pose {
  glm::vec3 position{0.0f};
  float c = 1.0f;  // cos(yaw)
  float s = 0.0f;  // sin(yaw)

  static Pose of(const glm::vec3& position, float yaw) {
    return {position, std::cos(yaw), std::sin(yaw)};
  }
  glm::vec3 rotate(const glm::vec3& v) const {
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
  }
  glm::vec3 apply(const glm::vec3& v) const { return position + rotate(v); }
  // Embree's 3×4 column-major affine matrix.
  std::array<float, 12> matrix() const {
    return {c, 0.0f, -s, 0.0f, 1.0f, 0.0f, s, 0.0f, c, position.x, position.y, position.z};
  }
};

inline bool nearly_equal(float a, float b) {
  return std::abs(a - b) <= 1e-6f * std::max({1.0f, std::abs(a), std::abs(b)});
}

inline glm::vec3 closest_on_segment(const glm::vec3& a, const glm::vec3& b, const glm::vec3& p) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  if (len2 <= 0.0f) return a;
  return a + ab * std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f);
}


// Every body's capsules as one Embree user geometry, one primitive per
// capsule. Embree 3.13 rebuilds round curves and sphere points on every
// commit whatever their build quality (following 500 people of 15 capsules
// cost 5 ms an update either way, bench_world BM_UpdateCrowd), but refits a
// user geometry's BVH from the primitives' bounds, and user callbacks can
// drop the ignored bodies themselves (Embree calls no filter for them).
struct BodyGeometry {
  const std::vector<Capsule>* capsules = nullptr;
  const std::vector<std::uint32_t>* owner = nullptr;  // capsule -> body
  // Each capsule's bounding sphere (centre, radius): most rays that reach a
  // capsule's box in a crowd pass wide of it, and this rejects them first.
  const std::vector<glm::vec4>* spheres = nullptr;
};


inline glm::vec4 bounding_sphere(const Capsule& c) {
  return {(c.a + c.b) * 0.5f, 0.5f * glm::distance(c.a, c.b) + c.radius};
}


// The first t >= tnear where o + t d crosses the surface of capsule c (the
// union of its lateral surface and end spheres), or infinity; bound is the
// capsule's bounding sphere.
float capsule_hit(const glm::vec3& origin, const glm::vec3& d, float tnear, const glm::vec4& bound,
                  const Capsule& c);

// The bodies' user-geometry callbacks (user data: a BodyGeometry).
void body_bounds(const RTCBoundsFunctionArguments* args);
void body_intersect(const RTCIntersectFunctionNArguments* args);
void body_occluded(const RTCOccludedFunctionNArguments* args);

// Capsules as Embree geometry: a round linear curve segment per capsule for
// the sides and sphere points for the ends, sharing one vertex buffer (x, y,
// z, radius; vertices 2k and 2k + 1 are capsule k's ends), which the caller
// keeps alive. The spheres are needed because Embree's curves miss rays
// within about 1e-4 rad of a segment's direction; such rays can only enter a
// capsule through an end, where the spheres catch them exactly.
struct CapsuleGeometry {
  RTCGeometry sides = nullptr;
  RTCGeometry ends = nullptr;

  // user: the geometries' user data (the same for both, or per geometry).
  CapsuleGeometry(RTCDevice device, const float* vertices, std::size_t capsules, void* sides_user,
                  void* ends_user, RTCFilterFunctionN intersect_filter, RTCFilterFunctionN occluded_filter);
  void release() const {
    rtcReleaseGeometry(sides);
    rtcReleaseGeometry(ends);
  }
};


inline void write_capsule_vertices(const Capsule& c, float* v) {
  v[0] = c.a.x, v[1] = c.a.y, v[2] = c.a.z, v[3] = c.radius;
  v[4] = c.b.x, v[5] = c.b.y, v[6] = c.b.z, v[7] = c.radius;
}

}  // namespace vh::world::rays
