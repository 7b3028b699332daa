#pragma once
// Expands an iPAR into the tasks that perform it, checking applicability
// against the world and adding the preparatory steps a person would take.
#include <memory>
#include <string>
#include <vector>

#include "vh/par/par.h"
#include "vh/planner/task.h"

namespace vh::planner {

struct Plan {
  std::vector<std::unique_ptr<Task>> steps;  // run in sequence
  std::string error;                         // non-empty: cannot be done, said why
};

Plan expand(const par::Par& par, const AgentBody& agent, const world::World& world);

}  // namespace vh::planner
