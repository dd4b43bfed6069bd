#include "squirmers/resistance/pair_matrix.hpp"

#include <cmath>

#include "squirmers/core/errors.hpp"

namespace squirmers::resistance {

using core::Mat3;
using core::Vec3;

namespace {

// Blocks for one (alpha, beta) with direction d and the (X, Y, Z) scalars of that pair.
struct Scal {
  double xa, ya, yb, xc, yc, xg, yg, yh, xm, ym, zm;
};

Mat3 epsilon_dot(const Vec3& d) {  // (eps . d)_ij = eps_ijk d_k
  Mat3 e;
  e << 0, d(2), -d(1), -d(2), 0, d(0), d(1), -d(0), 0;
  return e;
}

void fill(const Vec3& d, const Scal& k, Mat3& A, Mat3& B, Mat3& C, Mat53& G, Mat53& H, Mat5& M) {
  const double pi = M_PI;
  const Mat3 dd = d * d.transpose(), I = Mat3::Identity(), P = I - dd;
  A = 6 * pi * (k.xa * dd + k.ya * P);
  B = 4 * pi * k.yb * epsilon_dot(d);
  C = 8 * pi * (k.xc * dd + k.yc * P);
  for (int c = 0; c < 3; ++c) {
    const Vec3 e = Vec3::Unit(c);
    // G_ijc = X^G (d_i d_j - delta_ij/3) d_c + Y^G (d_i delta_jc + d_j delta_ic - 2 d_i d_j d_c)
    const Mat3 g = k.xg * (dd - I / 3) * d(c) +
                   k.yg * (d * e.transpose() + e * d.transpose() - 2 * dd * d(c));
    G.col(c) = 4 * pi * core::to_vec5(g);
    // H_ijc = Y^H (eps_icl d_l d_j + eps_jcl d_l d_i); eps_icl d_l = (e_c x d)_i
    const Vec3 w = e.cross(d);
    H.col(c) = 8 * pi * k.yh * core::to_vec5(w * d.transpose() + d * w.transpose());
  }
  // M:E for symmetric traceless E, with q = d.E.d and v = E.d (resistance.md §1):
  //   d0:E = (3/2)(dd - I/3) q,  d1:E = d v^T + v d^T - 2 dd q,
  //   d2:E = E + (I q)/2 - d v^T - v d^T + (dd q)/2.
  const auto& basis = core::vec5_basis();
  for (int q = 0; q < 5; ++q) {
    const Mat3& E = basis[q];
    const double dEd = d.dot(E * d);
    const Vec3 v = E * d;
    const Mat3 dv = d * v.transpose() + v * d.transpose();
    const Mat3 m = k.xm * 1.5 * (dd - I / 3) * dEd + k.ym * (dv - 2 * dd * dEd) +
                   k.zm * (E + 0.5 * I * dEd - dv + 0.5 * dd * dEd);
    M.col(q) = (20 * pi / 3) * core::to_vec5(m);
  }
}

}  // namespace

PairBlocks pair_blocks(const Vec3& r, const Scalars& f) {
  for (int c = 0; c < 3; ++c) core::require_finite("r (separation vector)", r(c));
  const double norm = r.norm();
  if (!(norm > 0)) throw std::invalid_argument("r (separation vector) must be non-zero, got 0");
  const Vec3 d = r / norm;
  const Scal self{f[XA11], f[YA11], f[YB11], f[XC11], f[YC11], f[XG11],
                  f[YG11], f[YH11], f[XM11], f[YM11], f[ZM11]};
  const Scal other{f[XA12], f[YA12], f[YB12], f[XC12], f[YC12], f[XG12],
                   f[YG12], f[YH12], f[XM12], f[YM12], f[ZM12]};
  PairBlocks b;
  fill(d, self, b.A[0][0], b.B[0][0], b.C[0][0], b.G[0][0], b.H[0][0], b.M[0][0]);
  fill(d, other, b.A[0][1], b.B[0][1], b.C[0][1], b.G[0][1], b.H[0][1], b.M[0][1]);
  // Sphere 2 sees the pair along -d: B (one d) and G (odd in d) change sign, A, C, H, M
  // (even in d) do not.
  for (int c = 0; c < 2; ++c) {
    b.A[1][1 - c] = b.A[0][c];
    b.B[1][1 - c] = -b.B[0][c];
    b.C[1][1 - c] = b.C[0][c];
    b.G[1][1 - c] = -b.G[0][c];
    b.H[1][1 - c] = b.H[0][c];
    b.M[1][1 - c] = b.M[0][c];
  }
  return b;
}

Scalars pair_excess(const Scalars& f) {
  Scalars e = f;
  for (int i : {XA11, YA11, XC11, YC11, XM11, YM11, ZM11}) e[i] -= 1;
  return e;
}

Eigen::Matrix<double, 22, 22> pair_matrix_22(const Vec3& r, const Scalars& f) {
  const PairBlocks b = pair_blocks(r, f);
  Eigen::Matrix<double, 22, 22> R;
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      const int fa = 6 * a, la = 6 * a + 3, ua = 6 * c, wa = 6 * c + 3;  // F/L rows, U/Omega cols
      const int sa = 12 + 5 * a, ec = 12 + 5 * c;                         // S rows, E cols
      R.block<3, 3>(fa, ua) = b.A[a][c];
      R.block<3, 3>(fa, wa) = b.B[c][a].transpose();
      R.block<3, 3>(la, ua) = b.B[a][c];
      R.block<3, 3>(la, wa) = b.C[a][c];
      R.block<3, 5>(fa, ec) = b.G[c][a].transpose();
      R.block<3, 5>(la, ec) = b.H[c][a].transpose();
      R.block<5, 3>(sa, ua) = b.G[a][c];
      R.block<5, 3>(sa, wa) = b.H[a][c];
      R.block<5, 5>(sa, ec) = b.M[a][c];
    }
  return R;
}

Eigen::Matrix<double, 12, 12> pair_matrix_12(const Vec3& r, const Scalars& f) {
  return pair_matrix_22(r, f).topLeftCorner<12, 12>();
}

}  // namespace squirmers::resistance
