#include "squirmers/bem/quadrature.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>

namespace squirmers::bem {

void gauss_legendre01(int n, std::vector<double>& x, std::vector<double>& w) {
  if (n < 1 || n > 64) throw std::invalid_argument("gauss_legendre01: n must be in [1, 64]");
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like first guess; converges to machine precision.
    double z = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = 0.5 * (1.0 - z);
    w[i] = 1.0 / ((1.0 - z * z) * dp * dp);  // 2/((1−z²)P'²) on [−1,1], halved for [0,1]
  }
}

const std::vector<TriPoint>& triangle_rule(int n) {
  static std::array<std::vector<TriPoint>, 33> cache;
  static std::once_flag flags[33];
  if (n < 1 || n > 32) throw std::invalid_argument("triangle_rule: n must be in [1, 32]");
  std::call_once(flags[n], [n] {
    std::vector<double> x, w;
    gauss_legendre01(n, x, w);
    auto& r = cache[n];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) r.push_back({x[i], x[j] * (1.0 - x[i]), w[i] * w[j] * (1.0 - x[i])});
  });
  return cache[n];
}

std::vector<TriPoint> duffy_rule(const std::array<double, 2>& p, const std::array<double, 2>& a,
                                 const std::array<double, 2>& b, int n) {
  std::vector<double> x, w;
  gauss_legendre01(n, x, w);
  const double ax = a[0] - p[0], ay = a[1] - p[1], bx = b[0] - p[0], by = b[1] - p[1];
  const double det = std::abs(ax * by - ay * bx);
  std::vector<TriPoint> r;
  r.reserve(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double s = x[i], t = x[j];
      r.push_back({p[0] + s * (ax + t * (b[0] - a[0])), p[1] + s * (ay + t * (b[1] - a[1])),
                   w[i] * w[j] * s * det});
    }
  return r;
}

}  // namespace squirmers::bem
