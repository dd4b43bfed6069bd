#include "squirmers/forcing/forcing.hpp"

#include <cmath>

#include "squirmers/core/errors.hpp"

namespace squirmers::forcing {

core::Mat3 simple_shear(double shear_rate) {
  core::Mat3 g = core::Mat3::Zero();
  g(0, 1) = shear_rate;
  return g;
}

core::Mat3 planar_extension(double strain_rate) {
  core::Mat3 g = core::Mat3::Zero();
  g(0, 0) = strain_rate;
  g(1, 1) = -strain_rate;
  return g;
}

core::Mat3 mixed_planar(double shear_rate, double chi) {
  core::Mat3 g = core::Mat3::Zero();
  g(0, 1) = shear_rate;
  g(1, 0) = chi * shear_rate;
  return g;
}

core::Mat3 uniaxial_extension(double strain_rate) {
  core::Mat3 g = core::Mat3::Zero();
  g(0, 0) = strain_rate;
  g(1, 1) = -0.5 * strain_rate;
  g(2, 2) = -0.5 * strain_rate;
  return g;
}

void Forcing::validate() const {
  if (!gradient.allFinite()) throw std::invalid_argument("the flow's velocity gradient must be finite");
  if (std::abs(gradient.trace()) > 1e-12 * gradient.norm())
    throw std::invalid_argument(core::concat("the flow's velocity gradient must be traceless (incompressible), got trace ",
                                             gradient.trace()));
  core::require_finite("B1", B1);
  core::require_finite("B2", B2);
  core::require_finite("gravity_torque", gravity_torque);
  if (!g_hat.allFinite() || std::abs(g_hat.norm() - 1.0) > 1e-12)
    throw std::invalid_argument(core::concat("g_hat must be a unit vector, got |g_hat| = ", g_hat.norm()));
  core::require_in("alpha1", alpha1, 0.0, 1e300);
  core::require_greater("alpha2", alpha2, 0.0);
}

core::Vec5 Forcing::strain() const { return core::to_vec5(0.5 * (gradient + gradient.transpose())); }

core::Vec3 Forcing::omega_inf() const {
  return {0.5 * (gradient(2, 1) - gradient(1, 2)), 0.5 * (gradient(0, 2) - gradient(2, 0)),
          0.5 * (gradient(1, 0) - gradient(0, 1))};
}

}  // namespace squirmers::forcing
