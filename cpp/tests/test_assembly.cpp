// forcing/ and hydrodynamics/pair/: repulsion, gravity torque, squirming models, and the
// structure of the pairwise-additive R, Φ, R_SU, R_SE for arbitrary pair scalars (symmetry,
// labelling independence, rotation covariance, dense = sparse, Φ = R_SUᵀ). The physics of
// the assembled matrices with the real resistance functions is in test_dynamics_physics.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/forcing/gravity.hpp"
#include "squirmers/forcing/repulsion.hpp"
#include "squirmers/hydrodynamics/pair/resistance_assembly.hpp"
#include "squirmers/forcing/squirming.hpp"
#include "physics_support.hpp"

using namespace squirmers;
using namespace squirmers::hydrodynamics;
using namespace squirmers::forcing;
using dynamics::ForceBalance;
using test_support::Physics;
using hydrodynamics::SolverKind;
using core::Mat5;
using core::RowMatX5;
using core::Vec5;
using core::Mat3;
using core::RowMatX3;
using core::Vec3;

namespace {

RowMatX3 unit_rows(int n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> nd;
  RowMatX3 e(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) e(i, k) = nd(g);
    e.row(i).normalize();
  }
  return e;
}

// Positions on a jittered grid with spacing 3 (no overlaps).
RowMatX3 grid_points(int n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  RowMatX3 x(n, 3);
  for (int i = 0; i < n; ++i)
    x.row(i) << 3.0 * (i % 4) + u(g), 3.0 * ((i / 4) % 4) + u(g), 3.0 * (i / 16) + u(g);
  return x;
}

// Smooth arbitrary "resistance functions": every scalar a distinct function of s, so any
// mix-up of indices or of 11/12 parts shows.
ResistanceScalars fake_scalars(double s) {
  ResistanceScalars f;
  for (int k = 0; k < kNumResistanceScalars; ++k)
    f[k] = (k % 2 == 0 ? 1.0 : 0.0) + (0.3 + 0.05 * k) * std::pow(2.0 / s, 1 + k % 5) *
                                          (k % 3 == 0 ? -1.0 : 1.0);
  return f;
}

// The isolated-sphere values: X^A_11 = Y^A_11 = X^C_11 = Y^C_11 = X^M_11 = Y^M_11 = Z^M_11 = 1,
// everything else 0 (resistance.md §1).
ResistanceScalars isolated_scalars(double) {
  ResistanceScalars f{};
  for (int k : {rs::XA11, rs::YA11, rs::XC11, rs::YC11, rs::XM11, rs::YM11, rs::ZM11}) f[k] = 1.0;
  return f;
}

Mat3 random_rotation(unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> nd;
  Eigen::Quaterniond q(nd(g), nd(g), nd(g), nd(g));
  return q.normalized().toRotationMatrix();
}

// The 5 × 5 action of a rotation on traceless symmetric tensors in the 5-vector basis.
Mat5 rotation5(const Mat3& q) {
  Mat5 m;
  for (int n = 0; n < 5; ++n) m.col(n) = to_vec5(q * from_vec5(Vec5::Unit(n)) * q.transpose());
  return m;
}

}  // namespace

// ---------------------------------------------------------------- repulsion (model.md §6)

TEST(Repulsion, AccurateFromTinyToLargeArgument) {
  // Reference e^{−x}/(1 − e^{−x}): for x ≤ 1e-3 from its Laurent series 1/x − 1/2 + x/12 −
  // x³/720 (next term x⁵/30240 < 1e-16·(1/x) there); for x ≥ 1 directly (1 − e^{−x} has no
  // cancellation, relative error a few ulp). Tolerance 1e-14 relative: a few ulp of expm1
  // and of the reference.
  const double a1 = 1e-2, a2 = 1000.0;
  for (double x : {1e-8, 1e-6, 1e-3}) {
    const double ref = 1.0 / x - 0.5 + x / 12.0 - x * x * x / 720.0;
    EXPECT_NEAR(repulsion_magnitude(a1, a2, x / a2) / (a1 * a2), ref, 1e-14 * ref) << x;
  }
  for (double x : {1.0, 10.0, 100.0, 700.0}) {
    const double ref = std::exp(-x) / (1.0 - std::exp(-x));
    EXPECT_NEAR(repulsion_magnitude(a1, a2, x / a2) / (a1 * a2), ref, 1e-14 * ref) << x;
  }
  EXPECT_EQ(repulsion_magnitude(a1, a2, 1.0), 0.0);  // α2ε = 1000: underflow to 0, not NaN
}

TEST(Repulsion, PushesApartAlongLineOfCentresAndBalances) {
  const double gap = 1.0 / 1024;  // exact in binary, so r − 2 recovers it exactly
  box::PairList pairs{{0, 1, Vec3(2.0 + gap, 0.0, 0.0), 2.0 + gap}};
  Eigen::VectorXd fl = Eigen::VectorXd::Zero(12);
  add_repulsion(pairs, 1e-2, 1000.0, fl);
  const double f = repulsion_magnitude(1e-2, 1000.0, gap);
  EXPECT_NEAR(fl[0], -f, 1e-15 * f);  // sphere 0 sits at −x of sphere 1
  EXPECT_NEAR(fl[6], f, 1e-15 * f);
  EXPECT_EQ(fl.segment<3>(3).norm() + fl.segment<3>(9).norm(), 0.0);  // no torque
  EXPECT_EQ(fl.segment<3>(0).tail<2>().norm(), 0.0);
}

// ---------------------------------------------------------------- gravity (model.md §5)

TEST(Gravity, TorqueTurnsOrientationTowardsMinusG) {
  // de/dt = (T/8π) × e for a free sphere; with T = T0 ĝ × e, (T × e)·(−ĝ) = T0 |ĝ × e|² > 0.
  const RowMatX3 e = unit_rows(20, 4);
  const Vec3 g(0.0, -1.0, 0.0);
  Eigen::VectorXd fl = Eigen::VectorXd::Zero(6 * 20);
  add_gravity_torque(2.5, g, e, fl);
  for (int i = 0; i < 20; ++i) {
    const Vec3 t = fl.segment<3>(6 * i + 3), ei = e.row(i).transpose();
    EXPECT_NEAR(t.norm(), 2.5 * g.cross(ei).norm(), 1e-14);
    EXPECT_NEAR(t.cross(ei).dot(-g), 2.5 * g.cross(ei).squaredNorm(), 1e-13);
    EXPECT_EQ(fl.segment<3>(6 * i).norm(), 0.0);
  }
}

// ---------------------------------------------------------------- squirming

TEST(Squirming, SolitaryForceAndStresslet) {
  // model.md §2: held fixed, F = 4πμaB1 e, L = 0, S = 4πμa²B2 (ee − I/3).
  const RowMatX3 e = unit_rows(3, 5);
  Eigen::VectorXd fl = Eigen::VectorXd::Zero(18);
  RowMatX5 s = RowMatX5::Zero(3, 5);
  SolitarySquirming().add(e, {}, 1.5, -3.0, fl, &s);
  for (int i = 0; i < 3; ++i) {
    const Vec3 ei = e.row(i).transpose();
    EXPECT_LT((fl.segment<3>(6 * i) - 4 * M_PI * 1.5 * ei).norm(), 1e-14);
    EXPECT_EQ(fl.segment<3>(6 * i + 3).norm(), 0.0);
    const Mat3 S = from_vec5(s.row(i).transpose());
    EXPECT_LT((S - 4 * M_PI * -3.0 * (ei * ei.transpose() - Mat3::Identity() / 3)).norm(), 1e-13);
  }
}

TEST(Squirming, PairSuperpositionWithFarFieldLimitsIsSolitary) {
  // squirming.md §1: as r → ∞, X^F1_1 = Y^F1_1 = 4π and X^S2_1 = Y^S2_1 = Z^S2_1 = 4π, all
  // else 0. The superposition of §3 must then give the solitary result exactly (this checks
  // the mode-2 decomposition E = (3/2)E_dd(dd − I/3) + dE_d⊥ + E_d⊥d + E_⊥⊥). Round-off 1e-12.
  SquirmPairValues lim{};
  lim[XF1] = lim[YF1] = lim[XS2] = lim[YS2] = lim[ZS2] = 4 * M_PI;
  const PairSquirming pair([lim](double) { return lim; });
  const RowMatX3 x = grid_points(10, 6), e = unit_rows(10, 7);
  const box::PairList pairs =
      box::find_pairs_brute(box::Domain::unbounded().lattice(0.0), x, box::kNoCutoff);
  Eigen::VectorXd f1 = Eigen::VectorXd::Zero(60), f2 = f1;
  RowMatX5 s1 = RowMatX5::Zero(10, 5), s2 = s1;
  pair.add(e, pairs, 0.7, 1.9, f1, &s1);
  SolitarySquirming().add(e, pairs, 0.7, 1.9, f2, &s2);
  EXPECT_LT((f1 - f2).norm(), 1e-12);
  EXPECT_LT((s1 - s2).norm(), 1e-12);
}

TEST(Squirming, PairSphereResultIsRotationCovariant) {
  double f[kSquirmPerSphere];
  for (int k = 0; k < kSquirmPerSphere; ++k) f[k] = 0.3 + 0.7 * k;
  const Vec3 e = Vec3(0.3, -0.5, 0.8).normalized(), d = Vec3(-0.2, 0.9, 0.1).normalized();
  const Mat3 q = random_rotation(8);
  const SquirmPairResult a = squirm_pair_sphere(f, e, d, 1.1, -0.6);
  const SquirmPairResult b = squirm_pair_sphere(f, q * e, q * d, 1.1, -0.6);
  EXPECT_LT((q * a.force - b.force).norm(), 1e-13);
  EXPECT_LT((q * a.torque - b.torque).norm(), 1e-13);
  EXPECT_LT((q * a.stresslet * q.transpose() - b.stresslet).norm(), 1e-13);
  EXPECT_NEAR(a.stresslet.trace(), 0.0, 1e-13);
}

// ---------------------------------------------------------------- pair blocks and assembly

namespace {
struct Assembled {
  Eigen::MatrixXd R;
  Eigen::VectorXd phi;
  StressletCouplings sc;
};
Assembled assemble_all(const RowMatX3& x, const ResistanceFunctions& fn, const Vec5& e) {
  const int n = static_cast<int>(x.rows());
  const box::PairList pairs =
      box::find_pairs_brute(box::Domain::unbounded().lattice(0.0), x, box::kNoCutoff);
  const auto f = evaluate_scalars(pairs, fn);
  Assembled a;
  assemble_R_dense(n, pairs, f, a.R);
  a.phi = assemble_phi_E(n, pairs, f, e);
  a.sc = assemble_stresslet_couplings(n, pairs, f);
  return a;
}
}  // namespace

TEST(Assembly, IsolatedSpheresGiveStokesDragAndEinsteinStresslet) {
  // Pairs with the isolated-sphere values add nothing: R = diag(6π I, 8π I), Φ = 0,
  // R_SU = 0, R_SE = (20/3)π I (resistance.md §1, validation.md single bodies).
  const RowMatX3 x = grid_points(6, 9);
  Vec5 e;
  e << 0.1, -0.4, 0.7, 0.2, 0.3;
  const Assembled a = assemble_all(x, isolated_scalars, e);
  Eigen::VectorXd diag(36);
  for (int k = 0; k < 6; ++k) diag.segment<6>(6 * k) << Vec3::Constant(6 * M_PI), Vec3::Constant(8 * M_PI);
  EXPECT_LT((a.R - Eigen::MatrixXd(diag.asDiagonal())).norm(), 1e-13);
  EXPECT_EQ(a.phi.norm(), 0.0);
  EXPECT_EQ(a.sc.su.norm(), 0.0);
  EXPECT_LT((a.sc.se - 20.0 / 3.0 * M_PI * Eigen::MatrixXd::Identity(30, 30)).norm(), 1e-13);
}

TEST(Assembly, SymmetricAndPhiIsTransposedStressletCoupling) {
  // Reciprocity: R = Rᵀ, R_SE = R_SEᵀ, and Φ:E∞ = R_SUᵀ·(E∞ on every particle) (the grand
  // resistance matrix is symmetric, resistance.md §1). Φ is computed by a closed form and
  // R_SU by projection, so this also checks one against the other. Round-off: entries O(10),
  // 1e-12 absolute.
  const RowMatX3 x = grid_points(12, 10);
  Vec5 e;
  e << 0.3, -0.2, 0.9, -0.5, 0.4;
  const Assembled a = assemble_all(x, fake_scalars, e);
  EXPECT_LT((a.R - a.R.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.sc.se - a.sc.se.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd e_all = e.replicate(12, 1);
  EXPECT_LT((a.phi - a.sc.su.transpose() * e_all).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Assembly, IndependentOfWhichParticleIsCalledFirst) {
  // Reversing the particle order relabels every pair (i, j) → (j', i'); the assembled
  // operators must be the same up to that permutation.
  const int n = 9;
  const RowMatX3 x = grid_points(n, 11);
  const RowMatX3 xr = x.colwise().reverse();
  Vec5 e;
  e << -0.3, 0.5, 0.1, 0.8, -0.6;
  const Assembled a = assemble_all(x, fake_scalars, e), b = assemble_all(xr, fake_scalars, e);
  auto perm = [n](int block) {
    Eigen::PermutationMatrix<Eigen::Dynamic> p(block * n);
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < block; ++c) p.indices()[block * k + c] = block * (n - 1 - k) + c;
    return p;
  };
  const auto p6 = perm(6), p5 = perm(5);
  EXPECT_LT((p6 * a.R * p6.transpose() - b.R).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((p6 * a.phi - b.phi).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((p5 * a.sc.su * p6.transpose() - b.sc.su).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((p5 * a.sc.se * p5.transpose() - b.sc.se).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Assembly, RotationCovariant) {
  // Rotating the configuration by Q rotates every block: R → Q6 R Q6ᵀ, R_SU → Q5 R_SU Q6ᵀ,
  // R_SE → Q5 R_SE Q5ᵀ (Q6 = diag(Q, Q) per particle; B, H are built from ε and stay
  // covariant under proper rotations).
  const int n = 5;
  const RowMatX3 x = grid_points(n, 12);
  const Mat3 q = random_rotation(13);
  const RowMatX3 xq = x * q.transpose();
  const Assembled a = assemble_all(x, fake_scalars, Vec5::Zero());
  const Assembled b = assemble_all(xq, fake_scalars, Vec5::Zero());
  Eigen::MatrixXd q6 = Eigen::MatrixXd::Zero(6 * n, 6 * n), q5 = Eigen::MatrixXd::Zero(5 * n, 5 * n);
  const Mat5 r5 = rotation5(q);
  for (int k = 0; k < 2 * n; ++k) q6.block<3, 3>(3 * k, 3 * k) = q;
  for (int k = 0; k < n; ++k) q5.block<5, 5>(5 * k, 5 * k) = r5;
  EXPECT_LT((q6 * a.R * q6.transpose() - b.R).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT((q5 * a.sc.su * q6.transpose() - b.sc.su).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT((q5 * a.sc.se * q5.transpose() - b.sc.se).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(Assembly, SparseEqualsDenseLowerTriangle) {
  const int n = 32;
  const RowMatX3 x = grid_points(n, 14);
  const box::Domain dom = box::Domain::unbounded();
  const box::PairList pairs = box::find_pairs(dom.lattice(0.0), x, 4.5);
  const auto f = evaluate_scalars(pairs, fake_scalars);
  Eigen::MatrixXd dense;
  assemble_R_dense(n, pairs, f, dense);
  const Eigen::MatrixXd sparse = Eigen::MatrixXd(assemble_R_sparse(n, pairs, f));
  EXPECT_LT((Eigen::MatrixXd(dense.triangularView<Eigen::Lower>()) - sparse).cwiseAbs().maxCoeff(),
            1e-13);
}

TEST(Assembly, OverlapNamesThePair) {
  box::PairList pairs{{3, 7, Vec3(1.999, 0, 0), 1.999}};
  try {
    evaluate_scalars(pairs, fake_scalars);
    FAIL() << "no exception";
  } catch (const core::OverlapError& e) {
    EXPECT_EQ(e.i, 3);
    EXPECT_EQ(e.j, 7);
    EXPECT_NE(std::string(e.what()).find("particles 3 and 7"), std::string::npos);
  }
}

// ---------------------------------------------------------------- force balance

namespace {
ResistanceFunctions never_called() {
  return [](double) -> ResistanceScalars {
    ADD_FAILURE() << "resistance functions evaluated";
    return isolated_scalars(0);
  };
}
}  // namespace

TEST(ForceBalance, SolitarySquirmerAndBottomHeavyTorque) {
  // One particle, no pairs: R = diag(6π, 8π), so U* = 4πB1 e/(6π) = (2/3)B1 e and
  // Ω* = T0 ĝ × e/(8π) (model.md §2, §5).
  Physics t;
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 4.0;
  t.forcing.gravity_torque = 3.0;
  t.forcing.g_hat = Vec3(0, 0, -1);
  ForceBalance fb = test_support::balance(box::Domain::unbounded(), t, never_called(),
                                          std::make_shared<SolitarySquirming>());
  RowMatX3 x = RowMatX3::Zero(1, 3), e(1, 3), U, W;
  e << 0.6, 0.0, 0.8;
  fb.solve(x, e, fb.domain().lattice(0.0), U, W);
  EXPECT_LT((U.row(0) - 1.0 * e.row(0)).norm(), 1e-15);
  const Vec3 w_ref = 3.0 * Vec3(0, 0, -1).cross(Vec3(0.6, 0, 0.8)) / (8 * M_PI);
  EXPECT_LT((W.row(0).transpose() - w_ref).norm(), 1e-15);
}

TEST(ForceBalance, NothingDrivenCostsNothing) {
  // Still fluid, inert, no torque, no repulsion: U* = 0 without evaluating any resistance
  // function or solving.
  Physics t;
  ForceBalance fb = test_support::balance(box::Domain::unbounded(), t, never_called(),
                                          std::make_shared<SolitarySquirming>());
  RowMatX3 x = grid_points(8, 15), e = unit_rows(8, 16), U, W;
  fb.solve(x, e, fb.domain().lattice(0.0), U, W);
  EXPECT_EQ(U.norm() + W.norm(), 0.0);
  EXPECT_EQ(fb.model().timings().solve, 0.0);
  EXPECT_EQ(fb.model().timings().assembly, 0.0);
}

TEST(ForceBalance, ForcingAndModelValidateNameTheField) {
  Physics t;
  t.model.cutoff = 1.5;
  EXPECT_THROW(t.model.validate(), std::invalid_argument);
  t.model.cutoff = box::kNoCutoff;
  t.forcing.g_hat = Vec3(0, 0, 2);
  EXPECT_THROW(t.forcing.validate(), std::invalid_argument);
  try {
    t.forcing.validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("g_hat"), std::string::npos) << e.what();
  }
}

TEST(Forcing, LinearFlowsGiveTheirStrainAndVorticity) {
  // Simple shear Γ = γ̇ x̂ŷ: E∞ = (γ̇/2)(x̂ŷ + ŷx̂), Ω∞ = −(γ̇/2)ẑ, u∞ = (γ̇y, 0, 0) exactly
  // (the values the shear-only code had); planar extension: E∞ = Γ = diag(ε̇, −ε̇, 0), Ω∞ = 0.
  // Exact comparisons: every entry is a product of γ̇ with 0, ½ or 1.
  forcing::Forcing f;
  EXPECT_FALSE(f.flows());
  f.gradient = forcing::simple_shear(2.0);
  core::Mat3 e = core::Mat3::Zero();
  e(0, 1) = e(1, 0) = 1.0;
  EXPECT_EQ(f.strain(), core::to_vec5(e));
  EXPECT_EQ(f.omega_inf(), Vec3(0.0, 0.0, -1.0));
  EXPECT_EQ(f.u_inf(Vec3(0.3, -0.7, 5.0)), Vec3(-1.4, 0.0, 0.0));
  f.gradient = forcing::planar_extension(2.0);
  EXPECT_EQ(f.strain(), core::to_vec5(core::Vec3(2.0, -2.0, 0.0).asDiagonal().toDenseMatrix()));
  EXPECT_EQ(f.omega_inf(), Vec3::Zero());
  EXPECT_EQ(f.u_inf(Vec3(0.3, -0.7, 5.0)), Vec3(0.6, 1.4, 0.0));
  // A flow with a trace (not incompressible) or a NaN is refused, naming the gradient.
  f.gradient(2, 2) = 1.0;
  EXPECT_THROW(f.validate(), std::invalid_argument);
  f.gradient(2, 2) = std::nan("");
  try {
    f.validate();
    ADD_FAILURE() << "a NaN gradient was accepted";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("velocity gradient"), std::string::npos) << ex.what();
  }
}

// ---------------------------------------------------------------- against resistance::pair_blocks

#include "squirmers/resistance/pair_matrix.hpp"

TEST(Assembly, PairBlocksAgreeWithResistanceAreaPairMatrices) {
  // Two independent writings of resistance.md §1 (this area's pair_blocks.cpp and the
  // resistance area's pair_matrix.cpp) on the real tabulated scalars, several separations
  // and directions. Both are the same formulas evaluated in a different order: 1e-12
  // relative to the largest entry (6π/(4ξ) at ξ = 1e-3: ~5e3).
  const auto& table = resistance::default_table();
  std::mt19937_64 g(21);
  std::normal_distribution<double> nd;
  for (double s : {2.001, 2.05, 2.5, 3.7, 9.0}) {
    const Vec3 d = Vec3(nd(g), nd(g), nd(g)).normalized();
    const ResistanceScalars f = table(s);
    const resistance::PairBlocks ex = resistance::pair_blocks(s * d, resistance::pair_excess(f));
    const resistance::PairBlocks full = resistance::pair_blocks(s * d, f);
    const PairR r = pair_R(f, d);
    const PairStresslet st = pair_stresslet(f, d);
    const double tol = 1e-12 * std::max(1.0, r.self_i.cwiseAbs().maxCoeff());
    Mat6 self_i, self_j, cross;
    self_i << ex.A[0][0], ex.B[0][0].transpose(), ex.B[0][0], ex.C[0][0];
    self_j << ex.A[1][1], ex.B[1][1].transpose(), ex.B[1][1], ex.C[1][1];
    cross << full.A[0][1], full.B[1][0].transpose(), full.B[0][1], full.C[0][1];
    EXPECT_LT((r.self_i - self_i).cwiseAbs().maxCoeff(), tol) << s;
    EXPECT_LT((r.self_j - self_j).cwiseAbs().maxCoeff(), tol) << s;
    EXPECT_LT((r.cross - cross).cwiseAbs().maxCoeff(), tol) << s;
    Mat56 su;
    su << full.G[0][1], full.H[0][1];
    EXPECT_LT((st.su_ij - su).cwiseAbs().maxCoeff(), tol) << s;
    su << full.G[1][0], full.H[1][0];
    EXPECT_LT((st.su_ji - su).cwiseAbs().maxCoeff(), tol) << s;
    su << ex.G[0][0], ex.H[0][0];
    EXPECT_LT((st.su_ii - su).cwiseAbs().maxCoeff(), tol) << s;
    su << ex.G[1][1], ex.H[1][1];
    EXPECT_LT((st.su_jj - su).cwiseAbs().maxCoeff(), tol) << s;
    EXPECT_LT((st.se_self - ex.M[0][0]).cwiseAbs().maxCoeff(), tol) << s;
    EXPECT_LT((st.se_cross - full.M[0][1]).cwiseAbs().maxCoeff(), tol) << s;
  }
}
