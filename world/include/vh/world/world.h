#pragma once
// The live world: objects (with generation-checked ids), their states and
// transforms, agent bodies as capsules, and the lookups the parser needs.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/world/scene.h"

namespace vh::world {

// Opaque handle to an object. A removed object's id stays detectably stale:
// World::get returns nullptr for it, even after its slot is reused.
struct ObjectId {
  std::uint32_t index = UINT32_MAX;
  std::uint32_t generation = 0;
  bool valid() const { return index != UINT32_MAX; }
  bool operator==(const ObjectId&) const = default;
};

struct Aabb {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return (min + max) * 0.5f; }
};

struct Object {
  ObjectId id;
  ObjectDesc desc;       // desc.position/yaw are the current transform
  int held_by = -1;      // body index of the agent holding it, or -1
  std::uint64_t moved_tick = 0;  // last tick its transform changed
};

// A body segment: a capsule from a to b (world frame, metres).
struct Capsule {
  glm::vec3 a{0.0f};
  glm::vec3 b{0.0f};
  float radius = 0.05f;
};

struct Body {
  std::string agent;
  std::vector<Capsule> capsules;
  glm::vec3 centre{0.0f};  // mean of the capsules' end points (m): where the body is, for perception
  glm::vec3 top{0.0f};     // the highest capsule end (the first of equals): the head, to look at
  std::uint64_t moved_tick = 0;
};

// What a noun phrase asks for: a category word (matches category or synonyms)
// and adjectives that must all be present.
struct ObjectQuery {
  std::string noun;
  std::vector<std::string> adjectives;
};

class World {
 public:
  World() = default;
  explicit World(const SceneDesc& scene);

  ObjectId add(ObjectDesc desc);
  // False when the id is stale or invalid.
  bool remove(ObjectId id);
  const Object* get(ObjectId id) const;
  std::optional<ObjectId> find_by_name(std::string_view name) const;
  // Live objects matching the query, in declaration order.
  std::vector<ObjectId> find(const ObjectQuery& q) const;
  void for_each(const std::function<void(const Object&)>& fn) const;
  std::size_t object_count() const { return live_; }
  // The latest tick any object moved on (0 if none has): lets observers skip
  // scanning every object when nothing moved.
  std::uint64_t last_moved_tick() const { return last_moved_tick_; }

  // Moves an object; tick is the simulation tick (for motion sensing).
  bool set_transform(ObjectId id, const glm::vec3& position, float yaw, std::uint64_t tick);
  bool set_state(ObjectId id, std::string_view value);
  bool set_held_by(ObjectId id, int body);

  // Bounds of the object's shape in the world frame.
  Aabb bounds(ObjectId id) const;
  // A site's world position; the "centre" site is the bounds' centre.
  std::optional<glm::vec3> site(ObjectId id, std::string_view site) const;

  // Spatial relations, as the parser resolves "the cup on the table".
  bool is_on(ObjectId a, ObjectId b) const;    // a rests on b's top surface
  bool is_in(ObjectId a, ObjectId b) const;    // a's centre inside b's bounds
  float distance(ObjectId a, ObjectId b) const;  // between bounds, metres

  int add_body(std::string agent);
  void set_body(int body, std::span<const Capsule> capsules, std::uint64_t tick);
  const std::vector<Body>& bodies() const { return bodies_; }
  // Where the scene places an agent (AgentDesc::position), for readers of the
  // scene that have no bodies yet ("the nearest cup" in `vhuman parse`).
  std::optional<glm::vec3> agent_start(std::string_view agent) const;

  // Bumped whenever an object is added or removed, so caches (the Embree scene)
  // know to rebuild.
  std::uint64_t layout_version() const { return layout_version_; }

 private:
  struct Slot {
    std::uint32_t generation = 0;
    std::optional<Object> object;
  };
  Object* get_mut(ObjectId id);

  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_;
  std::vector<Body> bodies_;
  std::vector<std::pair<std::string, glm::vec3>> agent_starts_;
  std::size_t live_ = 0;
  std::uint64_t last_moved_tick_ = 0;
  std::uint64_t layout_version_ = 0;
};

}  // namespace vh::world
