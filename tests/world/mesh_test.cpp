// Tessellation of primitive shapes and OBJ loading: closed, outward-facing
// meshes whose bounds match shape.size, and clear errors for bad OBJ files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "../../world/src/mesh.h"

namespace vh::world {
namespace {

struct Bounds {
  glm::vec3 lo{INFINITY}, hi{-INFINITY};
};

Bounds bounds_of(const TriangleMesh& m) {
  Bounds b;
  for (const auto& v : m.vertices) b.lo = glm::min(b.lo, v), b.hi = glm::max(b.hi, v);
  return b;
}

// Divergence theorem: positive exactly when the triangles face outwards.
double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::dvec3 a = m.vertices[m.indices[i]], b = m.vertices[m.indices[i + 1]],
                     c = m.vertices[m.indices[i + 2]];
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

// Closed and consistently wound: every directed edge appears once and its
// reverse once.
bool closed_and_consistent(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      ++edges[{m.indices[i + k], m.indices[i + (k + 1) % 3]}];
    }
  }
  for (const auto& [e, n] : edges) {
    if (n != 1) return false;
    const auto rev = edges.find({e.second, e.first});
    if (rev == edges.end() || rev->second != 1) return false;
  }
  return true;
}

void expect_bounds(const TriangleMesh& m, const glm::vec3& size, float tol = 1e-5f) {
  const Bounds b = bounds_of(m);
  EXPECT_NEAR(b.lo.x, -size.x / 2, tol);
  EXPECT_NEAR(b.hi.x, size.x / 2, tol);
  EXPECT_NEAR(b.lo.y, 0.0f, tol);
  EXPECT_NEAR(b.hi.y, size.y, tol);
  EXPECT_NEAR(b.lo.z, -size.z / 2, tol);
  EXPECT_NEAR(b.hi.z, size.z / 2, tol);
}

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(Mesh, MissingObjThrowsNamingTheFile) {
  Shape s{ShapeKind::Mesh, glm::vec3(1.0f), "/nonexistent/vh_no_such_mesh.obj"};
  try {
    tessellate(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, s.mesh);
    EXPECT_NE(std::string(e.what()).find("vh_no_such_mesh.obj"), std::string::npos);
  }
}

TEST(Mesh, ObjWithoutFacesThrows) {
  const auto p = temp_file("vh_mesh_test_nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  Shape s{ShapeKind::Mesh, glm::vec3(1.0f), p.string()};
  EXPECT_THROW(tessellate(s), InputError);
  std::filesystem::remove(p);
}

TEST(Mesh, EmptyObjThrows) {
  const auto p = temp_file("vh_mesh_test_empty.obj", "");
  Shape s{ShapeKind::Mesh, glm::vec3(1.0f), p.string()};
  EXPECT_THROW(tessellate(s), InputError);
  std::filesystem::remove(p);
}

TEST(Mesh, ObjFaceWithBadVertexThrows) {
  const auto p = temp_file("vh_mesh_test_badface.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  Shape s{ShapeKind::Mesh, glm::vec3(1.0f), p.string()};
  EXPECT_THROW(tessellate(s), InputError);
  std::filesystem::remove(p);
}

TEST(Mesh, BoxIsClosedOutwardAndExact) {
  const glm::vec3 size(2.0f, 1.0f, 0.5f);
  const TriangleMesh m = tessellate({ShapeKind::Box, size, ""});
  EXPECT_EQ(m.indices.size(), 36u);
  EXPECT_TRUE(closed_and_consistent(m));
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-6);
  expect_bounds(m, size);
}

TEST(Mesh, SphereApproachesAnalyticVolume) {
  const glm::vec3 size(0.4f);
  const TriangleMesh m = tessellate({ShapeKind::Sphere, size, ""});
  EXPECT_TRUE(closed_and_consistent(m));
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.2 * 0.2 * 0.2;
  EXPECT_GT(signed_volume(m), 0.97 * exact);
  EXPECT_LT(signed_volume(m), exact);  // inscribed facets
  expect_bounds(m, size);
  for (const auto& v : m.vertices) {
    EXPECT_NEAR(glm::length(v - glm::vec3(0, 0.2f, 0)), 0.2f, 1e-5f);
  }
}

TEST(Mesh, CylinderApproachesAnalyticVolume) {
  const glm::vec3 size(0.6f, 1.5f, 0.6f);
  const TriangleMesh m = tessellate({ShapeKind::Cylinder, size, ""});
  EXPECT_TRUE(closed_and_consistent(m));
  const double exact = std::numbers::pi * 0.3 * 0.3 * 1.5;
  EXPECT_GT(signed_volume(m), 0.99 * exact);
  EXPECT_LT(signed_volume(m), exact);
  expect_bounds(m, size);
}

TEST(Mesh, CapsuleApproachesAnalyticVolume) {
  const glm::vec3 size(0.4f, 1.8f, 0.4f);
  const TriangleMesh m = tessellate({ShapeKind::Capsule, size, ""});
  EXPECT_TRUE(closed_and_consistent(m));
  const double r = 0.2, h = 1.8 - 2 * r;
  const double exact = std::numbers::pi * r * r * h + 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_GT(signed_volume(m), 0.98 * exact);
  EXPECT_LT(signed_volume(m), exact);
  expect_bounds(m, size);
  // Every vertex lies on the capsule: radius r from the axis segment.
  for (const auto& v : m.vertices) {
    const float y = std::clamp(v.y, 0.2f, 1.6f);
    EXPECT_NEAR(glm::length(v - glm::vec3(0, y, 0)), 0.2f, 1e-5f);
  }
}

TEST(Mesh, SquatCapsuleStaysClosed) {
  const glm::vec3 size(1.0f, 0.6f, 1.0f);  // shorter than wide
  const TriangleMesh m = tessellate({ShapeKind::Capsule, size, ""});
  EXPECT_TRUE(closed_and_consistent(m));
  EXPECT_GT(signed_volume(m), 0.0);
  expect_bounds(m, size);
}

TEST(Mesh, ObjIsTriangulatedAndFittedIntoSize) {
  // A unit cube from (10, 10, 10) to (11, 12, 13) written with quads.
  const auto p = temp_file("vh_mesh_test_cube.obj",
                           "# test cube\n"
                           "v 10 10 10\nv 11 10 10\nv 11 12 10\nv 10 12 10\n"
                           "v 10 10 13\nv 11 10 13\nv 11 12 13\nv 10 12 13\n"
                           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n");
  const glm::vec3 size(0.5f, 0.25f, 1.0f);
  const TriangleMesh m = tessellate({ShapeKind::Mesh, size, p.string()});
  std::filesystem::remove(p);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.indices.size(), 36u);
  EXPECT_TRUE(closed_and_consistent(m));
  expect_bounds(m, size);
  EXPECT_NEAR(signed_volume(m), 0.5 * 0.25 * 1.0, 1e-6);
}

}  // namespace
}  // namespace vh::world
