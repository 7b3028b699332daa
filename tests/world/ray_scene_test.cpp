// The Embree scene against analytically known set-ups: exact hit distances and
// normals per primitive, occlusion by objects and bodies, instance updates,
// view rendering and its determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <glm/geometric.hpp>

#include "vh/world/ray_scene.h"

namespace vh::world {
namespace {

constexpr float kTol = 1e-4f;

ObjectDesc shape_at(const std::string& name, ShapeKind kind, const glm::vec3& size,
                    const glm::vec3& position, std::uint32_t flags = kStatic) {
  ObjectDesc d;
  d.name = name;
  d.category = name;
  d.shape.kind = kind;
  d.shape.size = size;
  d.position = position;
  d.flags = flags;
  return d;
}

void expect_vec(const glm::vec3& a, const glm::vec3& b, float tol = kTol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void expect_object_hit(const RayHit& h, ObjectId id, float distance, const glm::vec3& normal) {
  ASSERT_EQ(h.kind, RayHit::Kind::Object);
  EXPECT_EQ(h.object, id);
  EXPECT_NEAR(h.distance, distance, kTol);
  expect_vec(h.normal, normal);
}

// ---- invalid inputs -------------------------------------------------------

TEST(RayScene, MissingObjMeshThrowsNamingTheFile) {
  World w;
  ObjectDesc d = shape_at("statue", ShapeKind::Mesh, glm::vec3(1.0f), glm::vec3(0.0f));
  d.shape.mesh = "/nonexistent/vh_missing_statue.obj";
  w.add(d);
  try {
    RayScene scene(w);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vh_missing_statue.obj"), std::string::npos);
  }
}

TEST(RayScene, RenderRejectsBadSizeAndCamera) {
  World w;
  RayScene scene(w);
  ViewBuffers out;
  EXPECT_THROW(scene.render(Camera{}, 0, 10, out), InputError);
  EXPECT_THROW(scene.render(Camera{}, 10, 8193, out), InputError);
  Camera c;
  c.vfov = 0.0f;
  EXPECT_THROW(scene.render(c, 10, 10, out), InputError);
  c = Camera{};
  c.target = c.position;
  EXPECT_THROW(scene.render(c, 10, 10, out), InputError);
}

TEST(RayScene, StaleIdHasZeroVisibility) {
  World w;
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(0.4f), {0, 0, 3}));
  RayScene scene(w);
  const glm::vec3 eye(0, 0.2f, 0);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 1.0f);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ObjectId{}), 0.0f);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ObjectId{99, 0}), 0.0f);
  ASSERT_TRUE(w.remove(ball));
  const ObjectId other = w.add(shape_at("cube", ShapeKind::Box, glm::vec3(0.4f), {0, 0, 3}));
  ASSERT_EQ(other.index, ball.index);  // the slot is reused, with a new generation
  scene.update(w);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 0.0f);
  EXPECT_FLOAT_EQ(scene.visibility(eye, other), 1.0f);
  EXPECT_FLOAT_EQ(scene.body_visibility(eye, 0), 0.0f);  // no such body
  EXPECT_EQ(scene.intersect(eye, {0, 0, 1}, 10.0f).object, other);
}

// ---- ray hits per primitive -----------------------------------------------

TEST(RayScene, BoxHitsAreExact) {
  World w;
  const ObjectId box = w.add(shape_at("box", ShapeKind::Box, {2, 1, 2}, {0, 0, 0}));
  // Rotated a quarter turn, its 4 m long z side lies along x.
  ObjectDesc d = shape_at("long", ShapeKind::Box, {2, 1, 4}, {10, 0, 0}, kMovable);
  d.yaw = std::numbers::pi_v<float> / 2;
  const ObjectId turned = w.add(d);
  RayScene scene(w);

  RayHit h = scene.intersect({0, 5, 0}, {0, -2, 0}, 100.0f);
  expect_object_hit(h, box, 4.0f, {0, 1, 0});
  expect_vec(h.point, {0, 1, 0});
  expect_object_hit(scene.intersect({5, 0.5f, 0.3f}, {-1, 0, 0}, 100.0f), box, 4.0f, {1, 0, 0});
  expect_object_hit(scene.intersect({0.2f, 0.5f, -6}, {0, 0, 1}, 100.0f), box, 5.0f, {0, 0, -1});
  // The normal of an instanced object comes back in the world frame.
  expect_object_hit(scene.intersect({15, 0.5f, 0}, {-1, 0, 0}, 100.0f), turned, 3.0f, {1, 0, 0});
  expect_object_hit(scene.intersect({10, 0.5f, 5}, {0, 0, -1}, 100.0f), turned, 4.0f, {0, 0, 1});
  // Nothing within max_distance, and nothing at all.
  EXPECT_EQ(scene.intersect({0, 5, 0}, {0, -1, 0}, 3.5f).kind, RayHit::Kind::None);
  EXPECT_EQ(scene.intersect({0, 5, 0}, {0, 1, 0}, 100.0f).kind, RayHit::Kind::None);
}

TEST(RayScene, SphereHitsAreExact) {
  World w;
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(1.0f), {0, 0, 3}));
  const ObjectId moving =
      w.add(shape_at("moving", ShapeKind::Sphere, glm::vec3(1.0f), {5, 0, 3}, kMovable));
  RayScene scene(w);
  expect_object_hit(scene.intersect({0, 0.5f, 0}, {0, 0, 1}, 100.0f), ball, 2.5f, {0, 0, -1});
  // Off-centre by 0.3 m: enters at z = 3 - sqrt(0.5^2 - 0.3^2) = 2.6.
  RayHit h = scene.intersect({0.3f, 0.5f, 0}, {0, 0, 1}, 100.0f);
  expect_object_hit(h, ball, 2.6f, {0.6f, 0, -0.8f});
  expect_object_hit(scene.intersect({5.3f, 0.5f, 0}, {0, 0, 1}, 100.0f), moving, 2.6f,
                    {0.6f, 0, -0.8f});
  expect_object_hit(scene.intersect({0, 4, 3}, {0, -1, 0}, 100.0f), ball, 3.0f, {0, 1, 0});
}

TEST(RayScene, CylinderHitsAreExactOnCapsAndFacetEdges) {
  World w;
  const ObjectId cyl = w.add(shape_at("post", ShapeKind::Cylinder, {1, 2, 1}, {0, 0, 0}));
  RayScene scene(w);
  expect_object_hit(scene.intersect({0.2f, 5, 0.1f}, {0, -1, 0}, 100.0f), cyl, 3.0f, {0, 1, 0});
  expect_object_hit(scene.intersect({0.1f, -3, -0.2f}, {0, 1, 0}, 100.0f), cyl, 3.0f, {0, -1, 0});
  // Facet vertices lie on the true circle, one of them on +x: the distance is
  // exact there, and the facet normal is within pi/32 of the radial one.
  RayHit h = scene.intersect({5, 1, 0}, {-1, 0, 0}, 100.0f);
  ASSERT_EQ(h.kind, RayHit::Kind::Object);
  EXPECT_EQ(h.object, cyl);
  EXPECT_NEAR(h.distance, 4.5f, kTol);
  EXPECT_GT(glm::dot(h.normal, glm::vec3(1, 0, 0)), std::cos(std::numbers::pi_v<float> / 32) - 1e-5f);
}

TEST(RayScene, CapsuleHitsAreExact) {
  World w;
  const ObjectId cap = w.add(shape_at("pill", ShapeKind::Capsule, {0.4f, 1.8f, 0.4f}, {0, 0, 0}));
  RayScene scene(w);
  expect_object_hit(scene.intersect({0, 5, 0}, {0, -1, 0}, 100.0f), cap, 3.2f, {0, 1, 0});
  expect_object_hit(scene.intersect({3, 0.9f, 0}, {-1, 0, 0}, 100.0f), cap, 2.8f, {1, 0, 0});
  // On the upper cap, 0.1 m above its centre (0, 1.6, 0): x = sqrt(0.2^2 - 0.1^2).
  const float x = std::sqrt(0.03f);
  expect_object_hit(scene.intersect({3, 1.7f, 0}, {-1, 0, 0}, 100.0f), cap, 3.0f - x,
                    glm::vec3(x, 0.1f, 0) / 0.2f);
}

TEST(RayScene, ObjMeshIsFittedIntoItsSize) {
  const auto path = std::filesystem::temp_directory_path() / "vh_ray_scene_wedge.obj";
  // A wedge (triangular prism) 2 × 1 × 4 in file units, fitted into 1 × 0.5 × 1.
  std::ofstream(path) << "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 0 4\nv 2 0 4\nv 2 1 4\n"
                         "f 1 3 2\nf 4 5 6\nf 1 2 5 4\nf 2 3 6 5\nf 1 4 6 3\n";
  World w;
  ObjectDesc d = shape_at("wedge", ShapeKind::Mesh, {1, 0.5f, 1}, {0, 0, 0});
  d.shape.mesh = path.string();
  const ObjectId wedge = w.add(d);
  RayScene scene(w);
  std::filesystem::remove(path);
  // The tall side is at x = +0.5 (file x = 2), the wedge spans z in [-0.5, 0.5].
  expect_object_hit(scene.intersect({3, 0.25f, 0}, {-1, 0, 0}, 100.0f), wedge, 2.5f, {1, 0, 0});
  expect_object_hit(scene.intersect({0.2f, 0.1f, -3}, {0, 0, 1}, 100.0f), wedge, 2.5f, {0, 0, -1});
  // The slope rises from x = -0.5 to (0.5, 0.5): straight down at x = 0 it is 0.25 high.
  const RayHit h = scene.intersect({0, 3, 0}, {0, -1, 0}, 100.0f);
  ASSERT_EQ(h.kind, RayHit::Kind::Object);
  EXPECT_NEAR(h.distance, 2.75f, kTol);
  expect_vec(h.normal, glm::normalize(glm::vec3(-0.5f, 1, 0)));
}

// ---- occlusion --------------------------------------------------------------

TEST(RayScene, BoxHidesSphereUntilMovedAway) {
  World w;
  const ObjectId box = w.add(shape_at("screen", ShapeKind::Box, {1, 1, 0.2f}, {0, 0, 2}, kMovable));
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(0.4f), {0, 0.3f, 4}));
  RayScene scene(w);
  const glm::vec3 eye(0, 0.5f, 0);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 0.0f);
  EXPECT_FLOAT_EQ(scene.visibility(eye, box), 1.0f);  // an object never hides itself
  EXPECT_EQ(scene.intersect(eye, {0, 0, 1}, 10.0f).object, box);

  ASSERT_TRUE(w.set_transform(box, {5, 0, 2}, 0.0f, 1));
  EXPECT_EQ(scene.build_count(), 1u);
  scene.update(w);
  EXPECT_EQ(scene.build_count(), 1u);  // an instance transform update, no rebuild
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 1.0f);
  expect_object_hit(scene.intersect(eye, {0, 0, 1}, 10.0f), ball, 3.8f, {0, 0, -1});
  expect_object_hit(scene.intersect({5, 0.5f, 0}, {0, 0, 1}, 10.0f), box, 1.9f, {0, 0, -1});

  // And back again, turned: still blocking.
  ASSERT_TRUE(w.set_transform(box, {0, 0, 2}, 0.3f, 2));
  scene.update(w);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 0.0f);
}

TEST(RayScene, PartialOcclusionGivesAFraction) {
  World w;
  // Covers x in [-0.5, -0.02] at z = 2: the ball's left third of samples hide.
  w.add(shape_at("half", ShapeKind::Box, {0.48f, 1, 0.2f}, {-0.26f, 0, 2}));
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(0.4f), {0, 0.3f, 4}));
  RayScene scene(w);
  const float v = scene.visibility({0, 0.5f, 0}, ball);
  EXPECT_GT(v, 0.0f);
  EXPECT_LT(v, 1.0f);
  EXPECT_NEAR(v, 18.0f / 27.0f, 1e-6f);  // the 9 samples on the -x side are hidden
}

TEST(RayScene, VisibilityStopsCountingOnceEnoughIsSeen) {
  World w;
  w.add(shape_at("half", ShapeKind::Box, {0.48f, 1, 0.2f}, {-0.26f, 0, 2}));
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(0.4f), {0, 0.3f, 4}));
  RayScene scene(w);
  const glm::vec3 eye{0, 0.5f, 0};
  // 18 of 27 visible: asking whether a tenth is seen stops early with at least a tenth.
  const float early = scene.visibility(eye, ball, -1, 0.1f);
  EXPECT_GE(early, 0.1f);
  EXPECT_LE(early, 18.0f / 27.0f);
  // Asking for more than is visible still counts every sample: the exact fraction.
  EXPECT_NEAR(scene.visibility(eye, ball, -1, 0.9f), 18.0f / 27.0f, 1e-6f);
}

TEST(RayScene, BodyCapsuleHidesBall) {
  World w;
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(0.2f), {0, 0.4f, 4}));
  const int body = w.add_body("bob");
  const Capsule torso{{0, 0.2f, 2}, {0, 1.5f, 2}, 0.3f};
  w.set_body(body, std::span(&torso, 1), 0);
  RayScene scene(w);
  const glm::vec3 eye(0, 0.5f, 0);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 0.0f);
  EXPECT_FLOAT_EQ(scene.body_visibility(eye, body), 1.0f);
  const RayHit h = scene.intersect(eye, {0, 0, 1}, 10.0f);
  ASSERT_EQ(h.kind, RayHit::Kind::Body);
  EXPECT_EQ(h.body, body);
  EXPECT_NEAR(h.distance, 1.7f, kTol);
  expect_vec(h.normal, {0, 0, -1});
  // The capsule's rounded top: straight down onto the end point's sphere.
  const RayHit top = scene.intersect({0, 3, 2}, {0, -1, 0}, 10.0f);
  ASSERT_EQ(top.kind, RayHit::Kind::Body);
  EXPECT_NEAR(top.distance, 3.0f - 1.8f, kTol);
  expect_vec(top.normal, {0, 1, 0});

  // The body steps aside (a per-tick update, no layout change): the ball shows.
  const Capsule aside{{2, 0.2f, 2}, {2, 1.5f, 2}, 0.3f};
  w.set_body(body, std::span(&aside, 1), 1);
  scene.update(w);
  EXPECT_EQ(scene.build_count(), 1u);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 1.0f);
  EXPECT_EQ(scene.intersect({2, 0.5f, 0}, {0, 0, 1}, 10.0f).body, body);
}

TEST(RayScene, RaysAlongABoneHitItsRoundEnd) {
  World w;
  const int body = w.add_body("ava");
  const Capsule bones[] = {{{0, 0.9f, 0}, {0, 1.5f, 0}, 0.15f}, {{0, 1.4f, 0}, {0.6f, 1.4f, 0}, 0.05f}};
  w.set_body(body, bones, 0);
  RayScene scene(w);
  // Straight down the arm's axis onto its hand end (second capsule).
  const RayHit h = scene.intersect({3, 1.4f, 0}, {-1, 0, 0}, 10.0f);
  ASSERT_EQ(h.kind, RayHit::Kind::Body);
  EXPECT_EQ(h.body, body);
  EXPECT_NEAR(h.distance, 3.0f - 0.65f, kTol);
  expect_vec(h.normal, {1, 0, 0});
  // Grazing the arm's top, 1 mm off its axis direction.
  const RayHit g = scene.intersect({3, 1.449f, 0}, {-1, 0.0001f, 0}, 10.0f);
  ASSERT_EQ(g.kind, RayHit::Kind::Body);
  EXPECT_GT(g.normal.y, 0.0f);
}

TEST(RayScene, IgnoreBodySkipsTheViewersOwnBody) {
  World w;
  const ObjectId ball = w.add(shape_at("ball", ShapeKind::Sphere, glm::vec3(0.2f), {0, 1.5f, 3}));
  const int self = w.add_body("ava");
  const int other = w.add_body("bob");
  const Capsule own{{0, 0.1f, 0}, {0, 1.6f, 0}, 0.2f};
  const Capsule far{{5, 0.1f, 0}, {5, 1.6f, 0}, 0.2f};
  w.set_body(self, std::span(&own, 1), 0);
  w.set_body(other, std::span(&far, 1), 0);
  RayScene scene(w);
  // Eyes behind the body, looking through it at the ball.
  const glm::vec3 eye(0, 1.6f, -1);
  const RayHit blocked = scene.intersect(eye, {0, 0, 1}, 10.0f);
  ASSERT_EQ(blocked.kind, RayHit::Kind::Body);
  EXPECT_EQ(blocked.body, self);
  EXPECT_NEAR(blocked.distance, 0.8f, kTol);
  const RayHit seen = scene.intersect(eye, {0, 0, 1}, 10.0f, self);
  expect_object_hit(seen, ball, 3.9f, {0, 0, -1});
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball), 0.0f);
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball, self), 1.0f);
  // Ignoring someone else changes nothing.
  EXPECT_FLOAT_EQ(scene.visibility(eye, ball, other), 0.0f);
  // The other body is seen past the viewer's own.
  EXPECT_FLOAT_EQ(scene.body_visibility({-5, 1, 0}, other), 0.0f);
  EXPECT_FLOAT_EQ(scene.body_visibility({-5, 1, 0}, other, self), 1.0f);
}

// ---- layout and classification changes --------------------------------------

TEST(RayScene, RebuildsWhenObjectsAreAddedOrStaticOnesMove) {
  World w;
  const ObjectId a = w.add(shape_at("a", ShapeKind::Box, glm::vec3(1.0f), {0, 0, 3}));
  RayScene scene(w);
  const ObjectId b = w.add(shape_at("b", ShapeKind::Box, glm::vec3(1.0f), {0, 0, 1.5f}));
  EXPECT_EQ(scene.intersect({0, 0.5f, 0}, {0, 0, 1}, 10.0f).object, a);  // not yet updated
  scene.update(w);
  EXPECT_EQ(scene.build_count(), 2u);
  scene.update(w);
  EXPECT_EQ(scene.build_count(), 2u);  // nothing changed
  expect_object_hit(scene.intersect({0, 0.5f, 0}, {0, 0, 1}, 10.0f), b, 1.0f, {0, 0, -1});
  // A static object moved by a script: rebuilt, not lost.
  ASSERT_TRUE(w.set_transform(a, {0, 0, 0.8f}, 0.0f, 1));
  scene.update(w);
  expect_object_hit(scene.intersect({0, 0.5f, -2}, {0, 0, 1}, 10.0f), a, 2.3f, {0, 0, -1});
}

TEST(RayScene, HeldObjectFollowsItsTransform) {
  World w;
  const ObjectId cup = w.add(shape_at("cup", ShapeKind::Cylinder, {0.1f, 0.12f, 0.1f}, {0, 0.8f, 1}));
  RayScene scene(w);
  ASSERT_TRUE(w.set_held_by(cup, 0));
  ASSERT_TRUE(w.set_transform(cup, {1, 1.0f, 1}, 0.0f, 1));
  scene.update(w);
  expect_object_hit(scene.intersect({1, 3, 1}, {0, -1, 0}, 10.0f), cup, 3.0f - 1.12f, {0, 1, 0});
  EXPECT_EQ(scene.build_count(), 2u);  // picked up: it becomes an instance
  ASSERT_TRUE(w.set_transform(cup, {1, 1.2f, 1}, 0.0f, 2));
  scene.update(w);
  EXPECT_EQ(scene.build_count(), 2u);  // carried: moves only
  expect_object_hit(scene.intersect({1, 3, 1}, {0, -1, 0}, 10.0f), cup, 3.0f - 1.32f, {0, 1, 0});
}

// ---- rendering ---------------------------------------------------------------

struct RenderRig {
  World world;
  ObjectId box;
  ObjectId floor;
  int body = -1;
  Camera camera;

  RenderRig() {
    floor = world.add(shape_at("floor", ShapeKind::Box, {20, 0.1f, 20}, {0, -0.1f, 0}));
    ObjectDesc d = shape_at("crate", ShapeKind::Box, {1, 1, 0.2f}, {0, 0, 3}, kMovable);
    d.color = {0.8f, 0.2f, 0.1f};
    box = world.add(d);
    body = world.add_body("bob");
    const Capsule c{{-1.5f, 0.2f, 4}, {-1.5f, 1.6f, 4}, 0.3f};
    world.set_body(body, std::span(&c, 1), 0);
    camera.position = {0, 0.5f, 0};
    camera.target = {0, 0.5f, 1};
    camera.vfov = 1.0f;
  }
};

TEST(RayScene, RenderFillsIdsPositionsAndColours) {
  RenderRig rig;
  RayScene scene(rig.world);
  ViewBuffers v;
  const int w = 81, h = 61;
  scene.render(rig.camera, w, h, v);
  ASSERT_EQ(v.width, w);
  ASSERT_EQ(v.height, h);
  ASSERT_EQ(v.rgb.size(), 3u * w * h);
  ASSERT_EQ(v.id.size(), static_cast<std::size_t>(w * h));
  ASSERT_EQ(v.position.size(), static_cast<std::size_t>(w * h));

  // With odd sizes the centre pixel's ray is the camera's axis.
  const std::size_t centre = (h / 2) * w + w / 2;
  EXPECT_EQ(v.id[centre], static_cast<std::int32_t>(rig.box.index));
  expect_vec(v.position[centre], {0, 0.5f, 2.9f});
  // Top row looks over everything: background.
  EXPECT_EQ(v.id[w / 2], -1);
  EXPECT_EQ(v.position[w / 2], glm::vec3(0.0f));
  // Bottom row sees the floor.
  EXPECT_EQ(v.id[(h - 1) * w + w / 2], static_cast<std::int32_t>(rig.floor.index));

  int body_pixels = 0;
  for (std::size_t i = 0; i < v.id.size(); ++i) {
    if (v.id[i] == -2 - rig.body) ++body_pixels;
    if (v.id[i] == -1) continue;
    // Every hit position is where a ray from the eye through it first hits.
    const RayHit hit = scene.intersect(rig.camera.position, v.position[i] - rig.camera.position, 100.0f);
    ASSERT_NE(hit.kind, RayHit::Kind::None) << "pixel " << i;
    expect_vec(hit.point, v.position[i], 1e-3f);
    const std::int32_t id = hit.kind == RayHit::Kind::Body ? -2 - hit.body
                                                           : static_cast<std::int32_t>(hit.object.index);
    EXPECT_EQ(id, v.id[i]) << "pixel " << i;
  }
  EXPECT_GT(body_pixels, 0);

  // The crate's front faces the camera, lit partly: red dominates.
  const std::uint8_t* px = &v.rgb[3 * centre];
  EXPECT_GT(px[0], px[1]);
  EXPECT_GT(px[0], px[2]);
  // Hiding the body from its own view removes its pixels.
  ViewBuffers own;
  scene.render(rig.camera, w, h, own, rig.body);
  for (const auto id : own.id) EXPECT_NE(id, -2 - rig.body);
}

TEST(RayScene, CameraLookingAlongUpStillRenders) {
  RenderRig rig;
  RayScene scene(rig.world);
  Camera down;
  down.position = {0, 5, 0};
  down.target = {0, 0, 0};  // along -up: the renderer picks its own right vector
  ViewBuffers v;
  scene.render(down, 31, 31, v);
  EXPECT_EQ(v.id[15 * 31 + 15], static_cast<std::int32_t>(rig.floor.index));
  expect_vec(v.position[15 * 31 + 15], {0, 0, 0});
}

TEST(RayScene, RenderIsDeterministic) {
  RenderRig rig;
  RayScene a(rig.world);
  RayScene b(rig.world);
  ViewBuffers va, vb, vc;
  a.render(rig.camera, 120, 50, va);
  a.render(rig.camera, 120, 50, vb);
  b.render(rig.camera, 120, 50, vc);
  for (const ViewBuffers* other : {&vb, &vc}) {
    EXPECT_EQ(va.rgb, other->rgb);
    EXPECT_EQ(va.id, other->id);
    ASSERT_EQ(va.position.size(), other->position.size());
    EXPECT_EQ(std::memcmp(va.position.data(), other->position.data(),
                          va.position.size() * sizeof(glm::vec3)),
              0);
  }
}

}  // namespace
}  // namespace vh::world
