#include "squirmers/hydrodynamics/far_field/radial_jet.hpp"

namespace squirmers::hydrodynamics {

namespace {
// y = √u (u0 > 0): y_k = (u_k − Σ_{j=1}^{k−1} y_j y_{k−j}) / (2 y_0).
Jet jet_sqrt(const Jet& u) {
  Jet y{};
  y[0] = std::sqrt(u[0]);
  for (int k = 1; k < kJet; ++k) {
    double acc = u[k];
    for (int j = 1; j < k; ++j) acc -= y[j] * y[k - j];
    y[k] = acc / (2.0 * y[0]);
  }
  return y;
}
// e = exp(a): e_k = (1/k) Σ_{j=1}^{k} j a_j e_{k−j}.
Jet jet_exp(const Jet& a) {
  Jet e{};
  e[0] = std::exp(a[0]);
  for (int k = 1; k < kJet; ++k) {
    double acc = 0.0;
    for (int j = 1; j <= k; ++j) acc += j * a[j] * e[k - j];
    e[k] = acc / k;
  }
  return e;
}
// q = a / b: q_k = (a_k − Σ_{j=1}^{k} b_j q_{k−j}) / b_0.
Jet jet_div(const Jet& a, const Jet& b) {
  Jet q{};
  for (int k = 0; k < kJet; ++k) {
    double acc = a[k];
    for (int j = 1; j <= k; ++j) acc -= b[j] * q[k - j];
    q[k] = acc / b[0];
  }
  return q;
}
Jet two_s(double r0) {  // the jet of 2s = r²
  Jet u{};
  u[0] = r0 * r0;
  u[1] = 2.0;
  return u;
}
}  // namespace

Jet screened_jet(double xi, double r0) {
  const Jet u = two_s(r0);
  const Jet r = jet_sqrt(u);
  Jet a{};  // −ξ² r²
  for (int k = 0; k < kJet; ++k) a[k] = -xi * xi * u[k];
  const Jet w = jet_exp(a);
  // d erfc(ξr)/ds = −(2ξ/√π) e^{−ξ²r²} dr/ds; integrate the product term by term.
  Jet dr{};
  for (int j = 0; j + 1 < kJet; ++j) dr[j] = (j + 1) * r[j + 1];
  Jet c{};
  c[0] = std::erfc(xi * r0);
  for (int k = 1; k < kJet; ++k) {
    double acc = 0.0;
    for (int j = 0; j <= k - 1; ++j) acc += w[j] * dr[k - 1 - j];
    c[k] = -2.0 * xi / std::sqrt(M_PI) * acc / k;
  }
  return jet_div(c, r);
}

Jet long_range_jet_at_zero(double xi) {
  // erf(z)/z = (2/√π) Σ (−1)^n z^{2n} / (n! (2n + 1)), z² = 2ξ²s.
  Jet g{};
  double term = 2.0 * xi / std::sqrt(M_PI);  // (2ξ/√π)(−2ξ²)^n / n!
  for (int n = 0; n < kJet; ++n) {
    g[n] = term / (2 * n + 1);
    term *= -2.0 * xi * xi / (n + 1);
  }
  return g;
}

Jet unbounded_jet(double r0) {
  Jet one{};
  one[0] = 1.0;
  return jet_div(one, jet_sqrt(two_s(r0)));
}

Jet laplacian_step(const Jet& g, double s0) {
  // With s = s0 + t and g = Σ g_k t^k (g_k = 0 for k ≥ kJet): the t^j coefficient of g' is
  // (j+1) g_{j+1}, of g'' (j+1)(j+2) g_{j+2}, and of t g'' it is g''_{j−1} = j(j+1) g_{j+1}.
  Jet out{};
  for (int j = 0; j < kJet; ++j) {
    const double g1 = j + 1 < kJet ? g[j + 1] : 0.0;
    const double d1 = (j + 1) * g1;
    const double d2 = j + 2 < kJet ? (j + 1) * (j + 2) * g[j + 2] : 0.0;
    const double d2m = j * (j + 1) * g1;  // g''_{j−1} (0 at j = 0)
    out[j] = 2.0 * (s0 * d2 + d2m) + 5.0 * d1;
  }
  return out;
}

}  // namespace squirmers::hydrodynamics
