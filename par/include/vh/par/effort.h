#pragma once
// Laban Effort: four motion factors, each in [-1, 1] (see DESIGN.md):
//   space  -1 Indirect  … +1 Direct
//   weight -1 Light     … +1 Strong
//   time   -1 Sustained … +1 Sudden
//   flow   -1 Free      … +1 Bound
#include <string>

namespace vh::par {

struct Effort {
  float space = 0.0f;
  float weight = 0.0f;
  float time = 0.0f;
  float flow = 0.0f;

  bool operator==(const Effort&) const = default;
};

// Each factor clamped to [-1, 1]; NaN becomes 0 (neutral).
Effort clamped(const Effort& e);

// Adds a manner shift to a base Effort (the agent's personality) and clamps.
Effort shifted(const Effort& base, const Effort& shift);

// "Indirect Strong" style description of the dominant elements (|factor| >= 0.25);
// "neutral" when none is.
std::string describe(const Effort& e);

}  // namespace vh::par
