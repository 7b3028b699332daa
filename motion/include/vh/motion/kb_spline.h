#pragma once
// Kochanek–Bartels (TCB) Hermite spline through keys with uneven spacing
// (Kochanek and Bartels, "Interpolating splines with local tension, continuity,
// and bias control", SIGGRAPH 1984). V is any vector type with +, - and scalar
// * (glm::vec3 for positions, glm::vec4 for joint angles).
//
// Tangents (C = B = 0 unless given), at key i with neighbours i-1 and i+1:
//   D_in(i)  = a (P(i+1) - P(i)) + b (P(i) - P(i-1)),  a = ½(1-T)(1+C)(1-B), b = ½(1-T)(1-C)(1+B)
//   D_out(i) = c (P(i+1) - P(i)) + d (P(i) - P(i-1)),  c = ½(1-T)(1-C)(1-B), d = ½(1-T)(1+C)(1+B)
// corrected for uneven spacing N (interval i runs from key i to key i+1):
//   D_in(i) *= 2 N(i-1) / (N(i-1) + N(i)),  D_out(i) *= 2 N(i) / (N(i-1) + N(i)).
// The ends use a phantom key mirrored through the end key, so two keys with
// T = 0 give a straight segment traversed at uniform parameter speed.
// T = 1 makes every tangent zero: straight lines that stop at each key.
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace vh::motion {

struct Tcb {
  float tension = 0.0f;     // [-1, 1]
  float continuity = 0.0f;  // [-1, 1]
  float bias = 0.0f;        // [-1, 1]
};

template <class V>
class KbSpline {
 public:
  KbSpline() = default;
  // keys.size() >= 2; spacing.size() == keys.size() - 1, each > 0 (any unit:
  // only ratios matter); tcb.size() == keys.size() or 1 (shared).
  KbSpline(std::vector<V> keys, std::vector<float> spacing, std::vector<Tcb> tcb)
      : keys_(std::move(keys)), spacing_(std::move(spacing)) {
    const std::size_t n = keys_.size();
    if (n < 2 || spacing_.size() != n - 1 || (tcb.size() != n && tcb.size() != 1)) {
      throw std::invalid_argument("KbSpline: needs >= 2 keys, n-1 spacings and 1 or n TCB sets");
    }
    in_.resize(n);
    out_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Tcb& k = tcb.size() == 1 ? tcb[0] : tcb[i];
      const V prev = i > 0 ? keys_[i - 1] : keys_[0] - (keys_[1] - keys_[0]);
      const V next = i + 1 < n ? keys_[i + 1] : keys_[n - 1] + (keys_[n - 1] - keys_[n - 2]);
      const float n_prev = i > 0 ? spacing_[i - 1] : spacing_[0];
      const float n_next = i + 1 < n ? spacing_[i] : spacing_[n - 2];
      const float t = 1.0f - k.tension;
      const float a = 0.5f * t * (1 + k.continuity) * (1 - k.bias);
      const float b = 0.5f * t * (1 - k.continuity) * (1 + k.bias);
      const float c = 0.5f * t * (1 - k.continuity) * (1 - k.bias);
      const float d = 0.5f * t * (1 + k.continuity) * (1 + k.bias);
      const V ahead = next - keys_[i];
      const V behind = keys_[i] - prev;
      const float sum = n_prev + n_next;
      in_[i] = (a * ahead + b * behind) * (2.0f * n_prev / sum);
      out_[i] = (c * ahead + d * behind) * (2.0f * n_next / sum);
    }
  }

  std::size_t key_count() const { return keys_.size(); }
  const V& key(std::size_t i) const { return keys_[i]; }

  // The point on interval i (0 <= i < key_count() - 1) at local parameter u in [0, 1].
  V eval(std::size_t i, float u) const {
    const float u2 = u * u, u3 = u2 * u;
    const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
    const float h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    return h00 * keys_[i] + h10 * out_[i] + h01 * keys_[i + 1] + h11 * in_[i + 1];
  }

 private:
  std::vector<V> keys_;
  std::vector<float> spacing_;
  std::vector<V> in_, out_;
};

}  // namespace vh::motion
