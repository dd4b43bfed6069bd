// box/: the lattice (triclinic cell, reciprocal basis, minimum image, wrapping), the
// Lees–Edwards cube, and the cell-list pair search against the brute-force reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lattice_support.hpp"
#include "squirmers/box/neighbours.hpp"

using squirmers::box::Domain;
using squirmers::box::Lattice;
using squirmers::core::Mat3;
using squirmers::box::find_pairs;
using squirmers::box::find_pairs_brute;
using squirmers::box::PairList;
using squirmers::core::RowMatX3;
using squirmers::core::Vec3;

namespace {
RowMatX3 random_points(int n, double lo, double hi, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  RowMatX3 x(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) x(i, k) = u(gen);
  return x;
}
// Lattice vector of the sheared images: (n_y δ + n_x L, n_y L, n_z L).
Vec3 image(double L, double delta, int nx, int ny, int nz) {
  return Vec3(ny * delta + nx * L, ny * L, nz * L);
}
}  // namespace

TEST(Domain, OffsetIsShearTimesSideModSide) {
  const Domain d = Domain::lees_edwards(10.0, 1.0);
  EXPECT_DOUBLE_EQ(d.offset(0.25), 2.5);
  EXPECT_NEAR(d.offset(1.25), 2.5, 1e-12);  // γ̇Lt = 12.5, mod 10
  EXPECT_GE(d.offset(-0.25), 0.0);
  EXPECT_EQ(Domain::unbounded().offset(3.0), 0.0);
  EXPECT_THROW(Domain::lees_edwards(0.0, 1.0), std::invalid_argument);
}

TEST(Domain, SeparationIndependentOfImages) {
  // Translating either particle by any lattice vector of the sheared images leaves the
  // minimum image unchanged; round-off only (|d| ≤ L·√3, images up to 3L away: 1e-12).
  const double L = 7.3, delta = 2.9;
  const Domain dom = Domain::lees_edwards(L, 1.0);
  const RowMatX3 x = random_points(50, -L, 2 * L, 3);
  for (int p = 0; p + 1 < x.rows(); ++p) {
    const Vec3 a = x.row(p).transpose(), b = x.row(p + 1).transpose();
    const Vec3 d0 = dom.lattice(delta).minimum_image(b - a);
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(d0[k]), 0.5 * L + 1e-12);
    const Vec3 d1 = dom.lattice(delta).minimum_image((b + image(L, delta, -1, -2, p % 2)) -
                                                     (a + image(L, delta, p % 3 - 1, 1 - p % 2, 2)));
    EXPECT_LT((d1 - d0).norm(), 1e-12);
  }
}

TEST(Domain, PairAcrossLeesEdwardsBoundaryUsesShiftedImage) {
  // i near the top at x = 1, j near the bottom at x = 1 − δ: the image of j above is at
  // x = 1 and y + L, one radius pair apart in y, straight above i.
  const double L = 10.0, delta = 3.0;
  const Domain dom = Domain::lees_edwards(L, 1.0);
  const Vec3 xi(1.0, L - 0.5, 5.0), xj(1.0 - delta + L, 0.5, 5.0);
  const Vec3 d = dom.lattice(delta).minimum_image((xj) - (xi));
  EXPECT_NEAR((d - Vec3(0, 1, 0)).norm(), 0.0, 1e-13);
  EXPECT_NEAR((dom.lattice(delta).minimum_image((xi) - (xj)) + d).norm(), 0.0, 1e-13);
}

TEST(Domain, WrapLandsInCubeAndIsAnImage) {
  const double L = 5.0, delta = 1.7;
  const Domain dom = Domain::lees_edwards(L, 1.0);
  const RowMatX3 x = random_points(200, -3 * L, 3 * L, 5);
  for (int p = 0; p < x.rows(); ++p) {
    const Vec3 w = dom.lattice(delta).wrap(x.row(p).transpose());
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(w[k], 0.0);
      EXPECT_LT(w[k], L);
    }
    EXPECT_LT(dom.lattice(delta).minimum_image((x.row(p).transpose()) - (w)).norm(), 1e-12);
  }
}

namespace {
void expect_same_pairs(const PairList& a, const PairList& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].i, b[k].i);
    EXPECT_EQ(a[k].j, b[k].j);
    EXPECT_EQ(a[k].r, b[k].r);  // same formula on the same inputs: bitwise equal
  }
}
}  // namespace

TEST(Neighbours, CellListMatchesBruteForcePeriodic) {
  const double L = 13.0;
  const Domain dom = Domain::lees_edwards(L, 1.0);
  // Unwrapped positions spread over several images; offsets including 0 and near L.
  const RowMatX3 x = random_points(400, -L, 2 * L, 11);
  for (double delta : {0.0, 0.37, 6.5, L - 1e-9})
    for (double cutoff : {2.2, 4.0, L / 3.0, L / 2.0}) {
      const PairList fast = find_pairs(dom.lattice(delta), x, cutoff);
      expect_same_pairs(fast, find_pairs_brute(dom.lattice(delta), x, cutoff));
      EXPECT_GT(fast.size(), 0u);
    }
  // No cutoff: every pair once.
  EXPECT_EQ(find_pairs(dom.lattice(1.0), x, squirmers::box::kNoCutoff).size(), 400u * 399u / 2u);
}

TEST(Neighbours, CellListMatchesBruteForceUnbounded) {
  const Domain dom = Domain::unbounded();
  const RowMatX3 x = random_points(300, -20.0, 20.0, 12);
  for (double cutoff : {2.5, 4.0, 30.0}) expect_same_pairs(find_pairs(dom.lattice(0.0), x, cutoff),
                                                          find_pairs_brute(dom.lattice(0.0), x, cutoff));
}

TEST(Neighbours, RejectsCutoffBeyondHalfBox) {
  const Domain dom = Domain::lees_edwards(10.0, 1.0);
  const RowMatX3 x = random_points(5, 0, 10, 1);
  EXPECT_THROW(find_pairs(dom.lattice(0.0), x, 6.0), std::invalid_argument);
  EXPECT_THROW(find_pairs(dom.lattice(0.0), x, -1.0), std::invalid_argument);
}

namespace {
// A general triclinic lattice: every sub-diagonal entry non-zero (a3 tilted in x and y).
Lattice skewed() {
  Mat3 rows;
  rows << 9.0, 0.0, 0.0, 3.7, 8.0, 0.0, -2.1, 4.4, 10.0;
  return Lattice::triclinic(rows);
}
}  // namespace

TEST(Lattice, ReciprocalVolumeWidthsAndValidation) {
  const Lattice l = skewed();
  // a_i · b_j = 2π δ_ij: an inverse and a product of 3 × 3 matrices, rounding 1e-14.
  const Mat3 p = l.rows() * l.reciprocal().transpose();
  EXPECT_LT((p - 2.0 * M_PI * Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_DOUBLE_EQ(l.volume(), 720.0);
  // Widths V/|a_j × a_k| ≤ the diagonal entries (equal only for orthogonal rows).
  const Vec3 w = l.widths();
  EXPECT_NEAR(w[2], 10.0, 1e-12);  // a1, a2 span z = const planes
  EXPECT_LT(w[0], 9.0);
  EXPECT_DOUBLE_EQ(l.max_cutoff(), 4.0);
  // Lees–Edwards: the same lattice as its triclinic rows.
  Mat3 le;
  le << 5.0, 0.0, 0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 5.0;
  EXPECT_EQ(Lattice::lees_edwards(5.0, 1.5).rows(), Lattice::triclinic(le).rows());
  EXPECT_TRUE(Lattice::triclinic(le).aligned());
  Mat3 bad = le;
  bad(1, 1) = -5.0;
  EXPECT_THROW(Lattice::triclinic(bad), std::invalid_argument);  // left-handed (det < 0)
  bad = le;
  bad.row(2) = bad.row(0) + bad.row(1);
  EXPECT_THROW(Lattice::triclinic(bad), std::invalid_argument);  // degenerate
  EXPECT_THROW(Lattice::lees_edwards(5.0, std::nan("")), std::invalid_argument);
  EXPECT_FALSE(Lattice::unbounded().periodic());
}

TEST(Lattice, MinimumImageIsTheNearestBelowMaxCutoffAndWrapIsAnImage) {
  // For a separation with an image closer than max_cutoff the layer convention finds the
  // nearest image of all (brute force over |n| ≤ 3). Beyond it the convention may pick
  // another image: the negative control shows some far separations do differ, so the
  // brute-force check is not vacuous.
  const Lattice l = skewed();
  const RowMatX3 x = random_points(400, -25.0, 25.0, 21);
  int checked = 0, differ = 0;
  for (int p = 0; p + 1 < x.rows(); ++p) {
    const Vec3 d = (x.row(p + 1) - x.row(p)).transpose();
    const Vec3 m = l.minimum_image(d), nearest = squirmers::testing::nearest_image(l, d, 3, 3);
    // m is an image of d: d − m is a lattice vector (integer fractional coordinates).
    const Vec3 s = l.fractional(d - m);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s[k], std::nearbyint(s[k]), 1e-12);
    if (nearest.norm() < l.max_cutoff()) {
      ++checked;
      EXPECT_LT((m - nearest).norm(), 1e-12);
    } else if ((m - nearest).norm() > 1e-9) {
      ++differ;
    }
    const Vec3 w = l.wrap(x.row(p).transpose());
    const Vec3 sw = l.fractional(w - x.row(p).transpose());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sw[k], std::nearbyint(sw[k]), 1e-12);
  }
  EXPECT_GT(checked, 10);
  EXPECT_GT(differ, 0);
  // The reduced rows are the same lattice: each is an integer combination of the rows.
  const Lattice r = Lattice::lees_edwards(6.0, 5.1).reduced();
  EXPECT_NEAR(r.rows()(1, 0), -0.9, 1e-12);  // δ − L
  EXPECT_EQ(r.rows()(1, 1), 6.0);
}

TEST(Neighbours, CellListMatchesBruteForceTriclinic) {
  // Fractional-coordinate cells in a general triclinic lattice: the same pairs as brute
  // force, bit for bit (one minimum-image formula for both).
  const Lattice l = skewed();
  const RowMatX3 x = random_points(500, -20.0, 30.0, 31);
  for (double cutoff : {1.5, 2.2, 2.5}) {
    const PairList fast = find_pairs(l, x, cutoff);
    expect_same_pairs(fast, find_pairs_brute(l, x, cutoff));
    EXPECT_GT(fast.size(), 0u);
  }
}

TEST(Lattice, RotatedLatticeRotatesEveryOperation) {
  // A lattice that is not lower triangular (skewed() turned by a general rotation R: rows
  // a_i R^T) is held as T Q (lattice.hpp). Every operation must commute with R: minimum
  // image, wrap (up to the cell, which turns with it), fractional coordinates, volume,
  // widths, max_cutoff and the cell-list pairs. The rotation costs a few roundings of
  // |d| ≤ 50: 1e-12 absolute. Control: the same separations under the unrotated lattice
  // differ (the lattice really is turned).
  const Lattice l = skewed();
  const Mat3 rot = (Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()) *
                    Eigen::AngleAxisd(-1.9, Vec3::UnitZ()))
                       .toRotationMatrix();
  const Lattice t = Lattice::triclinic(l.rows() * rot.transpose());
  EXPECT_FALSE(t.aligned());
  EXPECT_LT((t.triangular() - l.rows()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(t.volume(), l.volume(), 1e-10);
  EXPECT_NEAR(t.max_cutoff(), l.max_cutoff(), 1e-12);
  EXPECT_LT((t.widths() - l.widths()).cwiseAbs().maxCoeff(), 1e-12);
  const RowMatX3 x = random_points(200, -25.0, 25.0, 5);
  int moved = 0;
  for (int p = 0; p + 1 < x.rows(); ++p) {
    const Vec3 d = (x.row(p + 1) - x.row(p)).transpose();
    EXPECT_LT((t.minimum_image(rot * d) - rot * l.minimum_image(d)).norm(), 1e-12);
    EXPECT_LT((t.fractional(rot * d) - l.fractional(d)).norm(), 1e-12);
    EXPECT_LT((t.wrap(rot * d) - rot * l.wrap(d)).norm(), 1e-12);
    if ((l.minimum_image(rot * d) - rot * l.minimum_image(d)).norm() > 1e-6) ++moved;
  }
  EXPECT_GT(moved, 150);
  RowMatX3 xr = x * rot.transpose();
  const auto cells = find_pairs(t, xr, 3.5), brute = find_pairs_brute(t, xr, 3.5);
  ASSERT_EQ(cells.size(), brute.size());
  EXPECT_GT(cells.size(), 5u);
  for (size_t k = 0; k < cells.size(); ++k) {
    EXPECT_EQ(cells[k].i, brute[k].i);
    EXPECT_EQ(cells[k].j, brute[k].j);
  }
  // reduced() keeps the frame and the lattice.
  const Lattice r = t.reduced();
  const Mat3 n = r.rows() * t.rows().inverse();
  EXPECT_LT((n - n.array().round().matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.frame() - t.frame()).cwiseAbs().maxCoeff(), 1e-12);
}
