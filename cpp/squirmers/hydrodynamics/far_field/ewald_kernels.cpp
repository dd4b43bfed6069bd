#include "squirmers/hydrodynamics/far_field/ewald_kernels.hpp"

#include <cmath>

#include "squirmers/hydrodynamics/far_field/ewald_mobility.hpp"

namespace squirmers::hydrodynamics {

using core::Vec3;

namespace {
// Index of (Ω, −E) entry (a, b), 0 ≤ a ≤ b < 8, in the terms: 6 + 8a − a(a − 1)/2 + b − a.
constexpr int upper8(int a, int b) { return 6 + a * 8 - a * (a - 1) / 2 + (b - a); }

constexpr double kR2 = 0.70710678118654752440, kR6 = 0.40824829046386301637;  // 1/√2, 1/√6
constexpr double kR12 = 0.28867513459481288225;                               // 1/√12

// Moments over the images of a scalar F (one row of RealImages::f): Σ F, Σ F d, Σ F dd
// (xx, yy, zz, xy, xz, yz), Σ F d_a w (one axis a), Σ F w_p w_q (upper triangle).
double moment0(const double* f, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += f[i];
  return s;
}
void moment1(const double* f, const RealImages& m, double out[3]) {
  double sx = 0.0, sy = 0.0, sz = 0.0;
  for (int i = 0; i < m.n; ++i) sx += f[i] * m.x[i], sy += f[i] * m.y[i], sz += f[i] * m.z[i];
  out[0] = sx, out[1] = sy, out[2] = sz;
}
void moment2(const double* f, const RealImages& m, double out[6]) {
  double s[6] = {};
  for (int i = 0; i < m.n; ++i) {
    const double x = m.x[i], y = m.y[i], z = m.z[i], fx = f[i] * x, fy = f[i] * y;
    s[0] += fx * x, s[1] += fy * y, s[2] += f[i] * z * z, s[3] += fx * y, s[4] += fx * z,
        s[5] += fy * z;
  }
  for (int e = 0; e < 6; ++e) out[e] = s[e];
}
void moment3(const double* f, const std::vector<double>& da, const RealImages& m, double out[5]) {
  const int c = m.capacity;
  const double* w = m.w.data();
  double s[5] = {};
  for (int i = 0; i < m.n; ++i) {
    const double fd = f[i] * da[i];
    for (int q = 0; q < 5; ++q) s[q] += fd * w[q * c + i];
  }
  for (int q = 0; q < 5; ++q) out[q] = s[q];
}
void moment4(const double* f, const RealImages& m, double out[15]) {
  // Rows p = 0, 1 (9 entries), then rows 2..4 (6): two loops of ≤ 9 accumulators.
  const int c = m.capacity;
  const double *w0 = m.w.data(), *w1 = w0 + c, *w2 = w1 + c, *w3 = w2 + c, *w4 = w3 + c;
  double s[9] = {}, u[6] = {};
  for (int i = 0; i < m.n; ++i) {
    const double f0 = f[i] * w0[i], f1 = f[i] * w1[i];
    s[0] += f0 * w0[i], s[1] += f0 * w1[i], s[2] += f0 * w2[i], s[3] += f0 * w3[i],
        s[4] += f0 * w4[i];
    s[5] += f1 * w1[i], s[6] += f1 * w2[i], s[7] += f1 * w3[i], s[8] += f1 * w4[i];
  }
  for (int i = 0; i < m.n; ++i) {
    const double f2 = f[i] * w2[i], f3 = f[i] * w3[i];
    u[0] += f2 * w2[i], u[1] += f2 * w3[i], u[2] += f2 * w4[i];
    u[3] += f3 * w3[i], u[4] += f3 * w4[i], u[5] += f[i] * w4[i] * w4[i];
  }
  for (int e = 0; e < 9; ++e) out[e] = s[e];
  for (int e = 0; e < 6; ++e) out[9 + e] = u[e];
}
}  // namespace

RadialScalars radial_scalars(const Jet& jet, double r) {
  // Along d = ẑ: b_q ẑ = 0, (0, 0, 2/√6), 0, (1/√2, 0, 0), (0, 1/√2, 0) and w = (0, 2/√6, 0,
  // 0, 0), so (rows/columns 0-2 U/F, 3-5 Ω/L, 6-10 −E/D):
  //   UF_xx = a1, UF_zz = a1 + a2; UL_yx = b; ΩL_xx = c1, ΩL_zz = c1 + c2;
  //   U_x(b4) = f1/√2, U_z(b2) = (2/√6)(f1 + f2); Ω_y(b4) = g/√2;
  //   E(b1, b1) = e1, E(b4, b4) = e1 + e2/2, E(b2, b2) = e1 + (2/3)(e2 + e3).
  const Mat11 m = operator_block_from_jet(jet, Vec3(0.0, 0.0, r));
  const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0);
  RadialScalars f;
  f[0] = m(0, 0);
  f[1] = m(2, 2) - m(0, 0);
  f[2] = m(1, 3);
  f[3] = m(3, 3);
  f[4] = m(5, 5) - m(3, 3);
  f[5] = s2 * m(0, 9);
  f[6] = 0.5 * s6 * m(2, 7) - f[5];
  f[7] = s2 * m(4, 9);
  f[8] = m(6, 6);
  f[9] = 2.0 * (m(9, 9) - f[8]);
  f[10] = 1.5 * (m(7, 7) - f[8]) - f[9];
  return f;
}

void add_real_images(RealImages& m, double* t) {
  // The single-image formulas (docs/ewald.md, "Method") with every scalar × monomial replaced by
  // its moment: UF = a1 I + a2 dd, ΩL = c1 I + c2 dd, Ω(b_q) = g d × b_q d (quadratic in d),
  // −E(b_p, b_q) = e1 δ + e2 (b_p d)·(b_q d) + e3 w_p w_q, v = b d,
  // U(b_q)_a = f1 (b_q d)_a + f2 d_a w_q; b_q d and the Gram matrix as in ewald_kernels.hpp.
  const int n = m.n, c = m.capacity;
  const double* f = m.f.data();
  // w_q = d·b_q d (core/tensor.hpp): ((xx − yy)/√2, (2zz − xx − yy)/√6, √2 xy, √2 xz, √2 yz).
  for (int i = 0; i < n; ++i) {
    const double x = m.x[i], y = m.y[i], z = m.z[i];
    m.w[i] = kR2 * (x * x - y * y);
    m.w[c + i] = kR6 * (2.0 * z * z - x * x - y * y);
    m.w[2 * c + i] = 2.0 * kR2 * x * y;
    m.w[3 * c + i] = 2.0 * kR2 * x * z;
    m.w[4 * c + i] = 2.0 * kR2 * y * z;
  }
  const double a1 = moment0(f, n), c1 = moment0(f + 3 * c, n), e1 = moment0(f + 8 * c, n);
  double b[3], f1[3], a2[6], c2[6], g[6], e2[6], f2[3][5], e3[15];
  moment1(f + 2 * c, m, b);
  moment1(f + 5 * c, m, f1);
  moment2(f + c, m, a2);
  moment2(f + 4 * c, m, c2);
  moment2(f + 7 * c, m, g);
  moment2(f + 9 * c, m, e2);
  moment3(f + 6 * c, m.x, m, f2[0]);
  moment3(f + 6 * c, m.y, m, f2[1]);
  moment3(f + 6 * c, m.z, m, f2[2]);
  moment4(f + 10 * c, m, e3);
  enum { XX, YY, ZZ, XY, XZ, YZ };
  t[0] += a1 + a2[XX], t[1] += a1 + a2[YY], t[2] += a1 + a2[ZZ];
  t[3] += a2[XY], t[4] += a2[XZ], t[5] += a2[YZ];
  t[6] += c1 + c2[XX], t[7] += c2[XY], t[8] += c2[XZ];
  t[14] += c1 + c2[YY], t[15] += c2[YZ], t[21] += c1 + c2[ZZ];
  // Ω(b_q)_a at upper8(a, 3 + q): d × b_q d for q = 0..4.
  t[9] += kR2 * g[YZ], t[16] += kR2 * g[XZ], t[22] -= 2.0 * kR2 * g[XY];
  t[10] += 3.0 * kR6 * g[YZ], t[17] -= 3.0 * kR6 * g[XZ];
  t[11] -= kR2 * g[XZ], t[18] += kR2 * g[YZ], t[24] += kR2 * (g[XX] - g[YY]);
  t[12] += kR2 * g[XY], t[19] += kR2 * (g[ZZ] - g[XX]), t[25] -= kR2 * g[YZ];
  t[13] += kR2 * (g[YY] - g[ZZ]), t[20] -= kR2 * g[XY], t[26] += kR2 * g[XZ];
  // −E(b_p, b_q), upper triangle row by row at 27..41 (diagonal 27, 32, 36, 39, 41).
  // (b_p d)·(b_q d), upper triangle row by row (quadratic in d: from the e2-weighted dd).
  const double sxy = e2[XX] + e2[YY];
  const double gram[15] = {0.5 * sxy,
                           kR12 * (e2[YY] - e2[XX]),
                           0.0,
                           0.5 * e2[XZ],
                           -0.5 * e2[YZ],
                           (sxy + 4.0 * e2[ZZ]) / 6.0,
                           -2.0 * kR12 * e2[XY],
                           kR12 * e2[XZ],
                           kR12 * e2[YZ],
                           0.5 * sxy,
                           0.5 * e2[YZ],
                           0.5 * e2[XZ],
                           0.5 * (e2[ZZ] + e2[XX]),
                           0.5 * e2[XY],
                           0.5 * (e2[ZZ] + e2[YY])};
  for (int e = 0; e < 15; ++e) t[27 + e] += gram[e] + e3[e];
  t[27] += e1, t[32] += e1, t[36] += e1, t[39] += e1, t[41] += e1;
  t[kEvenTerms + 0] += b[0], t[kEvenTerms + 1] += b[1], t[kEvenTerms + 2] += b[2];
  // U(b_q)_a at 45 + 5a + q: f1 (b_q d)_a + f2 d_a w_q.
  const double bd[3][5] = {{kR2 * f1[0], -kR6 * f1[0], kR2 * f1[1], kR2 * f1[2], 0.0},
                           {-kR2 * f1[1], -kR6 * f1[1], kR2 * f1[0], 0.0, kR2 * f1[2]},
                           {0.0, 2.0 * kR6 * f1[2], 0.0, kR2 * f1[0], kR2 * f1[1]}};
  for (int a = 0; a < 3; ++a)
    for (int q = 0; q < 5; ++q) t[kEvenTerms + 3 + 5 * a + q] += bd[a][q] + f2[a][q];
}

Mat11 block_from_terms(const double* t) {
  Mat11 m;
  m(0, 0) = t[0];
  m(1, 1) = t[1];
  m(2, 2) = t[2];
  m(0, 1) = m(1, 0) = t[3];
  m(0, 2) = m(2, 0) = t[4];
  m(1, 2) = m(2, 1) = t[5];
  for (int a = 0; a < 8; ++a)
    for (int b = a; b < 8; ++b) m(3 + a, 3 + b) = m(3 + b, 3 + a) = t[upper8(a, b)];
  // UL = ΩF = [v]×; U(D) and −E(F) = −U(D)ᵀ.
  const double* v = t + kEvenTerms;
  Eigen::Matrix3d vx;
  vx << 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0;
  m.block<3, 3>(0, 3) = vx;
  m.block<3, 3>(3, 0) = vx;
  for (int a = 0; a < 3; ++a)
    for (int q = 0; q < 5; ++q) {
      m(a, 6 + q) = v[3 + 5 * a + q];
      m(6 + q, a) = -v[3 + 5 * a + q];
    }
  return m;
}

void scatter_pair_terms(const double* terms, int i, int j, Eigen::MatrixXd& m) {
  const Mat11 b = block_from_terms(terms);
  m.block<kGrand, kGrand>(kGrand * i, kGrand * j) = b;
  m.block<kGrand, kGrand>(kGrand * j, kGrand * i) = b.transpose();
}

void reciprocal_terms(const Vec3& k, double g, double* even, double* odd) {
  // T = g τ P τ^H with τ = [α_F I; i Q], Q = [½[k]×; α_E (b_q k)ᵀ] (docs/ewald.md), so over
  // ±k: even 2 Re T = 2g [α_F² P, 0; 0, Q P Qᵀ], odd −2 Im T (the sin k·x coefficient) of
  // the U rows = 2g α_F P Qᵀ; with [k]× P = [k]×, ¼[k]×[k]×ᵀ = ¼(k² I − kkᵀ):
  //   UU = 2g α_F² P,  ΩΩ = (g/2)(k² I − kkᵀ),  Ω(b_q) = g α_E k × (b_q k),
  //   E(b_p, b_q) = 2g α_E² (b_p k)ᵀ P (b_q k),  v = −g k,  U(b_q) = 2g α_F α_E P b_q k.
  // UL = ΩF carries no α_F, as in the real-space operator (fts_operator_blocks.hpp: ∇×∇²G = 0,
  // so the factor is 1 for r > 0, and real and reciprocal parts must use the same operator).
  const double k2 = k.squaredNorm(), af = 1.0 - k2 / 6.0, ae = 1.0 - k2 / 10.0;
  const auto& basis = core::vec5_basis();
  Vec3 bk[5];
  double w[5];
  for (int q = 0; q < 5; ++q) {
    bk[q] = basis[q] * k;
    w[q] = k.dot(bk[q]);
  }
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - k * k.transpose() / k2;
  const Eigen::Matrix3d uu = 2.0 * g * af * af * P;
  even[0] = uu(0, 0);
  even[1] = uu(1, 1);
  even[2] = uu(2, 2);
  even[3] = uu(0, 1);
  even[4] = uu(0, 2);
  even[5] = uu(1, 2);
  for (int a = 0; a < 3; ++a)
    for (int c = a; c < 3; ++c) even[upper8(a, c)] = 0.5 * g * ((a == c ? k2 : 0.0) - k[a] * k[c]);
  for (int q = 0; q < 5; ++q) {
    const Vec3 kb = g * ae * k.cross(bk[q]);
    for (int a = 0; a < 3; ++a) even[upper8(a, 3 + q)] = kb[a];
    for (int p = 0; p <= q; ++p)
      even[upper8(3 + p, 3 + q)] = 2.0 * g * ae * ae * (bk[p].dot(bk[q]) - w[p] * w[q] / k2);
  }
  for (int a = 0; a < 3; ++a) odd[a] = -g * k[a];
  for (int q = 0; q < 5; ++q) {
    const Vec3 pb = 2.0 * g * af * ae * (P * bk[q]);
    for (int a = 0; a < 3; ++a) odd[3 + 5 * a + q] = pb[a];
  }
}

}  // namespace squirmers::hydrodynamics
