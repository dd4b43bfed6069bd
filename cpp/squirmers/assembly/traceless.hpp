// Symmetric traceless 3×3 tensors (stresslets S, strains E) as 5-vectors in the orthonormal
// basis of resistance.md / core tensor conventions:
//   b1 = (xx − yy)/√2, b2 = (2zz − xx − yy)/√6, b3 = (xy + yx)/√2, b4 = (xz + zx)/√2,
//   b5 = (yz + zy)/√2,
// so that s_m = b_m : S and S : E = s·e.
#pragma once

#include <cmath>

#include "squirmers/core/types.hpp"

namespace squirmers::assembly {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using RowMatX5 = Eigen::Matrix<double, Eigen::Dynamic, 5, Eigen::RowMajor>;  // (N, 5)

// b_m : A for any 3×3 A (only its symmetric part counts).
inline Vec5 to_vec5(const core::Mat3& a) {
  const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
  Vec5 s;
  s << (a(0, 0) - a(1, 1)) / r2, (2 * a(2, 2) - a(0, 0) - a(1, 1)) / r6,
      (a(0, 1) + a(1, 0)) / r2, (a(0, 2) + a(2, 0)) / r2, (a(1, 2) + a(2, 1)) / r2;
  return s;
}

// Σ_m s_m b_m.
inline core::Mat3 from_vec5(const Vec5& s) {
  const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
  core::Mat3 a;
  a(0, 0) = s[0] / r2 - s[1] / r6;
  a(1, 1) = -s[0] / r2 - s[1] / r6;
  a(2, 2) = 2 * s[1] / r6;
  a(0, 1) = a(1, 0) = s[2] / r2;
  a(0, 2) = a(2, 0) = s[3] / r2;
  a(1, 2) = a(2, 1) = s[4] / r2;
  return a;
}

}  // namespace squirmers::assembly
