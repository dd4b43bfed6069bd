// Tests of the Stokes BEM (cpp/squirmers/bem): quadrature exactness, the mesh, the exact
// single-sphere results (squirming.md §4, validation.md) with their observed convergence,
// and the two-sphere resistance functions against resistance.md §5.
//
// Tolerances: each is the discretisation error measured at that level
// (benchmarks/results/bem_convergence.txt, bem_two_sphere.txt) times a margin of 2-3. The
// physics mistakes these tests exist to catch are O(1): a sign (100-200 %), a missing
// velocity term of the stresslet (40 %), a wrong normalisation (factor 2-8).
#include <gtest/gtest.h>

#include <cmath>

#include "squirmers/bem/bem_solver.hpp"
#include "squirmers/bem/boundary_velocity.hpp"
#include "squirmers/bem/element_integrals.hpp"
#include "squirmers/bem/quadrature.hpp"
#include "squirmers/bem/resolution.hpp"
#include "squirmers/bem/rigid_resistance.hpp"

namespace {

using squirmers::core::Mat3;
using squirmers::core::Vec3;
using namespace squirmers::bem;
const double pi = std::acos(-1.0);

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

TEST(BemQuadrature, TriangleRuleIsExactForPolynomials) {
  // ∫_T ξ^a η^b = a! b! / (a + b + 2)!; the n×n collapsed rule is exact to degree 2n − 2
  // (rounding only: 1e-14).
  for (int n : {3, 4, 6}) {
    for (int a = 0; a + 0 <= 2 * n - 2; ++a)
      for (int b = 0; a + b <= 2 * n - 2; ++b) {
        double s = 0.0;
        for (const auto& p : triangle_rule(n)) s += p.w * std::pow(p.xi, a) * std::pow(p.eta, b);
        EXPECT_NEAR(s, factorial(a) * factorial(b) / factorial(a + b + 2), 1e-14) << n << a << b;
      }
  }
}

TEST(BemQuadrature, DuffyRuleIntegratesTheSingularKernelExactly) {
  // ∫ over the unit right triangle of 1/|x| (singular vertex at the origin) is
  // ∫_0^{π/2} dφ/(cos φ + sin φ) = √2 ln(1 + √2). In Duffy coordinates the integrand is
  // 1/√((1−t)² + t²), analytic with poles at t = ½ ± ½i: Gauss error ~ (1 + √2)^(−2n),
  // 7.5e-7 for n = 8 and 6.6e-10 for n = 12 (the solver's default); bounds ×3.
  const double exact = std::sqrt(2.0) * std::log(1.0 + std::sqrt(2.0));
  for (int n : {8, 12}) {
    double s = 0.0;
    for (const auto& p : duffy_rule({0, 0}, {1, 0}, {0, 1}, n)) s += p.w / std::hypot(p.xi, p.eta);
    EXPECT_NEAR(s, exact, 3.0 * std::pow(1.0 + std::sqrt(2.0), -2.0 * n)) << n;
  }
}

TEST(BemMesh, CountsAndExactSphere) {
  for (int n : {1, 2, 4}) {
    const SphereMesh m = make_sphere_mesh(n, Vec3(1, 2, 3), Vec3(0, 1, 1), Grading{0.3, 2.0});
    EXPECT_EQ(m.num_nodes(), 40 * n * n + 2);
    EXPECT_EQ(m.num_elements(), 20 * n * n);
    double area = 0.0;
    for (int e = 0; e < m.num_elements(); ++e) {
      std::array<double, 6> w;
      std::array<Vec3, 6> wx;
      element_moments(Element(m, e), w, wx);
      for (double x : w) area += x;
    }
    // The elements tile the exact sphere: area 4π up to the error of the order-8 rule on
    // the non-polynomial map y/|y|, measured 1.3e-7 at level 1 falling as ~h^14 (4e-12 at
    // level 2); bound 5e-7 / n^14.
    EXPECT_NEAR(area, 4 * pi, 5e-7 * std::pow(n, -14.0) + 1e-12) << n;
    for (int i = 0; i < m.num_nodes(); ++i)
      EXPECT_NEAR((m.nodes.row(i).transpose() - m.centre).norm(), 1.0, 1e-14);
  }
}

TEST(BemMesh, GradingRefinesTowardsThePole) {
  const SphereMesh u = make_sphere_mesh(4, Vec3::Zero(), Vec3::UnitX());
  const SphereMesh g = make_sphere_mesh(4, Vec3::Zero(), Vec3::UnitX(), default_grading(0.01));
  // δ = 0.05 with width 2: pole elements several times smaller than in the uniform mesh.
  EXPECT_LT(g.pole_element_size(), 0.25 * u.pole_element_size());
}

struct SingleErrors {
  double force, torque, strain, sq_force, sq_torque, sq_stresslet, sq_traction, sq_velocity;
};

SingleErrors single_sphere_errors(int level) {
  const Vec3 c(0.3, -0.2, 0.1);
  BemSolver s(level, c);
  const auto& m = s.mesh(0);
  SingleErrors err{};
  const Vec3 U(1, 0.5, -0.3), W(0.2, 1, 0.4);
  auto r = s.solve(rigid_velocity(m, U, Vec3::Zero()));
  err.force = (r.moments[0].force + 6 * pi * U).norm() / (6 * pi * U.norm());
  r = s.solve(rigid_velocity(m, Vec3::Zero(), W));
  err.torque = (r.moments[0].torque + 8 * pi * W).norm() / (8 * pi * W.norm());
  Mat3 E;
  E << 1, 0.3, 0, 0.3, -0.4, 0.2, 0, 0.2, -0.6;
  r = s.solve(linear_velocity(m, -E));  // held fixed in the strain E
  err.strain = (r.moments[0].stresslet - 20 * pi / 3 * E).norm() / (20 * pi / 3 * E.norm());
  const Vec3 e = Vec3(1, 2, -0.5).normalized();
  r = s.solve(squirmer_slip(m, e, 1.0, 0.0));
  err.sq_force = (r.moments[0].force - 4 * pi * e).norm() / (4 * pi);
  err.sq_torque = r.moments[0].torque.norm() / (4 * pi);
  r = s.solve(squirmer_slip(m, e, 0.0, 1.0));
  const Mat3 Q = e * e.transpose() - Mat3::Identity() / 3;
  const double sc = 4 * pi * Q.norm();
  err.sq_stresslet = (r.moments[0].stresslet - 4 * pi * Q).norm() / sc;
  err.sq_traction = (r.moments[0].stresslet_traction - 12 * pi / 5 * Q).norm() / sc;
  err.sq_velocity = (r.moments[0].stresslet_velocity - 8 * pi / 5 * Q).norm() / sc;
  return err;
}

TEST(BemSingleSphere, ExactResultsAndConvergence) {
  const SingleErrors e1 = single_sphere_errors(1), e2 = single_sphere_errors(2);
  // Level 2 (486 unknowns) measured: translation 2.5e-9 (rigid translation is reproduced
  // to the quadrature error), rotation and strain 3.7e-4, squirmer force 4.3e-6, squirmer
  // stresslet 3.8e-4 (traction part 1.0e-4, velocity part 2.8e-4); margins ×3-4.
  EXPECT_LT(e2.force, 1e-8);
  EXPECT_LT(e2.torque, 1.2e-3);
  EXPECT_LT(e2.strain, 1.2e-3);
  EXPECT_LT(e2.sq_force, 1.5e-5);
  // Zero in the continuum by the axial symmetry of the slip; the mesh is not symmetric
  // about e, so the discretisation leaves 1e-8 (measured); bound 1e-6.
  EXPECT_LT(e2.sq_torque, 1e-6);
  EXPECT_LT(e2.sq_stresslet, 1.2e-3);
  EXPECT_LT(e2.sq_traction, 3e-4);
  EXPECT_LT(e2.sq_velocity, 9e-4);
  // Observed order ≈ 4 in h ∝ 1/level (error ratio 15 from level 1 to 2): require order
  // ≥ 3, i.e. ratio ≥ 8, so that a loss of the quadratic elements' accuracy fails.
  EXPECT_GT(e1.torque / e2.torque, 8.0);
  EXPECT_GT(e1.strain / e2.strain, 8.0);
  EXPECT_GT(e1.sq_stresslet / e2.sq_stresslet, 8.0);
}

TEST(BemTwoSpheres, ResistanceFunctionsAtS3) {
  // resistance.md §5 at s = 3 (7 digits). Level 3 (1086 unknowns per half system),
  // uniform mesh: measured relative error ≤ 2e-4 for the functions above 1e-2 (absolute
  // ≤ 2e-6 for the small ones); bounds ×3 (relative 6e-4, absolute 1e-5).
  const double ref[22] = {1.36848,    -0.670175,   1.092102,   -0.2971759, -0.05674648, 0.1853881,
                          1.001959,   -0.03714535, 1.017986,   0.02166467, 0.3259383,   -0.5302782,
                          0.01620443, -0.02899825, -0.001562357, 0.04815585, 1.085349,  0.182265,
                          1.01454,    -0.06118966, 1.00052,    -0.00822855};
  const Vec3 d = Vec3(0.2, -0.4, 0.9).normalized(), c1(0.5, 0.1, -1.0);
  BemSolver s(3, c1, c1 + 3.0 * d, default_grading(1.0));
  const auto r = rigid_resistance(s);
  for (int k = 0; k < 22; ++k)
    EXPECT_NEAR(r[k], ref[k], std::max(6e-4 * std::abs(ref[k]), 1e-5)) << resistance_names()[k];
}

TEST(BemTwoSpheres, ReciprocityAndSymmetry) {
  // The Lorentz reciprocal theorem ties the coupling measured in two different problems:
  // F on sphere 1 held in a strain Q = dd − I/3 is (8π/3) XG11 d, the same XG11 as from the
  // stresslet of a translating sphere; the torque on sphere 1 rotating about t gives YB11
  // through F1 = −4π YB11 d × t. Equal to the discretisation error (1e-4 at level 3, s =
  // 2.5); bound 1e-3 relative.
  const Vec3 d = Vec3::UnitZ(), t = Vec3::UnitX();
  BemSolver s(3, Vec3::Zero(), 2.5 * d, default_grading(0.5));
  const auto r = rigid_resistance(s);
  const auto& m = s.mesh(0);
  const auto zero = squirmers::core::RowMatX3::Zero(m.num_nodes(), 3);
  const Mat3 Q = d * d.transpose() - Mat3::Identity() / 3;
  auto mo = s.solve(linear_velocity(m, -Q), zero).moments;
  EXPECT_NEAR(mo[0].force.dot(d) / (8 * pi / 3), r[10], 1e-3 * std::abs(r[10]));  // XG11
  EXPECT_NEAR(mo[1].force.dot(d) / (8 * pi / 3), r[11], 1e-3 * std::abs(r[11]));  // XG12
  mo = s.solve(rigid_velocity(m, Vec3::Zero(), t), zero).moments;
  EXPECT_NEAR(-mo[0].force.dot(d.cross(t)) / (4 * pi), r[4], 1e-3 * std::abs(r[4]));  // YB11
  EXPECT_NEAR(-mo[1].force.dot(d.cross(t)) / (4 * pi), r[5], 1e-3 * std::abs(r[5]));  // YB12
  // Both spheres translating along d: forces equal (mirror symmetry of the pair), and
  // F = −6π (XA11 + XA12) U (rounding / quadrature level, 1e-9).
  mo = s.solve(rigid_velocity(m, d, Vec3::Zero()), rigid_velocity(s.mesh(1), d, Vec3::Zero()))
           .moments;
  EXPECT_NEAR(mo[0].force.dot(d), mo[1].force.dot(d), 1e-9);
  EXPECT_NEAR(-mo[0].force.dot(d) / (6 * pi), r[0] + r[1], 1e-9);
}

TEST(BemInput, BadArgumentsThrow) {
  EXPECT_THROW(BemSolver(0, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(BemSolver(2, Vec3::Zero(), Vec3(0, 0, 1.9), Grading{}), std::invalid_argument);
  EXPECT_THROW(required_level(1e-4), std::invalid_argument);
  BemSolver s(1, Vec3::Zero());
  EXPECT_THROW(s.solve(squirmers::core::RowMatX3::Zero(5, 3)), std::invalid_argument);
  EXPECT_THROW(squirmer_slip(s.mesh(0), Vec3::Zero(), 1, 0), std::invalid_argument);
}

}  // namespace
