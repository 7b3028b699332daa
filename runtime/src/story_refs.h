#pragma once
// What a story's noun phrases name: "the red cup", "red_cup", "the light", "ben".
#include <string>
#include <string_view>
#include <vector>

#include "vh/runtime/simulation.h"

namespace vh::runtime {

struct Ref {
  enum class Kind { None, Object, Agent };
  Kind kind = Kind::None;
  world::ObjectId object;
  const Agent* agent = nullptr;  // null for an agent who has not entered yet
  std::string name;              // object or agent name
  std::string error;             // for None: why (with a suggestion)
};

// Agents first (by name), then an object by its name (spaces for '_'), then by
// category or synonym with adjectives ("the red cup"); several matches are an
// error naming them. later_agents: names that will exist once brought in.
Ref resolve(const Simulation& sim, std::string_view phrase,
            const std::vector<std::string>& later_agents = {});

// "the red cup" for an object, "ben" for an agent.
std::string display(const Ref& r);

// World-frame bounds of an agent's body capsules (radius included), metres.
world::Aabb body_bounds(const world::World& world, int body);

}  // namespace vh::runtime
