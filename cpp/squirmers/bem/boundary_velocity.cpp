#include "squirmers/bem/boundary_velocity.hpp"

#include <stdexcept>

#include "squirmers/core/errors.hpp"

namespace squirmers::bem {

using core::Mat3;
using core::RowMatX3;
using core::Vec3;

RowMatX3 rigid_velocity(const SphereMesh& m, const Vec3& U, const Vec3& Omega) {
  RowMatX3 u(m.num_nodes(), 3);
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3 r = m.nodes.row(i).transpose() - m.centre;
    u.row(i) = (U + Omega.cross(r)).transpose();
  }
  return u;
}

RowMatX3 linear_velocity(const SphereMesh& m, const Mat3& E) {
  RowMatX3 u(m.num_nodes(), 3);
  for (int i = 0; i < m.num_nodes(); ++i)
    u.row(i) = (E * (m.nodes.row(i).transpose() - m.centre)).transpose();
  return u;
}

RowMatX3 squirmer_slip(const SphereMesh& m, const Vec3& e_in, double B1, double B2) {
  core::require_finite("B1", B1);
  core::require_finite("B2", B2);
  if (!(e_in.norm() > 0.0) || !e_in.allFinite())
    throw std::invalid_argument("e (squirmer orientation) must be a finite non-zero vector");
  const Vec3 e = e_in.normalized();
  const Mat3 E = e * e.transpose() - Mat3::Identity() / 3.0;
  RowMatX3 u(m.num_nodes(), 3);
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3 r = (m.nodes.row(i).transpose() - m.centre).normalized();
    const Mat3 P = Mat3::Identity() - r * r.transpose();
    u.row(i) = (-B1 * (P * e) - B2 * (P * (E * r))).transpose();
  }
  return u;
}

}  // namespace squirmers::bem

namespace squirmers::bem {

RowMatX3 mode2_slip(const SphereMesh& m, const Mat3& E) {
  if (!E.allFinite() || (E - E.transpose()).norm() > 1e-12 * (1.0 + E.norm()) ||
      std::abs(E.trace()) > 1e-12 * (1.0 + E.norm()))
    throw std::invalid_argument("E (mode-2 squirming tensor) must be finite, symmetric and traceless");
  RowMatX3 u(m.num_nodes(), 3);
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3 r = (m.nodes.row(i).transpose() - m.centre).normalized();
    const Vec3 Er = E * r;
    u.row(i) = -(Er - r * r.dot(Er)).transpose();
  }
  return u;
}

}  // namespace squirmers::bem
