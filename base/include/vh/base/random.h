#pragma once
// The deterministic random stream every stochastic behaviour draws from (idle
// looking, peripheral capture): same seed ⇒ same numbers on every platform and
// standard library, so a story and seed give byte-identical outputs.
//
// The engine is MT19937-64 (the sequence std::mt19937_64 defines), kept here as
// plain state so public headers need not include <random>; uniform() draws the
// same numbers libstdc++'s std::uniform_real_distribution gives from that engine
// (one 64-bit draw, scaled), but by a formula of its own rather than one that
// varies between standard libraries.
#include <array>
#include <cstdint>

namespace vh {

class Random {
 public:
  explicit Random(std::uint64_t seed = kDefaultSeed) { this->seed(seed); }

  // Restarts the stream as a new one with this seed.
  void seed(std::uint64_t seed);

  // The next 64 raw bits.
  std::uint64_t next();

  // Uniform in [lo, hi) (hi > lo; lo itself when hi == lo).
  float uniform(float lo, float hi);
  double uniform(double lo, double hi);

  // std::mt19937_64's default seed.
  static constexpr std::uint64_t kDefaultSeed = 5489u;

 private:
  static constexpr int kN = 312;
  std::array<std::uint64_t, kN> state_{};
  int index_ = kN;
};

}  // namespace vh
