#include "squirmers/hydrodynamics/matrix_free/real_fft_3d.hpp"

#include <algorithm>
#include <stdexcept>

#include "squirmers/core/errors.hpp"

namespace squirmers::hydrodynamics {

RealFft3d::RealFft3d(int n0, int n1, int n2) : n_{n0, n1, n2}, h2_(n2 / 2 + 1) {
  for (int a = 0; a < 3; ++a)
    if (n_[a] < 2) throw std::invalid_argument(core::concat("FFT grid size n", a, " must be ≥ 2, got ", n_[a]));
  fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  const int longest = std::max({n0, n1, n2});
  real_line_.resize(longest);
  line_.resize(longest);
  line_out_.resize(longest);
}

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

void RealFft3d::forward(const double* f, int stride, Complex* s) {
  const int n2 = n_[2];
  const long lines = static_cast<long>(n_[0]) * n_[1];
  for (long l = 0; l < lines; ++l) {
    const double* src = f + static_cast<long>(stride) * l * n2;
    for (int i = 0; i < n2; ++i) real_line_[i] = src[static_cast<long>(stride) * i];
    fft_.fwd(s + l * h2_, real_line_.data(), n2);
  }
  complex_passes(s, false);
}

void RealFft3d::inverse(Complex* s, double* f, int stride) {
  complex_passes(s, true);
  const int n2 = n_[2];
  const long lines = static_cast<long>(n_[0]) * n_[1];
  for (long l = 0; l < lines; ++l) {
    fft_.inv(real_line_.data(), s + l * h2_, n2);
    double* dst = f + static_cast<long>(stride) * l * n2;
    for (int i = 0; i < n2; ++i) dst[static_cast<long>(stride) * i] = real_line_[i];
  }
}

}  // namespace squirmers::hydrodynamics
