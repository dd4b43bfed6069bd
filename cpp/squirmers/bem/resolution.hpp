// Mesh resolution for the two-sphere solver: the default grading towards the partner for a
// given gap ε = r/a − 2, the default level, and the coarsest level that resolves a gap.
// The numbers come from the measurements in docs/bem.md (benchmarks/bem_two_sphere.py).
#pragma once

#include "squirmers/bem/sphere_mesh.hpp"

namespace squirmers::bem {

// Default level (icosahedron edge divisions) of the two-sphere solver and of one sphere.
constexpr int kDefaultPairLevel = 6;
constexpr int kDefaultSingleLevel = 6;
// Smallest gap the solver accepts (the grading and quadrature were measured down to here).
constexpr double kMinGap = 5e-3;

// Grading towards the partner: δ = 0.5 √ε, width 2 (element size ∝ √(δ² + chord²) near
// the contact point, docs/bem.md); no grading for ε ≥ kUngradedGap.
constexpr double kGradingFactor = 0.5;
constexpr double kGradingWidth = 2.0;
constexpr double kUngradedGap = 1.0;
Grading default_grading(double gap);

// Coarsest level whose default-graded mesh meets the accuracy target of docs/bem.md
// (relative error ≤ 1e-3 in the resistance functions above 1e-2) at gap ε.
int required_level(double gap);

}  // namespace squirmers::bem
