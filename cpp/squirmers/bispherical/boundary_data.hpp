// Closed-form boundary data (stimson_jeffery.hpp) of the problems behind the axisymmetric
// pair functions: sphere 1 (ξ = +ξ0, z > 0) translating, or squirming with e = ±ẑ; sphere
// 2 held. No quadrature: every coefficient is a closed form in n and ξ0 (E_n = e^{−(n+½)ξ0}):
//   (1 − μ²)(cosh ξ0 − μ)^(−1/2) = Σ H1_n C_{n+1},  H1_n = √2 n(n+1) E_n [2(2n+1) sinh ξ0 + 4 cosh ξ0] / ((2n−1)(2n+3))
//   (1 − μ²)(cosh ξ0 − μ)^(−3/2) = Σ H3_n C_{n+1},  H3_n = 2√2 n(n+1) E_n
//   (1 − μ²)(cosh ξ0 − μ)^(−5/2) = Σ H5_n C_{n+1},  H5_n = (4√2 / (3 sinh ξ0)) n(n+1)(n+½) E_n
// A held sphere's tangential velocity u_η gives f = 0, g = c² sin η (cosh ξ0 − μ)^(−1/2) u_η;
// on sphere 1, sin θ̃ = sinh ξ0 sin η / (cosh ξ0 − μ), cos θ̃ = (μ cosh ξ0 − 1) / (cosh ξ0 − μ).
// The derivation (the generating function, the sign of u_η): docs/pairdb.md, "The
// Stimson–Jeffery series in detail".
#pragma once

#include "squirmers/bispherical/stimson_jeffery.hpp"

namespace squirmers::bispherical {

// Sphere 1 translating with velocity U1 ẑ, sphere 2 with U2 ẑ: ψ = ½Uρ² on each, so
//   f = ½ U c² H1 on both, g = ∂_ξ[½ U c² (1 − μ²)(cosh ξ − μ)^(−1/2)] = ∓¼ U c³ H3 at ξ = ±ξ0.
BoundaryData translation_data(const Geometry& geometry, double U1, double U2, int modes);

// Squirming mode 1 or 2 (model.md §2: u_s = B1 sin θ e_θ + B2 sin θ cos θ e_θ, θ from e) on
// sphere 1 with e = orientation ẑ (orientation ±1) and B_mode = 1, both spheres held:
//   mode 1: u_η = orientation · sin θ̃           → g1 = orientation · c³ H3,
//   mode 2: u_η = sin θ̃ cos θ̃ (either sign of e), with μ cosh ξ0 − 1 = sinh²ξ0 − cosh ξ0 (cosh ξ0 − μ)
//           → g1 = c³ (sinh²ξ0 H5 − cosh ξ0 H3).
// Throws std::invalid_argument for a mode other than 1, 2 or an orientation other than ±1.
BoundaryData squirming_data(const Geometry& geometry, int mode, int orientation, int modes);

}  // namespace squirmers::bispherical
