#include "squirmers/box/domain.hpp"

#include <cmath>

#include "squirmers/core/errors.hpp"

namespace squirmers::box {

Domain::Domain(DomainKind kind, double side, double shear_rate)
    : kind_(kind), side_(side), inv_side_(side > 0 ? 1.0 / side : 0.0), shear_rate_(shear_rate) {}

Domain Domain::unbounded() { return Domain(DomainKind::Unbounded, 0.0, 0.0); }

Domain Domain::lees_edwards(double side, double shear_rate) {
  core::require_greater("side", side, 0.0);
  core::require_finite("shear_rate", shear_rate);
  return Domain(DomainKind::LeesEdwards, side, shear_rate);
}

double Domain::offset(double t) const {
  if (kind_ == DomainKind::Unbounded) return 0.0;
  double delta = std::fmod(shear_rate_ * side_ * t, side_);
  if (delta < 0) delta += side_;
  return delta < side_ ? delta : 0.0;
}

namespace {
// y in [0, L): fold x into [0, L) after floor division (guards the rounding to exactly L).
double fold(double v, double side, double inv_side) {
  v -= std::floor(v * inv_side) * side;
  return (v >= side || v < 0) ? 0.0 : v;
}
}  // namespace

Vec3 Domain::wrap(const Vec3& x, double delta) const {
  if (kind_ == DomainKind::Unbounded) return x;
  Vec3 w = x;
  const double ny = std::floor(w.y() * inv_side_);
  w.y() -= ny * side_;
  w.x() -= ny * delta;
  w.x() = fold(w.x(), side_, inv_side_);
  w.y() = fold(w.y(), side_, inv_side_);
  w.z() = fold(w.z(), side_, inv_side_);
  return w;
}

}  // namespace squirmers::box
