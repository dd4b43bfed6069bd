#include "squirmers/box/kraynik_reinelt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "squirmers/core/errors.hpp"

namespace squirmers::box {

namespace {
using Vec2 = Eigen::Vector2d;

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
}  // namespace

double KraynikReinelt::strain_period() { return std::log(largest_eigenvalue()); }

KraynikReinelt::KraynikReinelt(double side) : side_(side) {
  core::require_greater("side", side, 0.0);
  const double theta = std::atan(largest_eigenvalue() - 2.0);
  const double c = std::cos(theta), s = std::sin(theta);
  rows0_ << side * c, -side * s, 0.0, side * s, side * c, 0.0, 0.0, 0.0, side;
  double smallest = std::numeric_limits<double>::infinity();
  const int samples = 4096;
  for (int k = 0; k < samples; ++k)
    smallest = std::min(smallest, lattice(strain_period() * k / samples).max_cutoff());
  smallest_max_cutoff_ = (1.0 - 1e-3) * smallest;
}

Lattice KraynikReinelt::lattice(double strain) const {
  core::require_finite("strain", strain);
  const double ep = strain_period();
  const double s = strain - ep * std::floor(strain / ep);
  const double stretch = std::exp(s), squeeze = std::exp(-s);
  Vec2 b1(rows0_(0, 0) * stretch, rows0_(0, 1) * squeeze);
  Vec2 b2(rows0_(1, 0) * stretch, rows0_(1, 1) * squeeze);
  gauss_reduce(b1, b2);
  core::Mat3 rows;
  rows << b1.x(), b1.y(), 0.0, b2.x(), b2.y(), 0.0, 0.0, 0.0, side_;
  return Lattice::triclinic(rows);
}

}  // namespace squirmers::box
