// The eleven real-space scalars of the Hasimoto-screened FTS kernel (ewald_kernels.hpp:
// a1 … e3 of operator_block_from_jet(screened_jet(ξ, r), x); Hasimoto 1959, Beenakker 1986,
// with the Faxén and multipole operators) tabulated once per splitting parameter ξ on
// [r_min, r_max] as piecewise polynomials, so that a real-space image costs one look-up.
// What is tabulated is r⁵ F(r): Chebyshev interpolation of degree kTableDegree on equal
// intervals, stored as monomials in the local coordinate t ∈ [−1, 1], evaluated by Estrin's
// scheme across the eleven scalars at once; the intervals are halved until every F meets the
// requested absolute error (times (2/r)⁵ below r = 2). Units a = μ = 1.
// Why r⁵ F, and the error floor below r = 2: docs/ewald.md, "Method", "Real space".
#pragma once

#include <vector>

#include "squirmers/hydrodynamics/far_field/ewald_kernels.hpp"

namespace squirmers::hydrodynamics {

inline constexpr int kTableDegree = 7;
inline constexpr int kTableLanes = 12;  // the 11 scalars, padded to whole SSE2 packets

class EwaldRealTable {
 public:
  // xi ξ > 0 (1/a), 0 < r_min < r_max, max_error > 0: the absolute error allowed in each F
  // (above the rounding floor, ~1e-15 for r_min ≥ 1).
  EwaldRealTable(double xi, double r_min, double r_max, double max_error);

  double r_min() const { return r_min_; }
  int intervals() const { return n_; }
  double measured_error() const { return measured_error_; }  // weighted max, test points

  // F(r) for r in [r_min, r_max], inv_r = 1/r: out[s · stride] = F_s (radial_scalars layout).
  void eval(double r, double inv_r, double* out, int stride) const {
    const double u = (r - r_min_) * inv_h_;
    int i = static_cast<int>(u);
    i = i < 0 ? 0 : (i >= n_ ? n_ - 1 : i);
    const double t = 2.0 * (u - i) - 1.0;
    // Estrin's scheme (dependency depth 3 multiply–adds instead of Horner's 7), across the
    // lanes as Eigen packets.
    using Lanes = Eigen::Array<double, kTableLanes, 1>;
    static_assert(kTableDegree == 7, "Estrin's scheme below is written for degree 7");
    const double* c = coef_.data() + static_cast<size_t>(i) * (kTableDegree + 1) * kTableLanes;
    const auto C = [c](int d) { return Eigen::Map<const Lanes>(c + d * kTableLanes); };
    const double t2 = t * t, t4 = t2 * t2;
    const Lanes acc = (C(0) + C(1) * t + (C(2) + C(3) * t) * t2) +
                      (C(4) + C(5) * t + (C(6) + C(7) * t) * t2) * t4;
    const double ir2 = inv_r * inv_r, ir5 = ir2 * ir2 * inv_r;
    for (int f = 0; f < kRadialScalars; ++f) out[f * stride] = acc[f] * ir5;
  }

 private:
  void build(double xi);
  double max_error_on_test_points(double xi) const;
  double r_min_, r_max_, inv_h_ = 0.0, measured_error_ = 0.0;
  int n_ = 0;
  std::vector<double> coef_;  // [interval][degree][lane]
};

}  // namespace squirmers::hydrodynamics
