#include "answers.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vh::runtime {
namespace {

// An object counts as seen when this fraction of its sample points is visible.
constexpr float kSeenFraction = 0.2f;
// Arm reach as a fraction of body height (shoulder to fingertip ≈ 0.44 H,
// plus a small lean).
constexpr float kReachPerHeight = 0.45f;

std::string plain(const std::string& name) {
  std::string s = name;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::string join(const std::vector<std::string>& items) {
  if (items.empty()) return "";
  std::string out = items.front();
  for (std::size_t i = 1; i < items.size(); ++i)
    out += (i + 1 == items.size() ? " and " : ", ") + items[i];
  return out;
}

// The supporting or nearest object, as "on the table" / "near the door".
std::string whereabouts(const world::World& world, world::ObjectId id) {
  const world::Object* o = world.get(id);
  if (!o) return "";
  std::string near;
  float best = std::numeric_limits<float>::max();
  std::string on;
  world.for_each([&](const world::Object& other) {
    if (other.id == id) return;
    if ((other.desc.flags & world::kSupport) && world.is_on(id, other.id)) on = other.desc.name;
    if (other.desc.category == "wall" || other.desc.category == "floor") return;
    float d = world.distance(id, other.id);
    if (d < best) {
      best = d;
      near = other.desc.name;
    }
  });
  if (!on.empty()) return "on the " + plain(on);
  if (!near.empty()) return "near the " + plain(near);
  return "";
}

std::optional<world::ObjectId> theme(const Simulation& sim, const par::Par& par) {
  const par::ObjectRef* ref = par.object(par::Role::Theme);
  if (!ref || ref->resolved.empty()) return std::nullopt;
  return sim.world().find_by_name(ref->resolved);
}

const Agent* agent_named(const Simulation& sim, const std::string& name) {
  for (const auto& a : sim.agents())
    if (a->body.name == name) return a.get();
  return nullptr;
}

}  // namespace

std::string describe_object(const world::World& world, world::ObjectId id) {
  const world::Object* o = world.get(id);
  if (!o) return "";
  return "the " + plain(o->desc.name);
}

std::string answer(const Simulation& sim, const Agent& agent, const par::Par& par) {
  const std::string& q = par.purpose;
  const world::World& world = sim.world();

  if (q == "where") {
    const par::ObjectRef* ref = par.object(par::Role::Theme);
    if (ref && !ref->resolved.empty()) {
      if (const Agent* other = agent_named(sim, ref->resolved)) {
        if (other == &agent) return "I'm here.";
        float d = std::hypot(other->body.root.x - agent.body.root.x,
                             other->body.root.z - agent.body.root.z);
        return plain(other->body.name) + " is " + std::to_string(static_cast<int>(std::lround(d))) +
               " metres from me.";
      }
    }
    auto id = theme(sim, par);
    if (!id) return "I don't know where that is.";
    const world::Object* o = world.get(*id);
    if (o->held_by >= 0) {
      const std::string& holder = world.bodies()[static_cast<std::size_t>(o->held_by)].agent;
      return holder == agent.body.name ? "I'm holding " + describe_object(world, *id) + "."
                                       : plain(holder) + " has " + describe_object(world, *id) + ".";
    }
    std::string where = whereabouts(world, *id);
    std::string what = describe_object(world, *id);
    what[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(what[0])));
    return what + " is " + (where.empty() ? "here" : where) + ".";
  }

  if (q == "what_doing") {
    std::vector<std::string> doing = agent.tasks.running();
    if (doing.empty()) return "Nothing at the moment.";
    for (auto& d : doing) d = plain(d) == "look_at" ? "looking" : plain(d);
    return "I'm doing this: " + join(doing) + ".";
  }

  if (q == "what_looking_at") {
    const std::string& t = agent.body.gaze.state().target;
    return t.empty() ? "Nothing in particular." : "I'm looking at the " + plain(t) + ".";
  }

  if (q == "what_holding") {
    std::vector<std::string> held;
    for (const world::ObjectId& h : agent.body.held)
      if (world.get(h)) held.push_back(describe_object(world, h));
    return held.empty() ? "Nothing." : "I'm holding " + join(held) + ".";
  }

  if (q == "what_see" || q == "who_is_there") {
    glm::vec3 eye = agent.body.eye();
    std::vector<std::string> seen;
    if (q == "what_see") {
      world.for_each([&](const world::Object& o) {
        if (o.desc.category == "wall" || o.desc.category == "floor") return;
        if (sim.rays().visibility(eye, o.id, agent.body.body) >= kSeenFraction)
          seen.push_back("the " + plain(o.desc.name));
      });
    }
    for (const auto& other : sim.agents()) {
      if (other.get() == &agent) continue;
      if (sim.rays().body_visibility(eye, other->body.body, agent.body.body) >= kSeenFraction)
        seen.push_back(plain(other->body.name));
    }
    if (seen.empty()) return q == "what_see" ? "I can't see anything." : "Nobody I can see.";
    return "I can see " + join(seen) + ".";
  }

  if (q == "can_reach") {
    auto id = theme(sim, par);
    if (!id) return "I don't know what you mean.";
    float d = agent.body.reach_distance(world, *id);
    bool yes = d <= kReachPerHeight * agent.body.height;
    return yes ? "Yes, I can reach " + describe_object(world, *id) + " from here."
               : "Not from here: " + describe_object(world, *id) + " is " +
                     std::to_string(static_cast<int>(std::lround(d))) + " metres away.";
  }

  return "I don't know how to answer that.";
}

}  // namespace vh::runtime
