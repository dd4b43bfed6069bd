// The wave-space part of the Ewald-summed FTS far-field mobility M∞ (far_field/fast_ewald.hpp,
// ewald_kernels.hpp) applied without forming it: spectral Ewald (Lindbo & Tornberg 2010,
// J. Comput. Phys. 229, 8994; its Stokes form in the positively split Ewald of Fiore,
// Balboa Usabiaga, Donev & Swan 2017, J. Chem. Phys. 146, 124116, and in fast Stokesian
// dynamics, Fiore & Swan 2019, J. Fluid Mech. 878, 544, §3). Units a = μ = 1.
//
// The reciprocal sum of the Hasimoto splitting,
//     y_i = Σ_{k ≠ 0} T(k) Σ_j e^{ik·(x_i − x_j)} s_j,  T(k) = g τ P τ^H + (i g k²/12) [k]× in UL, ΩF,
// g = φ(k)/(V k²), φ = (1 + k²/4ξ²) e^{−k²/4ξ²}, τ = [(1 − k²/6) I; ½ i[k]×; i(1 − k²/10)(b_q k)ᵀ]
// (ewald_kernels.hpp; the UL = ΩF correction undoes τ's (1 − k²/6) there, as in the
// real-space operator), s_j = (F, L, D) and y_i = (U, Ω, −E) (11 components), is evaluated on a
// grid of n0 × n1 × n2 points in the fractional coordinates of the reduced lattice basis (any
// triclinic cell, the sheared Lees–Edwards cube included: the wave vectors k = m·B of the
// grid are the lattice's). Writing e^{−k²/4ξ²} = e^{−s²k²/2} e^{−(1 − η)k²/4ξ²} e^{−s²k²/2},
// s² = η/4ξ²:
//   1. spread: H(x_g) = Σ_j W(x_g − x_j) s_j, W the normalised Gaussian of standard deviation
//      s (Cartesian, truncated at |x| = m_s s), periodic; 11 real fields;
//   2. FFT: Ĥ(m) ≈ (n_pts/V) e^{−s²k²/2} Σ_j e^{−ik·x_j} s_j;
//   3. per mode, Ŷ = φ e^{s²k²}/k² [τ P τ^H + UL/ΩF correction] Ĥ, as f = P τ^H Ĥ (3 complex)
//      then τ f (11); k = 0, |k| ≥ k_cut and the Nyquist planes set to zero (beyond k_cut the
//      deconvolution e^{s²k²} would amplify the aliasing of the sampled Gaussian);
//   4. inverse FFT, 11 fields;
//   5. interpolate: y_i = (V/n_pts) Σ_g W(x_g − x_i) Y(x_g).
// The errors (Gaussian truncation at m_s s, aliasing of the sampled Gaussian, the grid's
// wave-vector range) are set by the support (grid points per axis) and m_s; matrix_free/
// ewald_operator.hpp chooses them from the tolerance (measured: docs/matrix_free.md).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "squirmers/box/domain.hpp"
#include "squirmers/hydrodynamics/far_field/ewald_lattice.hpp"
#include "squirmers/hydrodynamics/matrix_free/real_fft_3d.hpp"

namespace squirmers::hydrodynamics {

// Grid and Gaussian of the spectral Ewald sum.
struct SpectralEwaldGrid {
  int n[3];         // grid points along the reduced basis vectors a0, a1, a2
  double sigma;     // Gaussian standard deviation s (a)
  double cut;       // truncation radius m_s s (a)
  int support[3];   // stencil points per axis: every grid point within `cut` of a particle
  double k_cut;     // modes with |k| ≥ k_cut are dropped (1/a)
};

// The grid for splitting ξ (1/a) and reciprocal cutoff k_cut (1/a) on the lattice: every
// |k| < oversampling × k_cut (oversampling in [1, 4]) is a non-Nyquist mode, s = width × the
// mean grid spacing (V/n_pts)^{1/3}, truncation m_s = shape standard deviations (both > 0).
// Oversampling makes room between k_cut and the Nyquist wave number k_N: the aliases of the
// sampled Gaussian, at distance ≥ 2k_N − k from a mode k < k_cut, are then damped by
// e^{−2 s² k_N (k_N − k_cut)} after the deconvolution.
SpectralEwaldGrid spectral_ewald_grid(double xi, double k_cut, const EwaldLattice& lattice,
                                      double width, double shape, double oversampling);

class SpectralEwald {
 public:
  SpectralEwald(double xi, const EwaldLattice& lattice, const SpectralEwaldGrid& grid);

  // The Gaussian weights of the particles at x (N × 3, any images).
  void set_positions(box::ConstRefX3 x);
  // y += M_wave · v for v, y in the 11N layout of far_field_mobility.hpp.
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& y);

  const SpectralEwaldGrid& grid() const { return grid_; }
  // Bytes held (grids, spectra, weights).
  long memory() const;

 private:
  double xi_;
  EwaldLattice lattice_;
  SpectralEwaldGrid grid_;
  RealFft3d fft_;
  int n_ = 0;
  std::vector<double> mode_k_;      // per mode: k (3) and φ e^{s²k²}/k² (0 at k = 0, Nyquist)
  std::vector<int> corner_;         // per particle: first stencil index per axis (3)
  std::vector<double> weight_;      // per particle: W at its stencil (support product)
  std::vector<double> field_;       // 11 real fields, interleaved (points × 11)
  std::vector<RealFft3d::Complex> spectrum_;  // 11 half spectra, one after the other
};

}  // namespace squirmers::hydrodynamics
