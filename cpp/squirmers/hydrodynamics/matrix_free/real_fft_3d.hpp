// The three-dimensional discrete Fourier transform of a real field on an n0 × n1 × n2 grid
// (row-major, index (i0 n1 + i1) n2 + i2), from one-dimensional transforms of Eigen's FFT
// module (unsupported/Eigen/FFT, kissfft backend): real-to-complex along axis 2 (half
// spectrum, n2/2 + 1 modes), then complex along axes 1 and 0. Used by the wave-space part of
// the matrix-free far field (spectral_ewald.hpp).
//   forward:  F[m] = Σ_g f[g] e^{−2πi m·(g/n)}           (unscaled)
//   inverse:  f[g] = (1/(n0 n1 n2)) Σ_m F[m] e^{+2πi m·(g/n)}   (F Hermitian)
// Spectrum layout: index (m0 n1 + m1) h2 + m2, h2 = n2/2 + 1, m0 in [0, n0), m1 in [0, n1)
// (wrapped: m > n/2 stands for m − n), m2 in [0, h2).
#pragma once

#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace squirmers::hydrodynamics {

class RealFft3d {
 public:
  using Complex = std::complex<double>;
  // n0, n1, n2 ≥ 2 (std::invalid_argument otherwise).
  RealFft3d(int n0, int n1, int n2);

  int n(int axis) const { return n_[axis]; }
  int half() const { return h2_; }  // n2/2 + 1
  long points() const { return static_cast<long>(n_[0]) * n_[1] * n_[2]; }
  long modes() const { return static_cast<long>(n_[0]) * n_[1] * h2_; }

  // spectrum (modes()) of the real field f[stride · g] (points() values at stride).
  void forward(const double* f, int stride, Complex* spectrum);
  // f[stride · g] (points() values) from a Hermitian spectrum (modes(); overwritten).
  void inverse(Complex* spectrum, double* f, int stride);

 private:
  // The complex transforms along axes 1 and 0 of a half spectrum, in place.
  void complex_passes(Complex* s, bool inverse);
  int n_[3], h2_;
  Eigen::FFT<double> fft_;
  std::vector<double> real_line_;
  std::vector<Complex> line_, line_out_;
};

}  // namespace squirmers::hydrodynamics
