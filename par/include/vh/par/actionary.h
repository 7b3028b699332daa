#pragma once
// The Actionary: the library of uPARs, loaded from data/actions.json.
//
// File format: {"actions": [ {"name", "parent", "verbs": ["pick up", …],
// "roles": [role…], "required_roles": [role…], "resources": ["legs", …],
// "attention", "applicability": [cond…], "preparatory": [{"condition", "action"}…],
// "culmination", "post_assertions": [cond…], "core", "subactions": [action…],
// "structure"} … ]}. Only action entries carry a "name" key, which is how errors
// found after parsing are placed at file:line:column.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "vh/par/par.h"

namespace vh::par {

class Actionary {
 public:
  // Parses and validates the JSON text; throws InputError naming
  // file:line:column and what was expected on bad input.
  static Actionary from_json(std::string_view text, const std::string& filename);
  // The embedded data/actions.json, loaded once (thread-safe).
  static const Actionary& builtin();

  const UPar* find(std::string_view name) const;
  // The action a surface verb ("pick up", lower case, single spaces) names, or nullptr.
  const UPar* find_verb(std::string_view verb) const;
  const std::vector<UPar>& actions() const { return actions_; }
  // Every surface verb with the action it names, sorted by verb.
  const std::map<std::string, std::size_t, std::less<>>& verbs() const { return verbs_; }

 private:
  std::vector<UPar> actions_;
  std::map<std::string, std::size_t, std::less<>> by_name_;
  std::map<std::string, std::size_t, std::less<>> verbs_;
};

}  // namespace vh::par
