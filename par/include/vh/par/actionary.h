#pragma once
// The Actionary: the library of uPARs, loaded from data/actions.json.
#include <string>
#include <string_view>
#include <vector>

#include "vh/par/par.h"

namespace vh::par {

class Actionary {
 public:
  // Parses the JSON text; throws InputError naming file:line:column on bad input.
  static Actionary from_json(std::string_view text, const std::string& filename);
  // The embedded data/actions.json.
  static const Actionary& builtin();

  const UPar* find(std::string_view name) const;
  // The action a surface verb ("pick up") names, or nullptr.
  const UPar* find_verb(std::string_view verb) const;
  const std::vector<UPar>& actions() const { return actions_; }

 private:
  std::vector<UPar> actions_;
};

}  // namespace vh::par
