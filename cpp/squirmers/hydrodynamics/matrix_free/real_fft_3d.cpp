#include "squirmers/hydrodynamics/matrix_free/real_fft_3d.hpp"

#include <algorithm>
#include <stdexcept>

#ifdef SQUIRMERS_FFTW
#include <fftw3.h>
#endif

#include "squirmers/core/errors.hpp"

namespace squirmers::hydrodynamics {

RealFft3d::RealFft3d(int n0, int n1, int n2, int howmany) : n_{n0, n1, n2}, h2_(n2 / 2 + 1), howmany_(howmany) {
  for (int a = 0; a < 3; ++a)
    if (n_[a] < 2) throw std::invalid_argument(core::concat("FFT grid size n", a, " must be ≥ 2, got ", n_[a]));
  if (howmany < 1) throw std::invalid_argument(core::concat("FFT field count must be ≥ 1, got ", howmany));
  fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  const int longest = std::max({n0, n1, n2});
  real_line_.resize(longest);
  line_.resize(longest);
  line_out_.resize(longest);
}

RealFft3d::~RealFft3d() {
#ifdef SQUIRMERS_FFTW
  if (plan_forward_) fftw_destroy_plan(static_cast<fftw_plan>(plan_forward_));
  if (plan_inverse_) fftw_destroy_plan(static_cast<fftw_plan>(plan_inverse_));
#endif
}

const char* RealFft3d::backend() {
#ifdef SQUIRMERS_FFTW
  return "fftw";
#else
  return "kissfft";
#endif
}

#ifdef SQUIRMERS_FFTW
void RealFft3d::forward(const double* f, Complex* s) {
  if (!plan_forward_ || forward_in_ != f || forward_out_ != s) {
    if (plan_forward_) fftw_destroy_plan(static_cast<fftw_plan>(plan_forward_));
    // FFTW_ESTIMATE plans without touching the arrays; the input is not overwritten.
    plan_forward_ = fftw_plan_many_dft_r2c(3, n_, howmany_, const_cast<double*>(f), nullptr, howmany_, 1,
                                           reinterpret_cast<fftw_complex*>(s), nullptr, 1,
                                           static_cast<int>(modes()), FFTW_ESTIMATE | FFTW_PRESERVE_INPUT);
    forward_in_ = f, forward_out_ = s;
  }
  fftw_execute(static_cast<fftw_plan>(plan_forward_));
}

void RealFft3d::inverse(Complex* s, double* f) {
  if (!plan_inverse_ || inverse_in_ != s || inverse_out_ != f) {
    if (plan_inverse_) fftw_destroy_plan(static_cast<fftw_plan>(plan_inverse_));
    plan_inverse_ = fftw_plan_many_dft_c2r(3, n_, howmany_, reinterpret_cast<fftw_complex*>(s), nullptr, 1,
                                           static_cast<int>(modes()), f, nullptr, howmany_, 1, FFTW_ESTIMATE);
    inverse_in_ = s, inverse_out_ = f;
  }
  fftw_execute(static_cast<fftw_plan>(plan_inverse_));
  const double scale = 1.0 / static_cast<double>(points());
  const long total = points() * howmany_;
  for (long i = 0; i < total; ++i) f[i] *= scale;
}
#else
void RealFft3d::forward(const double* f, Complex* s) {
  for (int c = 0; c < howmany_; ++c) forward_field(f + c, s + c * modes());
}

void RealFft3d::inverse(Complex* s, double* f) {
  for (int c = 0; c < howmany_; ++c) inverse_field(s + c * modes(), f + c);
}
#endif

void RealFft3d::complex_passes(Complex* s, bool inverse) {
  const int n0 = n_[0], n1 = n_[1];
  // Axis 1 (stride h2), then axis 0 (stride n1 h2); the inverse in the opposite order.
  const auto pass = [&](int axis) {
    const int len = n_[axis];
    const long stride = axis == 1 ? h2_ : static_cast<long>(n1) * h2_;
    const int outer = axis == 1 ? n0 : 1;
    const long inner = axis == 1 ? h2_ : static_cast<long>(n1) * h2_;
    const long outer_stride = static_cast<long>(n1) * h2_;
    for (int o = 0; o < outer; ++o)
      for (long q = 0; q < inner; ++q) {
        Complex* base = s + o * outer_stride + q;
        for (int i = 0; i < len; ++i) line_[i] = base[i * stride];
        if (inverse)
          fft_.inv(line_out_.data(), line_.data(), len);
        else
          fft_.fwd(line_out_.data(), line_.data(), len);
        for (int i = 0; i < len; ++i) base[i * stride] = line_out_[i];
      }
  };
  if (inverse) {
    pass(0);
    pass(1);
  } else {
    pass(1);
    pass(0);
  }
}

void RealFft3d::forward_field(const double* f, Complex* s) {
  const int n2 = n_[2];
  const long lines = static_cast<long>(n_[0]) * n_[1];
  for (long l = 0; l < lines; ++l) {
    const double* src = f + static_cast<long>(howmany_) * l * n2;
    for (int i = 0; i < n2; ++i) real_line_[i] = src[static_cast<long>(howmany_) * i];
    fft_.fwd(s + l * h2_, real_line_.data(), n2);
  }
  complex_passes(s, false);
}

void RealFft3d::inverse_field(Complex* s, double* f) {
  complex_passes(s, true);
  const int n2 = n_[2];
  const long lines = static_cast<long>(n_[0]) * n_[1];
  for (long l = 0; l < lines; ++l) {
    fft_.inv(real_line_.data(), s + l * h2_, n2);
    double* dst = f + static_cast<long>(howmany_) * l * n2;
    for (int i = 0; i < n2; ++i) dst[static_cast<long>(howmany_) * i] = real_line_[i];
  }
}

}  // namespace squirmers::hydrodynamics
