#include "squirmers/bem/squirming_functions.hpp"

#include <cmath>
#include <stdexcept>

#include "squirmers/bem/boundary_velocity.hpp"

namespace squirmers::bem {

using core::Mat3;
using core::RowMatX3;
using core::Vec3;

const std::array<const char*, 22>& squirming_names() {
  static const std::array<const char*, 22> names{
      "XF1_1", "XF1_2", "YF1_1", "YF1_2", "YL1_1", "YL1_2", "XS1_1", "XS1_2",
      "YS1_1", "YS1_2", "XF2_1", "XF2_2", "YF2_1", "YF2_2", "YL2_1", "YL2_2",
      "XS2_1", "XS2_2", "YS2_1", "YS2_2", "ZS2_1", "ZS2_2"};
  return names;
}

std::array<double, 22> squirming_functions(const BemSolver& s) {
  if (s.num_spheres() != 2)
    throw std::invalid_argument("squirming_functions needs a two-sphere solver");
  const SphereMesh& m1 = s.mesh(0);
  const Vec3 d = (s.mesh(1).centre - m1.centre).normalized();
  const Vec3 t = (std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(d).normalized();
  const Vec3 t2 = d.cross(t);
  const Vec3 dxt = d.cross(t);
  const Mat3 Q = d * d.transpose() - Mat3::Identity() / 3.0;  // Q:Q = 2/3
  const Mat3 Edt = d * t.transpose() + t * d.transpose();     // Edt:Edt = 2
  const Mat3 Ett = t * t2.transpose() + t2 * t.transpose();
  auto ddot = [](const Mat3& a, const Mat3& b) { return (a.array() * b.array()).sum(); };
  const RowMatX3 zero = RowMatX3::Zero(m1.num_nodes(), 3);
  std::array<double, 22> r{};
  // Mode 1, e = d: c0 = 1, P·e = 0.
  auto mo = s.solve(squirmer_slip(m1, d, 1.0, 0.0), zero).moments;
  for (int a = 0; a < 2; ++a) {
    r[0 + a] = mo[a].force.dot(d);
    r[6 + a] = ddot(mo[a].stresslet, Q) / (2.0 / 3.0);
  }
  // Mode 1, e = t: c0 = 0, P·e = t.
  mo = s.solve(squirmer_slip(m1, t, 1.0, 0.0), zero).moments;
  for (int a = 0; a < 2; ++a) {
    r[2 + a] = mo[a].force.dot(t);
    r[4 + a] = mo[a].torque.dot(dxt);
    r[8 + a] = ddot(mo[a].stresslet, Edt) / 2.0;
  }
  // Mode 2, E = Q: E_dd = 2/3, E_d⊥ = 0, E_⊥⊥ = 0.
  mo = s.solve(mode2_slip(m1, Q), zero).moments;
  for (int a = 0; a < 2; ++a) {
    r[10 + a] = mo[a].force.dot(d) / (2.0 / 3.0);
    r[16 + a] = ddot(mo[a].stresslet, Q) / (2.0 / 3.0);
  }
  // Mode 2, E = dt + td: E_d⊥ = t.
  mo = s.solve(mode2_slip(m1, Edt), zero).moments;
  for (int a = 0; a < 2; ++a) {
    r[12 + a] = mo[a].force.dot(t);
    r[14 + a] = mo[a].torque.dot(dxt);
    r[18 + a] = ddot(mo[a].stresslet, Edt) / 2.0;
  }
  // Mode 2, E = t t2 + t2 t: E_⊥⊥ = E.
  mo = s.solve(mode2_slip(m1, Ett), zero).moments;
  for (int a = 0; a < 2; ++a) r[20 + a] = ddot(mo[a].stresslet, Ett) / 2.0;
  return r;
}

}  // namespace squirmers::bem
