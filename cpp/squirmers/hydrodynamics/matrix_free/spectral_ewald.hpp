// The wave-space part of the Ewald-summed FTS far-field mobility M∞ (far_field/fast_ewald.hpp,
// ewald_kernels.hpp) applied without forming it: spectral Ewald (Lindbo & Tornberg 2010,
// J. Comput. Phys. 229, 8994; its Stokes form in the positively split Ewald of Fiore,
// Balboa Usabiaga, Donev & Swan 2017, J. Chem. Phys. 146, 124116, and in fast Stokesian
// dynamics, Fiore & Swan 2019, J. Fluid Mech. 878, 544, §3). Units a = μ = 1.
// It evaluates the reciprocal sum of the Hasimoto splitting,
//     y_i = Σ_{k ≠ 0} T(k) Σ_j e^{ik·(x_i − x_j)} s_j,   s_j = (F, L, D), y_i = (U, Ω, −E),
// T(k) the wave-space block of ewald_kernels.hpp, on a grid in the fractional coordinates of
// the reduced lattice basis (any triclinic cell): spread with a Gaussian of standard
// deviation s truncated at m_s s, FFT, multiply per mode, inverse FFT, interpolate.
// The steps, the Gaussian's split and the errors: docs/matrix_free.md, "Spectral Ewald, step
// by step"; ewald_operator.hpp chooses the grid and the Gaussian from the tolerance.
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
