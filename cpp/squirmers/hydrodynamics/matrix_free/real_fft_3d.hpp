// The three-dimensional discrete Fourier transform of `howmany` real fields on an
// n0 × n1 × n2 grid, interleaved (value of field c at grid index g = (i0 n1 + i1) n2 + i2 at
// f[howmany · g + c]), to their half spectra, one after the other (field c's mode q at
// s[c · modes() + q]). Used by the wave-space part of the matrix-free far field
// (spectral_ewald.hpp).
//   forward:  F[m] = Σ_g f[g] e^{−2πi m·(g/n)}                 (unscaled)
//   inverse:  f[g] = (1/(n0 n1 n2)) Σ_m F[m] e^{+2πi m·(g/n)}   (F Hermitian)
// Spectrum layout: index (m0 n1 + m1) h2 + m2, h2 = n2/2 + 1, m0 in [0, n0), m1 in [0, n1)
// (wrapped: m > n/2 stands for m − n), m2 in [0, h2).
// Backends: FFTW (one plan for all fields, FFTW_ESTIMATE) where CMake found it
// (SQUIRMERS_FFTW), otherwise Eigen's FFT module (unsupported/Eigen/FFT, kissfft): real-to-
// complex along axis 2, then complex along axes 1 and 0, line by line.
#pragma once

#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace squirmers::hydrodynamics {

class RealFft3d {
 public:
  using Complex = std::complex<double>;
  // n0, n1, n2 ≥ 2 and howmany ≥ 1 (std::invalid_argument otherwise).
  RealFft3d(int n0, int n1, int n2, int howmany);
  ~RealFft3d();
  RealFft3d(const RealFft3d&) = delete;
  RealFft3d& operator=(const RealFft3d&) = delete;

  int n(int axis) const { return n_[axis]; }
  int half() const { return h2_; }  // n2/2 + 1
  long points() const { return static_cast<long>(n_[0]) * n_[1] * n_[2]; }
  long modes() const { return static_cast<long>(n_[0]) * n_[1] * h2_; }
  // "fftw" or "kissfft".
  static const char* backend();

  // spectra (howmany × modes()) of the interleaved fields f (howmany × points()).
  void forward(const double* f, Complex* spectra);
  // f (howmany × points(), interleaved) from Hermitian spectra (overwritten).
  void inverse(Complex* spectra, double* f);

 private:
  void forward_field(const double* f, Complex* s);
  void inverse_field(Complex* s, double* f);
  // The complex transforms along axes 1 and 0 of a half spectrum, in place.
  void complex_passes(Complex* s, bool inverse);
  int n_[3], h2_, howmany_;
  Eigen::FFT<double> fft_;
  std::vector<double> real_line_;
  std::vector<Complex> line_, line_out_;
  // FFTW plans (fftw_plan) for the arrays they were made for.
  void* plan_forward_ = nullptr;
  void* plan_inverse_ = nullptr;
  const void *forward_in_ = nullptr, *forward_out_ = nullptr, *inverse_in_ = nullptr, *inverse_out_ = nullptr;
};

}  // namespace squirmers::hydrodynamics
