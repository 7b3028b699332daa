#include "ray_geometry.h"

#include <optional>

namespace vh::world::rays {

void reject_all(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

void object_occlusion_filter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const QueryContext*>(args->context);
  if (decode(args->geometryUserPtr) == ctx->ignore_slot) reject_all(args);
}

// The first t >= tnear where o + t d crosses the surface of capsule c (the
// union of its lateral surface and end spheres: from outside, the earliest
// entry into any of the three), or infinity. The ray is first moved to where
// it passes the capsule's middle, so the quadratics' terms stay as small as
// the capsule (from tens of metres away they would cancel to a float's
// rounding), and a ray passing wide of its bounding sphere stops there.
// bound: the capsule's bounding sphere.
float capsule_hit(const glm::vec3& origin, const glm::vec3& d, float tnear, const glm::vec4& bound,
                  const Capsule& c) {
  constexpr float kNone = INFINITY;
  const float dd = glm::dot(d, d);
  const glm::vec3 mid(bound);
  const float shift = glm::dot(mid - origin, d) / dd;
  const glm::vec3 o = origin + d * shift;
  if (glm::dot(o - mid, o - mid) > bound.w * bound.w) return kNone;
  const float near = tnear - shift;
  const float r2 = c.radius * c.radius;
  // Roots of a t^2 + 2 b t + k = 0, the first not before near.
  const auto first = [&](float a, float b, float k, auto&& on_surface) {
    const float h = b * b - a * k;
    if (h < 0.0f) return kNone;
    const float q = std::sqrt(h);
    for (const float t : {(-b - q) / a, (-b + q) / a})
      if (t >= near && on_surface(t)) return t;
    return kNone;
  };
  const auto sphere = [&](const glm::vec3& centre) {
    const glm::vec3 oc = o - centre;
    return first(dd, glm::dot(d, oc), glm::dot(oc, oc) - r2, [](float) { return true; });
  };
  float best = std::min(sphere(c.a), sphere(c.b));
  const glm::vec3 ba = c.b - c.a, oa = o - c.a;
  const float baba = glm::dot(ba, ba), bd = glm::dot(ba, d), baoa = glm::dot(ba, oa);
  const float a = baba * dd - bd * bd;
  if (baba > 0.0f && a > 1e-6f * baba * dd) {
    const float b = baba * glm::dot(d, oa) - baoa * bd;
    const float k = baba * glm::dot(oa, oa) - baoa * baoa - r2 * baba;
    best = std::min(best, first(a, b, k, [&](float t) {
                      const float y = baoa + t * bd;
                      return y >= 0.0f && y <= baba;
                    }));
  }
  return best + shift;
}

void body_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* g = static_cast<const BodyGeometry*>(args->geometryUserPtr);
  const Capsule& c = (*g->capsules)[args->primID];
  const glm::vec3 lo = glm::min(c.a, c.b) - c.radius, hi = glm::max(c.a, c.b) + c.radius;
  RTCBounds* b = args->bounds_o;
  b->lower_x = lo.x, b->lower_y = lo.y, b->lower_z = lo.z;
  b->upper_x = hi.x, b->upper_y = hi.y, b->upper_z = hi.z;
}

// Where ray i of a packet meets the capsule, or nullopt (also for ignored bodies).
namespace {

std::optional<float> body_ray_hit(const BodyGeometry& g, const RTCIntersectContext* context, unsigned prim,
                                  RTCRayN* ray, unsigned n, unsigned i) {
  const auto* ctx = reinterpret_cast<const QueryContext*>(context);
  const int body = static_cast<int>((*g.owner)[prim]);
  if (body == ctx->ignore_body || body == ctx->ignore_body2) return std::nullopt;
  const glm::vec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
  const glm::vec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
  const float t = capsule_hit(o, d, RTCRayN_tnear(ray, n, i), (*g.spheres)[prim], (*g.capsules)[prim]);
  if (!std::isfinite(t) || t > RTCRayN_tfar(ray, n, i)) return std::nullopt;
  return t;
}

}  // namespace

void body_intersect(const RTCIntersectFunctionNArguments* args) {
  const auto& g = *static_cast<const BodyGeometry*>(args->geometryUserPtr);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const auto t = body_ray_hit(g, args->context, args->primID, ray, args->N, i);
    if (!t) continue;
    RTCRayN_tfar(ray, args->N, i) = *t;
    // The hit's normal is recomputed from the capsule (decode_hit); Ng only
    // has to be non-zero.
    RTCHitN_Ng_x(hit, args->N, i) = 0.0f;
    RTCHitN_Ng_y(hit, args->N, i) = 1.0f;
    RTCHitN_Ng_z(hit, args->N, i) = 0.0f;
    RTCHitN_u(hit, args->N, i) = 0.0f;
    RTCHitN_v(hit, args->N, i) = 0.0f;
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

void body_occluded(const RTCOccludedFunctionNArguments* args) {
  const auto& g = *static_cast<const BodyGeometry*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (body_ray_hit(g, args->context, args->primID, args->ray, args->N, i))
      RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
  }
}

CapsuleGeometry::CapsuleGeometry(RTCDevice device, const float* vertices, std::size_t capsules, void* sides_user,
                                 void* ends_user, RTCFilterFunctionN intersect_filter, RTCFilterFunctionN occluded_filter) {
  sides = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
  ends = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  rtcSetSharedGeometryBuffer(sides, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, vertices, 0,
                             4 * sizeof(float), 2 * capsules);
  rtcSetSharedGeometryBuffer(ends, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, vertices, 0,
                             4 * sizeof(float), 2 * capsules);
  // Segment k starts at vertex 2k; no two segments share a vertex, so
  // Embree treats each as having no neighbours.
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      sides, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), capsules));
  for (std::size_t k = 0; k < capsules; ++k) idx[k] = static_cast<unsigned>(2 * k);
  rtcSetGeometryUserData(sides, sides_user);
  rtcSetGeometryUserData(ends, ends_user);
  for (RTCGeometry g : {sides, ends}) {
    if (intersect_filter) rtcSetGeometryIntersectFilterFunction(g, intersect_filter);
    if (occluded_filter) rtcSetGeometryOccludedFilterFunction(g, occluded_filter);
    rtcCommitGeometry(g);
  }
}

}  // namespace vh::world::rays
