// The navigation mesh: paths keep the agent's radius from static footprints,
// goals off the walkable area give the nearest reachable point (partial),
// sealed-off goals give no path, and the mesh rebuilds only when static
// geometry changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "vh/world/nav_mesh.h"
#include "vh/world/world.h"

namespace vh::world {
namespace {

constexpr float kRadius = 0.25f;

ObjectDesc box(const char* name, glm::vec3 size, glm::vec3 pos, float yaw = 0.0f,
               std::uint32_t flags = kStatic) {
  ObjectDesc d;
  d.name = name;
  d.category = name;
  d.shape.kind = ShapeKind::Box;
  d.shape.size = size;
  d.position = pos;
  d.yaw = yaw;
  d.flags = flags;
  return d;
}

// A 10 m × 10 m floor, top at y = 0.
World floor_world() {
  World w;
  w.add(box("floor", {10.0f, 0.1f, 10.0f}, {0.0f, -0.1f, 0.0f}, 0.0f, kStatic | kSupport));
  return w;
}

// An object's footprint in the XZ plane: a rectangle (centre, half sizes,
// yaw), or a disc for upright round shapes.
struct Footprint {
  glm::vec2 centre;
  glm::vec2 half;
  float yaw;
  bool round = false;
};

Footprint footprint(const ObjectDesc& d) {
  const bool round = d.shape.kind == ShapeKind::Cylinder || d.shape.kind == ShapeKind::Capsule ||
                     d.shape.kind == ShapeKind::Sphere;
  return {{d.position.x, d.position.z}, {d.shape.size.x * 0.5f, d.shape.size.z * 0.5f}, d.yaw, round};
}

// Into the footprint's own frame (inverse of the yaw about +Y).
glm::vec2 local(const Footprint& f, glm::vec2 p) {
  const glm::vec2 d = p - f.centre;
  const float c = std::cos(f.yaw), s = std::sin(f.yaw);
  return {c * d.x - s * d.y, s * d.x + c * d.y};
}

float point_rect(glm::vec2 q, glm::vec2 half) {
  const glm::vec2 out = glm::max(glm::abs(q) - half, glm::vec2(0.0f));
  return glm::length(out);
}

float point_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

bool segments_cross(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d) {
  const auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
  const float d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const float d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Exact distance between a segment and a rectangle footprint (0 if they meet).
float segment_footprint(glm::vec3 a3, glm::vec3 b3, const Footprint& f) {
  const glm::vec2 a = local(f, {a3.x, a3.z}), b = local(f, {b3.x, b3.z});
  if (f.round) return std::max(0.0f, point_segment(glm::vec2(0.0f), a, b) - f.half.x);
  const glm::vec2 h = f.half;
  const glm::vec2 corners[4] = {{-h.x, -h.y}, {h.x, -h.y}, {h.x, h.y}, {-h.x, h.y}};
  if (point_rect(a, h) == 0.0f || point_rect(b, h) == 0.0f) return 0.0f;
  float best = std::min(point_rect(a, h), point_rect(b, h));
  for (int i = 0; i < 4; ++i) {
    if (segments_cross(a, b, corners[i], corners[(i + 1) % 4])) return 0.0f;
    best = std::min(best, point_segment(corners[i], a, b));
  }
  return best;
}

float clearance(const NavPath& path, const Footprint& f) {
  float best = INFINITY;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
    best = std::min(best, segment_footprint(path.points[i], path.points[i + 1], f));
  if (path.points.size() == 1) best = segment_footprint(path.points[0], path.points[0], f);
  return best;
}

TEST(NavMesh, RejectsParametersOutOfRange) {
  World w = floor_world();
  NavMeshParams p;
  p.agent_radius = 0.0f;
  EXPECT_THROW(NavMesh(w, p), std::invalid_argument);
  p = {};
  p.cell_size = 0.0f;
  EXPECT_THROW(NavMesh(w, p), std::invalid_argument);
  p = {};
  p.agent_height = 10.0f;
  EXPECT_THROW(NavMesh(w, p), std::invalid_argument);
}

TEST(NavMesh, EmptyWorldHasNoPath) {
  World w;
  NavMesh nav(w);
  EXPECT_EQ(nav.polygon_count(), 0u);
  const NavPath path = nav.find_path({0, 0, 0}, {1, 0, 1});
  EXPECT_EQ(path.status, PathStatus::None);
  EXPECT_TRUE(path.points.empty());
  EXPECT_FALSE(path.reason.empty());
}

TEST(NavMesh, OpenFloorPathIsStraight) {
  World w = floor_world();
  NavMesh nav(w);
  EXPECT_GT(nav.polygon_count(), 0u);
  // 10 × 10 m shrunk by at least the radius on every side.
  EXPECT_LT(nav.walkable_area(), (10.0f - 2 * kRadius) * (10.0f - 2 * kRadius));
  EXPECT_GT(nav.walkable_area(), (10.0f - 4 * kRadius) * (10.0f - 4 * kRadius));
  const NavPath path = nav.find_path({-2, 0, -3}, {2, 0, 3});
  ASSERT_EQ(path.status, PathStatus::Complete) << path.reason;
  ASSERT_EQ(path.points.size(), 2u);
  EXPECT_NEAR(path.length, std::hypot(4.0f, 6.0f), 0.02f);
  EXPECT_TRUE(path.reason.empty());
  EXPECT_NEAR(glm::distance(path.points.front(), glm::vec3(-2, 0, -3)), 0.0f, 0.03f);
  EXPECT_NEAR(glm::distance(path.end, glm::vec3(2, 0, 3)), 0.0f, 0.03f);
}

TEST(NavMesh, PathAvoidsObstacleBoxByTheRadius) {
  for (float yaw : {0.0f, 0.6f}) {
    World w = floor_world();
    const ObjectDesc block = box("block", {2.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, yaw);
    w.add(block);
    NavMesh nav(w);
    const glm::vec3 start{0.2f, 0.0f, -3.0f}, goal{-0.1f, 0.0f, 3.0f};
    const NavPath path = nav.find_path(start, goal);
    ASSERT_EQ(path.status, PathStatus::Complete) << "yaw " << yaw << ": " << path.reason;
    EXPECT_GE(path.points.size(), 3u) << "the straight line crosses the box";
    EXPECT_GT(path.length, glm::distance(start, goal) + 0.1f);
    EXPECT_GE(clearance(path, footprint(block)), kRadius) << "yaw " << yaw;
    for (const glm::vec3& p : path.points) EXPECT_NEAR(p.y, 0.0f, 0.05f);
  }
}

TEST(NavMesh, GoalInsideObstacleIsPartialWithNearestPoint) {
  World w = floor_world();
  const ObjectDesc block = box("block", {2.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f});
  w.add(block);
  NavMesh nav(w);
  // Inside the box, 0.2 m from its +z face: the nearest walkable point is
  // straight out past that face, about 0.2 + radius away.
  const glm::vec3 goal{0.3f, 0.0f, 0.3f};
  const NavPath path = nav.find_path({0.0f, 0.0f, 3.0f}, goal);
  ASSERT_EQ(path.status, PathStatus::Partial) << path.reason;
  EXPECT_FALSE(path.reason.empty());
  EXPECT_GE(path.goal_gap, 0.2f + kRadius - 0.01f);
  EXPECT_LE(path.goal_gap, 0.2f + kRadius + 0.12f);
  EXPECT_NEAR(path.end.x, goal.x, 0.1f);
  EXPECT_GT(path.end.z, 0.5f);
  EXPECT_TRUE(nav.walkable(path.end));
  EXPECT_FALSE(nav.walkable(goal));
  EXPECT_GE(clearance(path, footprint(block)), kRadius);
}

TEST(NavMesh, GoalInSealedRegionHasNoPath) {
  World w = floor_world();
  // Four walls enclosing a 2 m × 2 m pen centred on (2, 2).
  w.add(box("pen_n", {2.2f, 1.0f, 0.1f}, {2.0f, 0.0f, 3.05f}));
  w.add(box("pen_s", {2.2f, 1.0f, 0.1f}, {2.0f, 0.0f, 0.95f}));
  w.add(box("pen_e", {0.1f, 1.0f, 2.0f}, {3.05f, 0.0f, 2.0f}));
  w.add(box("pen_w", {0.1f, 1.0f, 2.0f}, {0.95f, 0.0f, 2.0f}));
  NavMesh nav(w);
  const glm::vec3 inside{2.0f, 0.0f, 2.0f};
  EXPECT_TRUE(nav.walkable(inside)) << "the pen's floor is walkable, just cut off";
  const NavPath in = nav.find_path({-3.0f, 0.0f, -3.0f}, inside);
  EXPECT_EQ(in.status, PathStatus::None);
  EXPECT_TRUE(in.points.empty());
  EXPECT_EQ(in.reason, "the way is blocked");
  // And out of it.
  EXPECT_EQ(nav.find_path(inside, {-3.0f, 0.0f, -3.0f}).status, PathStatus::None);
  // Inside the pen, walking works.
  EXPECT_EQ(nav.find_path(inside, {2.3f, 0.0f, 1.7f}).status, PathStatus::Complete);
}

TEST(NavMesh, MovableObjectsAreNotObstacles) {
  World w = floor_world();
  w.add(box("crate", {1.0f, 0.5f, 1.0f}, {0.0f, 0.0f, 0.0f}, 0.0f, kMovable));
  NavMesh nav(w);
  const NavPath path = nav.find_path({0, 0, -3}, {0, 0, 3});
  ASSERT_EQ(path.status, PathStatus::Complete);
  EXPECT_EQ(path.points.size(), 2u);
}

// Under half a cell across, the grid Recast would get is 0 cells wide (it
// crashed): there is nothing to stand on, also once the floor is removed.
TEST(NavMesh, GeometryUnderHalfACellHasNoPath) {
  World thin;
  thin.add(box("wall", {0.01f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}));
  NavMesh nav(thin);
  EXPECT_EQ(nav.polygon_count(), 0u);
  EXPECT_EQ(nav.find_path({-1, 0, 0}, {1, 0, 0}).status, PathStatus::None);

  World w = floor_world();
  w.add(box("wall", {0.01f, 1.0f, 1.0f}, {2.0f, 0.0f, 2.0f}));
  NavMesh rebuilt(w);
  ASSERT_GT(rebuilt.polygon_count(), 0u);
  ASSERT_TRUE(w.remove(*w.find_by_name("floor")));
  EXPECT_TRUE(rebuilt.update(w));
  EXPECT_EQ(rebuilt.polygon_count(), 0u);
}

TEST(NavGrid, RefusesStaticGeometryTooThinOrTooWide) {
  SceneDesc scene;
  scene.objects.push_back(box("wall", {0.01f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}));
  scene.objects.back().loc = SourceLoc{"s.json", 3, 5};
  try {
    check_nav_grid(scene);
    FAIL() << "accepted a wall 1 cm thick as the only static geometry";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().str(), "s.json:3:5");
    EXPECT_NE(e.message().find("expected at least 0.025 m each way"), std::string::npos) << e.message();
  }
  scene.objects.push_back(box("floor", {10.0f, 0.1f, 10.0f}, {0.0f, -0.1f, 0.0f}));
  EXPECT_NO_THROW(check_nav_grid(scene));
  scene.objects.push_back(box("plain", {1000.0f, 0.1f, 1000.0f}, {0.0f, -0.1f, 0.0f}));
  scene.objects.back().loc = SourceLoc{"s.json", 9, 5};
  try {
    check_nav_grid(scene);
    FAIL() << "accepted a 1000 m floor";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().str(), "s.json:9:5");
    EXPECT_NE(e.message().find("expected at most 4000000 cells"), std::string::npos) << e.message();
  }
  scene.objects.back().flags = kMovable;  // not part of the navigation mesh
  EXPECT_NO_THROW(check_nav_grid(scene));
}

TEST(NavMesh, RebuildsOnlyWhenStaticGeometryChanges) {
  World w = floor_world();
  const ObjectId crate = w.add(box("crate", {0.5f, 0.5f, 0.5f}, {3.0f, 0.0f, 3.0f}, 0.0f, kMovable));
  NavMesh nav(w);
  EXPECT_EQ(nav.build_count(), 1u);
  EXPECT_FALSE(nav.update(w));
  ASSERT_TRUE(w.set_transform(crate, {-3.0f, 0.0f, 3.0f}, 0.0f, 1));
  EXPECT_FALSE(nav.update(w)) << "a movable object moved";
  EXPECT_EQ(nav.build_count(), 1u);

  const NavPath before = nav.find_path({0, 0, -3}, {0, 0, 3});
  ASSERT_EQ(before.points.size(), 2u);
  const ObjectDesc wall = box("wall", {4.0f, 1.0f, 0.2f}, {0.0f, 0.0f, 0.0f});
  const ObjectId wid = w.add(wall);
  EXPECT_TRUE(nav.update(w));
  EXPECT_EQ(nav.build_count(), 2u);
  const NavPath after = nav.find_path({0, 0, -3}, {0, 0, 3});
  ASSERT_EQ(after.status, PathStatus::Complete);
  EXPECT_GE(clearance(after, footprint(wall)), kRadius);
  EXPECT_GT(after.length, before.length + 0.5f);

  ASSERT_TRUE(w.set_transform(wid, {0.0f, 0.0f, -1.0f}, 0.0f, 2));
  EXPECT_TRUE(nav.update(w)) << "a static object moved";
  ASSERT_TRUE(w.remove(wid));
  EXPECT_TRUE(nav.update(w));
  EXPECT_EQ(nav.find_path({0, 0, -3}, {0, 0, 3}).points.size(), 2u);
  EXPECT_EQ(nav.build_count(), 4u);
}

TEST(NavMesh, Deterministic) {
  const World w = World(default_scene());
  NavMesh a(w), b(w);
  EXPECT_EQ(a.polygon_count(), b.polygon_count());
  const NavPath pa = a.find_path({-1.5f, 0, -2.5f}, {0.0f, 0, 2.6f});
  const NavPath pb = b.find_path({-1.5f, 0, -2.5f}, {0.0f, 0, 2.6f});
  ASSERT_EQ(pa.points.size(), pb.points.size());
  for (std::size_t i = 0; i < pa.points.size(); ++i) EXPECT_EQ(pa.points[i], pb.points[i]);
}

class NavMeshDefaultScene : public ::testing::Test {
 protected:
  NavMeshDefaultScene() : scene_(default_scene()), world_(scene_), nav_(world_, nav_mesh_params(scene_)) {}

  // Every static object's footprint except the floor and the flat rug.
  std::vector<std::pair<std::string, Footprint>> obstacles() const {
    std::vector<std::pair<std::string, Footprint>> out;
    world_.for_each([&](const Object& o) {
      if ((o.desc.flags & kMovable) || o.desc.shape.size.y < 0.2f || o.desc.position.y > 0.5f ||
          o.desc.position.y + o.desc.shape.size.y <= 0.0f)
        return;
      out.emplace_back(o.desc.name, footprint(o.desc));
    });
    return out;
  }

  SceneDesc scene_;
  World world_;
  NavMesh nav_;
};

TEST_F(NavMeshDefaultScene, BuildsWithTheAgentsHeight) {
  EXPECT_FLOAT_EQ(nav_.params().agent_height, 1.80f);  // ben, the taller
  EXPECT_GT(nav_.polygon_count(), 10u);
  // The room is 10 × 8 m; furniture and the radius take some of it.
  EXPECT_GT(nav_.walkable_area(), 40.0f);
  EXPECT_LT(nav_.walkable_area(), 80.0f);
  EXPECT_FALSE(nav_.walkable({0.0f, 0.0f, 1.0f})) << "under the table";
  EXPECT_TRUE(nav_.walkable({2.2f, 0.0f, -1.2f})) << "on the rug";
}

TEST_F(NavMeshDefaultScene, AgentsReachTheDoorAroundTheFurniture) {
  const auto door = world_.find_by_name("door");
  ASSERT_TRUE(door);
  const glm::vec3 doorway = *world_.site(*door, "doorway");
  const auto obstacles = this->obstacles();
  ASSERT_GE(obstacles.size(), 8u);
  for (const AgentDesc& agent : scene_.agents) {
    const NavPath path = nav_.find_path(agent.position, {doorway.x, 0.0f, doorway.z});
    ASSERT_TRUE(path.found()) << agent.name << ": " << path.reason;
    // The doorway is in the wall's thickness, closer to the walls than the
    // radius: the path gets as near as the radius allows.
    EXPECT_LT(path.goal_gap, 0.35f) << agent.name;
    for (const auto& [name, f] : obstacles)
      EXPECT_GE(clearance(path, f), kRadius) << agent.name << " passes " << name;
  }
}

TEST_F(NavMeshDefaultScene, PathAcrossTheTableGoesRoundIt) {
  const auto table = world_.find_by_name("table");
  ASSERT_TRUE(table);
  const Footprint tf = footprint(world_.get(*table)->desc);
  // From in front of the table to behind the chair: the straight line crosses both.
  const glm::vec3 start{0.0f, 0.0f, -0.3f}, goal{0.1f, 0.0f, 2.7f};
  const NavPath path = nav_.find_path(start, goal);
  ASSERT_EQ(path.status, PathStatus::Complete) << path.reason;
  EXPECT_GE(path.points.size(), 3u);
  EXPECT_GT(path.length, glm::distance(start, goal) + 0.5f);
  EXPECT_GE(clearance(path, tf), kRadius);
  for (const auto& [name, f] : obstacles()) EXPECT_GE(clearance(path, f), kRadius) << name;
}

TEST(NavCrowd, RejectsBadArguments) {
  World w = floor_world();
  NavMesh nav(w);
  EXPECT_THROW(NavCrowd(nav, 0), std::invalid_argument);
  NavCrowd crowd(nav, 2);
  CrowdAgentParams bad;
  bad.radius = 0.0f;
  EXPECT_THROW(crowd.add({0, 0, 0}, bad), std::invalid_argument);
  EXPECT_THROW(crowd.position(0), std::out_of_range);
  EXPECT_EQ(crowd.add({20.0f, 0.0f, 20.0f}), -1) << "nowhere walkable near";
  EXPECT_GE(crowd.add({0, 0, 0}), 0);
  EXPECT_GE(crowd.add({1, 0, 0}), 0);
  EXPECT_EQ(crowd.add({2, 0, 0}), -1) << "full";
  EXPECT_EQ(crowd.agent_count(), 2);
}

// Two agents walking straight at each other, ticked at 60 Hz for `seconds`.
struct Swap {
  std::vector<glm::vec3> a, b;
};
Swap swap_places(const NavMesh& nav, float seconds) {
  NavCrowd crowd(nav);
  const int a = crowd.add({-3.0f, 0.0f, 0.0f});
  const int b = crowd.add({3.0f, 0.0f, 0.02f});
  EXPECT_TRUE(crowd.set_goal(a, {3.0f, 0.0f, 0.0f}));
  EXPECT_TRUE(crowd.set_goal(b, {-3.0f, 0.0f, 0.0f}));
  Swap out;
  for (int i = 0; i < static_cast<int>(seconds * 60.0f); ++i) {
    crowd.update(1.0f / 60.0f);
    out.a.push_back(crowd.position(a));
    out.b.push_back(crowd.position(b));
  }
  return out;
}

TEST(NavCrowd, AgentsSwapPlacesWithoutColliding) {
  World w = floor_world();
  NavMesh nav(w);
  const Swap s = swap_places(nav, 12.0f);
  float closest = INFINITY;
  for (std::size_t i = 0; i < s.a.size(); ++i) closest = std::min(closest, glm::distance(s.a[i], s.b[i]));
  EXPECT_GE(closest, 2 * kRadius - 0.05f) << "the two bodies (0.25 m each) barely touch at most";
  // They met almost head on (0.02 m apart sideways): someone stepped aside.
  float aside = 0.0f;
  for (std::size_t i = 0; i < s.a.size(); ++i) aside = std::max({aside, std::abs(s.a[i].z), std::abs(s.b[i].z)});
  EXPECT_GT(aside, kRadius);
  EXPECT_LT(glm::distance(s.a.back(), glm::vec3(3, 0, 0)), 0.3f);
  EXPECT_LT(glm::distance(s.b.back(), glm::vec3(-3, 0, 0)), 0.3f);
  // Nobody walks faster than asked.
  for (std::size_t i = 1; i < s.a.size(); ++i) EXPECT_LE(glm::distance(s.a[i], s.a[i - 1]) * 60.0f, 1.36f);
  // Deterministic.
  const Swap again = swap_places(nav, 12.0f);
  EXPECT_EQ(again.a.back(), s.a.back());
  EXPECT_EQ(again.b.back(), s.b.back());
}

TEST(NavCrowd, SurvivesTheMeshBeingMoved) {
  World w = floor_world();
  auto nav = std::make_unique<NavMesh>(w);
  NavCrowd crowd(*nav);
  const int a = crowd.add({0.0f, 0.0f, -1.0f});
  NavMesh moved = std::move(*nav);
  nav.reset();
  ASSERT_TRUE(crowd.set_goal(a, {0.0f, 0.0f, 1.0f}));
  for (int i = 0; i < 240; ++i) crowd.update(1.0f / 60.0f);
  EXPECT_LT(glm::distance(crowd.position(a), glm::vec3(0, 0, 1)), 0.3f);
}

TEST(NavCrowd, WalksRoundStaticGeometryAndFollowsRebuilds) {
  World w = floor_world();
  NavMesh nav(w);
  NavCrowd crowd(nav);
  const int a = crowd.add({0.0f, 0.0f, -3.0f});
  ASSERT_GE(a, 0);
  ASSERT_TRUE(crowd.set_goal(a, {0.0f, 0.0f, 3.0f}));
  for (int i = 0; i < 30; ++i) crowd.update(1.0f / 60.0f);
  // A wall appears across the way; the mesh rebuilds and the crowd re-plans.
  const ObjectDesc wall = box("wall", {4.0f, 1.0f, 0.2f}, {0.0f, 0.0f, 0.0f});
  w.add(wall);
  ASSERT_TRUE(nav.update(w));
  float clear = INFINITY;
  for (int i = 0; i < 60 * 15; ++i) {
    crowd.update(1.0f / 60.0f);
    const glm::vec3 p = crowd.position(a);
    clear = std::min(clear, segment_footprint(p, p, footprint(wall)));
  }
  EXPECT_GE(clear, kRadius - 0.01f);
  EXPECT_LT(glm::distance(crowd.position(a), glm::vec3(0, 0, 3)), 0.3f);
  ASSERT_TRUE(crowd.goal(a));
  crowd.stop(a);
  EXPECT_FALSE(crowd.goal(a));
  crowd.remove(a);
  EXPECT_EQ(crowd.agent_count(), 0);
  EXPECT_THROW(crowd.velocity(a), std::out_of_range);
}

}  // namespace
}  // namespace vh::world
