// Stokesian dynamics and lubrication dynamics (hydrodynamics/stokesian, lubrication,
// near_pairs.hpp): the far-field
// mobility's symmetry and its inverse against the exact two-sphere functions at the measured
// order, exactness for two spheres (resistance and squirming), positive definiteness of
// R_grand for dense random configurations, force-free swimming, translation invariance, the
// Lees–Edwards image, and the stress with every hydrodynamic model.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <vector>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/hydrodynamics/pair/far_pair_table.hpp"
#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/hydrodynamics/pair/resistance_assembly.hpp"
#include "squirmers/hydrodynamics/far_field/far_field_mobility.hpp"
#include "squirmers/hydrodynamics/near_pairs.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/resistance/scalars.hpp"
#include "squirmers/stress/particle_stress.hpp"
#include "physics_support.hpp"

using namespace squirmers;
using hydrodynamics::ModelKind;
using Hydrodynamics = hydrodynamics::ModelKind;
using hydrodynamics::Mat11;
using hydrodynamics::Mat22;
using core::RowMatX3;
using core::Vec3;
using Eigen::MatrixXd;

namespace {

const hydrodynamics::ResistanceFunctions kExact = [](double s) { return resistance::exact(s); };

Mat22 isolated_pair() {
  Mat22 g = Mat22::Zero();
  const Mat11 iso = hydrodynamics::far_mobility_self().inverse();
  g.block<11, 11>(0, 0) = g.block<11, 11>(11, 11) = iso;
  return g;
}

// Stand-in squirming pair functions (smooth in r): the N = 2 identities hold for any.
forcing::SquirmPairValues squirm_functions(double r) {
  forcing::SquirmPairValues v{};
  const double t = 2.0 / r;
  for (int k = 0; k < 2 * forcing::kSquirmPerSphere; ++k)
    v[k] = 0.3 * (1 + k % 3) * std::pow(t, 1 + k % 4) * (k % 2 == 0 ? 1.0 : -1.0);
  v[forcing::XF1] += 4 * M_PI;  // the solitary squirmer at infinity
  v[forcing::YF1] += 4 * M_PI;
  v[forcing::XS1] += 4 * M_PI;
  v[forcing::YS1] += 2 * M_PI;
  return v;
}

test_support::Physics terms(Hydrodynamics h, double r_lub = hydrodynamics::kDefaultLubricationCutoff) {
  test_support::Physics t;
  t.model.kind = h;
  t.model.r_lub = r_lub;
  t.model.solver = hydrodynamics::SolverKind::Dense;
  return t;
}

// Random non-overlapping configuration with some surface gaps pushed down to 1e-6: every
// fourth particle moves along the line of centres to gap 1e-6 from its nearest neighbour
// when that creates no overlap with the others.
dynamics::Configuration dense_configuration(int n, double c, bool periodic, std::uint64_t seed,
                                            double& min_gap) {
  const double L = std::cbrt(4 * M_PI * n / (3 * c));
  auto conf = dynamics::random_configuration(n, L, periodic, 1e-3, seed);
  const box::Domain dom = periodic ? box::Domain::lees_edwards(L, 1.0) : box::Domain::unbounded();
  for (int k = 0; k < n; k += 4) {
    const auto pairs = box::find_pairs(dom.lattice(0.0), conf.x, box::kNoCutoff);
    const box::Pair* best = nullptr;
    for (const auto& p : pairs)
      if ((p.i == k || p.j == k) && (!best || p.r < best->r)) best = &p;
    const Vec3 d = (best->i == k ? -1.0 : 1.0) * best->rij / best->r;  // from partner to k
    const RowMatX3 saved = conf.x;
    conf.x.row(k) += ((2.0 + 1e-6 - best->r) * d).transpose();
    for (const auto& p : box::find_pairs(dom.lattice(0.0), conf.x, box::kNoCutoff))
      if (p.r - 2.0 < 1e-6 * (1 - 1e-9)) {
        conf.x = saved;
        break;
      }
  }
  min_gap = dynamics::smallest_gap(dom.lattice(0.0), conf.x).gap;
  return conf;
}

}  // namespace

TEST(FarMobility, SymmetricBlocks) {
  for (const Vec3& x : {Vec3(2.3, 0.4, -1.1), Vec3(0.0, 0.0, 5.0), Vec3(-7.0, 3.0, 1.0)}) {
    const Mat11 a = hydrodynamics::far_mobility_cross(x), b = hydrodynamics::far_mobility_cross(-x);
    // Rounding of entries O(1/8π): 1e-15.
    EXPECT_LT((a - b.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(FarMobility, PairInverseApproachesExactAtMeasuredOrder) {
  // The 22 scalars of inv(M∞ pair) against the exact ones (reference evaluator, relative
  // accuracy ~1e-15). Measured (benchmarks/results/stokesian_far_field.txt): the error of
  // every function falls as s⁻ᵖ with p = 6 (XA11, YA11), 7 (XA12, YA12, YB11, XG11, YG11) up
  // to 13 (ZM12); the local order log2(err(16)/err(32)) lies within 0.2 of those integers.
  // 5.8 fails for any wrong coefficient of the s⁻¹…s⁻⁵ terms of M∞ (order ≤ 5). Errors
  // below 1e-15 (rounding of the inverse) are not order-tested.
  const auto e16 = resistance::exact(16.0), e32 = resistance::exact(32.0);
  const auto f16 = hydrodynamics::far_pair_scalars(16.0), f32 = hydrodynamics::far_pair_scalars(32.0);
  double lowest = 100;
  for (int k = 0; k < resistance::kNumScalars; ++k) {
    const double d16 = std::abs(e16[k] - f16[k]), d32 = std::abs(e32[k] - f32[k]);
    EXPECT_LT(d16, 5e-7) << resistance::kScalarNames[k];  // largest measured 3.9e-7 (XA11)
    if (d32 < 1e-15) continue;
    const double order = std::log2(d16 / d32);
    lowest = std::min(lowest, order);
    EXPECT_GT(order, 5.8) << resistance::kScalarNames[k];
  }
  EXPECT_LT(lowest, 6.2);  // the leading error is s⁻⁶, not higher
  std::printf("lowest order of inv(M∞ pair) − R2B: %.3f\n", lowest);
}

TEST(GrandPair, FarScalarsRebuildTheInverse) {
  // inv(M∞ pair) at any d has the 22-function form: rebuilt from its scalars (extracted at
  // d = ẑ) it equals the inverse to rounding (entries ≤ 50: 1e-12 relative).
  for (double s : {2.05, 3.0, 7.5}) {
    Vec3 d(0.3, -0.7, 0.5);
    d.normalize();
    const Mat22 inv = hydrodynamics::far_mobility_pair(s * d).inverse();
    const Mat22 rebuilt = hydrodynamics::pair_grand(hydrodynamics::far_pair_scalars(s), d) + isolated_pair();
    EXPECT_LT((inv - rebuilt).norm() / inv.norm(), 1e-12) << s;
  }
}

TEST(Stokesian, TwoSpheresAreTheExactTwoSphereResistance) {
  // N = 2, r < r_lub: R_grand = inv(M∞) + R2B − R2B∞ = R2B, all 22 functions, to rounding
  // (near contact R2B ~ 1/ξ = 1e3; relative Frobenius error 1e-12 allows cond ~ 1e4·eps).
  for (double s : {2.001, 2.01, 2.1, 2.5, 3.0, 4.0, 6.0, 10.0, 15.0, 20.0}) {
    Vec3 d(0.6, 0.0, -0.8);
    const box::PairList pl{{0, 1, s * d, s}};
    MatrixXd m;
    hydrodynamics::assemble_far_mobility(2, pl, m);
    const hydrodynamics::FarFieldResistance far(2, m);
    const MatrixXd g = hydrodynamics::stokesian_grand(2, far, hydrodynamics::make_near_pairs(pl, 25.0, &kExact));
    const Mat22 exact = hydrodynamics::pair_grand(resistance::exact(s), d) + isolated_pair();
    EXPECT_LT((g - exact).norm() / exact.norm(), 1e-12) << s;
  }
}

TEST(Stokesian, TwoSquirmersAreThePairResult) {
  // F_sq (F, L, S) of two squirmers = PairSquirming's exact pair result (stokesian,
  // r < r_lub; lubrication lacks the far field R2B∞ − isolated, so is not exact for N = 2).
  // Rounding of entries O(4πB): 1e-12.
  const forcing::PairSquirming model(squirm_functions);
  RowMatX3 e(2, 3);
  e << 0.0, 0.6, 0.8, 1.0, 0.0, 0.0;
  for (double s : {2.01, 3.0, 8.0}) {
    Vec3 d(0.48, 0.6, -0.64);
    const box::PairList pl{{0, 1, s * d, s}};
    Eigen::VectorXd want = Eigen::VectorXd::Zero(12), got = want;
    hydrodynamics::RowMatX5 s_want = hydrodynamics::RowMatX5::Zero(2, 5), s_got = s_want;
    model.add(e, pl, 1.3, -0.7, want, &s_want);
    MatrixXd m;
    hydrodynamics::assemble_far_mobility(2, pl, m);
    const hydrodynamics::FarFieldResistance far(2, m);
    const auto near = hydrodynamics::make_near_pairs(pl, 10.0, &kExact);
    hydrodynamics::add_squirming(&far, near, model, e, 1.3, -0.7, got, &s_got);
    EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-12) << s;
    EXPECT_LT((s_got - s_want).cwiseAbs().maxCoeff(), 1e-12) << s;
  }
}

TEST(Stokesian, SquirmerFarFieldHasTheSignsOfItsMultipoles) {
  // The far-field model R2B∞·V of a held squirmer 2 acting on a held sphere 1 at distance
  // r = 40, against the leading multipoles of the held squirmer: its stresslet S2 = 4πB2 E2
  // drives u = −(3/8π) x (x·S2·x)/r⁵ at x = x1 − x2, so F1 = 6πu; its force on the fluid
  // −4πB1 e2 (a Stokeslet) strains the fluid at 1 by e = (1/8π)(x·f)(I/r³ − 3xx/r⁵), so
  // S1 = (20π/3)e. Corrections: Faxén ∇² terms and reflections, relative O(10/r²) = 6e-3;
  // tolerance 2e-2 (a wrong sign of V's strain part gives a relative error of 2).
  const double r = 40.0;
  const Vec3 d(0.0, 0.6, 0.8);  // from 1 to 2
  const Vec3 x = -r * d;
  RowMatX3 e(2, 3);
  e << 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;
  const Vec3 e2 = e.row(1).transpose();
  Mat22 g = hydrodynamics::pair_grand(hydrodynamics::far_pair_scalars(r), d) + isolated_pair();
  for (int mode = 1; mode <= 2; ++mode) {
    const double B1 = mode == 1 ? 1.0 : 0.0, B2 = mode == 2 ? 1.0 : 0.0;
    Eigen::VectorXd v = hydrodynamics::squirming_velocity(e, B1, B2);
    v.head<11>().setZero();  // only squirmer 2 squirms
    const Eigen::Matrix<double, 22, 1> out = g * v;
    if (mode == 2) {
      const core::Mat3 S2 = 4 * M_PI * (e2 * e2.transpose() - core::Mat3::Identity() / 3.0);
      const Vec3 want = 6 * M_PI * (-3.0 / (8 * M_PI)) * x * x.dot(S2 * x) / std::pow(r, 5);
      EXPECT_LT((out.head<3>() - want).norm(), 2e-2 * want.norm());
    } else {
      const Vec3 f = -4 * M_PI * e2;
      const core::Mat3 strain = (1.0 / (8 * M_PI)) * x.dot(f) *
                                (core::Mat3::Identity() / std::pow(r, 3) - 3.0 * x * x.transpose() / std::pow(r, 5));
      const hydrodynamics::Vec5 want = 20 * M_PI / 3 * hydrodynamics::to_vec5(strain);
      EXPECT_LT((out.segment<5>(6) - want).norm(), 2e-2 * want.norm());
    }
  }
}

TEST(Stokesian, TwoSpheresMoveAndStressAsThePairwiseModel) {
  // For N = 2 the pairwise model with the exact functions is exact; stokesian (r < r_lub)
  // must give the same U*, Ω* and all seven stress pieces: shear, squirming (pair model),
  // gravity torque, repulsion. Tolerance: the solves differ in rounding only (cond(R) ≤ 1e3
  // at gap 0.05): 1e-10 relative to the largest entry.
  RowMatX3 x(2, 3), e(2, 3);
  x << 0.0, 0.0, 0.0, 1.2, 1.5, -1.0;
  e << 0.0, 0.6, 0.8, 0.0, 0.0, -1.0;
  {
    const Hydrodynamics h = ModelKind::Stokesian;
    test_support::Physics t = terms(h, 10.0);
    t.forcing.gradient = forcing::simple_shear(1.0);
    t.forcing.B1 = 1.5;
    t.forcing.B2 = 3.0;
    t.forcing.gravity_torque = 0.7;
    t.forcing.alpha1 = 0.01;
    t.forcing.alpha2 = 10.0;
    test_support::Physics tp = t;
    tp.model.kind = ModelKind::Pairwise;
    auto model = std::make_shared<forcing::PairSquirming>(squirm_functions);
    dynamics::ForceBalance fb = test_support::balance(box::Domain::unbounded(), t, kExact, model);
    dynamics::ForceBalance fp = test_support::balance(box::Domain::unbounded(), tp, kExact, model);
    RowMatX3 U, W, Up, Wp;
    fb.solve(x, e, fb.domain().lattice(0.0), U, W);
    fp.solve(x, e, fp.domain().lattice(0.0), Up, Wp);
    EXPECT_LT((U - Up).cwiseAbs().maxCoeff(), 1e-10 * Up.cwiseAbs().maxCoeff());
    EXPECT_LT((W - Wp).cwiseAbs().maxCoeff(), 1e-10 * Up.cwiseAbs().maxCoeff());
    stress::StressEvaluator sb = test_support::evaluator(box::Domain::unbounded(), t, kExact, model);
    stress::StressEvaluator sp = test_support::evaluator(box::Domain::unbounded(), tp, kExact, model);
    const auto a = sb.evaluate(x, e, 0.0), b = sp.evaluate(x, e, 0.0);
    const double scale = b.total().cwiseAbs().maxCoeff();
    for (auto piece : {&stress::ParticleStress::strain, &stress::ParticleStress::drag_shear,
                       &stress::ParticleStress::elastic, &stress::ParticleStress::squirm,
                       &stress::ParticleStress::drag_squirm, &stress::ParticleStress::torque,
                       &stress::ParticleStress::drag_torque})
      EXPECT_LT(((a.*piece) - (b.*piece)).cwiseAbs().maxCoeff(), 1e-10 * scale);
    // The evaluator's U* is the engine's.
    EXPECT_LT((a.U - U).cwiseAbs().maxCoeff(), 1e-12 * U.cwiseAbs().maxCoeff());
  }
}

TEST(Stokesian, GrandResistanceIsPositiveDefinite) {
  // N = 64, dense random configurations with gaps down to 1e-6: stokesian R_grand
  // (unbounded domain) and lubrication R_grand (periodic box, r_lub default), 11N × 11N:
  // dense Cholesky succeeds and the smallest eigenvalue is positive.
  const int n = 64;
  for (double c : {0.1, 0.3}) {
    double gap_sd, gap_lub;
    const auto conf = dense_configuration(n, c, false, 11, gap_sd);
    const auto pairs = box::find_pairs(box::Domain::unbounded().lattice(0.0), conf.x, box::kNoCutoff);
    MatrixXd m;
    hydrodynamics::assemble_far_mobility(n, pairs, m);
    const hydrodynamics::FarFieldResistance far(n, m);
    const MatrixXd g = hydrodynamics::stokesian_grand(
        n, far, hydrodynamics::make_near_pairs(pairs, hydrodynamics::kDefaultLubricationCutoff, &kExact));
    EXPECT_EQ(Eigen::LLT<MatrixXd>(g).info(), Eigen::Success);
    const double sd_min = Eigen::SelfAdjointEigenSolver<MatrixXd>(g, Eigen::EigenvaluesOnly).eigenvalues()(0);

    const double L = std::cbrt(4 * M_PI * n / (3 * c));
    const auto confp = dense_configuration(n, c, true, 12, gap_lub);
    const auto dom = box::Domain::lees_edwards(L, 1.0);
    const auto near = hydrodynamics::make_near_pairs(
        box::find_pairs(dom.lattice(0.0), confp.x, hydrodynamics::kDefaultLubricationCutoff),
        hydrodynamics::kDefaultLubricationCutoff, &kExact);
    MatrixXd gl = MatrixXd::Zero(11 * n, 11 * n);
    for (int k = 0; k < n; ++k) gl.block<11, 11>(11 * k, 11 * k) = hydrodynamics::far_mobility_self().inverse();
    for (size_t k = 0; k < near.pairs.size(); ++k) hydrodynamics::add_pair_block(near.pairs[k], near.delta[k], gl);
    EXPECT_EQ(Eigen::LLT<MatrixXd>(gl).info(), Eigen::Success);
    const double lub_min = Eigen::SelfAdjointEigenSolver<MatrixXd>(gl, Eigen::EigenvaluesOnly).eigenvalues()(0);
    std::printf("c = %.1f: stokesian min eig/6pi = %.4f (min gap %.1e), lubrication %.4f (min gap %.1e)\n",
                c, sd_min / (6 * M_PI), gap_sd, lub_min / (6 * M_PI), gap_lub);
    EXPECT_GT(sd_min, 0.0);
    EXPECT_GT(lub_min, 0.0);
    EXPECT_LT(gap_sd, 2e-6);
    EXPECT_LT(gap_lub, 2e-6);
  }
}

TEST(Stokesian, ForceFreeSwimmersMoveAtTheSolitarySpeed) {
  // B2 = 0, solitary model: F_sq = R_grand·V, so U* = V = (2/3)B1 e_i and Ω* = 0 for every
  // particle whatever the configuration (no Stokeslet): a periodic lattice (lubrication),
  // a random dense one (lubrication, periodic) and a random cluster (stokesian, unbounded).
  // Tolerance: one Cholesky solve of cond ≤ 1e6 (gaps 1e-3): 1e-9 of B1.
  auto solitary = std::make_shared<forcing::SolitarySquirming>();
  const int n = 27;
  const double c = 0.2, L = std::cbrt(4 * M_PI * n / (3 * c));  // L/2 = 4.1 ≥ r_lub
  struct Case {
    Hydrodynamics h;
    dynamics::Configuration conf;
    box::Domain dom;
  };
  auto lattice = dynamics::lattice_configuration(n, L, 3);
  for (int k = 0; k < n; ++k) lattice.e.row(k) << 0.0, 0.6, 0.8;  // aligned
  const std::vector<Case> cases = {
      {ModelKind::Lubrication, lattice, box::Domain::lees_edwards(L, 0.0)},
      {ModelKind::Lubrication, dynamics::random_configuration(n, L, true, 1e-3, 4),
       box::Domain::lees_edwards(L, 0.0)},
      {ModelKind::Stokesian, dynamics::random_configuration(n, L, false, 1e-3, 5),
       box::Domain::unbounded()}};
  for (const auto& cs : cases) {
    test_support::Physics t = terms(cs.h);
    t.forcing.B1 = 1.5;
    dynamics::ForceBalance fb = test_support::balance(cs.dom, t, hydrodynamics::default_resistance(), solitary);
    RowMatX3 U, W;
    fb.solve(cs.conf.x, cs.conf.e, fb.domain().lattice(0.0), U, W);
    EXPECT_LT((U - 1.0 * cs.conf.e).cwiseAbs().maxCoeff(), 1e-9) << core::name(cs.h);
    EXPECT_LT(W.cwiseAbs().maxCoeff(), 1e-9) << core::name(cs.h);
  }
  // The same swimmers with B2 ≠ 0 interact through their stresslets (not force-free
  // interactions): a single one still swims at (2/3)B1 e exactly.
  test_support::Physics t = terms(ModelKind::Stokesian);
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 4.0;
  dynamics::ForceBalance fb = test_support::balance(box::Domain::unbounded(), t, hydrodynamics::default_resistance(), solitary);
  RowMatX3 x = RowMatX3::Zero(1, 3), e(1, 3), U, W;
  e << 0.0, 0.6, 0.8;
  fb.solve(x, e, fb.domain().lattice(0.0), U, W);
  EXPECT_LT((U - e).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Stokesian, InertSpheresTranslationInvariantAndLeesEdwardsImage) {
  // Inert spheres in shear: shifting every sphere by a vector leaves U*, Ω* unchanged
  // (stokesian, unbounded; lubrication, periodic: the shift crosses the boundary). A pair
  // across the Lees–Edwards boundary moves as the same pair in the unbounded domain, and a
  // large periodic box gives the unbounded answer (lubrication has no far field beyond
  // r_lub). Rounding of one solve: 1e-12.
  const int n = 27;
  const double c = 0.2, L = std::cbrt(4 * M_PI * n / (3 * c));  // L/2 = 4.1 ≥ r_lub
  RowMatX3 U0, W0, U1, W1;
  for (Hydrodynamics h : {ModelKind::Stokesian, ModelKind::Lubrication}) {
    const bool per = h == ModelKind::Lubrication;
    const auto dom = per ? box::Domain::lees_edwards(L, 1.0) : box::Domain::unbounded();
    const auto conf = dynamics::random_configuration(n, L, per, 1e-2, 9);
    test_support::Physics t = terms(h);
    t.forcing.gradient = forcing::simple_shear(1.0);
    dynamics::ForceBalance fb = test_support::balance(dom, t, hydrodynamics::default_resistance(),
                              std::make_shared<forcing::SolitarySquirming>());
    fb.solve(conf.x, conf.e, fb.domain().lattice(0.0), U0, W0);
    RowMatX3 shifted = conf.x;
    shifted.rowwise() += Eigen::RowVector3d(3.7, per ? 0.0 : 2.9, -5.1);  // y shift changes u∞ in a box
    fb.solve(shifted, conf.e, fb.domain().lattice(0.0), U1, W1);
    EXPECT_LT((U1 - U0).cwiseAbs().maxCoeff(), 1e-12) << core::name(h);
    EXPECT_LT((W1 - W0).cwiseAbs().maxCoeff(), 1e-12) << core::name(h);
  }
  // Lees–Edwards image: sphere 1 near the top, sphere 2 just across it (offset δ).
  const double side = 20.0, delta = 3.0;
  RowMatX3 x(2, 3), e = RowMatX3::Zero(2, 3);
  x << 5.0, 19.0, 5.0, 5.0 + 1.3 - delta + side, 0.6, 5.4;  // image of 2 at (6.3, 20.6, 5.4)
  RowMatX3 xu(2, 3);
  xu << 5.0, 19.0, 5.0, 6.3, 20.6, 5.4;
  test_support::Physics t = terms(ModelKind::Lubrication);
  t.forcing.gradient = forcing::simple_shear(1.0);
  t.model.solver = hydrodynamics::SolverKind::Sparse;
  dynamics::ForceBalance fp = test_support::balance(box::Domain::lees_edwards(side, 1.0), t,
                                                    hydrodynamics::default_resistance(),
                                                    std::make_shared<forcing::SolitarySquirming>());
  dynamics::ForceBalance fu = test_support::balance(box::Domain::unbounded(), t,
                                                    hydrodynamics::default_resistance(),
                                                    std::make_shared<forcing::SolitarySquirming>());
  fp.solve(x, e, fp.domain().lattice(delta), U0, W0);
  fu.solve(xu, e, fu.domain().lattice(0.0), U1, W1);
  EXPECT_EQ(fp.model().pairs().size(), 1u);
  EXPECT_LT((U1 - U0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((W1 - W0).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Stokesian, LargeBoxLimitAndEinstein) {
  // An isolated inert sphere in shear: H_xy = (20/3)π/2 = 10π/3 (Einstein) with every model.
  // Two spheres 40a apart (stokesian): their stresslet interaction is O(r⁻³) ~ 1e-5 relative.
  RowMatX3 x = RowMatX3::Zero(1, 3), e(1, 3);
  e << 1.0, 0.0, 0.0;
  for (Hydrodynamics h : {ModelKind::Pairwise, ModelKind::Stokesian, ModelKind::Lubrication}) {
    test_support::Physics t = terms(h);
    t.forcing.gradient = forcing::simple_shear(1.0);
    stress::StressEvaluator ev = test_support::evaluator(box::Domain::unbounded(), t, hydrodynamics::default_resistance(),
                                     std::make_shared<forcing::SolitarySquirming>());
    const auto s = ev.evaluate(x, e, 0.0);
    EXPECT_NEAR(s.total()(0, 1), 10 * M_PI / 3, 1e-12) << core::name(h);
  }
  RowMatX3 x2(2, 3), e2(2, 3);
  x2 << 0, 0, 0, 24.0, 32.0, 0.0;
  e2 << 1, 0, 0, 1, 0, 0;
  test_support::Physics t = terms(ModelKind::Stokesian);
  t.forcing.gradient = forcing::simple_shear(1.0);
  stress::StressEvaluator ev = test_support::evaluator(box::Domain::unbounded(), t, hydrodynamics::default_resistance(),
                                   std::make_shared<forcing::SolitarySquirming>());
  const auto s = ev.evaluate(x2, e2, 0.0);
  EXPECT_NEAR(s.total()(0, 1), 10 * M_PI / 3, 1e-4 * 10 * M_PI / 3);
  EXPECT_GT(std::abs(s.total()(0, 1) - 10 * M_PI / 3), 1e-9);  // but it does interact
}

TEST(Stokesian, StressPiecesSumToTheTotalForADenseSuspension) {
  // N = 27 random, c = 0.2, shear + squirming + gravity + repulsion: the seven pieces add up
  // to the total (by construction) and the three drag pieces to −R_SU·U* of the engine's U*
  // (so the split of U* is exact): checked through U* = ForceBalance U* (1e-10 relative:
  // two factorisations of cond ~ 1e4).
  const int n = 27;
  const double c = 0.2, L = std::cbrt(4 * M_PI * n / (3 * c));
  for (Hydrodynamics h : {ModelKind::Stokesian, ModelKind::Lubrication}) {
    const bool per = h == ModelKind::Lubrication;
    const auto dom = per ? box::Domain::lees_edwards(L, 1.0) : box::Domain::unbounded();
    const auto conf = dynamics::random_configuration(n, L, per, 1e-3, 21);
    const auto s = test_support::expect_stress_consistent_with_engine(
        dom, test_support::all_forcing(h), conf.x, conf.e, 0.3, core::name(h));
    // Traceless symmetric stresslet pieces (the antisymmetric part is S' only).
    const stress::RowMatX9 st = s.stresslet();
    for (int k = 0; k < n; ++k) {
      const core::Mat3 m = stress::from_row9(st.row(k));
      EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-9 * st.cwiseAbs().maxCoeff());
      EXPECT_LT(std::abs(m.trace()), 1e-9 * st.cwiseAbs().maxCoeff());
    }
  }
}

TEST(Stokesian, BadChoicesAreRejected) {
  test_support::Physics t = terms(ModelKind::Lubrication);
  t.model.cutoff = 5.0;
  EXPECT_THROW(t.model.validate(), std::invalid_argument);
  t = terms(ModelKind::Stokesian);
  t.model.solver = hydrodynamics::SolverKind::Sparse;
  EXPECT_THROW(t.model.validate(), std::invalid_argument);
  t = terms(ModelKind::Stokesian, 2.0);
  EXPECT_THROW(t.model.validate(), std::invalid_argument);
}

// The tabulated far-pair scalars (far_pair_table.hpp) against the 22 × 22 inverse they
// replace, at 4000 separations from contact (s = 2 + 1e-9) to s = 1e6, log-spaced in s − 2.
// Tolerance: 1e-13 of each scalar's largest magnitude over the range, i.e. ~500 ulp of the
// inverse's own rounding (a 22 × 22 Cholesky solve of a well-conditioned matrix); the
// measured worst is printed.
TEST(FarPairTable, MatchesTheInverse) {
  const auto& table = hydrodynamics::far_pair_table();
  std::vector<double> s(4000);
  std::vector<hydrodynamics::ResistanceScalars> direct(s.size());
  hydrodynamics::ResistanceScalars scale{};
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k] = 2.0 + std::pow(10.0, -9.0 + 15.0 * k / (s.size() - 1.0));
    direct[k] = hydrodynamics::far_pair_scalars(s[k]);
    for (int q = 0; q < hydrodynamics::kNumResistanceScalars; ++q)
      scale[q] = std::max(scale[q], std::abs(direct[k][q]));
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto fast = table(s[k]);
    for (int q = 0; q < hydrodynamics::kNumResistanceScalars; ++q) {
      if (scale[q] == 0.0) {
        EXPECT_EQ(fast[q], 0.0) << "scalar " << q;  // identically zero: exactly zero
        continue;
      }
      const double err = std::abs(fast[q] - direct[k][q]) / scale[q];
      worst = std::max(worst, err);
      ASSERT_LT(err, 1e-13) << "scalar " << q << " at s = " << s[k];
    }
  }
  std::printf("far-pair table: worst error %.2e of each scalar's largest magnitude\n", worst);
  EXPECT_THROW(table(2.0), std::invalid_argument);
}
