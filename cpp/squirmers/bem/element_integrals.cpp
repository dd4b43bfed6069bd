#include "squirmers/bem/element_integrals.hpp"

#include <cmath>

#include "squirmers/bem/quadrature.hpp"

namespace squirmers::bem {
namespace {

using core::Mat3;
using core::Vec3;
using P2 = std::array<double, 2>;

// G and K are symmetric: accumulate their 6 distinct entries (xx, yy, zz, xy, xz, yz)
// per shape function, expanded into 3×3 blocks once per element (to_blocks).
struct SymAccumulator {
  double S[6][6] = {};  // [k][entry]
  double D[6][6] = {};
  double K[6] = {};
};

inline void accumulate(const SurfacePoint& p, double w, const Vec3& x0, SymAccumulator& acc) {
  const Vec3 r = p.x - x0;
  const double r2 = r.squaredNorm();
  const double ir = 1.0 / std::sqrt(r2), ir3 = ir / r2;
  const double rr[6] = {r.x() * r.x(), r.y() * r.y(), r.z() * r.z(),
                        r.x() * r.y(), r.x() * r.z(), r.y() * r.z()};
  const double kf = -6.0 * r.dot(p.n) * ir3 / r2;
  double G[6], K[6];
  for (int m = 0; m < 6; ++m) {
    G[m] = rr[m] * ir3 + (m < 3 ? ir : 0.0);
    K[m] = rr[m] * kf;
  }
  const double wj = w * p.jac;
  for (int k = 0; k < 6; ++k) {
    const double c = wj * p.N[k];
    for (int m = 0; m < 6; ++m) {
      acc.S[k][m] += c * G[m];
      acc.D[k][m] += c * K[m];
    }
  }
  for (int m = 0; m < 6; ++m) acc.K[m] += wj * K[m];
}

inline Mat3 sym(const double* v) {
  Mat3 a;
  a << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return a;
}

void to_blocks(const SymAccumulator& acc, ElementIntegrals& out) {
  for (int k = 0; k < 6; ++k) {
    out.S[k] += sym(acc.S[k]);
    out.D[k] += sym(acc.D[k]);
  }
  out.Ksum += sym(acc.K);
}

// Sub-triangle (a, b, c) of the reference triangle, integrated with the tiered rules and
// recursive subdivision.
void integrate_piece(const Element& el, const Vec3& x0, const P2& a, const P2& b, const P2& c,
                     int depth, const QuadratureSettings& q, SymAccumulator& out) {
  const Vec3 xa = el.position(a[0], a[1]), xb = el.position(b[0], b[1]),
             xc = el.position(c[0], c[1]);
  const Vec3 xm = el.position((a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3);
  const double size = std::max({(xa - xb).norm(), (xb - xc).norm(), (xc - xa).norm()});
  const double dist =
      std::min({(xa - x0).norm(), (xb - x0).norm(), (xc - x0).norm(), (xm - x0).norm()});
  const double R = dist / size;
  int order = 0;
  if (R >= q.r_far) order = 3;
  else if (R >= q.r_mid) order = 4;
  else if (R >= q.r_near || depth >= q.max_depth) order = 6;
  if (order > 0 && depth == 0) {  // the whole element: cached surface points
    const auto& tr = triangle_rule(order);
    const auto& sp = el.rule[order];
    for (size_t k = 0; k < tr.size(); ++k) accumulate(sp[k], tr[k].w, x0, out);
    return;
  }
  if (order > 0) {
    const double det = std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    for (const auto& t : triangle_rule(order)) {
      const double xi = a[0] + t.xi * (b[0] - a[0]) + t.eta * (c[0] - a[0]);
      const double eta = a[1] + t.xi * (b[1] - a[1]) + t.eta * (c[1] - a[1]);
      accumulate(el.eval(xi, eta), t.w * det, x0, out);
    }
    return;
  }
  const P2 ab{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  const P2 bc{0.5 * (b[0] + c[0]), 0.5 * (b[1] + c[1])};
  const P2 ca{0.5 * (c[0] + a[0]), 0.5 * (c[1] + a[1])};
  integrate_piece(el, x0, a, ab, ca, depth + 1, q, out);
  integrate_piece(el, x0, ab, b, bc, depth + 1, q, out);
  integrate_piece(el, x0, ca, bc, c, depth + 1, q, out);
  integrate_piece(el, x0, ab, bc, ca, depth + 1, q, out);
}

}  // namespace

void integrate_element(const Element& el, const Vec3& x0, int local, const QuadratureSettings& q,
                       ElementIntegrals& out) {
  static const P2 v[3] = {{0, 0}, {1, 0}, {0, 1}};
  SymAccumulator acc;
  if (local < 0) {
    integrate_piece(el, x0, v[0], v[1], v[2], 0, q, acc);
    to_blocks(acc, out);
    return;
  }
  // Split the reference triangle at the singular point p into (p, v_i, v_{i+1}) for the
  // edges not containing p; each piece gets a Duffy rule collapsed at p.
  const P2 p = node_param(local);
  for (int i = 0; i < 3; ++i) {
    const P2& a = v[i];
    const P2& b = v[(i + 1) % 3];
    const double area2 = std::abs((a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]));
    if (area2 < 1e-12) continue;
    for (const auto& t : duffy_rule(p, a, b, q.n_duffy)) accumulate(el.eval(t.xi, t.eta), t.w, x0, acc);
  }
  to_blocks(acc, out);
}

void element_moments(const Element& el, std::array<double, 6>& w, std::array<Vec3, 6>& wx) {
  w.fill(0.0);
  for (auto& v : wx) v.setZero();
  // Order 8 (degree 14 in ξ, η): the integrand is smooth, quadratic N_k times the smooth
  // projected geometry; exact to rounding for the mesh sizes used.
  for (const auto& t : triangle_rule(8)) {
    const SurfacePoint p = el.eval(t.xi, t.eta);
    for (int k = 0; k < 6; ++k) {
      w[k] += t.w * p.jac * p.N[k];
      wx[k] += t.w * p.jac * p.N[k] * p.n;
    }
  }
}

}  // namespace squirmers::bem
