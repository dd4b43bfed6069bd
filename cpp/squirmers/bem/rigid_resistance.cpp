#include "squirmers/bem/rigid_resistance.hpp"

#include <cmath>
#include <stdexcept>

#include "squirmers/bem/boundary_velocity.hpp"

namespace squirmers::bem {

using core::Mat3;
using core::RowMatX3;
using core::Vec3;

const std::array<const char*, 22>& resistance_names() {
  static const std::array<const char*, 22> names{
      "XA11", "XA12", "YA11", "YA12", "YB11", "YB12", "XC11", "XC12", "YC11", "YC12", "XG11",
      "XG12", "YG11", "YG12", "YH11", "YH12", "XM11", "XM12", "YM11", "YM12", "ZM11", "ZM12"};
  return names;
}

std::array<double, 22> rigid_resistance(const BemSolver& s) {
  if (s.num_spheres() != 2) throw std::invalid_argument("rigid_resistance needs a two-sphere solver");
  const double pi = std::acos(-1.0);
  const SphereMesh& m1 = s.mesh(0);
  const Vec3 d = (s.mesh(1).centre - m1.centre).normalized();
  const Vec3 t = (std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(d).normalized();
  const Vec3 t2 = d.cross(t);
  const Vec3 w = t.cross(d);
  const RowMatX3 zero = RowMatX3::Zero(m1.num_nodes(), 3);
  auto run = [&](const RowMatX3& u1) { return s.solve(u1, zero).moments; };
  auto ddot = [](const Mat3& a, const Mat3& b) { return (a.array() * b.array()).sum(); };
  const Mat3 Q = d * d.transpose() - Mat3::Identity() / 3.0;    // Q:Q = 2/3
  const Mat3 Edt = d * t.transpose() + t * d.transpose();        // Edt:Edt = 2
  const Mat3 Ewd = w * d.transpose() + d * w.transpose();
  const Mat3 Ett = t * t2.transpose() + t2 * t.transpose();
  std::array<double, 22> r{};

  // Sphere 1 translating, U1 = d: F1 = −6π XA11 d, F2 = −6π XA12 d,
  // S1 = −G¹¹·U = −4π XG11 Q, S2 = −G²¹·U = +4π XG12 Q (G²¹ has d → −d).
  auto mo = run(rigid_velocity(m1, d, Vec3::Zero()));
  r[0] = -mo[0].force.dot(d) / (6 * pi);
  r[1] = -mo[1].force.dot(d) / (6 * pi);
  r[10] = -ddot(mo[0].stresslet, Q) / (4 * pi * 2.0 / 3.0);
  r[11] = ddot(mo[1].stresslet, Q) / (4 * pi * 2.0 / 3.0);
  // U1 = t: F = −6π YA t; L1 = −4π YB11 t×d, L2 = +4π YB12 t×d; S1 = −4π YG11 Edt,
  // S2 = +4π YG12 Edt.
  mo = run(rigid_velocity(m1, t, Vec3::Zero()));
  r[2] = -mo[0].force.dot(t) / (6 * pi);
  r[3] = -mo[1].force.dot(t) / (6 * pi);
  r[4] = -mo[0].torque.dot(w) / (4 * pi);
  r[5] = mo[1].torque.dot(w) / (4 * pi);
  r[12] = -ddot(mo[0].stresslet, Edt) / (4 * pi * 2.0);
  r[13] = ddot(mo[1].stresslet, Edt) / (4 * pi * 2.0);
  // Ω1 = d: L = −8π XC d.
  mo = run(rigid_velocity(m1, Vec3::Zero(), d));
  r[6] = -mo[0].torque.dot(d) / (8 * pi);
  r[7] = -mo[1].torque.dot(d) / (8 * pi);
  // Ω1 = t: L = −8π YC t; S = −8π YH (w d + d w), w = t × d (YH21 = +YH12).
  mo = run(rigid_velocity(m1, Vec3::Zero(), t));
  r[8] = -mo[0].torque.dot(t) / (8 * pi);
  r[9] = -mo[1].torque.dot(t) / (8 * pi);
  r[14] = -ddot(mo[0].stresslet, Ewd) / (8 * pi * 2.0);
  r[15] = -ddot(mo[1].stresslet, Ewd) / (8 * pi * 2.0);
  // Sphere 1 held in a strain E (disturbance u = −E·(x − c1)): S_α = (20/3)π M^{α1}:E,
  // M:Q = XM Q, M:Edt = YM Edt, M:Ett = ZM Ett (M²¹ is even in d).
  const double aM = 20.0 * pi / 3.0;
  mo = run(linear_velocity(m1, -Q));
  r[16] = ddot(mo[0].stresslet, Q) / (aM * 2.0 / 3.0);
  r[17] = ddot(mo[1].stresslet, Q) / (aM * 2.0 / 3.0);
  mo = run(linear_velocity(m1, -Edt));
  r[18] = ddot(mo[0].stresslet, Edt) / (aM * 2.0);
  r[19] = ddot(mo[1].stresslet, Edt) / (aM * 2.0);
  mo = run(linear_velocity(m1, -Ett));
  r[20] = ddot(mo[0].stresslet, Ett) / (aM * 2.0);
  r[21] = ddot(mo[1].stresslet, Ett) / (aM * 2.0);
  return r;
}

}  // namespace squirmers::bem
