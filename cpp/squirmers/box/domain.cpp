#include "squirmers/box/domain.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "squirmers/core/errors.hpp"

namespace squirmers::box {

Domain::Domain(DomainKind kind, double side, double shear_rate)
    : kind_(kind), side_(side), shear_rate_(shear_rate) {}

Domain Domain::unbounded() { return Domain(DomainKind::Unbounded, 0.0, 0.0); }

Domain Domain::lees_edwards(double side, double shear_rate) {
  core::require_greater("side", side, 0.0);
  core::require_finite("shear_rate", shear_rate);
  return Domain(DomainKind::LeesEdwards, side, shear_rate);
}

Domain Domain::kraynik_reinelt(double side, const core::Mat3& gradient) {
  Domain d(DomainKind::KraynikReinelt, side, 0.0);
  d.extension_.emplace(side, gradient);
  return d;
}

Lattice Domain::lattice(double delta) const {
  if (kind_ == DomainKind::KraynikReinelt)
    throw std::logic_error("Domain::lattice(delta) is for Lees-Edwards; use lattice_at(t)");
  return periodic() ? Lattice::lees_edwards(side_, delta) : Lattice::unbounded();
}

double Domain::max_cutoff() const {
  switch (kind_) {
    case DomainKind::Unbounded: return std::numeric_limits<double>::infinity();
    case DomainKind::LeesEdwards: return 0.5 * side_;
    case DomainKind::KraynikReinelt: return extension_->smallest_max_cutoff();
  }
  return 0.0;
}

core::Mat3 Domain::image_map(double tau) const {
  core::Mat3 m = core::Mat3::Identity();
  if (kind_ == DomainKind::LeesEdwards) m(0, 1) = shear_rate_ * tau;
  if (kind_ == DomainKind::KraynikReinelt) m = extension_->image_map(tau);
  return m;
}

const KraynikReinelt& Domain::kraynik_reinelt_box() const {
  if (!extension_) throw std::logic_error("not a Kraynik-Reinelt domain");
  return *extension_;
}

double Domain::offset(double t) const {
  if (kind_ != DomainKind::LeesEdwards) return 0.0;
  double delta = std::fmod(shear_rate_ * side_ * t, side_);
  if (delta < 0) delta += side_;
  return delta < side_ ? delta : 0.0;
}

}  // namespace squirmers::box
