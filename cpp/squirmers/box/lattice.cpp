#include "squirmers/box/lattice.hpp"

#include <cmath>
#include <limits>

#include "squirmers/core/errors.hpp"

namespace squirmers::box {

namespace {
// v folded into [0, a) after floor division (guards the rounding to exactly a).
double fold(double v, double a, double inv_a) {
  v -= std::floor(v * inv_a) * a;
  return (v >= a || v < 0) ? 0.0 : v;
}
}  // namespace

// rows = T Q by Gram–Schmidt on the rows (q1 ∥ a1, q2 ∥ a2 − (a2·q1) q1, q3 = q1 × q2); a
// lower-triangular basis with positive diagonal gives q_k = e_k exactly and T = rows.
Lattice::Lattice(bool periodic, const core::Mat3& rows)
    : periodic_(periodic),
      rows_(rows),
      tri_(rows),
      frame_(core::Mat3::Identity()),
      aligned_(true),
      inv_diag_(Vec3::Zero()) {
  if (!periodic_) return;
  aligned_ = rows(0, 1) == 0.0 && rows(0, 2) == 0.0 && rows(1, 2) == 0.0 && rows(0, 0) > 0.0 &&
             rows(1, 1) > 0.0 && rows(2, 2) > 0.0;
  if (!aligned_) {
    const Vec3 a1 = rows.row(0), a2 = rows.row(1);
    const Vec3 q1 = a1.normalized();
    const Vec3 q2 = (a2 - a2.dot(q1) * q1).normalized();
    frame_.row(0) = q1;
    frame_.row(1) = q2;
    frame_.row(2) = q1.cross(q2);
    tri_ = rows * frame_.transpose();
    tri_(0, 1) = tri_(0, 2) = tri_(1, 2) = 0.0;  // round-off of the orthogonalisation
  }
  inv_diag_ = tri_.diagonal().cwiseInverse();
}

Lattice Lattice::unbounded() { return Lattice(false, core::Mat3::Zero()); }

Lattice Lattice::triclinic(const core::Mat3& rows) {
  if (!rows.allFinite())
    throw std::invalid_argument("lattice rows must be finite");
  const double scale = rows.row(0).norm() * rows.row(1).norm() * rows.row(2).norm();
  if (!(rows.determinant() > 1e-12 * scale))
    throw std::invalid_argument(core::concat(
        "lattice rows must be right-handed and independent (det > 1e-12 |a1||a2||a3| = ",
        1e-12 * scale, "), got det = ", rows.determinant()));
  return Lattice(true, rows);
}

Lattice Lattice::lees_edwards(double side, double offset) {
  core::require_greater("side", side, 0.0);
  core::require_finite("offset", offset);
  core::Mat3 rows;
  rows << side, 0.0, 0.0, offset, side, 0.0, 0.0, 0.0, side;
  return Lattice(true, rows);
}

core::Mat3 Lattice::reciprocal() const {
  if (!periodic_) return core::Mat3::Zero();
  // B = 2π A⁻ᵀ: rows b_j with a_i·b_j = 2π δ_ij.
  return 2.0 * M_PI * rows_.inverse().transpose();
}

double Lattice::volume() const {
  return periodic_ ? tri_(0, 0) * tri_(1, 1) * tri_(2, 2)
                   : std::numeric_limits<double>::infinity();
}

double Lattice::max_cutoff() const {
  return periodic_ ? 0.5 * tri_.diagonal().minCoeff() : std::numeric_limits<double>::infinity();
}

Vec3 Lattice::widths() const {
  if (!periodic_) return Vec3::Constant(std::numeric_limits<double>::infinity());
  const Vec3 a1 = rows_.row(0), a2 = rows_.row(1), a3 = rows_.row(2);
  const double v = volume();
  return {v / a2.cross(a3).norm(), v / a1.cross(a3).norm(), v / a1.cross(a2).norm()};
}

Lattice Lattice::reduced() const {
  if (!periodic_) return *this;
  // Integer combinations of the rows, chosen on T (T and rows = T Q combine alike; for
  // lower-triangular rows T is the rows, and this is the same arithmetic on both).
  core::Mat3 t = tri_, r = rows_;
  auto subtract = [&](int i, int j, double m) {
    t.row(i) -= m * t.row(j);
    r.row(i) -= m * r.row(j);
  };
  subtract(2, 1, std::nearbyint(t(2, 1) / t(1, 1)));
  subtract(2, 0, std::nearbyint(t(2, 0) / t(0, 0)));
  subtract(1, 0, std::nearbyint(t(1, 0) / t(0, 0)));
  return Lattice(true, r);
}

Vec3 Lattice::wrap_triangular(const Vec3& x) const {
  Vec3 w = x;
  const double n3 = std::floor(w.z() * inv_diag_.z());
  w -= n3 * tri_.row(2).transpose();
  const double n2 = std::floor(w.y() * inv_diag_.y());
  w.y() -= n2 * tri_(1, 1);
  w.x() -= n2 * tri_(1, 0);
  w.x() = fold(w.x(), tri_(0, 0), inv_diag_.x());
  w.y() = fold(w.y(), tri_(1, 1), inv_diag_.y());
  w.z() = fold(w.z(), tri_(2, 2), inv_diag_.z());
  return w;
}

Vec3 Lattice::wrap(const Vec3& x) const {
  if (!periodic_) return x;
  if (aligned_) return wrap_triangular(x);
  return frame_.transpose() * wrap_triangular(frame_ * x);
}

Vec3 Lattice::fractional(const Vec3& x) const {
  if (!periodic_) return x;
  // Forward substitution through the lower-triangular T: Q x = s1 t1 + s2 t2 + s3 t3.
  const Vec3 v = aligned_ ? x : Vec3(frame_ * x);
  const double s3 = v.z() * inv_diag_.z();
  const double s2 = (v.y() - s3 * tri_(2, 1)) * inv_diag_.y();
  const double s1 = (v.x() - s2 * tri_(1, 0) - s3 * tri_(2, 0)) * inv_diag_.x();
  return {s1, s2, s3};
}

}  // namespace squirmers::box
