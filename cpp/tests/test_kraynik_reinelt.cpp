// The Kraynik–Reinelt lattice of planar extension (box/kraynik_reinelt.hpp) and the domain
// that carries it (box/domain.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lattice_support.hpp"
#include "squirmers/box/domain.hpp"
#include "squirmers/box/kraynik_reinelt.hpp"
#include "squirmers/forcing/forcing.hpp"
#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"

using squirmers::box::Domain;
using squirmers::box::KraynikReinelt;
using squirmers::box::Lattice;
using squirmers::core::Mat3;
using squirmers::core::Vec3;

namespace {
const Mat3 kExtension = squirmers::forcing::planar_extension(1.0);
// D(s) = diag(eˢ, e⁻ˢ, 1) applied to the rows: the images moved by the flow over strain s.
Mat3 deformed(const Mat3& rows, double s) {
  Mat3 d = rows;
  d.col(0) *= std::exp(s);
  d.col(1) *= std::exp(-s);
  return d;
}
// rows_a = N rows_b with N integer (to tol) and |det N| = 1: the same lattice.
bool same_lattice(const Mat3& rows_a, const Mat3& rows_b, double tol) {
  const Mat3 n = rows_a * rows_b.inverse();
  return (n - n.array().round().matrix()).cwiseAbs().maxCoeff() < tol &&
         std::abs(std::abs(n.array().round().matrix().determinant()) - 1.0) < 1e-12;
}
}  // namespace

TEST(KraynikReinelt, LatticeReturnsToItselfAfterOneStrainPeriod) {
  // The images at strain ε_p = ln((3 + √5)/2) are those at 0 (D(ε_p) A0 = M A0, M the
  // integer [[2, 1], [1, 1]]): to round-off of e^{ε_p} and the rows, 1e-13 relative.
  // Control: half a period later the deformed rows are not an integer combination.
  const double L = 13.9;
  const KraynikReinelt kr(L, kExtension);
  const double ep = kr.period();
  EXPECT_NEAR(ep, 0.9624236501192069, 1e-15);
  EXPECT_TRUE(same_lattice(deformed(kr.initial_rows(), ep), kr.initial_rows(), 1e-13));
  EXPECT_FALSE(same_lattice(deformed(kr.initial_rows(), 0.5 * ep), kr.initial_rows(), 1e-2));
  // The integer matrix is M itself (as rows: a_j(ε_p) = Σ_i M_ji a_i(0)).
  const Mat3 n = deformed(kr.initial_rows(), ep) * kr.initial_rows().inverse();
  EXPECT_NEAR(n(0, 0), 2.0, 1e-13);
  EXPECT_NEAR(n(0, 1), 1.0, 1e-13);
  EXPECT_NEAR(n(1, 1), 1.0, 1e-13);
  // At t = 0 the cell is the cube of side L turned about z.
  const Mat3 r = kr.start_map();
  EXPECT_TRUE(kr.start_is_rotation());
  EXPECT_LT((r * r.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)) * 180.0 / M_PI, 31.7175, 1e-4);
}

TEST(KraynikReinelt, EveryStrainGivesTheDeformedLatticeWithWideCells) {
  // lattice(s) is the lattice of D(s mod ε_p) A0 (its reduced rows are integer
  // combinations, to the rounding of a few reductions, 1e-12), of volume L³, and its
  // max_cutoff never falls below smallest_max_cutoff() = 0.4724 L (the 0.4729 L sampled at
  // 4096 strains, less 1e-3 relative; checked here at 997 others). Its minimum image is the
  // nearest of all whenever that is closer than max_cutoff (brute force). Control: the
  // unreduced deformed rows have a max_cutoff of 0.23 L late in the period.
  const double L = 10.0;
  const KraynikReinelt kr(L, kExtension);
  const double ep = kr.period();
  EXPECT_GT(kr.smallest_max_cutoff(), 0.4720 * L);
  EXPECT_LT(kr.smallest_max_cutoff(), 0.4730 * L);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  int checked = 0;
  for (int k = 0; k < 997; ++k) {
    const double s = 3.0 * ep * (k + 0.5) / 997.0 - ep;
    const Lattice l = kr.lattice(s);
    const double phase = s - ep * std::floor(s / ep);
    EXPECT_TRUE(same_lattice(l.rows(), deformed(kr.initial_rows(), phase), 1e-12)) << s;
    EXPECT_NEAR(l.volume(), L * L * L, 1e-9);
    EXPECT_GE(l.max_cutoff(), kr.smallest_max_cutoff());
    if (k % 10 == 0) {
      for (int q = 0; q < 20; ++q) {
        const Vec3 d(u(gen), u(gen), 0.4 * u(gen));
        const Vec3 nearest = squirmers::testing::nearest_image(l, d, 4, 1);
        if (nearest.norm() < l.max_cutoff()) {
          ++checked;
          EXPECT_LT((l.minimum_image(d) - nearest).norm(), 1e-12);
        }
      }
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_LT(Lattice::triclinic(deformed(kr.initial_rows(), 0.95 * ep)).max_cutoff(), 0.25 * L);
}

TEST(KraynikReinelt, PairSeparationIsContinuousThroughTheRemap) {
  // Two points carried by the flow, x(t) = D(t) x0, have separations d(t) = D(t) d0, and
  // their minimum image changes smoothly through the strain period (where the basis is
  // reset) and through the reduction's changes of basis: its derivative is bounded by
  // |D'd| ≤ |d| < L, so over the step 2η it moves by less than 2η·L (+ 1e-12 of rounding).
  // Control: the basis itself
  // jumps there.
  const double L = 12.0;
  const Domain dom = Domain::kraynik_reinelt(L, kExtension);
  const double ep = dom.kraynik_reinelt_box().period(), eta = 1e-9;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-L, L);
  for (int q = 0; q < 200; ++q) {
    const Vec3 d0(u(gen), u(gen), u(gen));
    for (int period = 1; period <= 3; ++period) {
      const double t = period * ep;
      const Vec3 before = dom.lattice_at(t - eta).minimum_image(dom.image_map(t - eta) * d0);
      const Vec3 after = dom.lattice_at(t + eta).minimum_image(dom.image_map(t + eta) * d0);
      if (before.norm() < 0.99 * dom.max_cutoff()) EXPECT_LT((before - after).norm(), 2 * eta * L + 1e-12);
    }
  }
  EXPECT_GT((dom.lattice_at(ep - eta).rows() - dom.lattice_at(ep + eta).rows()).norm(), 1.0);
  EXPECT_THROW(Domain::kraynik_reinelt(0.0, kExtension), std::invalid_argument);
  EXPECT_THROW(dom.lattice(0.0), std::logic_error);
  EXPECT_NEAR(dom.max_cutoff(), KraynikReinelt(L, kExtension).smallest_max_cutoff(), 0.0);
}

TEST(KraynikReinelt, EwaldMobilityFollowsTheTurnedLattice) {
  // The Ewald far field (fast_ewald.hpp) of the Kraynik–Reinelt lattice at strain 0.6, rows
  // T Q, is that of the lower-triangular T turned back by Q: for the force/torque ↔
  // velocity/angular-velocity block (vectors and pseudovectors alike under a rotation),
  // M_{TQ}(x) = diag(Qᵀ, Qᵀ) M_T(Q x) diag(Q, Q). Both are Ewald sums to tolerance 1e-9 of
  // max|M| (docs/ewald.md), so they agree to 2e-9 of max|M|. Control: the same T without the
  // turn (M_T(x)) differs by more than 1e-3 of max|M|.
  const double L = 11.0;
  const Lattice l = KraynikReinelt(L, kExtension).lattice(0.6);
  ASSERT_FALSE(l.aligned());
  const squirmers::hydrodynamics::FastEwaldPlan plan(2.5 / L, 1e-9);
  const squirmers::hydrodynamics::FastEwald turned(plan, l.rows()), aligned(plan, l.triangular());
  const Mat3 q = l.frame();
  Eigen::Matrix<double, 6, 6> rot = Eigen::Matrix<double, 6, 6>::Zero();
  rot.topLeftCorner<3, 3>() = q;
  rot.bottomRightCorner<3, 3>() = q;
  double worst = 0.0, control = 0.0, scale = 0.0;
  for (const Vec3& x : {Vec3(2.1, -0.7, 1.3), Vec3(-4.0, 3.5, -2.2), Vec3(0.3, 5.1, 4.4)}) {
    const Eigen::Matrix<double, 6, 6> m = turned.pair(x).topLeftCorner<6, 6>();
    const Eigen::Matrix<double, 6, 6> back =
        rot.transpose() * aligned.pair(q * x).topLeftCorner<6, 6>() * rot;
    scale = std::max(scale, m.cwiseAbs().maxCoeff());
    worst = std::max(worst, (m - back).cwiseAbs().maxCoeff());
    control = std::max(control, (m - aligned.pair(x).topLeftCorner<6, 6>()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 2e-9 * scale);
  EXPECT_GT(control, 1e-3 * scale);
  const Eigen::Matrix<double, 6, 6> self = turned.self().topLeftCorner<6, 6>();
  EXPECT_LT((self - rot.transpose() * aligned.self().topLeftCorner<6, 6>() * rot).cwiseAbs().maxCoeff(),
            2e-9 * scale);
}

TEST(KraynikReinelt, MixedFlowsReturnAfterTheirPeriod) {
  // The generalised box of u = (y, χx, 0) (Dobson 2014): e^{GT} A0 = A0 M at T = ln λ/√χ for
  // χ > 0 (A0 = V W⁻¹, non-orthogonal), e^{GT} = I at T = 2π/√−χ for χ < 0 (a rotation-
  // dominated flow deforms the cube and returns it). The closed forms of e^{Gτ} (cosh/sinh,
  // cos/sin) against a 40-term Taylor series at τ = 0.37 (to 1e-14). Volume L³ at every
  // time, and minimum images the nearest (brute force) below max_cutoff. Controls: 0.3 of a
  // period later the lattice is another one (half a period of a rotation is −I, a symmetry); planar extension's box is the χ-independent
  // diagonal one (A0 a rotation), a mixed one's is not.
  const double L = 10.0;
  for (double chi : {1.0, 0.5, 0.1, -0.3, -1.0}) {
    const Mat3 g = squirmers::forcing::mixed_planar(1.0, chi);
    const KraynikReinelt kr(L, g);
    const double period = kr.period();
    EXPECT_NEAR(period, chi > 0 ? std::log(0.5 * (3 + std::sqrt(5.0))) / std::sqrt(chi)
                                : 2 * M_PI / std::sqrt(-chi), 1e-13) << chi;
    const Mat3 end = kr.initial_rows() * kr.image_map(period).transpose();
    EXPECT_TRUE(same_lattice(end, kr.initial_rows(), 1e-12)) << chi;
    EXPECT_FALSE(same_lattice(kr.initial_rows() * kr.image_map(0.3 * period).transpose(),
                              kr.initial_rows(), 1e-2)) << chi;
    Mat3 taylor = Mat3::Identity(), term = Mat3::Identity();
    for (int k = 1; k < 40; ++k) {
      term = term * g * 0.37 / k;
      taylor += term;
    }
    EXPECT_LT((kr.image_map(0.37) - taylor).cwiseAbs().maxCoeff(), 1e-14) << chi;
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-12.0, 12.0);
    for (int k = 0; k < 50; ++k) {
      const Lattice l = kr.lattice(period * (k + 0.5) / 50.0);
      EXPECT_NEAR(l.volume(), L * L * L, 1e-9);
      EXPECT_GE(l.max_cutoff(), kr.smallest_max_cutoff());
      const Vec3 d(u(gen), u(gen), 0.4 * u(gen));
      const Vec3 nearest = squirmers::testing::nearest_image(l, d, 4, 1);
      if (nearest.norm() < l.max_cutoff()) EXPECT_LT((l.minimum_image(d) - nearest).norm(), 1e-12);
    }
    EXPECT_EQ(kr.start_is_rotation(), chi == 1.0 || chi < 0.0) << chi;
  }
  // Simple shear, three-dimensional and compressible flows are refused.
  EXPECT_THROW(KraynikReinelt(L, squirmers::forcing::simple_shear(1.0)), std::invalid_argument);
  EXPECT_THROW(KraynikReinelt(L, squirmers::forcing::uniaxial_extension(1.0)), std::invalid_argument);
  EXPECT_THROW(KraynikReinelt(L, Mat3::Identity()), std::invalid_argument);
}
