// The pairwise-additive FTS far-field grand mobility M∞ of Stokesian dynamics (Durlofsky,
// Brady & Bossis 1987, J. Fluid Mech. 180, 21, appendix; Kim & Karrila 1991 ch. 7–8), at the
// Rotne–Prager level: each particle's force F, torque L and force dipole D (the multipole
// fields of a sphere with their a²/6 and a²/10 corrections) seen by the others through
// Faxén's laws. Units a = μ = 1. Per particle, 11 generalised forces and velocities
// (core/tensor.hpp 5-vector basis):
//     (F, L, D = −S) ↦ (U*, Ω*, −E∞),
// F, L the force and torque the particle exerts on the fluid (= the external force and
// torque of the force balance), S its stresslet (the bulk-stress stresslet of model.md §7).
// The inverse, (U*, Ω*, −E∞) ↦ (F, L, −S), is the grand resistance [[R, R_SUᵀ], [R_SU, R_SE]]
// in the JO signs of pair_blocks.hpp (grand_pair.hpp). Self blocks I/6π, I/8π, I/(20π/3).
// The fields, the closed-form blocks and the proof of the signs: docs/dynamics.md, "The
// far-field mobility M∞".
#pragma once

#include "squirmers/core/tensor.hpp"
#include "squirmers/box/neighbours.hpp"

namespace squirmers::hydrodynamics {

// Symmetric traceless tensors as 5-vectors (core/tensor.hpp).
using core::from_vec5;
using core::Mat5;
using core::RowMatX5;
using core::to_vec5;
using core::Vec5;

inline constexpr int kGrand = 11;  // generalised components per particle: (3, 3, 5)
using Mat11 = Eigen::Matrix<double, kGrand, kGrand>;
using Mat22 = Eigen::Matrix<double, 2 * kGrand, 2 * kGrand>;

// Self block diag(I/6π, I/8π, I/(20π/3)).
Mat11 far_mobility_self();

// M(i, j): velocities of target i from the generalised force of source j, x = x_i − x_j.
Mat11 far_mobility_cross(const core::Vec3& x);

// Dense M∞ (11N × 11N, particle k at rows 11k..11k+10) over the listed pairs (each pair
// adds M(i, j) and M(j, i); box::find_pairs with no cutoff lists every minimum image).
void assemble_far_mobility(int n, const box::PairList& pairs, Eigen::MatrixXd& m);

// M∞ of an isolated pair, particle 2 at x2 − x1 = r d (22 × 22).
Mat22 far_mobility_pair(const core::Vec3& r_d);

}  // namespace squirmers::hydrodynamics
