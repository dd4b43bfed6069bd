// Physics of the assembled engine with the real inert resistance functions
// (resistance::default_table): R symmetric, positive definite with a short cutoff and
// indefinite with every pair (dense random configurations with near contacts), and two
// inert spheres in shear following the
// Batchelor–Green relative trajectory (resistance.md §5).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/hydrodynamics/pair/resistance_assembly.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/dynamics/simulation.hpp"

using namespace squirmers;
using namespace squirmers::dynamics;
using core::Mat3;
using core::RowMatX3;
using core::Vec3;
namespace rs = hydrodynamics::rs;

namespace {
// c = 0.3, N = 64, random sequential addition with gaps ≥ 0.01; then, pair by pair, one
// sphere is moved along the line of centres to a gap of 1e-6 … 1e-3 from a neighbour (kept
// only if no other gap closes below 1e-6).
Configuration near_contact_configuration(double L, std::uint64_t seed) {
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  Configuration c = random_configuration(64, L, true, 0.01, seed);
  int moved = 0;
  const double gaps[] = {1e-6, 1e-5, 1e-4, 1e-3};
  const box::PairList near = box::find_pairs(dom.lattice(0.0), c.x, 2.5);
  for (size_t k = 0; k < near.size() && moved < 8; ++k) {
    const auto& p = near[k];
    RowMatX3 trial = c.x;
    trial.row(p.j) += ((2.0 + gaps[moved % 4] - p.r) / p.r) * p.rij.transpose();
    if (smallest_gap(dom.lattice(0.0), trial).gap >= 0.99e-6) {
      c.x = trial;
      ++moved;
    }
  }
  return c;
}

Eigen::MatrixXd assembled_R(const Configuration& c, double L, double cutoff) {
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  const box::PairList pairs = box::find_pairs(dom.lattice(0.0), c.x, cutoff);
  const auto f = hydrodynamics::evaluate_scalars(pairs, hydrodynamics::default_resistance());
  Eigen::MatrixXd R;
  hydrodynamics::assemble_R_dense(static_cast<int>(c.x.rows()), pairs, f, R);
  return R;
}
}  // namespace

TEST(Physics, ResistanceMatrixSymmetricAndPositiveDefiniteWithShortCutoff) {
  // R is symmetric by construction (to round-off of its largest entries, 6π/(4·1e-6):
  // 1e-12 relative). With pair interactions cut at 2.2a it is positive definite at c = 0.3
  // with gaps down to 1e-6 (measured margin: benchmarks/results/r_definiteness.txt).
  const double L = std::cbrt(4 * M_PI * 64 / (3 * 0.3));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Configuration c = near_contact_configuration(L, seed);
    ASSERT_LT(smallest_gap(box::Domain::lees_edwards(L, 1.0).lattice(0.0), c.x).gap, 1.01e-6);
    const Eigen::MatrixXd R = assembled_R(c, L, 2.2);
    EXPECT_LT((R - R.transpose()).cwiseAbs().maxCoeff(), 1e-12 * R.cwiseAbs().maxCoeff());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(R).info(), Eigen::Success) << "seed " << seed;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R, Eigen::EigenvaluesOnly);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "seed " << seed;
  }
}

TEST(Physics, EveryPairResistanceIsIndefiniteAndSolvedByLU) {
  // Spec correction (model.md §3 says R is SPD): pairwise addition over every pair of the
  // cell over-counts the shielding of collective motion (Σ_j X^A_12 ≈ −(3/2)Σ 1/s_j is
  // O(10) for 63 partners), so R has negative eigenvalues at N = 64 even at c = 0.05.
  // The engine then solves by LU (Cholesky fails) and counts it.
  const double L = std::cbrt(4 * M_PI * 64 / (3 * 0.3));
  const Configuration c = near_contact_configuration(L, 1);
  const Eigen::MatrixXd R = assembled_R(c, L, box::kNoCutoff);
  EXPECT_LT((R - R.transpose()).cwiseAbs().maxCoeff(), 1e-12 * R.cwiseAbs().maxCoeff());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R, Eigen::EigenvaluesOnly);
  EXPECT_LT(eig.eigenvalues().minCoeff(), 0.0);
  Scene s;
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;  // the paper's every-pair R
  s.c = 0.3;
  s.Sq = 1.0;
  s.beta = 5.0;
  s.squirming = SquirmingKind::Solitary;  // the LU fallback is what is tested here
  s.J_sh = 0.0;                             // no repulsion
  s.initial = InitialKind::Explicit;
  s.positions = c.x;
  s.orientations = c.e;
  Simulation sim(s);
  RowMatX3 U, W;
  sim.velocities(U, W);
  EXPECT_EQ(sim.force_balance().model().timings().indefinite, 1);
  Eigen::VectorXd u(6 * 64);
  for (int i = 0; i < 64; ++i) u.segment<6>(6 * i) << U.row(i).transpose(), W.row(i).transpose();
  const Eigen::VectorXd& rhs = sim.force_balance().rhs();
  // Against an independent LU solve of the same system: two backward-stable solves differ
  // by ≲ κ(R)·ε, κ ≈ |R|/λ_min ≈ 1e7/0.1 here, so 1e-8 relative.
  const Eigen::VectorXd u_ref = R.partialPivLu().solve(rhs);
  EXPECT_LT((u - u_ref).norm(), 1e-8 * u_ref.norm());
}

TEST(Physics, EveryPairResistanceHasExactlyThreeNegativeEigenvalues) {
  // docs/stress.md: with every minimum-image pair, the pairwise-additive R of 64 spheres has
  // exactly three negative eigenvalues, the collective translations (their overlap with a
  // uniform translation ≥ 0.75, benchmarks/results/r_collective_modes.txt), from c = 0.001
  // to 0.3, on the lattice and in random sequential addition. Eigenvalues are counted
  // against 1e-9 |R| (rounding of the eigensolver ~ 1e-13 |R|; the smallest is ≤ −1 × 6π).
  // Control: the same configurations with a 3a cutoff have none at c ≤ 0.1 (at 0.3 they have
  // 3 and 7: clusters inside the cutoff, docs/stress.md).
  const int n = 64;
  for (double conc : {0.01, 0.1, 0.3}) {
    const double L = std::cbrt(4 * M_PI * n / (3 * conc));
    for (int kind = 0; kind < 2; ++kind) {
      const Configuration c = kind == 0 ? dynamics::lattice_configuration(n, L, 1)
                                        : dynamics::random_configuration(n, L, true, 0.0, 1);
      for (double cutoff : {box::kNoCutoff, 3.0}) {
        if (!std::isinf(cutoff) && conc > 0.1) continue;  // at c = 0.3 a 3a cutoff is indefinite too
        const Eigen::MatrixXd R = assembled_R(c, L, cutoff);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R);
        const double floor = 1e-9 * R.cwiseAbs().maxCoeff();
        int negative = 0;
        double overlap = 0.0;
        for (int k = 0; k < 6 * n; ++k) {
          if (eig.eigenvalues()(k) >= -floor) continue;
          ++negative;
          Eigen::Vector3d t = Eigen::Vector3d::Zero();  // the mode's mean translation
          for (int i = 0; i < n; ++i) t += eig.eigenvectors().col(k).segment<3>(6 * i);
          overlap = std::max(overlap, t.norm() / std::sqrt(double(n)));
        }
        EXPECT_EQ(negative, std::isinf(cutoff) ? 3 : 0) << "c = " << conc << (kind ? " RSA" : " lattice");
        if (std::isinf(cutoff)) EXPECT_GT(overlap, 0.75) << "c = " << conc;
      }
    }
  }
}

namespace {
void batchelor_green(double s, double& A, double& B) {
  const auto f = hydrodynamics::default_resistance()(s);
  A = 4.0 / 3.0 * (f[rs::XG11] - f[rs::XG12]) / (s * (f[rs::XA11] - f[rs::XA12]));
  Eigen::Matrix2d m;
  Eigen::Vector2d b;
  m << 6 * (f[rs::YA12] - f[rs::YA11]), -4 * (f[rs::YB12] - f[rs::YB11]),
      4 * (f[rs::YB11] - f[rs::YB12]), -8 * (f[rs::YC11] + f[rs::YC12]);
  b << -8 * (f[rs::YG11] - f[rs::YG12]), -16 * (f[rs::YH11] + f[rs::YH12]);
  B = 2 * (m.inverse() * b)[0] / s;
}

// dr/dt = E·r − [A dd + B(I − dd)]·E·r + Ω∞ × r, simple shear γ̇ = 1 (validation.md).
Vec3 relative_velocity(const Vec3& r) {
  Mat3 E = Mat3::Zero();
  E(0, 1) = E(1, 0) = 0.5;
  const double s = r.norm();
  double A, B;
  batchelor_green(s, A, B);
  const Vec3 d = r / s;
  const Mat3 dd = d * d.transpose();
  return E * r - (A * dd + B * (Mat3::Identity() - dd)) * E * r + Vec3(0, 0, -0.5).cross(r);
}

Vec3 reference_trajectory(Vec3 r, double T, int steps) {
  const double h = T / steps;
  for (int k = 0; k < steps; ++k) {
    const Vec3 k1 = relative_velocity(r), k2 = relative_velocity(r + 0.5 * h * k1),
               k3 = relative_velocity(r + 0.5 * h * k2), k4 = relative_velocity(r + h * k3);
    r += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return r;
}
}  // namespace

TEST(Physics, BatchelorGreenFunctionsMatchReference) {
  // resistance.md §5: A(2.5) = 0.347646, B(2.5) = 0.056495, A(4) = 0.076287,
  // B(4) = 0.005247 (six figures: tolerance half a unit in the last).
  double A, B;
  batchelor_green(2.5, A, B);
  EXPECT_NEAR(A, 0.347646, 5e-7);
  EXPECT_NEAR(B, 0.056495, 5e-7);
  batchelor_green(4.0, A, B);
  EXPECT_NEAR(A, 0.076287, 5e-7);
  EXPECT_NEAR(B, 0.005247, 5e-7);
}

TEST(Physics, TwoInertSpheresInShearFollowBatchelorGreen) {
  // Two free inert spheres, unbounded, simple shear: the engine's separation x2 − x1 must
  // follow the Batchelor–Green relative trajectory to the integrator's accuracy. The
  // reference is RK4 on the relative equation with 16× smaller steps (error < 1e-12 here);
  // the engine's own AB4 error is estimated by Richardson from dt and dt/2
  // (|r_dt − r_dt/2|·16/15, dt = 0.01) and the engine must agree with the reference within twice that
  // estimate plus 1e-10. A sign error in any coupling would give O(1) differences.
  const Vec3 r0(-6.0, 0.6, 0.4);
  const double T = 24.0;  // r_x goes from −6 to about +8 at the mean rate r_y = 0.6
  const Vec3 ref = reference_trajectory(r0, T, 24 * 16 * 50);
  auto engine = [&](double dt) {
    Scene s;
    s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;  // exact for two spheres
    s.n = 2;
    s.Sq = 0.0;
    s.J_sh = 0.0;  // no repulsion
    s.domain = DomainKind::Unbounded;
    s.initial = InitialKind::Explicit;
    s.positions.resize(2, 3);
    s.positions.row(0) = (-0.5 * r0).transpose();
    s.positions.row(1) = (0.5 * r0).transpose();
    s.orientations = RowMatX3::Constant(2, 3, 1.0);
    s.dt = dt;
    Simulation sim(s);
    sim.advance(T, 1'000'000);
    return Vec3((sim.state().x.row(1) - sim.state().x.row(0)).transpose());
  };
  const Vec3 a = engine(0.01), b = engine(0.005);
  const double estimate = (a - b).norm() * 16.0 / 15.0;
  EXPECT_LT((a - ref).norm(), 2 * estimate + 1e-10) << "estimate " << estimate;
  EXPECT_LT(estimate, 1e-4);  // the comparison is meaningful: error ≪ the O(10) displacement
  // The spheres passed each other: x changed sign, and the trajectory is open.
  EXPECT_GT(ref.x(), 5.0);
}
