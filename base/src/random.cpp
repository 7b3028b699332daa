#include "vh/base/random.h"

#include <cmath>

namespace vh {
namespace {

// MT19937-64's parameters (Matsumoto and Nishimura, 2000; the values
// std::mersenne_twister_engine is specified with for mt19937_64).
constexpr int kM = 156;
constexpr std::uint64_t kMatrix = 0xB5026F5AA96619E9ULL;
constexpr std::uint64_t kUpper = 0xFFFFFFFF80000000ULL;  // the top 33 bits
constexpr std::uint64_t kLower = 0x7FFFFFFFULL;          // the low 31 bits
constexpr std::uint64_t kInit = 6364136223846793005ULL;

}  // namespace

void Random::seed(std::uint64_t seed) {
  state_[0] = seed;
  for (int i = 1; i < kN; ++i)
    state_[i] = kInit * (state_[i - 1] ^ (state_[i - 1] >> 62)) + static_cast<std::uint64_t>(i);
  index_ = kN;
}

std::uint64_t Random::next() {
  if (index_ >= kN) {
    for (int i = 0; i < kN; ++i) {
      std::uint64_t y = (state_[i] & kUpper) | (state_[(i + 1) % kN] & kLower);
      state_[i] = state_[(i + kM) % kN] ^ (y >> 1) ^ ((y & 1) ? kMatrix : 0);
    }
    index_ = 0;
  }
  std::uint64_t x = state_[index_++];
  x ^= (x >> 29) & 0x5555555555555555ULL;
  x ^= (x << 17) & 0x71D67FFFEDA60000ULL;
  x ^= (x << 37) & 0xFFF7EEE000000000ULL;
  x ^= x >> 43;
  return x;
}

// A draw scaled into [0, 1): the 64 bits rounded to the type, over 2^64; a
// value that rounds up to 1 becomes the largest below it.
float Random::uniform(float lo, float hi) {
  float u = static_cast<float>(next()) / 18446744073709551616.0f;
  if (u >= 1.0f) u = std::nextafter(1.0f, 0.0f);
  return u * (hi - lo) + lo;
}

double Random::uniform(double lo, double hi) {
  double u = static_cast<double>(next()) / 18446744073709551616.0;
  if (u >= 1.0) u = std::nextafter(1.0, 0.0);
  return u * (hi - lo) + lo;
}

}  // namespace vh
