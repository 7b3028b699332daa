#pragma once
// Frames a person can look at: a third-person view of the world rendered with
// the world's Embree view renderer and written as PNG by a plugin
// (io/plugin/png_oiio.cpp, OpenImageIO), loaded the first time an image is written.
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "vh/world/ray_scene.h"

namespace vh::io {

// A camera above and behind the room's south side, looking at the room's
// centre, far enough back to keep every focus point (agents' heads, metres,
// world frame) in view.
// room: the bounds of the scene's static geometry.
world::Camera auto_camera(const world::Aabb& room, std::span<const glm::vec3> focus, float aspect);

// Bounds of every object in the world (the room), metres.
world::Aabb scene_bounds(const world::World& world);

// Writes the view's RGB as an 8-bit PNG, atomically; throws std::runtime_error,
// also when the PNG writer plugin cannot be loaded (io/src/png_plugin.h says where
// it is looked for).
void write_png(const std::string& path, const world::ViewBuffers& view);

}  // namespace vh::io
