// Axisymmetric Stokes flow about two equal spheres held on the z axis: the Stimson–Jeffery
// (1926) stream-function series in bispherical coordinates (coordinates.hpp), solved mode
// by mode for any boundary data on the two spheres. Units μ = a = 1.
//   ψ = (cosh ξ − μ)^(−3/2) Σ_{n≥1} U_n(ξ) C_{n+1}(μ),     C_{n+1}(μ) = (P_{n−1} − P_{n+1})/(2n+1),
//   U_n = a_n e^{k1 ξ} + b_n e^{−k1 ξ} + c_n e^{k2 ξ} + d_n e^{−k2 ξ},   k1 = n − ½, k2 = n + 3/2.
// The data on sphere ξ = ±ξ0 are the C_{n+1} coefficients of (cosh ξ − μ)^{3/2} ψ and of its
// ξ-derivative: a 4×4 system per mode, solved as its even and odd 2×2 halves in ξ with the
// determinants in a cancellation-free form. The moments, F_α the z force of the fluid on
// sphere α and σ_α its stresslet S_α = σ_α (ẑẑ − I/3) about z_α = ±cosh ξ0:
//   F_1 = −(4√2 π / c) Σ (a_n + c_n),          F_2 = −(4√2 π / c) Σ (b_n + d_n),
//   σ_1 = −8√2 π Σ (k1 a_n + k2 c_n) − z_1 F_1,   σ_2 = +8√2 π Σ (k1 b_n + k2 d_n) − z_2 F_2.
// Why these sums (and the stream function's signs): docs/pairdb.md, "The Stimson–Jeffery
// series in detail".
#pragma once

#include <vector>

#include "squirmers/bispherical/coordinates.hpp"

namespace squirmers::bispherical {

// The Gegenbauer coefficients of the boundary data for modes n = 1 … N (index n − 1):
// U_n(+ξ0), U_n'(+ξ0) on sphere 1 and U_n(−ξ0), U_n'(−ξ0) on sphere 2. Vectors of equal
// length N ≥ 1; an empty vector means zero data.
struct BoundaryData {
  std::vector<double> f1, g1, f2, g2;
};

// Force (z) and axial stresslet σ (S = σ(ẑẑ − I/3), about the centre) on each sphere, in
// μ a U and μ a² U for boundary velocities of scale U.
struct AxialMoments {
  double force1 = 0, force2 = 0, stresslet1 = 0, stresslet2 = 0;
};

// Solves every mode and sums the moments. Throws std::invalid_argument if the data vectors
// differ in length or are all empty.
AxialMoments solve_axisymmetric(const Geometry& geometry, const BoundaryData& data);

}  // namespace squirmers::bispherical
