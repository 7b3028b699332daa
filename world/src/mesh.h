#pragma once
// Triangle meshes of object shapes, in the object's own frame (base centre at the
// origin, +Y up), for the Embree scene and the navigation mesh.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/world/scene.h"

namespace vh::world {

struct TriangleMesh {
  std::vector<glm::vec3> vertices;
  std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise seen from outside
};

// Tessellates a primitive, or loads and fits an OBJ mesh (tinyobjloader) into
// shape.size. Throws InputError naming the OBJ file if a mesh is not a regular
// file, cannot be read or has no triangles, and its file:line:column for a
// malformed 'v', 'vt', 'vn' or 'f' line (a non-finite number, an index that
// names no vertex).
TriangleMesh tessellate(const Shape& shape);

}  // namespace vh::world
