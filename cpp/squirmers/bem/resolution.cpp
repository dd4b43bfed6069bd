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
  core::require_in("gap", gap, kMinGap, 1e300);
  // Measured (docs/bem.md, bem_two_sphere.txt): level 4 meets the target for ε ≥ 0.05,
  // level 6 down to ε = 0.01; below, the graded region needs proportionally more levels
  // (one more level per factor ~2 in ε, extrapolated).
  // The factor (1 + 1e-9) keeps s = 2.01 (gap 0.00999999999999979 in binary) in its band.
  const double g = gap * (1.0 + 1e-9);
  if (g >= 0.05) return 4;
  if (g >= 0.01) return 6;
  return 6 + static_cast<int>(std::ceil(std::log2(0.01 / g)));
}

}  // namespace squirmers::bem
