// The FTS Rotne–Prager blocks (far_field_mobility.hpp) written as differential operators on
// one scalar radial function, so that the same formulas give the unbounded kernel, the
// Ewald real-space (screened) kernel and, with ∂ → ik, the reciprocal-space kernel
// (ewald_mobility.hpp). Units a = μ = 1.
// The Stokeslet is G = (1/8π)(δ∇² − ∂∂) h with h = r (Ĝ = (I − k̂k̂)/k², ĥ = −8π/k⁴); the
// multipole sources and Faxén targets are polynomials in ∇, so each block is an operator on
// one of H_0 = h, H_A = (1 + ∇²/6)² h, H_B = (1 + ∇²/6)(1 + ∇²/10) h, H_C = (1 + ∇²/10) h,
// H_E = (1 + ∇²/10)² h (with h = r, term by term the closed forms of far_field_mobility.cpp:
// tested). The sources, the targets and the eight block formulas: docs/dynamics.md, "Ewald
// summation (periodic box)", "The blocks as operators".
#pragma once

#include <array>
#include <complex>

#include "squirmers/hydrodynamics/far_field/far_field_mobility.hpp"

namespace squirmers::hydrodynamics {

// Derivatives of one radial function H at one point: ∂H up to 4th order, ∇²H and its
// derivatives up to 2nd order, ∇⁴H. S = double (real space) or std::complex<double>
// (a plane wave e^{ik·x}, without its phase).
template <class S>
struct RadialDerivatives {
  S d1[3], d2[3][3], d3[3][3][3], d4[3][3][3][3];
  S lap, lap1[3], lap2[3][3], laplap;
};

// Which derivatives fts_operator_block reads, per radial function (H_0, H_A, H_B, H_C, H_E):
// real space fills only these.
enum RadialNeed : unsigned { kLap = 1, kLap1 = 2, kLap2 = 4, kLapLap = 8, kD2 = 16, kD3 = 32, kD4 = 64 };
inline constexpr unsigned kRadialNeeds[5] = {kLap1 | kLap2 | kLapLap, kLap | kD2, kLap1 | kD3, kLap2,
                                             kLap2 | kD4};

// Real space: x the point, dm[m] = D^m H (m = 1..4), ldm[m] = D^m ∇²H (m = 1, 2); only the
// derivatives in need are filled.
inline void fill_real(RadialDerivatives<double>& t, const core::Vec3& x, const double dm[5],
                      const double ldm[3], unsigned need) {
  const auto del = [](int i, int j) { return i == j ? 1.0 : 0.0; };
  const double r2 = x.squaredNorm();
  t.lap = r2 * dm[2] + 3.0 * dm[1];
  t.laplap = r2 * ldm[2] + 3.0 * ldm[1];
  for (int i = 0; i < 3; ++i) {
    t.d1[i] = x[i] * dm[1];
    t.lap1[i] = x[i] * ldm[1];
    for (int j = 0; j < 3; ++j) {
      if (need & kD2) t.d2[i][j] = del(i, j) * dm[1] + x[i] * x[j] * dm[2];
      if (need & kLap2) t.lap2[i][j] = del(i, j) * ldm[1] + x[i] * x[j] * ldm[2];
      for (int k = 0; k < 3; ++k) {
        if (need & kD3)
          t.d3[i][j][k] = (del(i, j) * x[k] + del(i, k) * x[j] + del(j, k) * x[i]) * dm[2] +
                          x[i] * x[j] * x[k] * dm[3];
        if (!(need & kD4)) continue;
        for (int l = 0; l < 3; ++l)
          t.d4[i][j][k][l] =
              (del(i, j) * del(k, l) + del(i, k) * del(j, l) + del(i, l) * del(j, k)) * dm[2] +
              (del(i, j) * x[k] * x[l] + del(i, k) * x[j] * x[l] + del(i, l) * x[j] * x[k] +
               del(j, k) * x[i] * x[l] + del(j, l) * x[i] * x[k] + del(k, l) * x[i] * x[j]) *
                  dm[3] +
              x[i] * x[j] * x[k] * x[l] * dm[4];
      }
    }
  }
}

// Reciprocal space: ∂ → ik on the amplitude hk = Ĥ(k).
inline void fill_fourier(RadialDerivatives<std::complex<double>>& t, const core::Vec3& k,
                         double hk) {
  using C = std::complex<double>;
  const C ik[3] = {C(0, k[0]), C(0, k[1]), C(0, k[2])};
  const double k2 = k.squaredNorm();
  t.lap = -k2 * hk;
  t.laplap = k2 * k2 * hk;
  for (int i = 0; i < 3; ++i) {  // one order at a time: each uses the previous one whole
    t.d1[i] = ik[i] * hk;
    t.lap1[i] = -k2 * t.d1[i];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      t.d2[i][j] = ik[i] * t.d1[j];
      t.lap2[i][j] = -k2 * t.d2[i][j];
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 3; ++l) t.d3[i][j][l] = ik[i] * t.d2[j][l];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 3; ++l)
        for (int m = 0; m < 3; ++m) t.d4[i][j][l][m] = ik[i] * t.d3[j][l][m];
}

// The 11 × 11 block (rows U, Ω, −E of the target; columns F, L, D of the source) from the
// derivatives of H_0, H_A, H_B, H_C, H_E (in that order).
template <class S>
Eigen::Matrix<S, kGrand, kGrand> fts_operator_block(const RadialDerivatives<S>* h) {
  const auto& h0 = h[0];
  const auto& hA = h[1];
  const auto& hB = h[2];
  const auto& hC = h[3];
  const auto& hE = h[4];
  const double c = 1.0 / (8.0 * M_PI);
  const auto eps = [](int i, int j, int k) {
    return 0.5 * (i - j) * (j - k) * (k - i);  // Levi-Civita for indices in {0, 1, 2}
  };
  static const std::array<core::Mat3, 5> basis = [] {
    std::array<core::Mat3, 5> b;
    for (int q = 0; q < 5; ++q) b[q] = from_vec5(Vec5::Unit(q));
    return b;
  }();
  Eigen::Matrix<S, kGrand, kGrand> m;
  m.setZero();
  for (int i = 0; i < 3; ++i)
    for (int l = 0; l < 3; ++l) {
      m(i, l) = c * ((i == l ? hA.lap : S(0)) - hA.d2[i][l]);
      S rot = S(0);
      for (int a = 0; a < 3; ++a) rot += eps(i, a, l) * h0.lap1[a];
      m(i, 3 + l) = m(3 + i, l) = 0.5 * c * rot;
      m(3 + i, 3 + l) = 0.25 * c * (h0.lap2[i][l] - (i == l ? h0.laplap : S(0)));
    }
  // Columns of D: the basis tensors b_q of core/tensor.hpp.
  for (int q = 0; q < 5; ++q) {
    const core::Mat3& D = basis[q];
    for (int i = 0; i < 3; ++i) {
      S u = S(0), w = S(0);
      for (int k = 0; k < 3; ++k) {
        u += hB.lap1[k] * D(i, k);
        for (int l = 0; l < 3; ++l) u -= hB.d3[i][l][k] * D(l, k);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) w += eps(i, a, b) * hC.lap2[a][k] * D(b, k);
      }
      m(i, 6 + q) = -c * u;
      m(3 + i, 6 + q) = -0.5 * c * w;
    }
    // Rows b_q : (−E) of the targets' strain from F and L.
    S e_f[3] = {S(0), S(0), S(0)}, e_l[3] = {S(0), S(0), S(0)};
    const core::Mat3& B = D;  // target basis tensor (symmetric: b_q : sym X = b_q : X)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (B(i, j) == 0.0) continue;
        for (int l = 0; l < 3; ++l) {
          // −E(F)_ij F_l coefficient.
          e_f[l] += B(i, j) * c * (0.5 * ((i == l ? hB.lap1[j] : S(0)) + (j == l ? hB.lap1[i] : S(0))) -
                                   hB.d3[i][j][l]);
          S el = S(0);
          for (int a = 0; a < 3; ++a) el += eps(i, a, l) * hC.lap2[a][j];
          e_l[l] += B(i, j) * 0.5 * c * el;
        }
      }
    for (int l = 0; l < 3; ++l) {
      m(6 + q, l) = e_f[l];
      m(6 + q, 3 + l) = e_l[l];
    }
  }
  for (int p = 0; p < 5; ++p) {
    const core::Mat3& B = basis[p];
    for (int q = 0; q < 5; ++q) {
      const core::Mat3& D = basis[q];
      S e = S(0);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          if (B(i, j) == 0.0) continue;
          for (int k = 0; k < 3; ++k) {
            e += B(i, j) * hE.lap2[j][k] * D(i, k);
            for (int l = 0; l < 3; ++l) e -= B(i, j) * hE.d4[i][j][l][k] * D(l, k);
          }
        }
      m(6 + p, 6 + q) = -c * e;
    }
  }
  return m;
}

}  // namespace squirmers::hydrodynamics
