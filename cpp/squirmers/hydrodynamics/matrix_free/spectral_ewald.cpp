#include "squirmers/hydrodynamics/matrix_free/spectral_ewald.hpp"

#include <cmath>
#include <stdexcept>

#include "squirmers/core/errors.hpp"
#include "squirmers/core/tensor.hpp"
#include "squirmers/hydrodynamics/far_field/far_field_mobility.hpp"

namespace squirmers::hydrodynamics {

using core::Vec3;
using Complex = RealFft3d::Complex;

namespace {
// The smallest n ≥ lo, n a multiple of `step`, with no prime factor above 5 (kissfft's
// radices).
int fft_size(double lo, int step) {
  for (int n = step * static_cast<int>(std::ceil(lo / step));; n += step) {
    int m = n;
    for (int p : {2, 3, 5})
      while (m % p == 0) m /= p;
    if (m == 1) return n;
  }
}
// Fixed-size 11-vector at p.
using Vec11 = Eigen::Matrix<double, kGrand, 1>;
// k × z for real k and complex z (Eigen's cross() conjugates complex results).
Eigen::Vector3cd cross(const Vec3& k, const Eigen::Vector3cd& z) {
  return {k.y() * z.z() - k.z() * z.y(), k.z() * z.x() - k.x() * z.z(), k.x() * z.y() - k.y() * z.x()};
}
}  // namespace

SpectralEwaldGrid spectral_ewald_grid(double xi, double k_cut, const EwaldLattice& lattice,
                                      double width, double shape, double oversampling) {
  core::require_greater("spectral Ewald xi", xi, 0.0);
  core::require_greater("spectral Ewald k_cut", k_cut, 0.0);
  core::require_greater("spectral Ewald width", width, 0.0);
  core::require_greater("spectral Ewald shape", shape, 0.0);
  core::require_in("spectral Ewald oversampling", oversampling, 1.0, 4.0);
  SpectralEwaldGrid g{};
  g.k_cut = k_cut;
  // Every |k| < oversampling × k_cut has |m_a| = |k·a_a|/2π < n_a/2 − 1 (not Nyquist).
  for (int a = 0; a < 3; ++a)
    g.n[a] = fft_size(oversampling * k_cut * lattice.basis().row(a).norm() / M_PI + 2.0, a == 2 ? 4 : 2);
  const double h = std::cbrt(lattice.volume() / (static_cast<double>(g.n[0]) * g.n[1] * g.n[2]));
  g.sigma = width * h;
  g.cut = shape * g.sigma;
  // Along axis a the ball |x| ≤ cut spans |Δu_a| ≤ cut |b_a|/2π (b the reciprocal rows), i.e.
  // R_a = cut |b_a| n_a/2π grid points either side: at most ⌊2R_a⌋ + 1 points.
  for (int a = 0; a < 3; ++a)
    g.support[a] = 1 + static_cast<int>(std::floor(2.0 * g.cut * lattice.reciprocal().row(a).norm() * g.n[a] / (2 * M_PI)));
  return g;
}

SpectralEwald::SpectralEwald(double xi, const EwaldLattice& lattice, const SpectralEwaldGrid& grid)
    : xi_(xi), lattice_(lattice), grid_(grid), fft_(grid.n[0], grid.n[1], grid.n[2], kGrand) {
  const int n0 = grid.n[0], n1 = grid.n[1], n2 = grid.n[2], h2 = fft_.half();
  const core::Mat3& b = lattice_.reciprocal();
  const double s2 = grid.sigma * grid.sigma, q = 1.0 / (4.0 * xi * xi);
  mode_k_.assign(4 * fft_.modes(), 0.0);
  long idx = 0;
  for (int m0 = 0; m0 < n0; ++m0)
    for (int m1 = 0; m1 < n1; ++m1)
      for (int m2 = 0; m2 < h2; ++m2, ++idx) {
        const int s0 = m0 <= n0 / 2 ? m0 : m0 - n0, s1 = m1 <= n1 / 2 ? m1 : m1 - n1;
        const Vec3 k = (s0 * b.row(0) + s1 * b.row(1) + m2 * b.row(2)).transpose();
        double* out = &mode_k_[4 * idx];
        out[0] = k.x(), out[1] = k.y(), out[2] = k.z();
        const bool nyquist = 2 * m0 == n0 || 2 * m1 == n1 || 2 * m2 == n2;
        const double k2 = k.squaredNorm();
        // φ e^{s²k²}/k² (the 1/V of g cancels the V of the transforms, header step 3).
        out[3] = (nyquist || k2 == 0.0 || k2 >= grid.k_cut * grid.k_cut) ? 0.0 : (1.0 + k2 * q) * std::exp(-k2 * q + s2 * k2) / k2;
      }
  field_.assign(kGrand * fft_.points(), 0.0);
  spectrum_.assign(kGrand * fft_.modes(), Complex(0.0, 0.0));
}

void SpectralEwald::set_positions(box::ConstRefX3 x) {
  n_ = static_cast<int>(x.rows());
  const int* P = grid_.support;
  const int stencil = P[0] * P[1] * P[2];
  corner_.resize(3 * n_);
  weight_.resize(static_cast<size_t>(stencil) * n_);
  const core::Mat3& a = lattice_.basis();
  const core::Mat3 metric = a * a.transpose();  // |Δx|² = Δuᵀ (A Aᵀ) Δu
  const double s2 = grid_.sigma * grid_.sigma;
  const double norm = std::pow(2.0 * M_PI * s2, -1.5);
  std::vector<double> du[3], e1[3], cross01(P[0] * P[1]), cross02(P[0] * P[2]), cross12(P[1] * P[2]);
  for (int ax = 0; ax < 3; ++ax) du[ax].resize(P[ax]), e1[ax].resize(P[ax]);
  const auto cross_table = [&](int p, int q, std::vector<double>& t) {
    const double c = metric(p, q) / s2;  // e^{−2 G_pq Δu_p Δu_q / 2s²}
    for (int i = 0; i < P[p]; ++i)
      for (int j = 0; j < P[q]; ++j) t[i * P[q] + j] = c == 0.0 ? 1.0 : std::exp(-c * du[p][i] * du[q][j]);
  };
  for (int j = 0; j < n_; ++j) {
    Vec3 u;
    lattice_.reduce(x.row(j).transpose(), &u);
    for (int ax = 0; ax < 3; ++ax) {
      const double t = u[ax] * grid_.n[ax];
      const double reach = grid_.cut * lattice_.reciprocal().row(ax).norm() * grid_.n[ax] / (2 * M_PI);
      const int c = static_cast<int>(std::ceil(t - reach));
      corner_[3 * j + ax] = c;
      for (int i = 0; i < P[ax]; ++i) {
        du[ax][i] = (c + i - t) / grid_.n[ax];
        e1[ax][i] = std::exp(-0.5 * metric(ax, ax) * du[ax][i] * du[ax][i] / s2);
      }
    }
    cross_table(0, 1, cross01);
    cross_table(0, 2, cross02);
    cross_table(1, 2, cross12);
    double* w = &weight_[static_cast<size_t>(stencil) * j];
    for (int i0 = 0; i0 < P[0]; ++i0)
      for (int i1 = 0; i1 < P[1]; ++i1) {
        const double w01 = norm * e1[0][i0] * e1[1][i1] * cross01[i0 * P[1] + i1];
        for (int i2 = 0; i2 < P[2]; ++i2)
          *w++ = w01 * e1[2][i2] * cross02[i0 * P[2] + i2] * cross12[i1 * P[2] + i2];
      }
  }
}

void SpectralEwald::apply(const Eigen::VectorXd& v, Eigen::VectorXd& y) {
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
  const int* P = grid_.support;
  const int stencil = P[0] * P[1] * P[2];
  std::vector<int> id0(P[0]), id1(P[1]), id2(P[2]);
  const auto wrap_indices = [&](int j) {
    const auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    for (int i = 0; i < P[0]; ++i) id0[i] = wrap(corner_[3 * j] + i, n0);
    for (int i = 0; i < P[1]; ++i) id1[i] = wrap(corner_[3 * j + 1] + i, n1);
    for (int i = 0; i < P[2]; ++i) id2[i] = wrap(corner_[3 * j + 2] + i, n2);
  };
  // 1. Spread.
  std::fill(field_.begin(), field_.end(), 0.0);
  for (int j = 0; j < n_; ++j) {
    wrap_indices(j);
    const Vec11 s = v.segment<kGrand>(kGrand * j);
    const double* w = &weight_[static_cast<size_t>(stencil) * j];
    for (int i0 = 0; i0 < P[0]; ++i0)
      for (int i1 = 0; i1 < P[1]; ++i1) {
        double* row = field_.data() + kGrand * (static_cast<long>(id0[i0]) * n1 + id1[i1]) * n2;
        for (int i2 = 0; i2 < P[2]; ++i2) Eigen::Map<Vec11>(row + kGrand * id2[i2]) += *w++ * s;
      }
  }
  // 2. Forward transforms.
  const long modes = fft_.modes();
  fft_.forward(field_.data(), spectrum_.data());
  // 3. Per mode: f = g̃ P τ^H ŝ, ŷ = τ f (+ the UL/ΩF correction), in place.
  const Complex I(0.0, 1.0);
  const auto& basis = core::vec5_basis();
  for (long q = 0; q < modes; ++q) {
    const double* km = &mode_k_[4 * q];
    const double g = km[3];
    Complex* s = spectrum_.data() + q;
    if (g == 0.0) {
      for (int c = 0; c < kGrand; ++c) s[c * modes] = 0.0;
      continue;
    }
    const Eigen::Vector3d k(km[0], km[1], km[2]);
    const double k2 = k.squaredNorm(), af = 1.0 - k2 / 6.0, ae = 1.0 - k2 / 10.0;
    const Eigen::Vector3cd F(s[0], s[modes], s[2 * modes]), L(s[3 * modes], s[4 * modes], s[5 * modes]);
    Eigen::Vector3cd Dk = Eigen::Vector3cd::Zero();
    Vec3 bk[5];
    for (int p = 0; p < 5; ++p) {
      bk[p] = basis[p] * k;
      Dk += s[(6 + p) * modes] * bk[p].cast<Complex>();  // D k = Σ_q D_q b_q k
    }
    const Eigen::Vector3cd kc = k.cast<Complex>();
    const Eigen::Vector3cd kxL = cross(k, L), kxF = cross(k, F);
    Eigen::Vector3cd f = af * F + 0.5 * I * kxL - I * ae * Dk;
    f = g * (f - kc * (kc.dot(f) / k2));  // g P f (dot: conjugates the real k)
    const Complex corr = I * g * k2 / 12.0;
    const Eigen::Vector3cd yu = af * f + corr * kxL, yw = 0.5 * I * cross(k, f) + corr * kxF;
    for (int a = 0; a < 3; ++a) s[a * modes] = yu[a], s[(3 + a) * modes] = yw[a];
    for (int p = 0; p < 5; ++p) s[(6 + p) * modes] = I * ae * bk[p].cast<Complex>().dot(f);
  }
  // 4. Inverse transforms.
  fft_.inverse(spectrum_.data(), field_.data());
  // 5. Interpolate, with the quadrature weight V/n_pts.
  const double dv = lattice_.volume() / static_cast<double>(fft_.points());
  for (int j = 0; j < n_; ++j) {
    wrap_indices(j);
    Vec11 acc = Vec11::Zero();
    const double* w = &weight_[static_cast<size_t>(stencil) * j];
    for (int i0 = 0; i0 < P[0]; ++i0)
      for (int i1 = 0; i1 < P[1]; ++i1) {
        const double* row = field_.data() + kGrand * (static_cast<long>(id0[i0]) * n1 + id1[i1]) * n2;
        for (int i2 = 0; i2 < P[2]; ++i2) acc += *w++ * Eigen::Map<const Vec11>(row + kGrand * id2[i2]);
      }
    y.segment<kGrand>(kGrand * j) += dv * acc;
  }
}

long SpectralEwald::memory() const {
  return static_cast<long>(sizeof(double)) * (mode_k_.size() + weight_.size() + field_.size()) +
         static_cast<long>(sizeof(Complex)) * spectrum_.size() + static_cast<long>(sizeof(int)) * corner_.size();
}

}  // namespace squirmers::hydrodynamics
