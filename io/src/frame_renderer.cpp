#include "vh/io/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <glm/geometric.hpp>

#include "png_plugin.h"

namespace vh::io {
namespace {

// The camera's vertical field of view, radians (about 50°).
constexpr float kVfov = 0.87f;
// How far back and up the camera sits, relative to the framed extent.
constexpr float kBack = 0.9f;
constexpr float kUp = 0.75f;

}  // namespace

world::Aabb scene_bounds(const world::World& world) {
  world::Aabb b{glm::vec3(1e9f), glm::vec3(-1e9f)};
  bool any = false;
  world.for_each([&](const world::Object& o) {
    world::Aabb ob = world.bounds(o.id);
    b.min = glm::min(b.min, ob.min);
    b.max = glm::max(b.max, ob.max);
    any = true;
  });
  return any ? b : world::Aabb{glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 3.0f, 5.0f)};
}

world::Camera auto_camera(const world::Aabb& room, std::span<const glm::vec3> focus, float aspect) {
  glm::vec3 lo = room.min, hi = room.max;
  for (const glm::vec3& p : focus) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // Centred on the room, so that frames of one run line up in a contact sheet;
  // the focus points only widen the frame.
  glm::vec3 centre{(room.min.x + room.max.x) * 0.5f, 0.8f, (room.min.z + room.max.z) * 0.5f};
  float extent = std::max(hi.x - lo.x, (hi.z - lo.z) / std::max(aspect, 0.1f));
  world::Camera c;
  c.vfov = kVfov;
  c.target = centre;
  // From the -Z side, inside the room's walls' height so walls do not block it:
  // the camera looks over the south wall from above.
  c.position = {centre.x, std::max(hi.y, 2.5f) + kUp * extent, room.min.z - kBack * extent * 0.4f};
  return c;
}

void write_png(const std::string& path, const world::ViewBuffers& view) {
  if (view.width <= 0 || view.height <= 0 ||
      view.rgb.size() != static_cast<std::size_t>(view.width) * view.height * 3)
    throw std::runtime_error("cannot write " + path + ": empty image");
  // Atomic, like every output (file_output.h): the plugin writes the
  // temporary file, which is renamed over `path` once whole.
  const std::string tmp = path + ".tmp";
  try {
    detail::plugin_write_png(tmp, view.width, view.height, view.rgb.data(), view.rgb.size());
  } catch (const std::runtime_error& e) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

}  // namespace vh::io
