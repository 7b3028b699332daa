#include "vh/par/effort.h"

#include <cmath>

namespace vh::par {
namespace {

float clamp_factor(float v) {
  if (std::isnan(v)) return 0.0f;
  return v < -1.0f ? -1.0f : (v > 1.0f ? 1.0f : v);
}

// Elements whose magnitude reaches this are named by describe().
constexpr float kDominant = 0.25f;

}  // namespace

Effort clamped(const Effort& e) {
  return {clamp_factor(e.space), clamp_factor(e.weight), clamp_factor(e.time), clamp_factor(e.flow)};
}

Effort shifted(const Effort& base, const Effort& shift) {
  const Effort b = clamped(base);
  const Effort s = clamped(shift);
  return clamped({b.space + s.space, b.weight + s.weight, b.time + s.time, b.flow + s.flow});
}

std::string describe(const Effort& e) {
  const Effort c = clamped(e);
  struct Factor {
    float value;
    const char* negative;
    const char* positive;
  };
  const Factor factors[] = {{c.space, "Indirect", "Direct"},
                            {c.weight, "Light", "Strong"},
                            {c.time, "Sustained", "Sudden"},
                            {c.flow, "Free", "Bound"}};
  std::string out;
  for (const Factor& f : factors) {
    if (std::fabs(f.value) < kDominant) continue;
    if (!out.empty()) out += ' ';
    out += f.value < 0.0f ? f.negative : f.positive;
  }
  return out.empty() ? "neutral" : out;
}

}  // namespace vh::par
