// The Ewald-summed FTS Rotne–Prager mobility of the periodic Lees–Edwards lattice
// (hydrodynamics/far_field/ewald_mobility.hpp): the operator kernel against the closed forms, independence
// from the splitting parameter, Hasimoto's cubic-lattice mobility, the large-box limit,
// positive definiteness, lattice and translation invariance, and Stokesian dynamics in the
// periodic box.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "squirmers/hydrodynamics/far_field/ewald_mobility.hpp"
#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/hydrodynamics/far_field/radial_jet.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/run/runner.hpp"
#include "squirmers/stress/particle_stress.hpp"
#include "physics_support.hpp"

using namespace squirmers;
using hydrodynamics::EwaldMobility;
using hydrodynamics::EwaldParameters;
using hydrodynamics::Mat11;
using core::RowMatX3;
using core::Vec3;
using Eigen::MatrixXd;

namespace {

double max_abs(const MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// The Hasimoto (1959) constant of the simple cubic lattice, 2.8372974794 (Beenakker 1986
// quotes 2.837297): the periodic Stokeslet's regular part at the origin is −2.837297/(6πL) I.
constexpr double kHasimoto = 2.8372974794;

// Random sequential addition of n spheres at volume fraction c in the Lees–Edwards box with
// offset delta (gaps ≥ 1e-3 to every image: a configuration valid at δ = 0 can overlap an
// image at another δ).
RowMatX3 random_positions(int n, double c, std::uint64_t seed, double& L, double delta_over_L = 0.0) {
  L = box::cube_side(n, c);
  return dynamics::random_configuration(n, L, true, 1e-3, seed, delta_over_L * L).x;
}

}  // namespace

TEST(EwaldKernel, UnboundedJetReproducesTheClosedForms) {
  // The operator formulas (docs/dynamics.md) with g = 1/r are term by term the closed
  // forms of far_field_mobility.cpp; both are sums of O(10) terms of size ≤ 1/r, so they agree
  // to a few ulp of the largest entry: 1e-14 relative.
  for (const Vec3 x : {Vec3(2.1, 0.3, -0.4), Vec3(-1.0, 3.0, 2.0), Vec3(0.0, 0.0, 5.0)}) {
    const Mat11 a = hydrodynamics::operator_block_from_jet(hydrodynamics::unbounded_jet(x.norm()), x);
    const Mat11 b = hydrodynamics::far_mobility_cross(x);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-14 * b.cwiseAbs().maxCoeff()) << x.transpose();
  }
}

TEST(EwaldKernel, LaplacianStepIsExactOnPolynomials) {
  // g a polynomial of degree kJet − 1 in t = s − s0 (the jet holds all of it): Λg = 2s g'' +
  // 5g' is then the polynomial of degree kJet − 2 computed here term by term, so every
  // coefficient agrees up to rounding (at most three products of O(100) summed: a few ulp;
  // 1e-13 of the largest leaves 100x), the last one exactly 0. (The last coefficient used to read g[kJet], one past the jet: AddressSanitizer.)
  // Control: Λ with the Laplacian's own 3g' in place of 5g' (∇²H rather than D∇²H) misses.
  const double s0 = 0.7;
  hydrodynamics::Jet g{};
  for (int k = 0; k < hydrodynamics::kJet; ++k) g[k] = 1.0 + 0.5 * k - 0.1 * k * k;
  const auto lambda = [&](double c1) {  // 2(s0 + t) g'' + c1 g', term g_k t^k by term
    hydrodynamics::Jet out{};
    for (int k = 1; k < hydrodynamics::kJet; ++k) {
      out[k - 1] += (c1 * k + 2.0 * k * (k - 1)) * g[k];
      if (k >= 2) out[k - 2] += 2.0 * s0 * k * (k - 1) * g[k];
    }
    return out;
  };
  const hydrodynamics::Jet got = hydrodynamics::laplacian_step(g, s0);
  const auto want = lambda(5.0), wrong = lambda(3.0);
  double scale = 0.0, miss = 0.0;
  for (int j = 0; j < hydrodynamics::kJet; ++j) scale = std::max(scale, std::abs(want[j]));
  for (int j = 0; j < hydrodynamics::kJet; ++j) {
    EXPECT_NEAR(got[j], want[j], 1e-13 * scale) << j;
    miss = std::max(miss, std::abs(got[j] - wrong[j]));
  }
  EXPECT_EQ(got[hydrodynamics::kJet - 1], 0.0);
  EXPECT_GT(miss, 1e-13 * scale);
}

TEST(EwaldKernel, ScreenedPlusLongRangeIsTheUnboundedJet) {
  // erfc + erf = 1: the jets of erfc(ξr)/r and erf(ξr)/r (the latter from its series at
  // r = 0, shifted here by re-evaluating at r0 through the unbounded jet) add to 1/r. At r0
  // the long-range jet is 1/r − screened; check its value and derivatives at s0 against the
  // series by Taylor-shifting the series jet from 0 to s0 (|s0| = 0.08, 8 terms: the
  // remainder (2ξ²s0)^8/8! ≈ 1e-11 of the leading term for ξ = 1).
  const double xi = 1.0, r0 = 0.4, s0 = 0.5 * r0 * r0;
  const hydrodynamics::Jet scr = hydrodynamics::screened_jet(xi, r0), unb = hydrodynamics::unbounded_jet(r0);
  const hydrodynamics::Jet ser = hydrodynamics::long_range_jet_at_zero(xi);
  for (int m = 0; m < 3; ++m) {  // derivatives of order m at s0 from the series (to s⁷)
    double v = 0.0;
    for (int n = m; n < hydrodynamics::kJet; ++n) {
      double binom = 1.0;
      for (int q = 0; q < m; ++q) binom *= double(n - q) / (q + 1);
      v += ser[n] * binom * std::pow(s0, n - m);
    }
    EXPECT_NEAR(unb[m] - scr[m], v, 1e-9 * std::abs(unb[m])) << m;
  }
}

TEST(Ewald, IndependentOfTheSplittingParameter) {
  // N = 16 random spheres, c = 0.1, sheared lattice δ = 0.3L. The sum does not depend on ξ:
  // at tolerance 1e-12 (cutoffs e^{−α²}α⁴ = 1e-12, measured error ~1e-14 relative to the
  // largest entry, benchmarks/results/ewald.txt) three ξL agree to the stated 1e-10; the
  // default tolerance is within the stated 1e-10 of them too.
  double L;
  const RowMatX3 x = random_positions(16, 0.1, 3, L, 0.3);
  MatrixXd ref, m;
  EwaldMobility(L, 0.3 * L, EwaldParameters{3.0, 1e-12}).assemble(x, ref);
  for (double xs : {2.0, 4.5}) {
    EwaldMobility(L, 0.3 * L, EwaldParameters{xs, 1e-12}).assemble(x, m);
    EXPECT_LT(max_abs(m - ref), 1e-10 * max_abs(ref)) << xs;
  }
  EwaldMobility(L, 0.3 * L).assemble(x, m);
  EXPECT_LT(max_abs(m - ref), 1e-10 * max_abs(ref));
  // The error does scale with the tolerance (the cutoffs matter): at tolerance 1e-3 the
  // truncation shows, and stays below the tolerance.
  EwaldMobility(L, 0.3 * L, EwaldParameters{3.0, 1e-3}).assemble(x, m);
  EXPECT_GT(max_abs(m - ref), 1e-9 * max_abs(ref));
  EXPECT_LT(max_abs(m - ref), 1e-3 * max_abs(ref));
}

TEST(Ewald, HasimotoSimpleCubicMobilityAndRotation) {
  // One sphere per simple cubic cell of side L: the Rotne–Prager-level translational mobility
  // is exactly (1/6π)(1 − κ a/L + (4π/3)(a/L)³), κ = 2.8372974794 (Hasimoto 1959): the
  // periodic Stokeslet's regular part at the origin is −κ/(6πL) I, and the Faxén term
  // (a²/3)∇²G_per(0) = (a²/3)(2/3V) I (the k = 0 term of −(I − k̂k̂)/V dropped, whose
  // average is −2/(3V)) gives 6π·2/(9V) = (4π/3)/L³; the ∇⁴ term vanishes (its Fourier
  // transform k²(I − k̂k̂) has no k = 0 term). κ has 10 digits (error < 1e-10/L) and the
  // sum 1e-10 relative: 1e-9. The mobility is isotropic (cubic symmetry): off-diagonal
  // entries are rounding, 1e-13 of the diagonal.
  for (double L : {2.5, 4.0, 6.0, 10.0, 20.0}) {
    const EwaldMobility e(L, 0.0);
    const Mat11& s = e.self();
    const double expected = 1.0 - kHasimoto / L + 4.0 * M_PI / 3.0 / (L * L * L);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(6 * M_PI * s(i, i), expected, 1e-9) << L;
      for (int j = 0; j < 3; ++j)
        if (i != j) EXPECT_LT(std::abs(s(i, j)), 1e-13 * s(0, 0)) << L;
    }
    // Rotation: ΩL = (1/32π)(∂∂ − δ∇²)∇²h is (1/4V)(I − k̂k̂) in k space; the traceless part
    // of its lattice sum vanishes by cubic symmetry and the dropped k = 0 term has average
    // (1/4V)(2/3), so 8πμ_ΩL = 1 − 8π/(6V) = 1 − (4π/3)(a/L)³ exactly (same 1e-9).
    for (int i = 3; i < 6; ++i)
      EXPECT_NEAR(8 * M_PI * s(i, i), 1.0 - 4.0 * M_PI / 3.0 / (L * L * L), 1e-9) << L;
    // The literature's 7-digit coefficient 2.837297 agrees to its last digit (5e-7 a/L).
    EXPECT_NEAR(6 * M_PI * s(0, 0), 1.0 - 2.837297 / L + 4.0 * M_PI / 3.0 / (L * L * L), 5e-7 / L);
  }
}

TEST(Ewald, LargeBoxTendsToTheUnboundedPairPlusTheHasimotoShift) {
  // A pair at x in a box of side L: M_Ewald(x) = far_mobility_cross(x) + C(x, L) with
  //   UF:  C = −κ/(6πL) I + O(r²/L³)   (the regular part of the periodic Stokeslet near 0),
  //   the other blocks: C = O(1/L³)     (derivatives of that regular part: no 1/L term).
  // Checked through the orders: doubling L divides (6πL·C_UF + κI) by 4 and the other
  // blocks' C by 8 (to 5%: the next terms are a further (r/L)² ≈ 1e-3 smaller), and at
  // L = 200 the UF shift is −κ/(6πL) up to the O((r/L)²) term, whose coefficient (lattice
  // sums of order 1–10) is bounded here by 10: 10 (r/L)² ≈ 4e-3 of 6πL·C.
  const Vec3 x(2.5, -1.0, 3.0);
  const auto parts = [&](double L, double& uf, double& rest) {
    const Mat11 d = EwaldMobility(L, 0.0).pair(x) - hydrodynamics::far_mobility_cross(x);
    Mat11 s = d * 6 * M_PI * L;
    s.block<3, 3>(0, 0) += kHasimoto * Eigen::Matrix3d::Identity();
    uf = s.block<3, 3>(0, 0).cwiseAbs().maxCoeff();
    Mat11 o = d;
    o.block<3, 3>(0, 0).setZero();
    rest = o.cwiseAbs().maxCoeff();
  };
  double uf1, r1, uf2, r2, uf3, r3;
  parts(50.0, uf1, r1);
  parts(100.0, uf2, r2);
  parts(200.0, uf3, r3);
  EXPECT_NEAR(uf1 / uf2, 4.0, 0.2);
  EXPECT_NEAR(uf2 / uf3, 4.0, 0.2);
  EXPECT_NEAR(r1 / r2, 8.0, 0.4);
  EXPECT_NEAR(r2 / r3, 8.0, 0.4);
  EXPECT_LT(uf3, 10.0 * x.squaredNorm() / (200.0 * 200.0));
}

TEST(Ewald, SymmetricPositiveDefiniteAndReciprocal) {
  // N = 64 random spheres (gaps ≥ 1e-3) at c = 0.1 and 0.3, plain (δ = 0) and sheared
  // (δ = 0.37L): the smallest eigenvalue is positive (the minimum-image M∞ has 3 and 32
  // negative ones: benchmarks/results/stokesian.txt); margins are reported. Reciprocity,
  // M(j, i) = M(i, j)ᵀ, holds term by term (x → −x flips the odd-derivative blocks), checked on
  // pair() for both orders: rounding of sums of O(100) terms, 1e-13 of the largest entry.
  for (double c : {0.1, 0.3})
    for (double dl : {0.0, 0.37}) {
      double L;
      const RowMatX3 x = random_positions(64, c, 5, L, dl);
      const EwaldMobility e(L, dl * L);
      MatrixXd m;
      e.assemble(x, m);
      EXPECT_LT(max_abs(m - m.transpose()), 1e-15 * max_abs(m));
      const double lo = Eigen::SelfAdjointEigenSolver<MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues()(0);
      std::printf("c = %.1f, delta/L = %.2f: smallest eigenvalue x 6pi = %.4f\n", c, dl, 6 * M_PI * lo);
      EXPECT_GT(lo, 0.0) << c << " " << dl;
      const Vec3 xij = (x.row(3) - x.row(7)).transpose();
      const Mat11 a = e.pair(xij), b = e.pair(-xij);
      EXPECT_LT((a - b.transpose()).cwiseAbs().maxCoeff(), 1e-13 * a.cwiseAbs().maxCoeff());
      EXPECT_LT((a - m.block<11, 11>(33, 77)).cwiseAbs().maxCoeff(), 1e-13 * a.cwiseAbs().maxCoeff());
    }
}

TEST(Ewald, LatticeAndTranslationInvariance) {
  // The lattice of (δ + L) is that of δ (a2' = a2 + a1), and moving a sphere by a lattice
  // vector or all spheres by any vector changes nothing. Both cutoffs are spheres, so the
  // sums agree to rounding except for terms that cross a cutoff by rounding: 1e-12 relative.
  double L;
  RowMatX3 x = random_positions(12, 0.2, 8, L, 0.41);
  const double delta = 0.41 * L;
  MatrixXd m0, m;
  EwaldMobility(L, delta).assemble(x, m0);
  const double tol = 1e-12 * max_abs(m0);
  EwaldMobility(L, delta + L).assemble(x, m);
  EXPECT_LT(max_abs(m - m0), tol);
  EwaldMobility(L, delta - 2 * L).assemble(x, m);
  EXPECT_LT(max_abs(m - m0), tol);
  RowMatX3 y = x;
  y.row(4) += Eigen::RowVector3d(delta, L, 0.0);  // the Lees–Edwards image above
  y.row(9) -= Eigen::RowVector3d(L, 0.0, -L);
  EwaldMobility(L, delta).assemble(y, m);
  EXPECT_LT(max_abs(m - m0), tol);
  y = x;
  y.rowwise() += Eigen::RowVector3d(3.7, -8.2, 0.9);
  EwaldMobility(L, delta).assemble(y, m);
  EXPECT_LT(max_abs(m - m0), tol);
}

TEST(Ewald, BadParametersAreRejected) {
  EXPECT_THROW(EwaldMobility(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(EwaldMobility(10.0, NAN), std::invalid_argument);
  EXPECT_THROW(EwaldMobility(10.0, 0.0, EwaldParameters{-1.0, 1e-8}), std::invalid_argument);
  EXPECT_THROW(EwaldMobility(10.0, 0.0, EwaldParameters{3.0, 0.5}), std::invalid_argument);
}

TEST(EwaldStokesian, PeriodicBoxForceBalanceAndStressPieces) {
  // Stokesian dynamics in the sheared periodic box (N = 27, c = 0.2, δ = 0.3): shear,
  // squirming, gravity and repulsion. The stress evaluator's U*, Ω* are the force balance's
  // (two factorisations of cond ~ 1e4: 1e-10 relative) and the seven pieces add up to the
  // total (one sum of seven terms: 1e-12 relative). A pair of the Ewald box is the same pair
  // moved by a lattice vector (U* changes by rounding, 1e-12).
  const int n = 27;
  const double c = 0.2, delta = 0.3;
  double L;
  const RowMatX3 x = random_positions(n, c, 21, L, delta / box::cube_side(n, c));
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  const auto conf = dynamics::random_configuration(n, L, true, 1e-3, 21);  // orientations only
  const test_support::Physics t = test_support::all_forcing(hydrodynamics::ModelKind::Stokesian);
  test_support::expect_stress_consistent_with_engine(dom, t, x, conf.e, delta, "stokesian, Ewald");
  auto model = std::make_shared<forcing::SolitarySquirming>();
  dynamics::ForceBalance fb = test_support::balance(dom, t, hydrodynamics::default_resistance(), model);
  RowMatX3 U, W, U2, W2;
  fb.solve(x, conf.e, fb.domain().lattice(delta), U, W);
  RowMatX3 y = x;
  y.row(5) += Eigen::RowVector3d(delta, L, 0.0);  // the Lees–Edwards image above
  fb.solve(y, conf.e, fb.domain().lattice(delta), U2, W2);             // (U* is relative to u∞)
  EXPECT_LT((U2 - U).cwiseAbs().maxCoeff(), 1e-10 * U.cwiseAbs().maxCoeff());
  EXPECT_LT((W2 - W).cwiseAbs().maxCoeff(), 1e-10 * U.cwiseAbs().maxCoeff());
}

TEST(EwaldStokesian, ShortShearRunInThePeriodicBox) {
  // hydrodynamics = stokesian in the periodic box runs: a short sheared run of inert spheres
  // (N = 27, c = 0.1: L/2 = 5.2 ≥ r_lub; Sq = 0) whose frames carry finite stress pieces and
  // keep the spheres apart (lubrication; squirmers in the solitary model can reach contact
  // at finite speed, which the repulsion J_sh must then resolve with a small step).
  dynamics::Scene sc;
  sc.n = 27;
  sc.c = 0.1;
  sc.Sq = 0.0;
  sc.J_sh = 1e-2;
  sc.seed = 4;
  sc.hydrodynamics = hydrodynamics::ModelKind::Stokesian;
  sc.dt = 0.01;
  sc.tol = 1e-6;
  run::Settings rs;
  rs.t_end = 0.1;
  rs.average_from = 0.0;
  rs.frame_interval = 0.05;
  run::Runner r(sc, rs);
  int frames = 0;
  while (!r.done()) {
    const run::Frame f = r.next_frame();
    ++frames;
    ASSERT_TRUE(f.has_stress);
    ASSERT_TRUE(f.pieces.allFinite() && f.x.allFinite());
    EXPECT_GT(f.min_gap, 0.0);
  }
  EXPECT_EQ(frames, 3);
}
