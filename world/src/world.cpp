#include "vh/world/world.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace vh::world {
namespace {

bool has_word(const std::vector<std::string>& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

bool names_category(const ObjectDesc& d, std::string_view noun) {
  return d.category == noun || d.name == noun || has_word(d.synonyms, noun);
}

// Half-extents of the shape's bounding box in the object's frame.
glm::vec3 half_extent(const Shape& s) { return s.size * 0.5f; }

// Vertical tolerance for "rests on", metres: scene files are hand-written.
constexpr float kContactTolerance = 0.02f;

}  // namespace

World::World(const SceneDesc& scene) {
  for (const ObjectDesc& d : scene.objects) add(d);
  for (const AgentDesc& a : scene.agents) agent_starts_.emplace_back(a.name, a.position);
}

std::optional<glm::vec3> World::agent_start(std::string_view agent) const {
  for (const auto& [name, position] : agent_starts_)
    if (name == agent) return position;
  return std::nullopt;
}

ObjectId World::add(ObjectDesc desc) {
  std::uint32_t index;
  if (!free_.empty()) {
    index = free_.back();
    free_.pop_back();
  } else {
    index = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  Slot& slot = slots_[index];
  ObjectId id{index, slot.generation};
  slot.object = Object{id, std::move(desc), -1, 0};
  ++live_;
  ++layout_version_;
  return id;
}

bool World::remove(ObjectId id) {
  if (!get(id)) return false;
  Slot& slot = slots_[id.index];
  slot.object.reset();
  ++slot.generation;  // every outstanding id for this slot is now stale
  free_.push_back(id.index);
  --live_;
  ++layout_version_;
  return true;
}

const Object* World::get(ObjectId id) const {
  if (id.index >= slots_.size()) return nullptr;
  const Slot& slot = slots_[id.index];
  if (slot.generation != id.generation || !slot.object) return nullptr;
  return &*slot.object;
}

Object* World::get_mut(ObjectId id) { return const_cast<Object*>(std::as_const(*this).get(id)); }

std::optional<ObjectId> World::find_by_name(std::string_view name) const {
  for (const Slot& slot : slots_)
    if (slot.object && slot.object->desc.name == name) return slot.object->id;
  return std::nullopt;
}

std::vector<ObjectId> World::find(const ObjectQuery& q) const {
  std::vector<ObjectId> out;
  for (const Slot& slot : slots_) {
    if (!slot.object) continue;
    const ObjectDesc& d = slot.object->desc;
    if (!q.noun.empty() && !names_category(d, q.noun)) continue;
    bool all = std::all_of(q.adjectives.begin(), q.adjectives.end(),
                           [&](const std::string& a) { return has_word(d.adjectives, a); });
    if (all) out.push_back(slot.object->id);
  }
  return out;
}

void World::for_each(const std::function<void(const Object&)>& fn) const {
  for (const Slot& slot : slots_)
    if (slot.object) fn(*slot.object);
}

bool World::set_transform(ObjectId id, const glm::vec3& position, float yaw, std::uint64_t tick) {
  Object* o = get_mut(id);
  if (!o) return false;
  if (o->desc.position != position || o->desc.yaw != yaw) {
    o->moved_tick = tick;
    last_moved_tick_ = std::max(last_moved_tick_, tick);
  }
  o->desc.position = position;
  o->desc.yaw = yaw;
  return true;
}

bool World::set_state(ObjectId id, std::string_view value) {
  Object* o = get_mut(id);
  if (!o || !o->desc.state || !has_word(o->desc.state->values, value)) return false;
  o->desc.state->value = std::string(value);
  return true;
}

bool World::set_held_by(ObjectId id, int body) {
  Object* o = get_mut(id);
  if (!o) return false;
  o->held_by = body;
  return true;
}

Aabb World::bounds(ObjectId id) const {
  const Object* o = get(id);
  if (!o) return {};
  const ObjectDesc& d = o->desc;
  glm::vec3 h = half_extent(d.shape);
  // The yawed box's extent on X and Z.
  float c = std::abs(std::cos(d.yaw)), s = std::abs(std::sin(d.yaw));
  glm::vec3 e{c * h.x + s * h.z, h.y, s * h.x + c * h.z};
  glm::vec3 centre = d.position + glm::vec3(0.0f, h.y, 0.0f);
  return {centre - e, centre + e};
}

std::optional<glm::vec3> World::site(ObjectId id, std::string_view name) const {
  const Object* o = get(id);
  if (!o) return std::nullopt;
  if (name == "centre" || name == "center") return bounds(id).center();
  for (const Site& s : o->desc.sites) {
    if (s.name != name) continue;
    float c = std::cos(o->desc.yaw), sn = std::sin(o->desc.yaw);
    glm::vec3 r{c * s.offset.x + sn * s.offset.z, s.offset.y, -sn * s.offset.x + c * s.offset.z};
    return o->desc.position + r;
  }
  return std::nullopt;
}

bool World::is_on(ObjectId a, ObjectId b) const {
  if (!get(a) || !get(b) || a == b) return false;
  Aabb ba = bounds(a), bb = bounds(b);
  glm::vec3 c = ba.center();
  bool above = std::abs(ba.min.y - bb.max.y) <= kContactTolerance;
  bool inside = c.x >= bb.min.x && c.x <= bb.max.x && c.z >= bb.min.z && c.z <= bb.max.z;
  return above && inside;
}

bool World::is_in(ObjectId a, ObjectId b) const {
  if (!get(a) || !get(b) || a == b) return false;
  glm::vec3 c = bounds(a).center();
  Aabb bb = bounds(b);
  return glm::all(glm::greaterThanEqual(c, bb.min)) && glm::all(glm::lessThanEqual(c, bb.max));
}

float World::distance(ObjectId a, ObjectId b) const {
  Aabb ba = bounds(a), bb = bounds(b);
  glm::vec3 gap = glm::max(glm::vec3(0.0f), glm::max(ba.min - bb.max, bb.min - ba.max));
  return glm::length(gap);
}

int World::add_body(std::string agent) {
  Body b;
  b.agent = std::move(agent);
  bodies_.push_back(std::move(b));
  ++layout_version_;
  return static_cast<int>(bodies_.size()) - 1;
}

void World::set_body(int body, std::span<const Capsule> capsules, std::uint64_t tick) {
  if (body < 0 || body >= static_cast<int>(bodies_.size())) return;
  Body& b = bodies_[static_cast<std::size_t>(body)];
  b.capsules.assign(capsules.begin(), capsules.end());
  b.centre = glm::vec3(0.0f);
  b.top = capsules.empty() ? glm::vec3(0.0f) : capsules.front().a;
  for (const Capsule& c : capsules) {
    b.centre += c.a + c.b;
    if (c.a.y > b.top.y) b.top = c.a;
    if (c.b.y > b.top.y) b.top = c.b;
  }
  if (!capsules.empty()) b.centre /= static_cast<float>(2 * capsules.size());
  b.moved_tick = tick;
}

}  // namespace vh::world
