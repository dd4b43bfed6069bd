// The particle stress of model.md §7: exact single-body values (Einstein, the solitary
// squirmer 1.4, the dipolar sphere of Brenner 4.3), the two-body stresslet against the
// independent 22×22 pair matrix of resistance/, the decomposition adding up to the
// engine's U* and stresslet, the elastic part (2.9), sparse = dense, particle relabelling,
// and the Rheometer's sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/hydrodynamics/pair/resistance_assembly.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/resistance/pair_matrix.hpp"
#include "squirmers/resistance/scalars.hpp"
#include "squirmers/stress/rheometer.hpp"
#include "physics_support.hpp"

using namespace squirmers;
using namespace squirmers::stress;
using core::Mat3;
using core::RowMatX3;
using core::Vec3;

namespace {

hydrodynamics::ResistanceScalars table(double s) { return resistance::default_table()(s); }

test_support::Physics shear_terms() {
  test_support::Physics t;
  t.forcing.gradient = forcing::simple_shear(1.0);
  return t;
}

StressEvaluator make(const box::Domain& d, const test_support::Physics& t) {
  return test_support::evaluator(d, t, table, std::make_shared<forcing::SolitarySquirming>());
}

Mat3 tensor(const RowMatX9& m, int i) { return from_row9(m.row(i)); }

Mat3 traceless_ee(const Vec3& e) { return e * e.transpose() - Mat3::Identity() / 3.0; }

// Largest |a − b| relative to the largest |b| (the scale of the compared quantity).
double rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

// Einstein: an isolated free sphere in shear has S = (20/3)π E∞, H_xy = 10π/3 and no other
// component, U* = Ω* = 0. Every operation is a product of exact constants: 1e-14.
TEST(Stress, IsolatedInertSphereIsEinstein) {
  RowMatX3 x(1, 3), e(1, 3);
  x << 0.3, -1.0, 2.0;
  e << 0.0, 0.0, 1.0;
  const ParticleStress s = make(box::Domain::unbounded(), shear_terms()).evaluate(x, e, 0.0);
  Mat3 expect = Mat3::Zero();
  expect(0, 1) = expect(1, 0) = 10.0 * M_PI / 3.0;
  EXPECT_LT((tensor(s.total(), 0) - expect).norm(), 1e-14 * expect.norm());
  EXPECT_EQ(s.U.norm(), 0.0);
  EXPECT_EQ(s.W.norm(), 0.0);
  EXPECT_EQ(tensor(s.squirming(), 0).norm(), 0.0);
  EXPECT_EQ(tensor(s.bottom_heaviness(), 0).norm(), 0.0);
}

// Solitary squirmer in shear (1.4): S = (20/3)πE∞ + 4πB2(ee − I/3), U* = (2/3)B1 e, Ω* = 0;
// the squirming contribution is exactly 4πB2(ee − I/3) (R_SU of one sphere is zero).
TEST(Stress, SolitarySquirmerStresslet) {
  test_support::Physics t = shear_terms();
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 7.5;
  RowMatX3 x(1, 3), e(1, 3);
  x << 0.0, 0.0, 0.0;
  e << 0.6, -0.8, 0.0;
  const ParticleStress s = make(box::Domain::unbounded(), t).evaluate(x, e, 0.0);
  const Vec3 ev = e.row(0).transpose();
  const Mat3 sq = 4.0 * M_PI * t.forcing.B2 * traceless_ee(ev);
  Mat3 ein = Mat3::Zero();
  ein(0, 1) = ein(1, 0) = 10.0 * M_PI / 3.0;
  EXPECT_LT((tensor(s.squirming(), 0) - sq).norm(), 1e-13 * sq.norm());
  EXPECT_LT((tensor(s.total(), 0) - sq - ein).norm(), 1e-13 * sq.norm());
  EXPECT_LT((s.U.row(0).transpose() - 2.0 / 3.0 * t.forcing.B1 * ev).norm(), 1e-14);
  EXPECT_LT(s.W.norm(), 1e-14);
}

// Dipolar sphere (Brenner, paper 4.3): gravity torque T0 ĝ×e with ĝ = −x, T0 = 8π, at the
// fixed angle sin θ = −4π/T0 the torque is exactly 4π ẑ = 8π Ω∞ reversed, so Ω = 0
// (Ω* = ẑ/2) and H gains the antisymmetric part H_xy − H_yx = T_z = 4π (2π in the paper's
// (H_xy − H_yx)/2); the symmetric part stays 10π/3. This is what fixes the sign of S'.
TEST(Stress, DipolarSphereAntisymmetricStressIsBrenner) {
  test_support::Physics t = shear_terms();
  t.forcing.gravity_torque = 8.0 * M_PI;
  t.forcing.g_hat = Vec3(-1.0, 0.0, 0.0);
  const double th = std::asin(-4.0 * M_PI / t.forcing.gravity_torque);
  RowMatX3 x(1, 3), e(1, 3);
  x << 0.0, 0.0, 0.0;
  e << std::cos(th), std::sin(th), 0.0;
  const ParticleStress s = make(box::Domain::unbounded(), t).evaluate(x, e, 0.0);
  const Mat3 h = tensor(s.total(), 0);
  EXPECT_NEAR(s.W(0, 2), 0.5, 1e-14);
  EXPECT_NEAR(0.5 * (h(0, 1) - h(1, 0)), 2.0 * M_PI, 1e-13);
  EXPECT_NEAR(0.5 * (h(0, 1) + h(1, 0)), 10.0 * M_PI / 3.0, 1e-13);
  EXPECT_NEAR(tensor(s.bottom_heaviness(), 0)(0, 1), 2.0 * M_PI, 1e-13);
}

// Two free spheres with every term on (shear, solitary squirming, gravity, repulsion), in
// the unbounded fluid: pairwise additivity is then the exact two-body problem, so the
// stresslet must equal the one from the independent 22×22 grand resistance matrix
// (resistance::pair_matrix_22, sign convention (F, L, S) = R·(−U*, −Ω*, E)):
//   R12·(U*; Ω*) = Φ:E + F_ext,  S = −R_SU·(U*; Ω*) + R_SE:E + S_sq.
// Both sides are one 12×12 solve of the same scalars: agreement to 1e-12 relative (the
// condition number at gap 0.05 is ~1e2, so round-off stays near 1e-14).
TEST(Stress, TwoBodyStressletMatchesPairMatrix) {
  test_support::Physics t = shear_terms();
  t.forcing.B1 = 1.5;
  t.forcing.B2 = -3.0;
  t.forcing.gravity_torque = 5.0;
  t.forcing.g_hat = Vec3(0.0, -1.0, 0.0);
  t.forcing.alpha1 = 1e-2;
  t.forcing.alpha2 = 30.0;
  RowMatX3 x(2, 3), e(2, 3);
  x << 0.1, 0.2, -0.3, 1.6, 1.3, 0.7;
  e << 0.0, 0.6, 0.8, -1.0, 0.0, 0.0;
  const ParticleStress s = make(box::Domain::unbounded(), t).evaluate(x, e, 0.0);

  const Vec3 r = (x.row(1) - x.row(0)).transpose();
  const auto M = resistance::pair_matrix_22(r, resistance::default_table()(r.norm()));
  Mat3 em = Mat3::Zero();
  em(0, 1) = em(1, 0) = 0.5;
  const core::Vec5 ev = core::to_vec5(em);
  Eigen::Matrix<double, 10, 1> strain;
  strain << ev, ev;
  Eigen::Matrix<double, 12, 1> fext = Eigen::Matrix<double, 12, 1>::Zero();
  const double gap = r.norm() - 2.0;
  const Vec3 frep = t.forcing.alpha1 * t.forcing.alpha2 / std::expm1(t.forcing.alpha2 * gap) * r.normalized();
  for (int a = 0; a < 2; ++a) {
    const Vec3 ea = e.row(a).transpose();
    fext.segment<3>(6 * a) += 4.0 * M_PI * t.forcing.B1 * ea + (a == 0 ? -frep : frep);
    fext.segment<3>(6 * a + 3) += t.forcing.gravity_torque * t.forcing.g_hat.cross(ea);
  }
  const Eigen::Matrix<double, 12, 1> uw =
      M.topLeftCorner<12, 12>().llt().solve(M.topRightCorner<12, 10>() * strain + fext);
  const Eigen::Matrix<double, 10, 1> S = -M.bottomLeftCorner<10, 12>() * uw +
                                         M.bottomRightCorner<10, 10>() * strain;
  Eigen::MatrixXd got(2, 9), want(2, 9);
  for (int a = 0; a < 2; ++a) {
    const Mat3 sq = 4.0 * M_PI * t.forcing.B2 * traceless_ee(e.row(a).transpose());
    want.row(a) = to_row9(core::from_vec5(S.segment<5>(5 * a)) + sq);
    got.row(a) = s.stresslet().row(a);
    EXPECT_LT((s.U.row(a).transpose() - uw.segment<3>(6 * a)).norm(), 1e-12 * uw.norm());
    EXPECT_LT((s.W.row(a).transpose() - uw.segment<3>(6 * a + 3)).norm(), 1e-12 * uw.norm());
  }
  EXPECT_LT(rel_diff(got, want), 1e-12);
}

// The three contributions add up to the total, their U* parts to the engine's U*, and the
// stresslet to the one from the engine's dense R_SU, R_SE (hydrodynamics/pair/resistance_assembly):
// 27 random spheres in the periodic box at c = 0.1 with every term on. Exact algebraic
// identities evaluated in two orders: 1e-12 relative. (A cutoff of 3a keeps R positive
// definite: without one the pairwise-additive R of 27 spheres has three negative
// eigenvalues, the collective translations; docs/stress.md.)
TEST(Stress, DecompositionAddsUpToTheEngine) {
  const int n = 27;
  const double side = std::cbrt(4.0 * M_PI * n / (3.0 * 0.1));
  const box::Domain dom = box::Domain::lees_edwards(side, 1.0);
  const dynamics::Configuration c = dynamics::random_configuration(n, side, true, 0.02, 7);
  const double delta = 0.0;  // the configuration is non-overlapping at offset 0
  test_support::Physics t = shear_terms();
  t.model.cutoff = 3.0;
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 7.5;
  t.forcing.gravity_torque = 20.0;
  t.forcing.g_hat = Vec3(0.0, -1.0, 0.0);
  t.forcing.alpha1 = 1e-2;
  t.forcing.alpha2 = 100.0;
  const ParticleStress s = make(dom, t).evaluate(c.x, c.e, delta);

  dynamics::ForceBalance fb = test_support::balance(dom, t, table, std::make_shared<forcing::SolitarySquirming>());
  RowMatX3 U, W;
  fb.solve(c.x, c.e, fb.domain().lattice(delta), U, W);
  EXPECT_LT(rel_diff(s.U, U), 1e-12);
  EXPECT_LT(rel_diff(s.W, W), 1e-12);

  const auto f = hydrodynamics::evaluate_scalars(fb.model().pairs(), table);
  const auto cpl = hydrodynamics::assemble_stresslet_couplings(n, fb.model().pairs(), f);
  Eigen::VectorXd uw(6 * n), einf(5 * n);
  for (int k = 0; k < n; ++k) {
    uw.segment<3>(6 * k) = U.row(k).transpose();
    uw.segment<3>(6 * k + 3) = W.row(k).transpose();
    einf.segment<5>(5 * k) = fb.forcing().strain();
  }
  const Eigen::VectorXd S = cpl.se * einf - cpl.su * uw;
  Eigen::MatrixXd want(n, 9), got = s.stresslet() - s.squirm;
  for (int k = 0; k < n; ++k) want.row(k) = to_row9(core::from_vec5(S.segment<5>(5 * k)));
  EXPECT_LT(rel_diff(got, want), 1e-12);
  EXPECT_LT(rel_diff(s.total(), RowMatX9(s.stresslet() + s.torque + s.elastic)), 1e-14);
  // Every part is non-trivial here, so the test sees each of them.
  for (const RowMatX9* p : {&s.drag_shear, &s.drag_squirm, &s.drag_torque, &s.elastic})
    EXPECT_GT(p->cwiseAbs().maxCoeff(), 1e-6);
}

// J (2.9): Σ_i J_i = −Σ_pairs r_ij F_ij. Two spheres on the x axis at gap ε: J_xx of each is
// −(1/2)|F| r, everything else zero; the force is α1α2/expm1(α2ε). Exact: 1e-14.
TEST(Stress, ElasticStressOfOnePair) {
  test_support::Physics t;  // still fluid: only the repulsion acts
  t.forcing.alpha1 = 1e-2;
  t.forcing.alpha2 = 1000.0;
  const double gap = (2.0 + 1e-3) - 2.0;  // the gap the code sees (2.001 is not exact)
  RowMatX3 x(2, 3), e(2, 3);
  x << 0.0, 0.0, 0.0, 2.0 + 1e-3, 0.0, 0.0;
  e << 0.0, 0.0, 1.0, 0.0, 0.0, 1.0;
  const ParticleStress s = make(box::Domain::unbounded(), t).evaluate(x, e, 0.0);
  const double f = t.forcing.alpha1 * t.forcing.alpha2 / std::expm1(t.forcing.alpha2 * gap);
  for (int a = 0; a < 2; ++a) {
    Mat3 want = Mat3::Zero();
    want(0, 0) = -0.5 * f * (2.0 + gap);
    EXPECT_LT((tensor(s.elastic, a) - want).norm(), 1e-14 * want.norm());
  }
  EXPECT_LT(s.U(0, 0), 0.0);  // pushed apart
  EXPECT_NEAR(s.min_gap, gap, 1e-15);
}

// Relabelling the particles permutes the result; sparse Cholesky (with a cutoff) equals the
// dense one with the same cutoff. Same linear system by different routes: 1e-12.
TEST(Stress, RelabellingAndSparseDense) {
  const int n = 20;
  const double side = std::cbrt(4.0 * M_PI * n / (3.0 * 0.1));
  const box::Domain dom = box::Domain::lees_edwards(side, 1.0);
  const dynamics::Configuration c = dynamics::random_configuration(n, side, true, 0.02, 3);
  test_support::Physics t = shear_terms();
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 7.5;
  t.forcing.gravity_torque = 3.0;
  t.model.cutoff = 3.5;
  t.model.solver = hydrodynamics::SolverKind::Dense;
  const ParticleStress dense = make(dom, t).evaluate(c.x, c.e, 0.0);
  t.model.solver = hydrodynamics::SolverKind::Sparse;
  const ParticleStress sparse = make(dom, t).evaluate(c.x, c.e, 0.0);
  EXPECT_LT(rel_diff(sparse.total(), dense.total()), 1e-12);

  RowMatX3 xr = c.x.colwise().reverse(), er = c.e.colwise().reverse();
  const ParticleStress rev = make(dom, t).evaluate(xr, er, 0.0);
  EXPECT_LT(rel_diff(RowMatX9(rev.total().colwise().reverse()), dense.total()), 1e-12);
}

// The Rheometer samples the initial state and then every sample_every steps; its first
// sample is the evaluator's stress of the initial state; arguments are checked.
TEST(Stress, RheometerSampling) {
  dynamics::Scene sc;
  sc.hydrodynamics = hydrodynamics::ModelKind::Pairwise;  // with a cutoff
  sc.n = 8;
  sc.c = 0.05;
  sc.Sq = 0.0;
  sc.J_sh = 1e-2;
  sc.seed = 4;
  sc.dt = 1e-2;
  sc.cutoff = 3.0;
  Rheometer rh(sc, table, std::make_shared<forcing::SolitarySquirming>());
  const ParticleStress s0 = rh.evaluate_now();
  const RheologyRecord rec = rh.run(0.2, 5, 2);
  ASSERT_EQ(rec.t.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(rec.t[k], 0.05 * k, 1e-12);
  EXPECT_EQ(rec.state_t.size(), 3u);
  const auto avg = average_pieces(s0);
  for (int q = 0; q < kNumPieces * 9; ++q) EXPECT_EQ(rec.pieces[q], avg.data()[q]);
  EXPECT_THROW(rh.run(1.0, 0, 0), std::invalid_argument);
  EXPECT_THROW(rh.run(1.0, 1, -1), std::invalid_argument);
}

// Lees–Edwards minimum image: two spheres on either side of the y boundary, whose nearest
// images are a given separation apart only at offset delta, have the stress of the same
// pair in the unbounded fluid (the image displaced by (delta, L, 0) is the partner).
// Same pair, same scalars, one translated: 1e-12.
TEST(Stress, LeesEdwardsImageAcrossTheBoundary) {
  const double side = 12.0, delta = 4.3;
  const Vec3 sep(0.7, 2.2, -0.4);
  RowMatX3 x(2, 3), e(2, 3);
  x << 1.0, side - 1.0, 5.0, 1.0 + sep.x() - delta, side - 1.0 + sep.y() - side, 5.0 + sep.z();
  e << 1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
  test_support::Physics t = shear_terms();
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 7.5;
  const ParticleStress per = make(box::Domain::lees_edwards(side, 1.0), t).evaluate(x, e, delta);
  RowMatX3 xu(2, 3);
  xu << 0.0, 0.0, 0.0, sep.x(), sep.y(), sep.z();
  const ParticleStress unb = make(box::Domain::unbounded(), t).evaluate(xu, e, 0.0);
  EXPECT_LT(rel_diff(per.total(), unb.total()), 1e-12);
  EXPECT_LT(rel_diff(per.U, unb.U), 1e-12);
}
