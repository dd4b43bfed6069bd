// Two-body resistance tensors of resistance.md §1 for an equal-sphere pair, units a = mu = 1.
//
// Sign convention: (F, L, S) = R . (u_inf - U, Omega_inf - Omega, E_inf), R symmetric
// positive definite. Sphere 1 at x1, sphere 2 at x2, r = x2 - x1, d = r/|r|; the scalars f
// must be those at s = |r|. Stresslets and strains are 5-vectors in the orthonormal basis of
// core/tensor.hpp.
#pragma once

#include <Eigen/Dense>

#include "squirmers/core/tensor.hpp"
#include "squirmers/core/types.hpp"
#include "squirmers/resistance/scalars.hpp"

namespace squirmers::resistance {

using Mat53 = Eigen::Matrix<double, 5, 3>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// All blocks [alpha][beta] (alpha, beta = 0 for sphere 1, 1 for sphere 2) with the
// prefactors a_A = 6pi, a_B = 4pi, a_C = 8pi, a_G = 4pi, a_H = 8pi, a_M = 20pi/3 included:
//   A[a][b]  3x3  F_a from (u_inf - U_b)          A_ij = X^A d_i d_j + Y^A (delta_ij - d_i d_j)
//   B[a][b]  3x3  L_a from (u_inf - U_b)          B_ij = Y^B eps_ijk d_k
//   C[a][b]  3x3  L_a from (Omega_inf - Omega_b)
//   G[a][b]  5x3  S_a from (u_inf - U_b)          G[p][k] = b_p : G_..k
//   H[a][b]  5x3  S_a from (Omega_inf - Omega_b)
//   M[a][b]  5x5  S_a from E_b                    M[p][q] = b_p : M : b_q
// The 11 scalars give the [0][0] blocks, the 12 scalars the [0][1] blocks, and sphere 2's
// blocks are sphere 1's with d -> -d ([1][1] from 11, [1][0] from 12): B and G change sign,
// A, C, H, M do not. The transposed couplings follow from §1: F_a from Omega_b is
// B[b][a]^T, F_a from E_b is G[b][a]^T, L_a from E_b is H[b][a]^T.
struct PairBlocks {
  core::Mat3 A[2][2], B[2][2], C[2][2];
  Mat53 G[2][2], H[2][2];
  Mat5 M[2][2];
};
PairBlocks pair_blocks(const core::Vec3& r, const Scalars& f);

// f with the isolated-sphere values removed (XA11, YA11, XC11, YC11, XM11, YM11, ZM11 minus 1):
// pair_blocks(r, pair_excess(f)).X[0][0] is what the pair adds to sphere 1's self block in
// the pairwise-additive assembly of resistance.md §4 (the [0][1] blocks are unchanged).
Scalars pair_excess(const Scalars& f);

// 12x12: rows (F1, L1, F2, L2), columns (u_inf - U1, Omega_inf - Omega1, u_inf - U2, Omega_inf - Omega2).
Eigen::Matrix<double, 12, 12> pair_matrix_12(const core::Vec3& r, const Scalars& f);
// 22x22: rows (F1, L1, F2, L2, S1, S2), columns (.. as above .., E1, E2); the leading 12x12
// block is pair_matrix_12. E1 = E2 = E_inf for a linear background flow.
Eigen::Matrix<double, 22, 22> pair_matrix_22(const core::Vec3& r, const Scalars& f);

}  // namespace squirmers::resistance
