#pragma once
// Ray queries over the world, on Embree 3: first hit, visibility from an eye
// point, and view rendering into colour / object id / position buffers — the
// primitive that spontaneous looking and frame rendering both use. Embree's
// types stay inside the implementation.
//
// Geometry: static objects share one child scene (baked in world space); each
// movable object (kMovable, or held) is an instance of its own child scene, so a
// move is a transform update. Capsules — every body bone, and upright round
// capsule objects — are exact: an Embree round linear curve segment (a sphere
// swept along the bone) plus sphere points at both ends, because Embree's
// curves miss rays running within ~1e-4 rad of the segment. Each body is one
// such geometry pair in the top-level scene whose shared vertices are rewritten
// per tick. Spheres with equal extents are Embree's exact sphere points; boxes,
// cylinders, squashed shapes and OBJ meshes are triangles (cylinder sides are
// 32 facets, within 0.5 % of the true radius).
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/world/world.h"

namespace vh::world {

struct RayHit {
  enum class Kind : std::uint8_t { None, Object, Body };
  Kind kind = Kind::None;
  float distance = 0.0f;  // metres along the (normalised) ray
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f};  // unit, facing the ray origin
  ObjectId object;         // for Kind::Object
  int body = -1;           // for Kind::Body
};

// A pinhole camera. vfov in radians, (0, pi).
struct Camera {
  glm::vec3 position{0.0f, 1.6f, 0.0f};
  glm::vec3 target{0.0f, 1.6f, 1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float vfov = 0.7f;
};

// What rendering a view produces. Row-major from the top-left pixel.
struct ViewBuffers {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;      // 3 bytes per pixel, sRGB
  std::vector<std::int32_t> id;       // object slot index, -2 - body index for bodies, -1 for none
  std::vector<glm::vec3> position;    // world hit point (zero where nothing was hit)
};

class RayScene {
 public:
  // Builds the geometry of every object and body in the world. Throws
  // InputError if an OBJ mesh cannot be read, std::runtime_error if Embree fails.
  explicit RayScene(const World& world);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Brings transforms of movable objects and bodies up to date (instances, no
  // rebuild of their geometry); rebuilds if objects were added or removed
  // (World::layout_version), if a static object moved, if an object became or
  // stopped being movable, or if a body's capsule count changed. Queries see
  // the world as of the last update.
  void update(const World& world);

  // How many times the geometry was built, counting the constructor: the
  // cost signature of update() (moves must not rebuild).
  std::uint64_t build_count() const;

  // Colour (linear RGB in [0, 1]) that render uses for a body; bodies without
  // one use the default agent colour of AgentDesc. Kept across rebuilds.
  void set_body_color(int body, const glm::vec3& linear_rgb);

  // First hit along dir (need not be normalised) within max_distance metres.
  // ignore_body skips one agent's own body (its eyes sit inside it).
  RayHit intersect(const glm::vec3& origin, const glm::vec3& dir, float max_distance,
                   int ignore_body = -1) const;

  // Fraction in [0, 1] of the object's 27 sample points (its bounds' centre
  // and 26 points just inside its surface, towards the faces, edges and
  // corners of its bounds) whose line of sight from eye is not blocked by other
  // objects or bodies; the object never hides itself. 0 for a stale or
  // invalid id. With enough < 1 the count may stop early, once that fraction
  // is known to be visible: the result is then at least enough (not exact),
  // and a result below enough is still exact.
  // coarse: only the kCoarseObjectPoints corner samples (one ray packet),
  // for a glance.
  float visibility(const glm::vec3& eye, ObjectId object, int ignore_body = -1, float enough = 1.0f,
                   bool coarse = false) const;
  static constexpr std::size_t kCoarseObjectPoints = 8;
  // The same for a body: the ends and midpoint of each of its capsules'
  // axes (coarse: the midpoints of at most kCoarseBodyPoints capsules spread
  // evenly over the body's list, one ray packet, for a glance at the
  // periphery), blocked by objects and other bodies. 0 for an unknown body.
  float body_visibility(const glm::vec3& eye, int body, int ignore_body = -1, float enough = 1.0f,
                        bool coarse = false) const;
  static constexpr std::size_t kCoarseBodyPoints = 8;

  // Renders width × height pixels (each in [1, 8192]) with Lambert shading
  // from a fixed key light plus ambient; pixel centres, no randomness, so the
  // same scene and camera give byte-identical buffers. Throws InputError for a
  // size out of range, a vfov outside (0, pi) or a camera whose target equals
  // its position.
  void render(const Camera& camera, int width, int height, ViewBuffers& out,
              int ignore_body = -1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh::world
