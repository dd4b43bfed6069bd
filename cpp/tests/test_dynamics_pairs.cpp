// Multi-body dynamics over the assembled R and Φ: the Batchelor–Green relative velocity of
// two free spheres, invariance under translation in the Lees–Edwards box, the minimum image
// across the boundary, the unbounded limit, dense = sparse, and 4th-order convergence.
#include <gtest/gtest.h>

#include <cmath>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/dynamics/simulation.hpp"

using namespace squirmers;
using namespace squirmers::dynamics;
using core::Mat3;
using core::RowMatX3;
using core::Vec3;
namespace rs = hydrodynamics::rs;

namespace {

// Smooth stand-in pair functions with the isolated values at infinity and O(1/s³)
// interactions, for identities that hold for any scalar functions (the Batchelor–Green
// relative velocity); every other test uses the real functions.
hydrodynamics::ResistanceScalars smooth_functions(double s) {
  hydrodynamics::ResistanceScalars f{};
  for (int k : {rs::XA11, rs::YA11, rs::XC11, rs::YC11, rs::XM11, rs::YM11, rs::ZM11}) f[k] = 1.0;
  const double t = 2.0 / s;
  for (int k = 0; k < hydrodynamics::kNumResistanceScalars; ++k)
    f[k] += 0.08 * (1 + k % 4) * std::pow(t, 2 + k % 3) * (k % 2 == 0 ? 1.0 : -1.0);
  return f;
}

Scene explicit_scene(const RowMatX3& x, const RowMatX3& e, double Sq, DomainKind domain,
                     double c = 0.01) {
  Scene s;
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;  // the resistance functions passed in
  s.n = static_cast<int>(x.rows());
  s.c = c;
  s.Sq = Sq;
  (std::isfinite(Sq) ? s.J_sh : s.J_sq) = 0.0;  // no repulsion
  s.domain = domain;
  s.initial = InitialKind::Explicit;
  s.positions = x;
  s.orientations = e;
  return s;
}

// The real tabulated inert functions unless a test says otherwise.
Simulation make(const Scene& s, hydrodynamics::ResistanceFunctions f = hydrodynamics::default_resistance()) {
  return Simulation(s, std::move(f), std::make_shared<forcing::SolitarySquirming>());
}

// Batchelor & Green (resistance.md §5): for two free spheres in a linear flow with strain E,
// U*_2 − U*_1 = −[A dd + B(I − dd)]·E·r.
void batchelor_green(const hydrodynamics::ResistanceScalars& f, double s, double& A, double& B) {
  A = 4.0 / 3.0 * (f[rs::XG11] - f[rs::XG12]) / (s * (f[rs::XA11] - f[rs::XA12]));
  Eigen::Matrix2d m;
  Eigen::Vector2d b;
  m << 6 * (f[rs::YA12] - f[rs::YA11]), -4 * (f[rs::YB12] - f[rs::YB11]),
      4 * (f[rs::YB11] - f[rs::YB12]), -8 * (f[rs::YC11] + f[rs::YC12]);
  b << -8 * (f[rs::YG11] - f[rs::YG12]), -16 * (f[rs::YH11] + f[rs::YH12]);
  const Eigen::Vector2d wo = m.inverse() * b;
  B = 2 * wo[0] / s;
}

}  // namespace

TEST(Pairs, RelativeVelocityIsBatchelorGreen) {
  // Any pair functions: the force- and torque-free pair in simple shear moves relative to
  // u∞ by −[A dd + B(I − dd)]·E∞·r, with A, B of resistance.md §5 from the same functions.
  // This checks the signs of every coupling (A, B̃, G̃, H̃) in the assembly. Round-off 1e-12.
  for (double s : {2.3, 3.0, 4.5}) {
    const Vec3 d = Vec3(0.6, 0.48, 0.64).normalized();
    RowMatX3 x(2, 3), e(2, 3);
    x.row(0) = Vec3(0.3, -0.2, 0.1).transpose();
    x.row(1) = x.row(0) + s * d.transpose();
    e << 1, 0, 0, 0, 1, 0;
    Simulation sim = make(explicit_scene(x, e, 0.0, DomainKind::Unbounded), smooth_functions);
    RowMatX3 U, W;
    sim.velocities(U, W);
    double A, B;
    batchelor_green(smooth_functions(s), s, A, B);
    Mat3 E = Mat3::Zero();
    E(0, 1) = E(1, 0) = 0.5;
    const Mat3 dd = d * d.transpose();
    const Vec3 ref = -(A * dd + B * (Mat3::Identity() - dd)) * E * (s * d);
    EXPECT_LT(((U.row(1) - U.row(0)).transpose() - ref).norm(), 1e-12) << "s = " << s;
    // Momentum: equal and opposite relative velocities about the pair's centre.
    EXPECT_LT((U.row(1) + U.row(0)).norm(), 1e-12);
  }
}

namespace {
Scene dense_random_scene(int n, double c, std::uint64_t seed) {
  Scene s;
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;  // the paper's R, dense against sparse
  s.n = n;
  s.c = c;
  s.Sq = 1.0;
  s.beta = 2.0;
  s.G_bh = 4.0;
  s.gravity = Vec3(0, -1, 0);
  s.J_sh = 1e-2;
  s.seed = seed;
  s.initial_min_gap = 0.05;
  return s;
}
}  // namespace

TEST(Pairs, PeriodicBoxInvariantUnderTranslation) {
  // Translating every particle by the same vector (across the Lees–Edwards boundary too)
  // changes no relative position, hence no U*, Ω* (U* is relative to u∞ at each particle).
  // Round-off: R entries O(10), condition moderate at gaps ≥ 0.05: 1e-10.
  Scene sc = dense_random_scene(20, 0.1, 3);
  sc.dt = 0.01;
  Simulation a = make(sc);
  a.advance(0.05, 10);  // to a non-zero image offset δ = 0.05 L
  ASSERT_GT(a.state().offset, 0.1);
  RowMatX3 U0, W0, U1, W1;
  a.velocities(U0, W0);
  const State s = a.state();
  for (const Vec3 shift : {Vec3(1.3, 0.0, 0.0), Vec3(0.2, 5.1, -2.2), Vec3(0.0, -9.0, 0.0)}) {
    a.set_state(s.x.rowwise() + shift.transpose(), s.e, s.t);
    a.velocities(U1, W1);
    EXPECT_LT((U1 - U0).cwiseAbs().maxCoeff(), 1e-10) << shift.transpose();
    EXPECT_LT((W1 - W0).cwiseAbs().maxCoeff(), 1e-10) << shift.transpose();
  }
}

TEST(Pairs, PairAcrossLeesEdwardsBoundaryIsItsMinimumImage) {
  // Sphere 0 near the top of the box, sphere 1 near the bottom shifted back by δ: its image
  // above sits at separation (0.4, 2.5, 0.3). The pair must move exactly as the same pair
  // side by side in the unbounded fluid.
  const double L = std::cbrt(4 * M_PI * 2 / (3 * 0.01)), t = 0.61;
  const double delta = std::fmod(L * t, L);
  RowMatX3 x(2, 3), e(2, 3);
  x << 5.0, L - 1.0, 5.0, 5.0 + 0.4 - delta, 1.5, 5.3;
  e << 0.6, 0.8, 0, 0, 0.6, 0.8;
  Scene s = explicit_scene(x, e, 1.0, DomainKind::Periodic);
  s.beta = 1.0;
  Simulation box = make(s);
  box.set_state(x, e, t);
  RowMatX3 xu(2, 3);
  xu << 5.0, L - 1.0, 5.0, 5.4, L + 1.5, 5.3;
  Simulation free = make(explicit_scene(xu, e, 1.0, DomainKind::Unbounded));
  RowMatX3 U0, W0, U1, W1;
  box.velocities(U0, W0);
  free.velocities(U1, W1);
  EXPECT_LT((U0 - U1).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((W0 - W1).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((U0.row(0) - U0.row(1)).norm(), 1e-3);  // the pair does interact
}

TEST(Pairs, LargeBoxIsTheUnboundedAnswer) {
  // A cluster smaller than L/2: every minimum image is the direct separation, so the
  // periodic answer equals the unbounded one (the method has no other images).
  // The random cloud fills a cube of side 14.9 (c = 0.02); boxes with L/2 = 34.7 and 43.7.
  Scene su = dense_random_scene(16, 0.02, 5);
  su.domain = DomainKind::Unbounded;
  const State st = make(su).state();
  su.initial = InitialKind::Explicit;
  su.positions = st.x;
  su.orientations = st.e;
  Simulation free = make(su);
  RowMatX3 Uf, Wf;
  free.velocities(Uf, Wf);
  for (double c : {2e-4, 1e-4}) {
    Scene sp = su;
    sp.domain = DomainKind::Periodic;
    sp.c = c;
    sp.positions = st.x.rowwise() + Vec3::Constant(0.25 * sp.side()).transpose();
    Simulation per = make(sp);
    RowMatX3 Up, Wp;
    per.velocities(Up, Wp);
    EXPECT_LT((Up - Uf).cwiseAbs().maxCoeff(), 1e-12) << c;
    EXPECT_LT((Wp - Wf).cwiseAbs().maxCoeff(), 1e-12) << c;
  }
}

TEST(Pairs, SparseSolveEqualsDense) {
  // With a cutoff both solvers factorise the same R. Cholesky backward error ~ n ε κ:
  // 1e-9 relative to |U*| ~ 1.
  Scene s = dense_random_scene(40, 0.15, 9);
  s.cutoff = 4.0;
  s.solver = hydrodynamics::SolverKind::Dense;
  Simulation a = make(s);
  s.solver = hydrodynamics::SolverKind::Sparse;
  Simulation b = make(s);
  RowMatX3 U0, W0, U1, W1;
  a.velocities(U0, W0);
  b.velocities(U1, W1);
  EXPECT_LT((U0 - U1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((W0 - W1).cwiseAbs().maxCoeff(), 1e-9);
  // Conjugate gradients to relative residual 1e-12: error ≤ κ(R)·1e-12·|U*|, κ ≲ 1e3 here.
  s.solver = hydrodynamics::SolverKind::Iterative;
  s.solver_tol = 1e-12;
  Simulation c = make(s);
  c.velocities(U1, W1);
  EXPECT_LT((U0 - U1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((W0 - W1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(c.force_balance().model().timings().iterations, 0);
}

TEST(Pairs, AdamsBashforthFourthOrderOnTwoBodies) {
  // Two squirmers in shear, interacting, with torques: the global error at t = 4 against a
  // step-halved reference must fall by 2⁴ per halving (order 4 ± 0.3, O(dt) correction).
  RowMatX3 x(2, 3), e(2, 3);
  x << 0, 0, 0, 2.6, 1.2, 0.4;
  e << 0.6, 0.8, 0, 0, -0.6, 0.8;
  Scene s = explicit_scene(x, e, 0.3, DomainKind::Unbounded);
  s.beta = 1.0;
  s.G_bh = 2.0;
  s.gravity = Vec3(0, -1, 0);
  auto run = [&](double dt) {
    Scene q = s;
    q.dt = dt;
    Simulation sim = make(q);
    sim.advance(4.0, 1'000'000);
    RowMatX3 out(4, 3);
    out << sim.state().x, sim.state().e;
    return out;
  };
  const RowMatX3 ref = run(0.1 / 64);
  std::vector<double> err;
  for (double dt : {0.1, 0.05, 0.025}) err.push_back((run(dt) - ref).cwiseAbs().maxCoeff());
  for (size_t k = 1; k < err.size(); ++k)
    EXPECT_NEAR(std::log2(err[k - 1] / err[k]), 4.0, 0.3) << err[k - 1] << " " << err[k];
}
