#include "squirmers/bem/resolution.hpp"

#include <cmath>

#include "squirmers/core/errors.hpp"

namespace squirmers::bem {

Grading default_grading(double gap) {
  core::require_greater("gap", gap, 0.0);
  Grading g;
  if (gap >= kUngradedGap) return g;  // delta = 0: uniform mesh
  g.delta = kGradingFactor * std::sqrt(gap);
  g.width = kGradingWidth;
  return g;
}

int required_level(double gap) {
  core::require_in("gap", gap, kMinGap * (1.0 - 1e-9), 1e300);
  // Measured worst relative error of the 22 functions (those above 1e-2) against the
  // exact values, benchmarks/results/bem_two_sphere.txt:
  //   ε ≥ 0.1: level 4 ≤ 1.2e-4;  ε = 0.05: level 4 2.0e-3, level 5 8.5e-4, level 6 4.2e-4;
  //   ε = 0.01: level 5 5.4e-4, level 6 2.7e-4 (YH11 both). Below ε = 0.01 the target is
  //   not measured against exact values; level 8 is required there (Stimson–Jeffery and
  //   self-convergence, docs/bem.md).
  // The factor (1 + 1e-9) keeps s = 2.01 (gap 0.00999999999999979 in binary) in its band.
  const double g = gap * (1.0 + 1e-9);
  if (g >= 0.1) return 4;
  if (g >= 0.05) return 5;
  if (g >= 0.01) return 6;
  return 8;
}

}  // namespace squirmers::bem
