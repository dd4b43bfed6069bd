// box/: minimum image in the Lees–Edwards cube, wrapping, and the cell-list pair search
// against the brute-force reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "squirmers/box/neighbours.hpp"

using squirmers::box::Domain;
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
    const Vec3 d0 = dom.separation(a, b, delta);
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(d0[k]), 0.5 * L + 1e-12);
    const Vec3 d1 = dom.separation(a + image(L, delta, p % 3 - 1, 1 - p % 2, 2),
                                   b + image(L, delta, -1, -2, p % 2), delta);
    EXPECT_LT((d1 - d0).norm(), 1e-12);
  }
}

TEST(Domain, PairAcrossLeesEdwardsBoundaryUsesShiftedImage) {
  // i near the top at x = 1, j near the bottom at x = 1 − δ: the image of j above is at
  // x = 1 and y + L, one radius pair apart in y, straight above i.
  const double L = 10.0, delta = 3.0;
  const Domain dom = Domain::lees_edwards(L, 1.0);
  const Vec3 xi(1.0, L - 0.5, 5.0), xj(1.0 - delta + L, 0.5, 5.0);
  const Vec3 d = dom.separation(xi, xj, delta);
  EXPECT_NEAR((d - Vec3(0, 1, 0)).norm(), 0.0, 1e-13);
  EXPECT_NEAR((dom.separation(xj, xi, delta) + d).norm(), 0.0, 1e-13);
}

TEST(Domain, WrapLandsInCubeAndIsAnImage) {
  const double L = 5.0, delta = 1.7;
  const Domain dom = Domain::lees_edwards(L, 1.0);
  const RowMatX3 x = random_points(200, -3 * L, 3 * L, 5);
  for (int p = 0; p < x.rows(); ++p) {
    const Vec3 w = dom.wrap(x.row(p).transpose(), delta);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(w[k], 0.0);
      EXPECT_LT(w[k], L);
    }
    EXPECT_LT(dom.separation(w, x.row(p).transpose(), delta).norm(), 1e-12);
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
      const PairList fast = find_pairs(dom, x, delta, cutoff);
      expect_same_pairs(fast, find_pairs_brute(dom, x, delta, cutoff));
      EXPECT_GT(fast.size(), 0u);
    }
  // No cutoff: every pair once.
  EXPECT_EQ(find_pairs(dom, x, 1.0, squirmers::box::kNoCutoff).size(), 400u * 399u / 2u);
}

TEST(Neighbours, CellListMatchesBruteForceUnbounded) {
  const Domain dom = Domain::unbounded();
  const RowMatX3 x = random_points(300, -20.0, 20.0, 12);
  for (double cutoff : {2.5, 4.0, 30.0}) expect_same_pairs(find_pairs(dom, x, 0.0, cutoff),
                                                          find_pairs_brute(dom, x, 0.0, cutoff));
}

TEST(Neighbours, RejectsCutoffBeyondHalfBox) {
  const Domain dom = Domain::lees_edwards(10.0, 1.0);
  const RowMatX3 x = random_points(5, 0, 10, 1);
  EXPECT_THROW(find_pairs(dom, x, 0.0, 6.0), std::invalid_argument);
  EXPECT_THROW(find_pairs(dom, x, 0.0, -1.0), std::invalid_argument);
}
