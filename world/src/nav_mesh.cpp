#include "vh/world/nav_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vector_relational.hpp>

#include <DetourCommon.h>
#include <DetourCrowd.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshBuilder.h>
#include <DetourNavMeshQuery.h>
#include <Recast.h>

#include "mesh.h"

#include "vh/base/angles.h"

namespace vh::world {
namespace {

// Polygons a path may cross, straight-path corners, and the search's node pool:
// ample for a furnished room or a floor of rooms (a 10 m room is ~150 polys).
constexpr int kMaxPathPolys = 1024;
constexpr int kMaxStraight = 256;
constexpr int kMaxNodes = 4096;
// Contours may deviate this far from the eroded boundary, in voxels; the erosion
// adds as many voxels again so paths keep the full agent radius.
constexpr float kContourError = 1.0f;
// Islands smaller than this (voxels²) are dropped, regions smaller than the
// merge size joined to a neighbour (Recast's usual 8² and 20²).
constexpr int kMinRegionArea = 8 * 8;
constexpr int kMergeRegionArea = 20 * 20;
constexpr unsigned short kWalkFlag = 1;

template <class T, void (*Free)(T*)>
struct RcDeleter {
  void operator()(T* p) const { Free(p); }
};
template <class T, void (*Free)(T*)>
using RcPtr = std::unique_ptr<T, RcDeleter<T, Free>>;

struct NavMeshFree {
  void operator()(dtNavMesh* p) const { dtFreeNavMesh(p); }
};
struct NavQueryFree {
  void operator()(dtNavMeshQuery* p) const { dtFreeNavMeshQuery(p); }
};
struct CrowdFree {
  void operator()(dtCrowd* p) const { dtFreeCrowd(p); }
};

// Crowd agents may be this wide at most (m); CrowdAgentParams checks it.
// Detour sizes its neighbour grid from it (cells of 3 radii), so it is kept
// near real body radii: a larger one makes every neighbour query in a dense
// crowd scan more agents.
constexpr float kMaxCrowdRadius = 1.0f;
// nav_mesh_params: a scene's walkable area is voxelised at most this many
// cells across, with cells at most kMaxAutoCell (m) wide.
constexpr float kMaxCellsAcross = 1000.0f;
constexpr float kMaxAutoCell = 0.15f;
// Largest navigation grid a scene may need, cells: Recast holds about 27 bytes
// per cell while building (a 1000 m box took 2.4 GB for 89 million cells), so
// this keeps a build near 110 MB; 2000 x 2000 cells of 15 cm is 300 m square.
constexpr int kMaxNavCells = 4'000'000;
// How far from the walkable area a new crowd agent may stand, m.
constexpr float kCrowdPlacement = 2.0f;

// One static object as it took part in the build, to detect changes.
struct StaticKey {
  std::uint32_t index, generation;
  int kind;
  float sx, sy, sz;
  std::string mesh;
  float px, py, pz, yaw;
  bool operator==(const StaticKey&) const = default;
};

bool is_static(const Object& o) { return (o.desc.flags & kMovable) == 0 && o.held_by < 0; }

std::vector<StaticKey> static_keys(const World& world) {
  std::vector<StaticKey> keys;
  world.for_each([&](const Object& o) {
    if (!is_static(o)) return;
    const ObjectDesc& d = o.desc;
    keys.push_back({o.id.index, o.id.generation, static_cast<int>(d.shape.kind), d.shape.size.x,
                    d.shape.size.y, d.shape.size.z, d.shape.mesh, d.position.x, d.position.y,
                    d.position.z, d.yaw});
  });
  return keys;
}

void check_params(const NavMeshParams& p) {
  const auto in = [](float v, float lo, float hi) { return v >= lo && v <= hi; };
  if (!(p.agent_radius > 0.0f && p.agent_radius <= 2.0f) || !in(p.agent_height, 0.5f, 3.0f) ||
      !in(p.max_climb, 0.0f, 1.0f) || !(p.max_slope > 0.0f && p.max_slope <= 1.5f) ||
      !in(p.cell_size, 0.01f, 0.5f) || !in(p.cell_height, 0.005f, 0.2f))
    throw std::invalid_argument("NavMesh: parameter out of range (see NavMeshParams)");
}

float horizontal(const glm::vec3& a, const glm::vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }

// Static triangles in world space, as Recast takes them: x, y, z per vertex.
struct StaticGeometry {
  std::vector<float> verts;
  std::vector<int> tris;

  void bounds(float bmin[3], float bmax[3]) const {
    bmin[0] = bmin[1] = bmin[2] = std::numeric_limits<float>::max();
    bmax[0] = bmax[1] = bmax[2] = std::numeric_limits<float>::lowest();
    for (std::size_t i = 0; i < verts.size(); i += 3)
      for (std::size_t k = 0; k < 3; ++k) {
        bmin[k] = std::min(bmin[k], verts[i + k]);
        bmax[k] = std::max(bmax[k], verts[i + k]);
      }
  }
};

void add_static(const ObjectDesc& d, StaticGeometry& g) {
  const TriangleMesh m = tessellate(d.shape);
  const float c = std::cos(d.yaw), s = std::sin(d.yaw);
  const int base = static_cast<int>(g.verts.size() / 3);
  for (const glm::vec3& v : m.vertices) {
    g.verts.push_back(d.position.x + c * v.x + s * v.z);
    g.verts.push_back(d.position.y + v.y);
    g.verts.push_back(d.position.z - s * v.x + c * v.z);
  }
  for (std::uint32_t i : m.indices) g.tris.push_back(base + static_cast<int>(i));
}

std::string metres(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g m", static_cast<double>(v));
  return buf;
}

}  // namespace

NavMeshParams nav_mesh_params(const SceneDesc& scene) {
  NavMeshParams p;
  // Cells small enough for a room's gaps, but at most kMaxCellsAcross across
  // the static geometry's extent, so a large floor builds in seconds.
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (const ObjectDesc& o : scene.objects) {
    if (o.flags & kMovable) continue;
    const float r = 0.5f * std::hypot(o.shape.size.x, o.shape.size.z);
    lo = glm::min(lo, glm::vec2(o.position.x - r, o.position.z - r));
    hi = glm::max(hi, glm::vec2(o.position.x + r, o.position.z + r));
  }
  if (lo.x <= hi.x) {
    const float extent = std::max(hi.x - lo.x, hi.y - lo.y);
    p.cell_size = std::clamp(extent / kMaxCellsAcross, p.cell_size, kMaxAutoCell);
  }
  if (!scene.agents.empty()) {
    p.agent_height = 0.0f;
    for (const AgentDesc& a : scene.agents) p.agent_height = std::max(p.agent_height, a.height);
    p.agent_height = std::clamp(p.agent_height, 0.5f, 3.0f);
  }
  return p;
}

void check_nav_grid(const SceneDesc& scene) {
  StaticGeometry g;
  const ObjectDesc* first = nullptr;
  const ObjectDesc* widest = nullptr;
  for (const ObjectDesc& o : scene.objects) {
    if (o.flags & kMovable) continue;
    add_static(o, g);
    if (!first) first = &o;
    if (!widest || o.shape.size.x * o.shape.size.z > widest->shape.size.x * widest->shape.size.z) widest = &o;
  }
  if (g.tris.empty()) return;
  float bmin[3], bmax[3];
  g.bounds(bmin, bmax);
  const float cell = nav_mesh_params(scene).cell_size;
  int width = 0, height = 0;
  rcCalcGridSize(bmin, bmax, cell, &width, &height);
  if (width < 1 || height < 1)
    throw InputError(first->loc, "the static objects span " + metres(bmax[0] - bmin[0]) + " by " +
                                     metres(bmax[2] - bmin[2]) + " across the floor (x by z); expected at least " +
                                     metres(0.5f * cell) + " each way (half a navigation cell of " + metres(cell) +
                                     ") for the navigation mesh, or no static object");
  if (static_cast<double>(width) * height > kMaxNavCells)
    throw InputError(widest->loc, "the static objects span " + metres(bmax[0] - bmin[0]) + " by " +
                                      metres(bmax[2] - bmin[2]) + " across the floor (x by z), a navigation grid of " +
                                      std::to_string(width) + " x " + std::to_string(height) + " cells of " +
                                      metres(cell) + "; expected at most " + std::to_string(kMaxNavCells) +
                                      " cells (about 300 m by 300 m)");
}

const char* to_string(PathStatus s) {
  switch (s) {
    case PathStatus::Complete: return "complete";
    case PathStatus::Partial: return "partial";
    case PathStatus::None: return "none";
  }
  return "";
}

struct NavMesh::Impl {
  NavMeshParams params;
  std::vector<StaticKey> keys;
  std::uint64_t builds = 0;
  std::unique_ptr<dtNavMesh, NavMeshFree> mesh;
  std::unique_ptr<dtNavMeshQuery, NavQueryFree> query;
  dtQueryFilter filter;
  std::size_t polys = 0;
  float area = 0.0f;

  void build(const World& world);
  // Nearest polygon to p within max_distance horizontally (and kSnapHeight
  // vertically); 0 when there is none.
  dtPolyRef nearest(const glm::vec3& p, float max_distance, glm::vec3& out) const;
};

void NavMesh::Impl::build(const World& world) {
  ++builds;
  mesh.reset();
  query.reset();
  polys = 0;
  area = 0.0f;
  keys = static_keys(world);

  // The static triangles in world space, in slot order (deterministic).
  StaticGeometry g;
  world.for_each([&](const Object& o) {
    if (is_static(o)) add_static(o.desc, g);
  });
  std::vector<float>& verts = g.verts;
  std::vector<int>& tris = g.tris;
  const int nv = static_cast<int>(verts.size() / 3);
  const int nt = static_cast<int>(tris.size() / 3);
  if (nt == 0) return;  // nothing to stand on: every query finds no path
  float bmin[3], bmax[3];
  g.bounds(bmin, bmax);
  // Headroom above the highest surface, so its top is a span with clearance.
  bmax[1] += params.agent_height;

  const NavMeshParams& p = params;
  rcConfig cfg{};
  cfg.cs = p.cell_size;
  cfg.ch = p.cell_height;
  cfg.walkableSlopeAngle = p.max_slope * 180.0f / kPi;
  cfg.walkableHeight = static_cast<int>(std::ceil(p.agent_height / p.cell_height));
  cfg.walkableClimb = static_cast<int>(std::floor(p.max_climb / p.cell_height));
  cfg.walkableRadius = static_cast<int>(std::ceil(p.agent_radius / p.cell_size)) +
                       static_cast<int>(std::ceil(kContourError));
  cfg.maxEdgeLen = static_cast<int>(12.0f / p.cell_size);
  cfg.maxSimplificationError = kContourError;
  cfg.minRegionArea = kMinRegionArea;
  cfg.mergeRegionArea = kMergeRegionArea;
  cfg.maxVertsPerPoly = DT_VERTS_PER_POLYGON;
  cfg.detailSampleDist = 6.0f * p.cell_size;
  cfg.detailSampleMaxError = p.cell_height;
  rcVcopy(cfg.bmin, bmin);
  rcVcopy(cfg.bmax, bmax);
  rcCalcGridSize(cfg.bmin, cfg.bmax, cfg.cs, &cfg.width, &cfg.height);
  // Static geometry under half a cell across rounds to a grid 0 cells wide,
  // which Recast does not check (it crashed): nothing there to stand on.
  // check_nav_grid refuses such a scene at load; this is reached when a world
  // event removes the rest of the static geometry.
  if (cfg.width < 1 || cfg.height < 1) return;

  rcContext ctx(false);
  const auto fail = [](const char* step) {
    throw std::runtime_error(std::string("NavMesh: Recast failed to ") + step);
  };

  RcPtr<rcHeightfield, rcFreeHeightField> solid(rcAllocHeightfield());
  if (!solid || !rcCreateHeightfield(&ctx, *solid, cfg.width, cfg.height, cfg.bmin, cfg.bmax, cfg.cs,
                                     cfg.ch))
    fail("create the heightfield");
  std::vector<unsigned char> areas(static_cast<std::size_t>(nt), 0);
  rcMarkWalkableTriangles(&ctx, cfg.walkableSlopeAngle, verts.data(), nv, tris.data(), nt, areas.data());
  if (!rcRasterizeTriangles(&ctx, verts.data(), nv, tris.data(), areas.data(), nt, *solid,
                            cfg.walkableClimb))
    fail("rasterize the triangles");
  rcFilterLowHangingWalkableObstacles(&ctx, cfg.walkableClimb, *solid);
  rcFilterLedgeSpans(&ctx, cfg.walkableHeight, cfg.walkableClimb, *solid);
  rcFilterWalkableLowHeightSpans(&ctx, cfg.walkableHeight, *solid);

  RcPtr<rcCompactHeightfield, rcFreeCompactHeightfield> chf(rcAllocCompactHeightfield());
  if (!chf || !rcBuildCompactHeightfield(&ctx, cfg.walkableHeight, cfg.walkableClimb, *solid, *chf))
    fail("build the compact heightfield");
  solid.reset();
  if (!rcErodeWalkableArea(&ctx, cfg.walkableRadius, *chf)) fail("erode the walkable area");
  if (!rcBuildDistanceField(&ctx, *chf)) fail("build the distance field");
  if (!rcBuildRegions(&ctx, *chf, 0, cfg.minRegionArea, cfg.mergeRegionArea)) fail("build regions");

  RcPtr<rcContourSet, rcFreeContourSet> cset(rcAllocContourSet());
  if (!cset || !rcBuildContours(&ctx, *chf, cfg.maxSimplificationError, cfg.maxEdgeLen, *cset))
    fail("build contours");
  RcPtr<rcPolyMesh, rcFreePolyMesh> pmesh(rcAllocPolyMesh());
  if (!pmesh || !rcBuildPolyMesh(&ctx, *cset, cfg.maxVertsPerPoly, *pmesh)) fail("build the polygon mesh");
  RcPtr<rcPolyMeshDetail, rcFreePolyMeshDetail> dmesh(rcAllocPolyMeshDetail());
  if (!dmesh ||
      !rcBuildPolyMeshDetail(&ctx, *pmesh, *chf, cfg.detailSampleDist, cfg.detailSampleMaxError, *dmesh))
    fail("build the detail mesh");
  if (pmesh->npolys == 0) return;  // nowhere wide enough to stand

  std::vector<unsigned short> flags(static_cast<std::size_t>(pmesh->npolys), 0);
  for (int i = 0; i < pmesh->npolys; ++i)
    if (pmesh->areas[i] == RC_WALKABLE_AREA) flags[static_cast<std::size_t>(i)] = kWalkFlag;

  dtNavMeshCreateParams dp{};
  dp.verts = pmesh->verts;
  dp.vertCount = pmesh->nverts;
  dp.polys = pmesh->polys;
  dp.polyAreas = pmesh->areas;
  dp.polyFlags = flags.data();
  dp.polyCount = pmesh->npolys;
  dp.nvp = pmesh->nvp;
  dp.detailMeshes = dmesh->meshes;
  dp.detailVerts = dmesh->verts;
  dp.detailVertsCount = dmesh->nverts;
  dp.detailTris = dmesh->tris;
  dp.detailTriCount = dmesh->ntris;
  dp.walkableHeight = p.agent_height;
  dp.walkableRadius = p.agent_radius;
  dp.walkableClimb = p.max_climb;
  rcVcopy(dp.bmin, pmesh->bmin);
  rcVcopy(dp.bmax, pmesh->bmax);
  dp.cs = cfg.cs;
  dp.ch = cfg.ch;
  dp.buildBvTree = true;

  unsigned char* data = nullptr;
  int size = 0;
  if (!dtCreateNavMeshData(&dp, &data, &size)) throw std::runtime_error("NavMesh: Detour rejected the mesh data");
  std::unique_ptr<dtNavMesh, NavMeshFree> nav(dtAllocNavMesh());
  if (!nav) {
    dtFree(data);
    throw std::runtime_error("NavMesh: out of memory");
  }
  if (dtStatusFailed(nav->init(data, size, DT_TILE_FREE_DATA))) {
    dtFree(data);
    throw std::runtime_error("NavMesh: Detour could not initialise the mesh");
  }
  std::unique_ptr<dtNavMeshQuery, NavQueryFree> q(dtAllocNavMeshQuery());
  if (!q || dtStatusFailed(q->init(nav.get(), kMaxNodes)))
    throw std::runtime_error("NavMesh: Detour could not initialise the query");

  for (int i = 0; i < pmesh->npolys; ++i) {
    const unsigned short* poly = &pmesh->polys[static_cast<std::size_t>(i) * 2 * pmesh->nvp];
    int n = 0;
    while (n < pmesh->nvp && poly[n] != RC_MESH_NULL_IDX) ++n;
    double twice = 0.0;
    for (int k = 0; k < n; ++k) {
      const unsigned short* a = &pmesh->verts[3 * poly[k]];
      const unsigned short* b = &pmesh->verts[3 * poly[(k + 1) % n]];
      twice += static_cast<double>(a[0]) * b[2] - static_cast<double>(b[0]) * a[2];
    }
    area += static_cast<float>(std::abs(twice) * 0.5 * cfg.cs * cfg.cs);
  }
  polys = static_cast<std::size_t>(pmesh->npolys);
  mesh = std::move(nav);
  query = std::move(q);
}

dtPolyRef NavMesh::Impl::nearest(const glm::vec3& p, float max_distance, glm::vec3& out) const {
  if (!query) return 0;
  // Grow the search square until it finds a polygon; the nearest one may lie
  // outside the square's inscribed circle, so search once more out to the
  // distance found.
  float extent = std::min(0.5f, max_distance);
  for (;;) {
    const float half[3] = {extent, kSnapHeight, extent};
    dtPolyRef ref = 0;
    float pt[3];
    query->findNearestPoly(&p.x, half, &filter, &ref, pt);
    if (ref) {
      const float d = horizontal(p, glm::vec3(pt[0], pt[1], pt[2]));
      if (d > extent && d <= max_distance) {
        const float wide[3] = {d + 1e-3f, kSnapHeight, d + 1e-3f};
        dtPolyRef r2 = 0;
        float pt2[3];
        query->findNearestPoly(&p.x, wide, &filter, &r2, pt2);
        if (r2) {
          ref = r2;
          std::copy(pt2, pt2 + 3, pt);
        }
      }
      if (horizontal(p, glm::vec3(pt[0], pt[1], pt[2])) > max_distance) return 0;
      out = glm::vec3(pt[0], pt[1], pt[2]);
      return ref;
    }
    if (extent >= max_distance) return 0;
    extent = std::min(extent * 4.0f, max_distance);
  }
}

NavMesh::NavMesh(const World& world, NavMeshParams params) : impl_(std::make_unique<Impl>()) {
  check_params(params);
  impl_->params = params;
  impl_->filter.setIncludeFlags(kWalkFlag);
  impl_->filter.setExcludeFlags(0);
  impl_->build(world);
}

NavMesh::~NavMesh() = default;
NavMesh::NavMesh(NavMesh&&) noexcept = default;
NavMesh& NavMesh::operator=(NavMesh&&) noexcept = default;

bool NavMesh::update(const World& world) {
  if (static_keys(world) == impl_->keys) return false;
  impl_->build(world);
  return true;
}

std::uint64_t NavMesh::build_count() const { return impl_->builds; }
std::size_t NavMesh::polygon_count() const { return impl_->polys; }
float NavMesh::walkable_area() const { return impl_->area; }
const NavMeshParams& NavMesh::params() const { return impl_->params; }

std::optional<glm::vec3> NavMesh::nearest_point(const glm::vec3& p, float max_distance) const {
  glm::vec3 out;
  if (!(max_distance >= 0.0f) || !impl_->nearest(p, max_distance, out)) return std::nullopt;
  return out;
}

bool NavMesh::walkable(const glm::vec3& p) const { return nearest_point(p, kGoalTolerance).has_value(); }

NavPath NavMesh::find_path(const glm::vec3& start, const glm::vec3& goal) const {
  NavPath path;
  const Impl& m = *impl_;
  // Anything inside the mesh's bounds is within this distance of it.
  constexpr float kAnywhere = 1e4f;
  glm::vec3 from, to;
  const dtPolyRef start_ref = m.nearest(start, kAnywhere, from);
  if (!start_ref) {
    path.reason = "there is nowhere to walk here";
    return path;
  }
  const dtPolyRef goal_ref = m.nearest(goal, kAnywhere, to);
  if (!goal_ref) {
    path.reason = "the way is blocked";
    return path;
  }
  std::vector<dtPolyRef> corridor(kMaxPathPolys);
  int count = 0;
  const dtStatus st =
      m.query->findPath(start_ref, goal_ref, &from.x, &to.x, &m.filter, corridor.data(), &count, kMaxPathPolys);
  if (dtStatusFailed(st) || count == 0 || corridor[static_cast<std::size_t>(count - 1)] != goal_ref) {
    path.reason = "the way is blocked";
    return path;
  }
  std::vector<float> corners(3 * kMaxStraight);
  int ncorners = 0;
  if (dtStatusFailed(m.query->findStraightPath(&from.x, &to.x, corridor.data(), count, corners.data(), nullptr,
                                               nullptr, &ncorners, kMaxStraight)) ||
      ncorners == 0) {
    path.reason = "the way is blocked";
    return path;
  }
  for (int i = 0; i < ncorners; ++i) {
    const glm::vec3 c(corners[static_cast<std::size_t>(3 * i)], corners[static_cast<std::size_t>(3 * i + 1)],
                      corners[static_cast<std::size_t>(3 * i + 2)]);
    if (!path.points.empty() && glm::all(glm::lessThan(glm::abs(c - path.points.back()), glm::vec3(1e-4f))))
      continue;
    if (!path.points.empty()) path.length += std::hypot(horizontal(c, path.points.back()), c.y - path.points.back().y);
    path.points.push_back(c);
  }
  path.end = path.points.back();
  path.goal_gap = horizontal(goal, path.end);
  if (path.goal_gap <= kGoalTolerance) {
    path.status = PathStatus::Complete;
  } else {
    path.status = PathStatus::Partial;
    char buf[64];
    std::snprintf(buf, sizeof buf, "I can only get within %.2f m of it", static_cast<double>(path.goal_gap));
    path.reason = buf;
  }
  return path;
}

struct NavCrowd::Impl {
  struct Member {
    bool live = false;
    CrowdAgentParams params;
    int index = -1;  // in the dtCrowd, -1 while there is no mesh to walk on
    glm::vec3 position{0.0f};
    glm::vec3 velocity{0.0f};
    std::optional<glm::vec3> goal;
  };

  const NavMesh::Impl* mesh = nullptr;  // stable when the NavMesh object is moved
  int max_agents = 0;
  std::uint64_t built_at = 0;
  std::unique_ptr<dtCrowd, CrowdFree> crowd;
  std::vector<Member> members;

  Member& member(int id) {
    if (id < 0 || id >= static_cast<int>(members.size()) || !members[static_cast<std::size_t>(id)].live)
      throw std::out_of_range("NavCrowd: unknown agent " + std::to_string(id));
    return members[static_cast<std::size_t>(id)];
  }

  // (Re)creates the Detour crowd on the mesh as it is now and puts every
  // live member back, heading for its goal again.
  void init() {
    crowd.reset();
    built_at = mesh->builds;
    dtNavMesh* nav = mesh->mesh.get();
    if (nav) {
      crowd.reset(dtAllocCrowd());
      if (!crowd || !crowd->init(max_agents, kMaxCrowdRadius, nav))
        throw std::runtime_error("NavCrowd: Detour could not initialise the crowd");
    }
    for (Member& m : members) {
      if (!m.live) continue;
      m.index = place(m);
      if (m.goal && !head_for(m, *m.goal)) m.goal.reset();
    }
  }

  int place(Member& m) {
    if (!crowd) return -1;
    glm::vec3 at;
    if (!mesh->nearest(m.position, kCrowdPlacement, at)) return -1;
    m.position = at;
    dtCrowdAgentParams ap{};
    ap.radius = m.params.radius;
    ap.height = m.params.height;
    ap.maxAcceleration = m.params.max_acceleration;
    ap.maxSpeed = m.params.max_speed;
    // Neighbours within 12 radii are steered round; corridors are
    // straightened over 30 radii (Detour's sample values).
    ap.collisionQueryRange = 12.0f * m.params.radius;
    ap.pathOptimizationRange = 30.0f * m.params.radius;
    // No separation force: it pushes apart everyone within the query range
    // (3 m), which turns a walker away from a person it would pass at arm's
    // length; the velocity-obstacle avoidance alone steers round people.
    ap.separationWeight = 0.0f;
    ap.updateFlags = m.params.obstacle ? 0
                                       : DT_CROWD_ANTICIPATE_TURNS | DT_CROWD_OBSTACLE_AVOIDANCE |
                                             DT_CROWD_OPTIMIZE_VIS | DT_CROWD_OPTIMIZE_TOPO;
    ap.obstacleAvoidanceType = 0;
    ap.queryFilterType = 0;
    return crowd->addAgent(&m.position.x, &ap);
  }

  // Moves the Detour agent to the walkable point nearest to p, at rest.
  bool pin(Member& m, const glm::vec3& p) {
    if (!crowd || m.index < 0) return false;
    glm::vec3 at;
    const dtPolyRef ref = mesh->nearest(p, kCrowdPlacement, at);
    if (!ref) return false;
    dtCrowdAgent* a = crowd->getEditableAgent(m.index);
    a->corridor.reset(ref, &at.x);
    a->boundary.reset();
    a->partial = false;
    a->topologyOptTime = 0.0f;
    a->targetReplanTime = 0.0f;
    a->nneis = 0;
    dtVset(a->dvel, 0.0f, 0.0f, 0.0f);
    dtVset(a->nvel, 0.0f, 0.0f, 0.0f);
    dtVset(a->vel, 0.0f, 0.0f, 0.0f);
    dtVset(a->disp, 0.0f, 0.0f, 0.0f);
    dtVcopy(a->npos, &at.x);
    a->desiredSpeed = 0.0f;
    a->state = DT_CROWDAGENT_STATE_WALKING;
    const float rest[3] = {0.0f, 0.0f, 0.0f};
    crowd->requestMoveVelocity(m.index, rest);
    m.position = at;
    m.velocity = glm::vec3(0.0f);
    m.goal.reset();
    return true;
  }

  bool head_for(Member& m, const glm::vec3& goal) {
    if (!crowd || m.index < 0) return false;
    glm::vec3 at;
    constexpr float kAnywhere = 1e4f;
    const dtPolyRef ref = mesh->nearest(goal, kAnywhere, at);
    if (!ref || !crowd->requestMoveTarget(m.index, ref, &at.x)) return false;
    m.goal = at;
    return true;
  }
};

NavCrowd::NavCrowd(const NavMesh& mesh, int max_agents) : impl_(std::make_unique<Impl>()) {
  if (max_agents < 1 || max_agents > kMaxAgents)
    throw std::invalid_argument("NavCrowd: max_agents must be in [1, " + std::to_string(kMaxAgents) + "]");
  impl_->mesh = mesh.impl_.get();
  impl_->max_agents = max_agents;
  impl_->init();
}

NavCrowd::~NavCrowd() = default;
NavCrowd::NavCrowd(NavCrowd&&) noexcept = default;
NavCrowd& NavCrowd::operator=(NavCrowd&&) noexcept = default;

int NavCrowd::add(const glm::vec3& position, const CrowdAgentParams& params) {
  if (!(params.radius > 0.0f && params.radius <= kMaxCrowdRadius) || !(params.height > 0.0f) ||
      !(params.max_speed > 0.0f) || !(params.max_acceleration > 0.0f))
    throw std::invalid_argument("NavCrowd: agent parameter out of range (see CrowdAgentParams)");
  Impl::Member m;
  m.live = true;
  m.params = params;
  m.position = position;
  m.index = impl_->place(m);
  if (m.index < 0) return -1;
  impl_->members.push_back(m);
  return static_cast<int>(impl_->members.size()) - 1;
}

void NavCrowd::remove(int agent) {
  Impl::Member& m = impl_->member(agent);
  if (impl_->crowd && m.index >= 0) impl_->crowd->removeAgent(m.index);
  m = Impl::Member{};
}

bool NavCrowd::set_goal(int agent, const glm::vec3& goal) { return impl_->head_for(impl_->member(agent), goal); }

void NavCrowd::request_velocity(int agent, const glm::vec3& velocity) {
  Impl::Member& m = impl_->member(agent);
  m.goal.reset();
  if (!impl_->crowd || m.index < 0) return;
  const float v[3] = {velocity.x, 0.0f, velocity.z};
  impl_->crowd->requestMoveVelocity(m.index, v);
}

void NavCrowd::set_max_speed(int agent, float speed) {
  Impl::Member& m = impl_->member(agent);
  if (!(speed > 0.0f)) throw std::invalid_argument("NavCrowd: max speed must be > 0");
  if (m.params.max_speed == speed) return;
  m.params.max_speed = speed;
  if (!impl_->crowd || m.index < 0) return;
  dtCrowdAgentParams p = impl_->crowd->getAgent(m.index)->params;
  p.maxSpeed = speed;
  impl_->crowd->updateAgentParameters(m.index, &p);
}

bool NavCrowd::place(int agent, const glm::vec3& position) { return impl_->pin(impl_->member(agent), position); }

bool NavCrowd::place(int agent, const glm::vec3& position, const glm::vec3& velocity) {
  Impl::Member& m = impl_->member(agent);
  if (!impl_->pin(m, position)) return false;
  // What the others' avoidance reads of a neighbour: its velocity and the
  // velocity it wants; requesting it keeps the two the same after steering.
  const glm::vec3 v{velocity.x, 0.0f, velocity.z};
  dtCrowdAgent* a = impl_->crowd->getEditableAgent(m.index);
  dtVcopy(a->vel, &v.x);
  dtVcopy(a->dvel, &v.x);
  dtVcopy(a->nvel, &v.x);
  impl_->crowd->requestMoveVelocity(m.index, &v.x);
  m.velocity = v;
  return true;
}

void NavCrowd::reserve(int max_agents) {
  if (max_agents < 1 || max_agents > kMaxAgents)
    throw std::invalid_argument("NavCrowd: max_agents must be in [1, " + std::to_string(kMaxAgents) + "]");
  if (max_agents <= impl_->max_agents) return;
  impl_->max_agents = max_agents;
  impl_->init();
}

int NavCrowd::capacity() const { return impl_->max_agents; }

void NavCrowd::stop(int agent) {
  Impl::Member& m = impl_->member(agent);
  if (impl_->crowd && m.index >= 0) impl_->crowd->resetMoveTarget(m.index);
  m.goal.reset();
}

void NavCrowd::update(float dt) {
  if (impl_->mesh->builds != impl_->built_at) impl_->init();
  if (!impl_->crowd) return;
  impl_->crowd->update(dt, nullptr);
  for (Impl::Member& m : impl_->members) {
    if (!m.live || m.index < 0) continue;
    const dtCrowdAgent* a = impl_->crowd->getAgent(m.index);
    m.position = glm::vec3(a->npos[0], a->npos[1], a->npos[2]);
    m.velocity = glm::vec3(a->vel[0], a->vel[1], a->vel[2]);
  }
}

glm::vec3 NavCrowd::position(int agent) const { return impl_->member(agent).position; }
float NavCrowd::clearance(int agent, const glm::vec3& p) const {
  const Impl::Member& m = impl_->member(agent);
  float room = std::numeric_limits<float>::infinity();
  if (!impl_->crowd || m.index < 0) return room;
  const dtCrowdAgent* a = impl_->crowd->getAgent(m.index);
  for (int i = 0; i < a->nneis; ++i) {
    const dtCrowdAgent* n = impl_->crowd->getAgent(a->neis[i].idx);
    room = std::min(room, std::hypot(n->npos[0] - p.x, n->npos[2] - p.z) - n->params.radius - m.params.radius);
  }
  return room;
}

glm::vec3 NavCrowd::velocity(int agent) const { return impl_->member(agent).velocity; }
std::optional<glm::vec3> NavCrowd::goal(int agent) const { return impl_->member(agent).goal; }

int NavCrowd::agent_count() const {
  int n = 0;
  for (const Impl::Member& m : impl_->members) n += m.live ? 1 : 0;
  return n;
}

}  // namespace vh::world
