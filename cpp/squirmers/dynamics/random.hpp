// Reproducible random numbers: std::mt19937_64 is fully specified by the standard, the
// standard distributions are not, so the few we need are written here. Same seed, same
// numbers, bit for bit, on every standard library.
#pragma once

#include <cstdint>
#include <random>

#include "squirmers/core/types.hpp"

namespace squirmers::dynamics {

class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}
  // Uniform on [0, 1): the top 53 bits of one 64-bit draw.
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  // Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform on the unit sphere: rejection from the cube [−1, 1)³ (only +, ×, sqrt, which
  // IEEE 754 rounds exactly, so the result is reproducible too).
  core::Vec3 unit_vector() {
    for (;;) {
      const core::Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double n2 = v.squaredNorm();
      if (n2 <= 1.0 && n2 > 1e-12) return v / std::sqrt(n2);
    }
  }

 private:
  std::mt19937_64 gen_;
};

}  // namespace squirmers::dynamics
