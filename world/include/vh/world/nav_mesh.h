#pragma once
// The navigation mesh: where an agent can walk, built with Recast from the
// world's static geometry, and path queries on it with Detour. Recast and
// Detour types stay inside the implementation.
//
// What counts as static geometry: every object that is not movable (kMovable,
// which every graspable object also has) and not held. The floor and any
// other upward surface within max_climb of the floor become walkable; the
// walkable area is shrunk by the agent's radius, so a path's points and
// segments keep at least agent_radius (horizontally) from every static
// object's footprint. Movable objects (a ball on the floor) and agents' bodies
// are not obstacles here: they move.
//
// Points given to and returned by the queries are floor points: y is the
// height of the surface the agent stands on (0 for the default floor). A query
// point is matched to walkable surfaces within kSnapHeight metres above or
// below it, so the tops of tables and shelves (walkable to Recast, but out of
// reach) are never chosen.
//
// Same world and parameters ⇒ the same mesh and the same paths. NavCrowd
// (below) steers several agents on one mesh round each other.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace vh::world {

struct NavMeshParams {
  float agent_radius = 0.25f;  // m, (0, 2]: clearance kept from static geometry
  float agent_height = 1.8f;   // m, [0.5, 3]: headroom a walkable spot needs
  float max_climb = 0.2f;      // m, [0, 1]: highest step walked up or down
  float max_slope = 0.7854f;   // radians, (0, 1.5]: steepest walkable incline (45°)
  float cell_size = 0.05f;     // m, [0.01, 0.5]: voxel size across the floor
  float cell_height = 0.02f;   // m, [0.005, 0.2]: voxel size in height
};

// Parameters for the agents of a scene: the default radius and the tallest
// agent's height (1.8 m when there are none); cells of 5 cm, coarser for a
// scene over 50 m across (at most 1000 cells across, up to 15 cm).
NavMeshParams nav_mesh_params(const SceneDesc& scene);

// Throws InputError, at a static object's entry, when the scene's static
// geometry cannot make a navigation mesh: under half a cell across in x or z
// (Recast would get a grid 0 cells wide), or needing more than 4 000 000 cells
// (about 300 m by 300 m; memory grows with the cells). parse_scene calls it.
void check_nav_grid(const SceneDesc& scene);

enum class PathStatus : std::uint8_t {
  Complete,  // the path ends on the goal
  Partial,   // the goal is off the walkable area (inside or against an obstacle):
             // the path ends on the nearest walkable point to it
  None,      // no walkable path: the start or goal region is sealed off
};
const char* to_string(PathStatus s);  // "complete", "partial", "none"

struct NavPath {
  PathStatus status = PathStatus::None;
  // Floor points from the (snapped) start to the end, corners of the shortest
  // path in between; empty when status is None.
  std::vector<glm::vec3> points;
  glm::vec3 end{0.0f};     // where the path ends (the goal for Complete)
  float length = 0.0f;     // m, along points
  float goal_gap = 0.0f;   // m, horizontal distance from the asked goal to end
  // Empty for Complete; otherwise a sentence for the user, e.g. "the way is
  // blocked" or "I can only get within 0.62 m of it".
  std::string reason;
  bool found() const { return status != PathStatus::None; }
};

class NavMesh {
 public:
  // Points are matched to walkable surfaces within this height (m) of them.
  static constexpr float kSnapHeight = 0.5f;
  // A goal whose nearest walkable point is within this horizontal distance (m)
  // counts as reached (status Complete).
  static constexpr float kGoalTolerance = 0.05f;

  // Builds from the world's static objects. Throws std::invalid_argument for
  // parameters out of range (a programmer error), InputError if an OBJ mesh
  // cannot be read, std::runtime_error if Recast or Detour fail.
  explicit NavMesh(const World& world, NavMeshParams params = {});
  ~NavMesh();
  NavMesh(NavMesh&&) noexcept;
  NavMesh& operator=(NavMesh&&) noexcept;
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;

  // Rebuilds when the static geometry differs from the last build (an object
  // added, removed, moved, reshaped, or turned movable or static). Returns
  // true when it rebuilt. Moving a movable object never rebuilds.
  bool update(const World& world);
  // How many times the mesh was built, counting the constructor.
  std::uint64_t build_count() const;

  // The shortest walkable path from start to goal (floor points). See
  // PathStatus; a start off the walkable area is first moved to its nearest
  // walkable point (an agent pressed against a wall still finds its way).
  NavPath find_path(const glm::vec3& start, const glm::vec3& goal) const;

  // The nearest walkable point within max_distance metres horizontally.
  std::optional<glm::vec3> nearest_point(const glm::vec3& p, float max_distance) const;
  // True when p is on the walkable area (within kGoalTolerance of it).
  bool walkable(const glm::vec3& p) const;

  std::size_t polygon_count() const;
  // Total walkable area, m² (of the surfaces at any height).
  float walkable_area() const;
  const NavMeshParams& params() const;

 private:
  friend class NavCrowd;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One member of a crowd.
struct CrowdAgentParams {
  float radius = 0.25f;           // m, (0, 1]: how much room it keeps from other agents
  float height = 1.8f;            // m, > 0
  float max_speed = 1.35f;        // m/s, > 0
  float max_acceleration = 1.2f;  // m/s², > 0
  // Something its owner moves (a rolling ball): placed every tick with its
  // velocity, which the others' avoidance anticipates; it avoids nobody.
  bool obstacle = false;
};

// Several agents walking on one NavMesh and steering round each other
// (DetourCrowd: corridor following, velocity-obstacle avoidance, separation).
// An agent either walks to a goal the crowd plans for (set_goal) or asks for
// a velocity each tick (request_velocity: the caller follows its own path and
// the crowd only avoids, slowing it or steering it aside). Agents are
// identified by small integers from add(). The mesh must outlive the crowd
// (moving the NavMesh object is fine, assigning over it is not); when it
// rebuilds, the next update() moves every agent onto the new mesh and
// re-plans its goal. Deterministic for the same calls.
class NavCrowd {
 public:
  static constexpr int kMaxAgents = 4096;
  // max_agents in [1, kMaxAgents]; out of range throws std::invalid_argument.
  explicit NavCrowd(const NavMesh& mesh, int max_agents = 16);
  ~NavCrowd();
  NavCrowd(NavCrowd&&) noexcept;
  NavCrowd& operator=(NavCrowd&&) noexcept;
  NavCrowd(const NavCrowd&) = delete;
  NavCrowd& operator=(const NavCrowd&) = delete;

  // Places an agent on the walkable point nearest to position (within 2 m).
  // Returns its id, or -1 when the crowd is full or nothing walkable is near.
  // Parameters out of range throw std::invalid_argument.
  int add(const glm::vec3& position, const CrowdAgentParams& params = {});
  void remove(int agent);
  // Walks toward the walkable point nearest to goal; false if there is none.
  bool set_goal(int agent, const glm::vec3& goal);
  // Asks to move at velocity (m/s, horizontal) this tick; the crowd changes
  // it only as much as avoiding the others needs, and keeps the agent on the
  // walkable area. Clears the goal.
  void request_velocity(int agent, const glm::vec3& velocity);
  // The speed avoidance may choose up to, m/s (> 0). Detour scales its
  // velocity samples by it, so it should be near the speed the agent walks
  // at: a much larger one makes avoidance prefer crawling to steering round.
  void set_max_speed(int agent, float speed);
  // Puts the agent at the walkable point nearest to position (within 2 m),
  // at rest: for someone standing, whom the others' pushes must not move.
  // False (and the agent stays) when nothing walkable is near.
  bool place(int agent, const glm::vec3& position);
  // The same, moving at velocity (m/s, horizontal): for an obstacle member.
  bool place(int agent, const glm::vec3& position, const glm::vec3& velocity);
  // Room for this many agents in all; growing keeps every agent and its goal
  // (velocities restart from rest). Out of range throws std::invalid_argument.
  void reserve(int max_agents);
  int capacity() const;
  // Stops where it is (decelerating).
  void stop(int agent);
  // Advances every agent by dt seconds (> 0).
  void update(float dt);

  glm::vec3 position(int agent) const;  // floor point
  // Room between the agent's disc, were it centred at p, and its nearest
  // neighbour's (m; negative: they would overlap; +inf with none near). The
  // neighbours are those of the last update().
  float clearance(int agent, const glm::vec3& p) const;
  glm::vec3 velocity(int agent) const;  // m/s
  // The walkable goal it walks to, if any.
  std::optional<glm::vec3> goal(int agent) const;
  int agent_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh::world
