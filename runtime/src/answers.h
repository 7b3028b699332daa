#pragma once
// Answers to questions put to an agent ("where is the cup?"), from what the
// world and the agent's own state say.
#include <string>

#include "vh/par/par.h"
#include "vh/runtime/simulation.h"

namespace vh::runtime {

// The reply the agent says; par.action is "answer" and par.purpose names the question.
std::string answer(const Simulation& sim, const Agent& agent, const par::Par& par);

// "the red cup on the table", "the keys on the shelf": how an agent names an object.
std::string describe_object(const world::World& world, world::ObjectId id);

}  // namespace vh::runtime
