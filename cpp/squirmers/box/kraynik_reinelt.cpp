#include "squirmers/box/kraynik_reinelt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "squirmers/core/errors.hpp"

namespace squirmers::box {

namespace {
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

double largest_eigenvalue() { return 0.5 * (3.0 + std::sqrt(5.0)); }

// Lagrange–Gauss reduction of the in-plane basis (b1, b2): afterwards |b1| ≤ |b2| and
// |b1·b2| ≤ |b1|²/2, the same lattice; then b2 is negated if needed for b1 × b2 > 0.
void gauss_reduce(Vec2& b1, Vec2& b2) {
  for (int it = 0; it < 100; ++it) {
    if (b2.squaredNorm() < b1.squaredNorm()) std::swap(b1, b2);
    const double m = std::nearbyint(b1.dot(b2) / b1.squaredNorm());
    if (m == 0.0) break;
    b2 -= m * b1;
  }
  if (b1.x() * b2.y() - b1.y() * b2.x() < 0.0) b2 = -b2;
}

// An eigenvector of the 2 × 2 G for the real eigenvalue mu (unit length, its larger
// component positive): the larger of the two candidate null vectors of G − mu I.
Vec2 eigenvector(const Mat2& g, double mu) {
  const Vec2 a(g(0, 1), mu - g(0, 0)), b(mu - g(1, 1), g(1, 0));
  Vec2 v = (a.squaredNorm() >= b.squaredNorm() ? a : b).normalized();
  const double big = std::abs(v.x()) >= std::abs(v.y()) ? v.x() : v.y();
  return big < 0.0 ? Vec2(-v) : v;
}
}  // namespace

KraynikReinelt::KraynikReinelt(double side, const core::Mat3& gradient)
    : side_(side), gradient_(gradient) {
  core::require_greater("side", side, 0.0);
  if (!gradient.allFinite()) throw std::invalid_argument("the flow's velocity gradient must be finite");
  const double scale = gradient.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) throw std::invalid_argument("the Kraynik-Reinelt box needs a flow (gradient is zero)");
  if (gradient(0, 2) != 0.0 || gradient(1, 2) != 0.0 || gradient(2, 0) != 0.0 ||
      gradient(2, 1) != 0.0 || gradient(2, 2) != 0.0)
    throw std::invalid_argument(core::concat(
        "the Kraynik-Reinelt box needs a planar flow (no z row or column of the gradient); no "
        "periodic lattice stays reproducible in a three-dimensional extension (Kraynik & "
        "Reinelt 1992), got gradient row z = (",
        gradient(2, 0), ", ", gradient(2, 1), ", ", gradient(2, 2), ")"));
  const Mat2 g = gradient.topLeftCorner<2, 2>();
  if (std::abs(g.trace()) > 1e-12 * scale)
    throw std::invalid_argument(core::concat("the flow's velocity gradient must be traceless, got trace ", g.trace()));
  const double d = -g.determinant();  // G² = d I
  if (std::abs(d) <= 1e-12 * scale * scale)
    throw std::invalid_argument(core::concat(
        "the Kraynik-Reinelt box needs det G != 0 (simple shear, det G = 0, is the "
        "Lees-Edwards cube: flow = \"shear\"), got det G = ", -d));
  hyperbolic_ = d > 0.0;
  rate_ = std::sqrt(std::abs(d));
  Mat2 a0;  // columns a1, a2
  if (hyperbolic_) {
    const double lam = largest_eigenvalue();
    period_ = std::log(lam) / rate_;
    Mat2 v, w;
    v.col(0) = eigenvector(g, rate_);
    v.col(1) = eigenvector(g, -rate_);
    const Mat2 m = (Mat2() << 2.0, 1.0, 1.0, 1.0).finished();
    w.col(0) = eigenvector(m - 1.5 * Mat2::Identity(), lam - 1.5);  // M − (3/2) I is traceless
    w.col(1) = eigenvector(m - 1.5 * Mat2::Identity(), 1.0 / lam - 1.5);
    a0 = v * w.inverse();
    if (a0.determinant() < 0.0) a0.col(1) = -a0.col(1);
    a0 *= side / std::sqrt(a0.determinant());
  } else {
    period_ = 2.0 * M_PI / rate_;
    a0 = side * Mat2::Identity();
  }
  rows0_.setZero();
  rows0_.topLeftCorner<2, 2>() = a0.transpose();
  rows0_(2, 2) = side;
  double smallest = std::numeric_limits<double>::infinity();
  const int samples = 4096;
  for (int k = 0; k < samples; ++k) smallest = std::min(smallest, lattice(period_ * k / samples).max_cutoff());
  smallest_max_cutoff_ = (1.0 - 1e-3) * smallest;
}

bool KraynikReinelt::start_is_rotation() const {
  const core::Mat3 r = start_map();
  return (r * r.transpose() - core::Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12;
}

core::Mat3 KraynikReinelt::image_map(double tau) const {
  core::require_finite("tau", tau);
  const Mat2 g = gradient_.topLeftCorner<2, 2>();
  const double x = rate_ * tau;
  const Mat2 e = hyperbolic_ ? Mat2(std::cosh(x) * Mat2::Identity() + (std::sinh(x) / rate_) * g)
                             : Mat2(std::cos(x) * Mat2::Identity() + (std::sin(x) / rate_) * g);
  core::Mat3 out = core::Mat3::Identity();
  out.topLeftCorner<2, 2>() = e;
  return out;
}

Lattice KraynikReinelt::lattice(double t) const {
  core::require_finite("t", t);
  const double tau = t - period_ * std::floor(t / period_);
  // Rows of e^{Gτ} A0: a_i(τ) = e^{Gτ} a_i(0).
  const core::Mat3 rows = rows0_ * image_map(tau).transpose();
  Vec2 b1 = rows.block<1, 2>(0, 0).transpose(), b2 = rows.block<1, 2>(1, 0).transpose();
  gauss_reduce(b1, b2);
  core::Mat3 r;
  r << b1.x(), b1.y(), 0.0, b2.x(), b2.y(), 0.0, 0.0, 0.0, side_;
  return Lattice::triclinic(r);
}

}  // namespace squirmers::box
