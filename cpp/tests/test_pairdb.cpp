// The C++ pair-database table (cpp/squirmers/pairdb/table.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "squirmers/pairdb/table.hpp"

namespace pdb = squirmers::pairdb;
using squirmers::core::Mat3;
using squirmers::core::Vec3;

namespace {

// Function j = (1 + j) (x + 0.1 x^2 - 0.02 x^3), x = ln eps, with its exact second
// derivative: a C2 cubic spline through a cubic reproduces it exactly.
double cubic(int j, double x) { return (1.0 + j) * (x + 0.1 * x * x - 0.02 * x * x * x); }
double cubic2(int j, double x) { return (1.0 + j) * (0.2 - 0.12 * x); }

pdb::PairTable make_table() {
  std::vector<double> eps, v, m;
  for (int i = 0; i < 6; ++i) {
    const double e = 0.01 * std::pow(3.0, i);
    eps.push_back(e);
    for (int j = 0; j < pdb::kFunctions; ++j) {
      v.push_back(cubic(j, std::log(e)));
      m.push_back(cubic2(j, std::log(e)));
    }
  }
  pdb::PairValues lub, c, c2, p, lim;
  for (int j = 0; j < pdb::kFunctions; ++j) {
    lub[j] = 0.5 * j;
    lim[j] = j == 0 ? 4.0 * M_PI : 0.0;
    p[j] = 1.0 + j % 4;
    c2[j] = 0.3 * j;
    const double r1 = 2.0 + eps.back();
    c[j] = (cubic(j, std::log(eps.back())) - lim[j]) * std::pow(r1, p[j]) - c2[j] / (r1 * r1);
  }
  return pdb::PairTable(eps, v, m, lub, c, c2, p, lim);
}

}  // namespace

TEST(PairTable, SplineReproducesCubicsExactly) {
  const auto t = make_table();
  for (double e : {0.01, 0.013, 0.05, 0.3, 1.0, 2.42, 2.43}) {
    const auto v = t.values(2.0 + e);
    // Rounding of a few operations on values ≤ 150: 1e-12 relative.
    for (int j = 0; j < pdb::kFunctions; ++j)
      EXPECT_NEAR(v[j], cubic(j, std::log(e)), 1e-12 * (1 + std::abs(cubic(j, std::log(e)))));
  }
}

TEST(PairTable, HandOversAreContinuousAndFollowTheirForms) {
  const auto t = make_table();
  const double e0 = t.eps_min(), e1 = t.eps_max();
  const auto below = t.values(2.0 + e0 / 4), at0 = t.values(2.0 + e0);
  const auto above = t.values(2.0 + 2 * e1), at1 = t.values(2.0 + e1);
  for (int j = 0; j < pdb::kFunctions; ++j) {
    EXPECT_NEAR(below[j], at0[j] + 0.5 * j * std::log(4.0), 1e-12 * (1 + std::abs(below[j])));
    const double lim = j == 0 ? 4.0 * M_PI : 0.0, p = 1.0 + j % 4, c2 = 0.3 * j;
    const double r1 = 2.0 + e1, r2 = 2.0 + 2 * e1;
    const double c = (at1[j] - lim) * std::pow(r1, p) - c2 / (r1 * r1);
    EXPECT_NEAR(above[j] - lim, c * std::pow(r2, -p) + c2 * std::pow(r2, -p - 2),
                1e-12 * (1 + std::abs(above[j])));
    const auto a1 = t.values(r1 * (1 + 1e-12));
    EXPECT_NEAR(a1[j], at1[j], 1e-9);
    const auto l = t.values(2.0 + e0 * (1 - 1e-12)), h = t.values(2.0 + e0 * (1 + 1e-12));
    EXPECT_NEAR(l[j], h[j], 1e-9);
  }
}

TEST(PairTable, SolitaryLimitsRebuildTheSolitarySquirmer) {
  // With the r -> ∞ values (squirming.md §1) sphere 1 must get F = 4πB1 e and
  // S = 4πB2 (ee - I/3) exactly for any d: this checks the split of E into its dd, d⊥, ⊥⊥
  // parts and the mode-1 basis.
  double f[pdb::kPerSphere] = {4 * M_PI, 4 * M_PI, 0, 0, 0, 0, 0, 0, 4 * M_PI, 4 * M_PI, 4 * M_PI};
  const Vec3 e = Vec3(0.3, -0.5, 0.8).normalized(), d = Vec3(-0.7, 0.2, 0.4).normalized();
  const auto m = pdb::sphere_moments(f, e, d, 1.3, -0.7);
  EXPECT_LT((m.force - 4 * M_PI * 1.3 * e).norm(), 1e-13);
  EXPECT_LT(m.torque.norm(), 1e-15);
  const Mat3 S = 4 * M_PI * -0.7 * (e * e.transpose() - Mat3::Identity() / 3.0);
  EXPECT_LT((m.stresslet - S).norm(), 1e-13);
}

TEST(PairTable, RejectsBadInput) {
  const auto t = make_table();
  EXPECT_THROW(t.values(2.0), std::invalid_argument);
  EXPECT_THROW(t.values(NAN), std::invalid_argument);
  pdb::PairValues z{};
  EXPECT_THROW(pdb::PairTable({0.1, 0.2, 0.3}, std::vector<double>(66), std::vector<double>(66),
                              z, z, z, z, z),
               std::invalid_argument);
  EXPECT_THROW(pdb::PairTable({0.1, 0.3, 0.2, 0.4}, std::vector<double>(88),
                              std::vector<double>(88), z, z, z, z, z),
               std::invalid_argument);
}
