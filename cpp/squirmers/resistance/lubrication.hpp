// Near-contact form of the 22 scalars (equal spheres), xi = s - 2, L = ln(1/xi):
//   f = a/xi + b L + c0 + d xi L + c1 xi + e2 xi^2 L + c2 xi^2 + e3 xi^3 L + c3 xi^3.
// a, b, d are the exact lubrication coefficients of resistance.md §3 (the appendix g's);
// c0, c1, e2, c2, e3, c3 are matched to the all-s form with 300 far-field terms on
// xi in [0.03, 0.2] (benchmarks/near_contact_fit.py, docs/resistance.md), with c0 pinned to
// the exact contact values where exact solutions exist (XA11, XA12 bispherical; XC11, XC12
// = 7 zeta(3)/8, -zeta(3)/8). The constants c0 of resistance.md §3 are those of a ~100-term
// series and are off by up to 6e-4 (XM12).
#pragma once

#include <array>

#include "squirmers/resistance/scalars.hpp"

namespace squirmers::resistance {

struct NearContactCoefficients {
  double a, b, c0, d, c1, e2, c2, e3, c3;
};
extern const std::array<NearContactCoefficients, kNumScalars> kNearContact;

// The form above at gap xi > 0 (no argument check); accurate to ~3e-7 (XA, XC: 2e-8) for xi < kHandOverXi.
Scalars near_contact(double xi);

// Its singular part a/xi + b L, subtracted before tabulating in ln xi.
Scalars singular_part(double xi);

}  // namespace squirmers::resistance
