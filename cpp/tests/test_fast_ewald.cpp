// The fast Ewald-summed FTS mobility of a general lattice (hydrodynamics/far_field/fast_ewald.hpp) against
// the reference EwaldMobility (far_field/ewald_mobility.hpp, tolerance 1e-12): the lean
// kernels, agreement to the requested tolerance, Hasimoto's cubic lattice, independence from
// ξ, lattice and translation invariance, a non-orthogonal (FCC) lattice against the
// reference's cubic cell with four spheres, rotation covariance on a general triclinic
// lattice, positive definiteness with gaps of 1e-6, and bad input. Each accuracy test has a
// negative control that must fail its bound.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "squirmers/hydrodynamics/far_field/ewald_mobility.hpp"
#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"
#include "squirmers/box/lattice.hpp"
#include "squirmers/box/neighbours.hpp"
#include "squirmers/dynamics/initial_state.hpp"

using namespace squirmers;
using hydrodynamics::EwaldCutoffs;
using hydrodynamics::FastEwald;
using hydrodynamics::FastEwaldPlan;
using hydrodynamics::Mat11;
using core::Mat3;
using core::RowMatX3;
using core::Vec3;
using Eigen::MatrixXd;

namespace {

double max_abs(const MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
double rel_diff(const MatrixXd& a, const MatrixXd& ref) { return max_abs(a - ref) / max_abs(ref); }

// The Hasimoto (1959) constant of the simple cubic lattice (test_ewald.cpp).
constexpr double kHasimoto = 2.8372974794;
// The reference's own error at tolerance 1e-12: ≤ 7e-15 relative (benchmarks/results/ewald.txt
// §1, every ξL); bounds below add 1e-13 for it.
constexpr double kReferenceError = 1e-13;

// ξ = (default ξL)/L for a cubic box of side L.
double default_xi(double side) { return hydrodynamics::kFastEwaldXiSide / side; }

// Random sequential addition at volume fraction c in the Lees–Edwards box at offset δ/L (gaps
// ≥ 1e-3 to every image).
RowMatX3 random_positions(int n, double c, std::uint64_t seed, double delta_over_L, double& L) {
  L = box::cube_side(n, c);
  return dynamics::random_configuration(n, L, true, 1e-3, seed, delta_over_L * L).x;
}

// Rotation from a random unit quaternion.
Mat3 random_rotation(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> nd;
  Eigen::Quaterniond q(nd(g), nd(g), nd(g), nd(g));
  return q.normalized().toRotationMatrix();
}

// The (3, 3, 5) representation of a rotation Q on (F, L, D): D' = Q D Qᵀ in the 5-vector basis,
// (Q5)_pq = b_p : (Q b_q Qᵀ).
Mat11 grand_rotation(const Mat3& q) {
  Mat11 r = Mat11::Zero();
  r.block<3, 3>(0, 0) = q;
  r.block<3, 3>(3, 3) = q;
  const auto& b = core::vec5_basis();
  for (int p = 0; p < 5; ++p)
    for (int s = 0; s < 5; ++s)
      r(6 + p, 6 + s) = (b[p].cwiseProduct(q * b[s] * q.transpose())).sum();
  return r;
}

}  // namespace

TEST(FastEwaldKernel, MomentKernelReproducesTheOperatorBlocks) {
  // The terms of several images, summed by add_real_images from their eleven scalars
  // (radial_scalars), against the sum of the reference operator blocks (operator_block_from_jet)
  // for the unbounded kernel (g = 1/r) and the screened one: sums of ~10 terms of entries
  // ≤ 0.05, so rounding is 1e-15 of the largest entry; bound 1e-14. Control: the same scalars
  // with the images' directions reversed (x → −x flips the odd blocks UL, U(D)) fail it.
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  for (int screened = 0; screened < 2; ++screened) {
    const int n = 7;
    hydrodynamics::RealImages im(n), flipped(n);
    im.n = flipped.n = n;
    Mat11 ref = Mat11::Zero();
    for (int i = 0; i < n; ++i) {
      Vec3 x;
      do x = Vec3(u(g), u(g), u(g));
      while (x.norm() < 2.0);
      const double r = x.norm();
      const hydrodynamics::Jet jet =
          screened ? hydrodynamics::screened_jet(0.3, r) : hydrodynamics::unbounded_jet(r);
      ref += hydrodynamics::operator_block_from_jet(jet, x);
      const hydrodynamics::RadialScalars f = hydrodynamics::radial_scalars(jet, r);
      im.x[i] = x.x() / r, im.y[i] = x.y() / r, im.z[i] = x.z() / r;
      flipped.x[i] = -im.x[i], flipped.y[i] = -im.y[i], flipped.z[i] = -im.z[i];
      for (int s = 0; s < hydrodynamics::kRadialScalars; ++s)
        im.f[s * n + i] = flipped.f[s * n + i] = f[s];
    }
    hydrodynamics::PairTerms t{}, tf{};
    hydrodynamics::add_real_images(im, t.data());
    hydrodynamics::add_real_images(flipped, tf.data());
    const double bound = 1e-14 * ref.cwiseAbs().maxCoeff();
    EXPECT_LT((hydrodynamics::block_from_terms(t.data()) - ref).cwiseAbs().maxCoeff(), bound)
        << screened;
    EXPECT_GT((hydrodynamics::block_from_terms(tf.data()) - ref).cwiseAbs().maxCoeff(), bound)
        << screened;
  }
}

TEST(FastEwaldKernel, UnboundedScalarsGiveTheClosedForms) {
  // radial_scalars of g = 1/r through the kernel are far_mobility_cross (closed forms,
  // far_field_mobility.cpp): rounding, 1e-14 of the largest entry.
  for (const Vec3& x : {Vec3(2.1, 0.3, -0.4), Vec3(-1.0, 3.0, 2.0), Vec3(0.0, 0.0, 5.0)}) {
    hydrodynamics::RealImages im(1);
    im.n = 1;
    const double r = x.norm();
    const hydrodynamics::RadialScalars f = hydrodynamics::radial_scalars(hydrodynamics::unbounded_jet(r), r);
    im.x[0] = x.x() / r, im.y[0] = x.y() / r, im.z[0] = x.z() / r;
    for (int s = 0; s < hydrodynamics::kRadialScalars; ++s) im.f[s] = f[s];
    hydrodynamics::PairTerms t{};
    hydrodynamics::add_real_images(im, t.data());
    const Mat11 b = hydrodynamics::far_mobility_cross(x);
    EXPECT_LT((hydrodynamics::block_from_terms(t.data()) - b).cwiseAbs().maxCoeff(),
              1e-14 * b.cwiseAbs().maxCoeff());
  }
}

TEST(FastEwaldTable, MeetsItsErrorAndRefinesWithIt) {
  // The table's own measurement (between the Chebyshev nodes) is below the requested error,
  // and an independent check at 2000 other radii in [2, r_max] agrees with it to a factor 2
  // (the interpolation error is smooth in r). A coarser request needs fewer intervals.
  const double xi = 0.2, err = 1e-12;
  const hydrodynamics::EwaldRealTable t(xi, 1.0, 20.0, err), coarse(xi, 1.0, 20.0, 1e-8);
  EXPECT_LE(t.measured_error(), err);
  EXPECT_LT(coarse.intervals(), t.intervals());
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double r = 2.0 + 18.0 * (i + 0.37) / 2000;
    const hydrodynamics::RadialScalars exact =
        hydrodynamics::radial_scalars(hydrodynamics::screened_jet(xi, r), r);
    double out[hydrodynamics::kRadialScalars];
    t.eval(r, 1.0 / r, out, 1);
    for (int s = 0; s < hydrodynamics::kRadialScalars; ++s)
      worst = std::max(worst, std::abs(out[s] - exact[s]));
  }
  EXPECT_LT(worst, 2.0 * err);
}

TEST(FastEwald, AgreesWithTheReferenceToTheRequestedTolerance) {
  // N = 64 random spheres at c = 0.05, 0.1, 0.3 and δ = 0, 0.3L, 0.37L: max|ΔM| / max|M|
  // against EwaldMobility at tolerance 1e-12 is at most the requested tolerance (+ the
  // reference's error) for tolerance 1e-4, 1e-6 (default) and 1e-9. Controls, at the default
  // tolerance: no reciprocal part (k_cut below the shortest k), and the real-space cutoff at
  // half its value, each fail the same bound.
  for (double c : {0.05, 0.1, 0.3})
    for (double dl : {0.0, 0.3, 0.37}) {
      double L;
      const RowMatX3 x = random_positions(64, c, 11, dl, L);
      MatrixXd ref, m;
      hydrodynamics::EwaldMobility(L, dl * L, hydrodynamics::EwaldParameters{3.0, 1e-12}).assemble(x, ref);
      const Mat3 lat = box::Lattice::lees_edwards(L, dl * L).rows();
      const double xi = default_xi(L);
      for (double tol : {1e-4, 1e-6, 1e-9}) {
        const FastEwaldPlan plan(xi, tol);
        FastEwald(plan, lat).assemble(x, m);
        const double err = rel_diff(m, ref);
        EXPECT_LE(err, tol + kReferenceError) << c << " " << dl << " " << tol;
        if (tol != hydrodynamics::kFastEwaldTolerance) continue;
        std::printf("c = %.2f, delta/L = %.2f: relative error %.2e at tolerance %.0e\n", c, dl, err,
                    tol);
        const EwaldCutoffs cut = plan.cutoffs();
        FastEwald(FastEwaldPlan(xi, EwaldCutoffs{cut.r_cut, 1e-3, cut.table_error}), lat)
            .assemble(x, m);
        EXPECT_GT(rel_diff(m, ref), tol + kReferenceError) << "no reciprocal part";
        FastEwald(FastEwaldPlan(xi, EwaldCutoffs{0.5 * cut.r_cut, cut.k_cut, cut.table_error}), lat)
            .assemble(x, m);
        EXPECT_GT(rel_diff(m, ref), tol + kReferenceError) << "half the real-space cutoff";
      }
    }
}

TEST(FastEwald, PairAndSelfAreTheAssembledBlocks) {
  // pair(x_i − x_j) (a direct cos/sin sum, one pair) and self() are the blocks (i, j) and
  // (i, i) of assemble (tiled matrix products): rounding of sums of ~100 terms, 1e-13 of the
  // largest entry. Control: pair(x_j − x_i) = M(i, j)ᵀ differs from M(i, j) (the odd blocks).
  double L;
  const RowMatX3 x = random_positions(20, 0.2, 6, 0.3, L);
  const FastEwaldPlan plan(default_xi(L));
  const FastEwald e(plan, box::Lattice::lees_edwards(L, 0.3 * L).rows());
  MatrixXd m;
  e.assemble(x, m);
  const double bound = 1e-13 * max_abs(m);
  for (const auto& [i, j] : {std::pair{3, 17}, std::pair{12, 5}, std::pair{0, 19}}) {
    const Vec3 xij = (x.row(i) - x.row(j)).transpose();
    EXPECT_LT((e.pair(xij) - m.block<11, 11>(11 * i, 11 * j)).cwiseAbs().maxCoeff(), bound);
    EXPECT_GT((e.pair(-xij) - m.block<11, 11>(11 * i, 11 * j)).cwiseAbs().maxCoeff(), bound);
    EXPECT_LT((e.self() - m.block<11, 11>(11 * i, 11 * i)).cwiseAbs().maxCoeff(), bound);
  }
}

TEST(FastEwald, HasimotoSimpleCubicMobility) {
  // One sphere per simple cubic cell of side L: 6πμ_UF = 1 − κ a/L + (4π/3)(a/L)³ exactly at
  // Rotne–Prager level (test_ewald.cpp derives it; the last term is the Faxén (1 − k²/6)
  // factor's), κ = 2.8372974794 to 10 digits: at tolerance 1e-11 the self block is within 1e-9
  // of it, and the other diagonal entries, 8πμ_ΩL = 1 − (4π/3)(a/L)³. Control: without the
  // Faxén term, 1 − κ a/L alone, fails the bound at every L (the term is ≥ 5e-4 ≫ 1e-9).
  for (double L : {2.5, 4.0, 6.0, 10.0, 20.0}) {
    const FastEwaldPlan plan(default_xi(L), 1e-11);
    const FastEwald e(plan, box::Lattice::lees_edwards(L, 0.0).rows());
    const double faxen = 4.0 * M_PI / 3.0 / (L * L * L);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(6 * M_PI * e.self()(i, i), 1.0 - kHasimoto / L + faxen, 1e-9) << L;
      EXPECT_GT(std::abs(6 * M_PI * e.self()(i, i) - (1.0 - kHasimoto / L)), 1e-9) << L;
      EXPECT_NEAR(8 * M_PI * e.self()(3 + i, 3 + i), 1.0 - faxen, 1e-9) << L;
    }
  }
}

TEST(FastEwald, IndependentOfTheSplittingParameter) {
  // N = 32 at c = 0.1, δ = 0.3L, tolerance 1e-10: ξL = 1.8, 2.6, 3.6 each lie within 1e-10 of
  // the exact sum, so within 2e-10 of each other. Control: the real-space sum alone (no
  // reciprocal part) depends on ξ by far more.
  double L;
  const RowMatX3 x = random_positions(32, 0.1, 4, 0.3, L);
  const Mat3 lat = box::Lattice::lees_edwards(L, 0.3 * L).rows();
  MatrixXd base, m, base_real, m_real;
  const auto real_only = [&](double xs, MatrixXd& out) {
    const EwaldCutoffs cut = hydrodynamics::fast_ewald_cutoffs(xs / L, 1e-10);
    FastEwald(FastEwaldPlan(xs / L, EwaldCutoffs{cut.r_cut, 1e-3, cut.table_error}), lat)
        .assemble(x, out);
  };
  FastEwald(FastEwaldPlan(2.6 / L, 1e-10), lat).assemble(x, base);
  real_only(2.6, base_real);
  for (double xs : {1.8, 3.6}) {
    FastEwald(FastEwaldPlan(xs / L, 1e-10), lat).assemble(x, m);
    EXPECT_LT(rel_diff(m, base), 2e-10) << xs;
    real_only(xs, m_real);
    EXPECT_GT(rel_diff(m_real, base_real), 2e-10) << xs;
  }
}

TEST(FastEwald, LatticeAndTranslationInvariance) {
  // δ → δ + L and δ − 2L give the same lattice (the same reduced basis), moving spheres by
  // lattice vectors (the Lees–Edwards one included) or all of them by any vector changes
  // nothing: rounding of phases k·x with |k·x| ≤ 100 and of the reduced separations, 1e-12
  // of the largest entry. Control: a sphere moved by a non-lattice vector (the Lees–Edwards
  // image with δ missing) changes M by more.
  double L;
  const RowMatX3 x = random_positions(12, 0.2, 8, 0.41, L);
  const double delta = 0.41 * L;
  const FastEwaldPlan plan(default_xi(L));
  MatrixXd m0, m;
  FastEwald(plan, box::Lattice::lees_edwards(L, delta).rows()).assemble(x, m0);
  const double tol = 1e-12;
  for (double d : {delta + L, delta - 2 * L}) {
    FastEwald(plan, box::Lattice::lees_edwards(L, d).rows()).assemble(x, m);
    EXPECT_LT(rel_diff(m, m0), tol) << d;
  }
  const FastEwald e(plan, box::Lattice::lees_edwards(L, delta).rows());
  RowMatX3 y = x;
  y.row(4) += Eigen::RowVector3d(delta, L, 0.0);
  y.row(9) -= Eigen::RowVector3d(L, 0.0, -L);
  e.assemble(y, m);
  EXPECT_LT(rel_diff(m, m0), tol);
  y = x;
  y.rowwise() += Eigen::RowVector3d(3.7, -8.2, 0.9);
  e.assemble(y, m);
  EXPECT_LT(rel_diff(m, m0), tol);
  y = x;
  y.row(4) += Eigen::RowVector3d(0.0, L, 0.0);
  e.assemble(y, m);
  EXPECT_GT(rel_diff(m, m0), tol);
}

TEST(FastEwald, FaceCentredLatticeAgreesWithTheReferenceCubicCell) {
  // A non-orthogonal lattice against the reference: the FCC lattice with one sphere per
  // primitive cell (rows (0, ½, ½)L, (½, 0, ½)L, (½, ½, 0)L) is the simple cubic lattice of
  // side L with four spheres per cell. Equal generalised forces on every sphere give equal
  // velocities, so the primitive lattice's self block is the sum over the four spheres j of
  // the reference's M(0, j). Both sums drop k = 0 (the same mean condition). Tolerance 1e-9
  // for the fast sum, the four-block sum of the reference adds 4e-13: bound 1e-9 relative to
  // the largest entry. Control: the FCC self block against the single-sphere cubic self block
  // of the same cell volume differs by more.
  const double L = 6.0;
  Mat3 fcc;
  fcc << 0, 0.5 * L, 0.5 * L, 0.5 * L, 0, 0.5 * L, 0.5 * L, 0.5 * L, 0;
  RowMatX3 x(4, 3);
  x << 0, 0, 0, 0, 0.5 * L, 0.5 * L, 0.5 * L, 0, 0.5 * L, 0.5 * L, 0.5 * L, 0;
  MatrixXd ref;
  hydrodynamics::EwaldMobility(L, 0.0, hydrodynamics::EwaldParameters{3.0, 1e-12}).assemble(x, ref);
  Mat11 sum = Mat11::Zero();
  for (int j = 0; j < 4; ++j) sum += ref.block<11, 11>(0, 11 * j);
  const double volume = L * L * L / 4;
  const FastEwaldPlan plan(hydrodynamics::kFastEwaldXiSide / std::cbrt(volume), 1e-9);
  const FastEwald e(plan, fcc);
  EXPECT_NEAR(e.lattice().volume(), volume, 1e-12 * volume);
  const double bound = 1e-9 * sum.cwiseAbs().maxCoeff();
  EXPECT_LT((e.self() - sum).cwiseAbs().maxCoeff(), bound);
  const FastEwald cubic(plan, box::Lattice::lees_edwards(std::cbrt(volume), 0.0).rows());
  EXPECT_GT((cubic.self() - sum).cwiseAbs().maxCoeff(), bound);
}

TEST(FastEwald, RotationCovarianceOnATriclinicLattice) {
  // A general triclinic lattice (rows not orthogonal, no symmetry) and random positions;
  // rotating the lattice and the positions by Q maps M to R M Rᵀ, R = diag(Q, Q, Q5) the
  // (3, 3, 5) representation. The cutoffs are spheres and the basis reduction uses dot
  // products only, so the same terms are summed: rounding, 1e-12. The same lattice given
  // by a skewed basis (integer unimodular combination of the rows) gives the same M.
  // Control: R M Rᵀ against the unrotated M (a non-trivial rotation changes the blocks).
  Mat3 a;
  a << 11.0, 0.0, 0.0, 3.1, 9.7, 1.2, -1.3, 2.4, 10.6;
  RowMatX3 x(10, 3);
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 10; ++i)  // spread over the cell (gaps are irrelevant to covariance)
    x.row(i) = (Eigen::RowVector3d(u(g), u(g), u(g)) * a);
  const FastEwaldPlan plan(hydrodynamics::kFastEwaldXiSide / std::cbrt(a.determinant()));
  MatrixXd m, mr, ms;
  FastEwald(plan, a).assemble(x, m);
  const Mat3 q = random_rotation(9);
  FastEwald(plan, a * q.transpose()).assemble(x * q.transpose(), mr);
  const Mat11 r = grand_rotation(q);
  MatrixXd big = MatrixXd::Zero(m.rows(), m.cols());
  for (int i = 0; i < 10; ++i) big.block<11, 11>(11 * i, 11 * i) = r;
  const MatrixXd expected = big * m * big.transpose();
  EXPECT_LT(rel_diff(mr, expected), 1e-12);
  EXPECT_GT(rel_diff(m, expected), 1e-12);
  Eigen::Matrix3d unimodular;
  unimodular << 1, 3, 0, 0, 1, 0, 2, -1, 1;  // det 1
  FastEwald(plan, unimodular * a).assemble(x, ms);
  EXPECT_LT(rel_diff(ms, m), 1e-12);
}

TEST(FastEwald, SymmetricPositiveDefiniteWithGapsOfOneMillionth) {
  // N = 64 at c = 0.3 (δ = 0 and 0.37L), the eight closest disjoint pairs pushed to a surface
  // gap of 1e-6 (each sphere moved half-way along the pair's line, skipped where that would
  // bring it within 1e-6 of a third sphere): M∞ is symmetric to rounding and Cholesky
  // succeeds; the smallest eigenvalue is reported. Control: the minimum-image M∞ of the same
  // configuration is indefinite (docs/dynamics.md), its Cholesky fails.
  for (double dl : {0.0, 0.37}) {
    double L;
    RowMatX3 x = random_positions(64, 0.3, 21, dl, L);
    const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
    box::PairList pairs = box::find_pairs(dom.lattice(dl * L), x, 2.5);
    std::sort(pairs.begin(), pairs.end(),
              [](const box::Pair& p, const box::Pair& q) { return p.r < q.r; });
    std::vector<bool> used(64, false);
    int closed = 0;
    for (const box::Pair& p : pairs) {
      if (closed == 8 || used[p.i] || used[p.j]) continue;
      const Vec3 d = p.rij / p.r, step = 0.5 * (p.r - 2.0 - 1e-6) * d;  // rij from i to j
      RowMatX3 y = x;
      y.row(p.i) += step.transpose();
      y.row(p.j) -= step.transpose();
      if (dynamics::smallest_gap(dom.lattice(dl * L), y).gap < 1e-6 * (1 - 1e-6)) continue;
      x = y, used[p.i] = used[p.j] = true, ++closed;
    }
    ASSERT_EQ(closed, 8);
    const double gap = dynamics::smallest_gap(dom.lattice(dl * L), x).gap;
    EXPECT_NEAR(gap, 1e-6, 1e-9);
    MatrixXd m;
    FastEwald(FastEwaldPlan(default_xi(L)), box::Lattice::lees_edwards(L, dl * L).rows())
        .assemble(x, m);
    EXPECT_LT(max_abs(m - m.transpose()), 1e-15 * max_abs(m));
    EXPECT_EQ(Eigen::LLT<MatrixXd>(m).info(), Eigen::Success);
    const double lo =
        Eigen::SelfAdjointEigenSolver<MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues()(0);
    std::printf("c = 0.3, delta/L = %.2f, smallest gap %.2e: smallest eigenvalue x 6pi = %.4f\n",
                dl, gap, 6 * M_PI * lo);
    EXPECT_GT(lo, 0.0);
    MatrixXd mi;
    hydrodynamics::assemble_far_mobility(64, box::find_pairs(dom.lattice(dl * L), x, box::kNoCutoff), mi);
    EXPECT_NE(Eigen::LLT<MatrixXd>(mi).info(), Eigen::Success);
  }
}

TEST(FastEwald, ReciprocalVectorCount) {
  // The half-space count is the number of reciprocal vectors 0 < |k| < k_cut over two
  // (Lees–Edwards at δ = 0.3L, counted directly on k = (2π/L)(m1, m2 − 0.3 m1, m3)).
  const double L = 13.89;
  const FastEwaldPlan plan(default_xi(L));
  const FastEwald e(plan, box::Lattice::lees_edwards(L, 0.3 * L).rows());
  int full = 0;
  const double u = 2 * M_PI / L;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      for (int k = -20; k <= 20; ++k) {
        const Vec3 kv(u * i, u * (j - 0.3 * i), u * k);
        full += (i || j || k) && kv.norm() < plan.cutoffs().k_cut;
      }
  EXPECT_EQ(2 * e.reciprocal_vectors(), full);
}

TEST(FastEwald, BadInputIsRejected) {
  EXPECT_THROW(FastEwaldPlan(0.0), std::invalid_argument);
  EXPECT_THROW(FastEwaldPlan(0.2, 0.5), std::invalid_argument);
  EXPECT_THROW(FastEwaldPlan(0.2, 1e-14), std::invalid_argument);
  EXPECT_THROW(FastEwaldPlan(0.2, EwaldCutoffs{0.9, 1.0, 1e-10}), std::invalid_argument);
  EXPECT_THROW(FastEwaldPlan(0.2, EwaldCutoffs{10.0, -1.0, 1e-10}), std::invalid_argument);
  EXPECT_THROW(FastEwaldPlan(0.2, EwaldCutoffs{10.0, 1.0, 1e-20}), std::invalid_argument);
  const FastEwaldPlan plan(0.2);
  Mat3 flat;
  flat << 10, 0, 0, 0, 10, 0, 5, 5, 0;
  EXPECT_THROW(FastEwald(plan, flat), std::invalid_argument);
  EXPECT_THROW(FastEwald(plan, Mat3::Constant(NAN)), std::invalid_argument);
  EXPECT_THROW(box::Lattice::lees_edwards(-1.0, 0.0).rows(), std::invalid_argument);
}
