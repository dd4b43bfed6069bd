// Lean kernels of the fast Ewald sum (fast_ewald.hpp): one 11 × 11 FTS block of the
// Rotne–Prager far-field mobility (far_field_mobility.hpp layout: rows U, Ω, −E of the
// target, columns F, L, D of the source) as 60 numbers, its real-space image from 11 scalar
// functions of r, and its reciprocal-space term from one wave vector. Units a = μ = 1.
// By isotropy a cross block K(x), x = x_i − x_j = r d, is set by eleven scalars of r
// (a1, a2, b, c1, c2, f1, f2, g, e1, e2, e3; e.g. UF = a1 I + a2 dd), and K = S + A with S
// symmetric and even in x (42 numbers), A antisymmetric and odd (18): the 60 "terms".
// Reciprocal space (Hasimoto 1959; Beenakker 1986 J. Chem. Phys. 85, 1581; Brady et al.
// 1988 J. Fluid Mech. 195, 257): T(k) = g τ P τ^H, g = φ(k)/(V k²), summed over ±k as
//   M(x) = Σ_{k in a half space} [E(k) cos k·x + O(k) sin k·x]   (E: 42 terms, O: 18).
// The form of a block, φ, τ and the UL = ΩF exception: docs/ewald.md, "Method".
#pragma once

#include <array>
#include <vector>

#include "squirmers/hydrodynamics/far_field/far_field_mobility.hpp"
#include "squirmers/hydrodynamics/far_field/radial_jet.hpp"

namespace squirmers::hydrodynamics {

inline constexpr int kEvenTerms = 42;  // S: UU (6), then the (Ω, −E) 8 × 8 upper triangle (36)
inline constexpr int kOddTerms = 18;   // A: the rotlet vector v (3), then U(D) (3 × 5, row-major)
inline constexpr int kPairTerms = kEvenTerms + kOddTerms;
using PairTerms = std::array<double, kPairTerms>;

inline constexpr int kRadialScalars = 11;  // a1, a2, b, c1, c2, f1, f2, g, e1, e2, e3
using RadialScalars = std::array<double, kRadialScalars>;

// The eleven scalars of the block operator_block_from_jet(jet, r ẑ) (ewald_mobility.hpp)
// for the radial jet g = Dh at r > 0: unbounded_jet(r) gives far_mobility_cross, the
// screened_jet(ξ, r) the Ewald real-space kernel. Read off the block along ẑ.
RadialScalars radial_scalars(const Jet& jet, double r);

// The 11 × 11 block of the 60 terms (both triangles: S + A).
Mat11 block_from_terms(const double* terms);

// Writes the block of terms at (11i, 11j) of m and its transpose at (11j, 11i).
void scatter_pair_terms(const double* terms, int i, int j, Eigen::MatrixXd& m);

// The even (E, 42) and odd (O, 18) terms of one wave vector k ≠ 0 with weight
// g = φ(k)/(V k²) (above).
void reciprocal_terms(const core::Vec3& k, double g, double* even, double* odd);

// Real-space images of one pair, structure of arrays: unit directions (x, y, z) and the
// eleven scalars (f[s · capacity + i], radial_scalars layout) of images i < n; r is the
// caller's scratch (the distances), w add_real_images' (w_q = d·b_q d, w[q · capacity + i]).
struct RealImages {
  explicit RealImages(int capacity)
      : capacity(capacity),
        x(capacity),
        y(capacity),
        z(capacity),
        r(capacity),
        f(kRadialScalars * capacity),
        w(5 * capacity) {}
  int n = 0, capacity;
  std::vector<double> x, y, z, r, f, w;
};

// Adds the images' terms to t (and fills images.w). Each term is linear in (scalar ×
// monomial of d), so the sums over images of those products (the moments) are formed first,
// in short loops with their accumulators in registers, and the terms from them once
// (ewald_kernels.cpp).
void add_real_images(RealImages& images, double* t);

}  // namespace squirmers::hydrodynamics
