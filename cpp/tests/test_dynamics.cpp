// dynamics/: scene validation, seeded initial states, and the integrators on single-body
// problems with exact solutions (model.md §2, §5, §9; validation.md single bodies), plus
// the overlap and non-finite guards. Two-body physics with the real resistance functions:
// test_dynamics_pairs.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "squirmers/core/errors.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/dynamics/random.hpp"
#include "squirmers/dynamics/simulation.hpp"

using namespace squirmers;
using namespace squirmers::dynamics;
using core::RowMatX3;
using core::Vec3;

namespace {

// Pairs that do not interact hydrodynamically (isolated-sphere values, resistance.md §1):
// lets the integrator tests run several bodies without the resistance tables.
hydrodynamics::ResistanceScalars no_interaction(double) {
  hydrodynamics::ResistanceScalars f{};
  namespace rs = hydrodynamics::rs;
  for (int k : {rs::XA11, rs::YA11, rs::XC11, rs::YC11, rs::XM11, rs::YM11, rs::ZM11}) f[k] = 1.0;
  return f;
}

Simulation make(const Scene& s) {
  return Simulation(s, no_interaction, std::make_shared<forcing::SolitarySquirming>());
}

Scene one_body(double Sq, const Vec3& x0, const Vec3& e0) {
  Scene s;
  // The resistance passed in (no_interaction) is then the whole model: no far field.
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;
  s.n = 1;
  s.c = 0.01;
  s.Sq = Sq;
  s.initial = InitialKind::Explicit;
  s.positions = x0.transpose();
  s.orientations = e0.transpose();
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// ---------------------------------------------------------------- scene

TEST(Scene, ValidationNamesTheKey) {
  auto bad = [](const std::function<void(Scene&)>& edit) {
    Scene s;
    edit(s);
    return message_of([&] { s.validate(); });
  };
  EXPECT_NE(bad([](Scene& s) { s.c = 0.7; }).find("c must lie in"), std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.Sq = -1; }).find("Sq must be >= 0"), std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.Sq = 0.0; s.G_bh = 10.0; }).find("G_bh needs Sq > 0"), std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.Sq = INFINITY; s.J_sh = 1e-2; }).find("J_sh needs"),
            std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.J_sh = 1e-2; s.J_sq = 1.0; }).find("at most one"),
            std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.initial = InitialKind::Lattice; s.n = 10; }).find("perfect cube"),
            std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.cutoff = 8.0; }).find("cutoff must lie in (2, "),
            std::string::npos);
  EXPECT_NE(bad([](Scene& s) { s.dt = 0.0; }).find("dt must be > 0"), std::string::npos);
  // Non-finite values: the message names the allowed range too.
  EXPECT_EQ(bad([](Scene& s) { s.c = NAN; }), "c must lie in [1e-12, 0.6], got nan");
  EXPECT_EQ(bad([](Scene& s) { s.dt = INFINITY; }), "dt must be finite and > 0, got inf");
  EXPECT_EQ(bad([](Scene& s) { s.Sq = 1.0; s.G_bh = NAN; }), "G_bh must be finite and >= 0, got nan");
  EXPECT_EQ(bad([](Scene& s) { s.cutoff = NAN; }).rfind("cutoff must lie in (2, ", 0), 0u);
  EXPECT_EQ(bad([](Scene& s) { s.gravity.x() = NAN; }),
            "gravity must be a finite non-zero vector, got (nan, 0, -1)");
  EXPECT_EQ(bad([](Scene& s) { s.n = 0; }), "n must lie in [1, 10000000], got 0");
  // A lattice start realises c < π/6 only (simple cubic close packing).
  EXPECT_EQ(bad([](Scene& s) { s.initial = InitialKind::Lattice; s.n = 8; s.c = 0.53; }),
            "c must be < pi/6 = 0.5235987756 (simple cubic close packing) for a lattice start, "
            "got 0.53");
  // (pairwise: the default stokesian model's r_lub = 4 exceeds this box's L/2 = 2.0)
  EXPECT_EQ(bad([](Scene& s) {
              s.initial = InitialKind::Lattice;
              s.n = 8;
              s.c = 0.52;
              s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;
            }),
            "");
  EXPECT_EQ(bad([](Scene& s) {
              s.n = 2;
              s.initial = InitialKind::Explicit;
              s.positions = RowMatX3::Zero(2, 3);
              s.positions(1, 0) = 3.0;
              s.positions(1, 2) = -INFINITY;
              s.orientations = RowMatX3::Ones(2, 3);
            }),
            "positions[1] must be finite, got (3, 0, -inf)");
  EXPECT_EQ(bad([](Scene&) {}), "");
}

TEST(Scene, DerivedUnits) {
  Scene s;
  s.Sq = 2.0;
  s.beta = 5.0;
  s.G_bh = 3.0;
  s.J_sq = 0.5;
  s.validate();
  EXPECT_DOUBLE_EQ(s.B1(), 3.0);           // (2.10): B1 = (3/2)Sq in shear units
  EXPECT_DOUBLE_EQ(s.B2(), 15.0);
  EXPECT_DOUBLE_EQ(s.gravity_torque(), 6.0);       // G'_bh = G_bh·Sq
  EXPECT_DOUBLE_EQ(s.alpha1(), 1.0);       // (3.3): α1 = (2/3)B1·J_sq = J_sq·Sq
  EXPECT_NEAR(s.side(), 13.89, 0.005);     // model.md §1: N = 64, c = 0.1 gives L = 13.89
}

// ---------------------------------------------------------------- initial states

TEST(Random, IsTheStandardMersenneTwister) {
  // [rand.predef]: the 10000th output of a default-seeded mt19937_64 is
  // 9981545732273789042; uniform() keeps its top 53 bits.
  Random r(5489u);
  for (int k = 0; k < 9999; ++k) r.uniform();
  EXPECT_EQ(r.uniform(), static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53);
}

TEST(Random, UnitVectorsAreUniform) {
  // Uniform on the sphere: ⟨e⟩ = 0 (per-component variance 1/3) and ⟨e_z²⟩ = 1/3
  // (variance 1/5 − 1/9 = 4/45). Bounds: 5 standard errors with n = 40000.
  Random r(42);
  const int n = 40000;
  Vec3 mean = Vec3::Zero();
  double z2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const Vec3 e = r.unit_vector();
    EXPECT_NEAR(e.norm(), 1.0, 1e-15);
    mean += e / n;
    z2 += e.z() * e.z() / n;
  }
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 5 * std::sqrt(1.0 / 3.0 / n));
  EXPECT_NEAR(z2, 1.0 / 3.0, 5 * std::sqrt(4.0 / 45.0 / n));
}

TEST(InitialState, RandomIsNonOverlappingAndReproducible) {
  const double L = std::cbrt(4 * M_PI * 64 / (3 * 0.3));  // c = 0.3
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  const Configuration a = random_configuration(64, L, true, 0.01, 7);
  const Configuration b = random_configuration(64, L, true, 0.01, 7);
  const Configuration c = random_configuration(64, L, true, 0.01, 8);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.e, b.e);
  EXPECT_NE(a.x, c.x);
  EXPECT_GE(smallest_gap(dom.lattice(0.0), a.x).gap, 0.01);
  EXPECT_GE(a.x.minCoeff(), 0.0);
  EXPECT_LT(a.x.maxCoeff(), L);
  // Random sequential addition jams near c = 0.38: c = 0.5 cannot be filled.
  EXPECT_THROW(random_configuration(64, std::cbrt(4 * M_PI * 64 / (3 * 0.5)), true, 0.01, 1),
               std::invalid_argument);
}

TEST(InitialState, RandomInTheShearedLattice) {
  // At a Lees–Edwards offset δ the gaps hold against the sheared images: the smallest
  // minimum-image gap at δ is ≥ min_gap. The start valid at δ = 0 is not valid there (it
  // overlaps an image: the negative control), so the offset is really used; offset = 0 is
  // the default start bit for bit, and δ + L is the same lattice as δ.
  const double L = box::cube_side(64, 0.3);
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  const Configuration plain = random_configuration(64, L, true, 0.01, 5);
  EXPECT_EQ(random_configuration(64, L, true, 0.01, 5, 0.0).x, plain.x);
  bool plain_fails_somewhere = false;
  for (double frac : {0.13, 0.37, 0.5, 0.81}) {
    const double delta = frac * L;
    const Configuration a = random_configuration(64, L, true, 0.01, 5, delta);
    EXPECT_GE(smallest_gap(dom.lattice(delta), a.x).gap, 0.01) << frac;
    EXPECT_EQ(random_configuration(64, L, true, 0.01, 5, delta + L).x, a.x) << frac;
    plain_fails_somewhere |= smallest_gap(dom.lattice(delta), plain.x).gap < 0.01;
  }
  EXPECT_TRUE(plain_fails_somewhere);
  EXPECT_THROW(random_configuration(8, L, true, 0.01, 5, std::nan("")), std::invalid_argument);
}

TEST(InitialState, SimpleCubicLattice) {
  const Configuration c = lattice_configuration(64, 16.0, 3);
  EXPECT_NEAR(smallest_gap(box::Domain::lees_edwards(16.0, 0.0).lattice(0.0), c.x).gap, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.x(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(c.x(63, 2), 14.0);
}

// ---------------------------------------------------------------- single bodies, exact

TEST(SingleBody, SquirmerSwimsAtTwoThirdsB1InStillFluid) {
  // model.md §2: U = (2/3)B1 e, Ω = 0; B1 = 1 in still fluid units. A constant velocity is
  // integrated exactly by AB4 and its RK4 start: round-off only, 1000 additions to |x| ≤ 10
  // give ≤ 1000·2.2e-16·10 = 2e-12; bound 1e-11.
  const Vec3 e0 = Vec3(1, -2, 2) / 3.0;
  Scene sc = one_body(INFINITY, Vec3(1, 2, 3), e0);
  sc.dt = 0.01;
  Simulation sim = make(sc);
  RowMatX3 U, W;
  sim.velocities(U, W);
  EXPECT_LT((U.row(0).transpose() - 2.0 / 3.0 * e0).norm(), 1e-15);
  EXPECT_EQ(W.norm(), 0.0);
  sim.advance(10.0, 100);
  const State s = sim.state();
  EXPECT_EQ(s.step, 1000);
  EXPECT_NEAR(s.t, 10.0, 1e-12);
  EXPECT_LT((s.x.row(0).transpose() - (Vec3(1, 2, 3) + 10.0 * 2.0 / 3.0 * e0)).norm(), 1e-11);
  EXPECT_LT((s.e.row(0).transpose() - e0).norm(), 1e-15);
}

TEST(SingleBody, OrientationTurnsAtHalfShearRateAboutMinusZ) {
  // validation.md (Jeffery orbit of a sphere): Ω = Ω∞ = −(γ̇/2)ẑ, so e(t) = R_z(−t/2) e0.
  // AB4 global error for a rotation at ω = 1/2: ≈ (251/720) t ω⁵ dt⁴ = 1e-9 at t = 10,
  // dt = 0.01; bound 1e-8.
  const Vec3 e0 = Vec3(0.48, 0.6, 0.64);
  Scene s = one_body(0.0, Vec3(0, 3, 0), e0);
  s.dt = 0.01;
  Simulation sim = make(s);
  sim.advance(10.0, 1000);
  const Vec3 ref = Eigen::AngleAxisd(-5.0, Vec3::UnitZ()) * e0;
  EXPECT_LT((sim.state().e.row(0).transpose() - ref).norm(), 1e-8);
  // The inert sphere is carried by u∞ = (γ̇y, 0, 0): exact for AB4.
  EXPECT_LT((sim.state().x.row(0).transpose() - Vec3(30, 3, 0)).norm(), 1e-11);
}

TEST(SingleBody, SquirmerAlongVorticitySwimsAndIsAdvected) {
  // e = ẑ is fixed under Ω∞ = −ẑ/2; x(t) = x0 + (γ̇ y0 t, 0, (2/3)B1 t), B1 = (3/2)Sq.
  Scene s = one_body(0.5, Vec3(0, -2, 1), Vec3::UnitZ());
  Simulation sim = make(s);
  sim.advance(2.0, 10);
  EXPECT_LT((sim.state().x.row(0).transpose() - Vec3(-4.0, -2.0, 1.0 + 2.0 * 0.5)).norm(), 1e-12);
}

TEST(SingleBody, BottomHeavySquirmerAlignsWithMinusG) {
  // model.md §5 in still fluid: dθ/dt = −k sinθ, θ the angle from −ĝ, k = T0/(8π),
  // T0 = (2/3)B1 G_bh; exact: tan(θ/2) = tan(θ0/2) e^{−kt}. G_bh = 12π gives k = 1.
  // AB4 at dt = 0.01: global error ~ t dt⁴ k⁵ = 2e-7 at t = 20; bound 1e-6.
  const double theta0 = 2.8;
  Scene s = one_body(INFINITY, Vec3::Zero(), Vec3(std::sin(theta0), 0, std::cos(theta0)));
  s.G_bh = 12 * M_PI;
  s.gravity = Vec3(0, 0, -1);
  s.dt = 0.01;
  Simulation sim = make(s);
  const Trajectory tr = sim.advance(20.0, 100);
  for (size_t k = 0; k < tr.t.size(); ++k) {
    const double theta = 2 * std::atan(std::tan(theta0 / 2) * std::exp(-tr.t[k]));
    EXPECT_LT((tr.e[k].row(0).transpose() - Vec3(std::sin(theta), 0, std::cos(theta))).norm(),
              1e-6)
        << tr.t[k];
  }
  EXPECT_NEAR(tr.e.back()(0, 2), 1.0, 1e-12);  // θ(20) = 2.4e-8: aligned with −ĝ = +z
}

namespace {
// Angle of e in the shear plane, unwrapped over a trajectory.
std::vector<double> unwrapped_angles(const Trajectory& tr) {
  std::vector<double> a;
  for (const auto& e : tr.e) {
    double v = std::atan2(e(0, 1), e(0, 0));
    if (!a.empty()) v += 2 * M_PI * std::round((a.back() - v) / (2 * M_PI));
    a.push_back(v);
  }
  return a;
}
}  // namespace

TEST(SingleBody, BottomHeavyInShearStopsTumblingAtFourPi) {
  // validation.md: T = T0 ĝ × e, ĝ = −y, e in the shear plane at angle θ from x:
  // dθ/dt = −1/2 + (T0/8π) cos θ. For T0 > 4π it stops at cos θ* = 4π/T0 (θ* > 0, stable);
  // for T0 < 4π it tumbles with period 2π / sqrt(1/4 − (T0/8π)²). One per cent either side.
  for (double ratio : {1.01, 0.99}) {
    const double T0 = ratio * 4 * M_PI;
    Scene s = one_body(0.0, Vec3::Zero(), Vec3::UnitY());
    s.G_bh_shear = T0;
    s.gravity = Vec3(0, -1, 0);
    s.dt = 0.02;
    Simulation sim = make(s);
    const Trajectory tr = sim.advance(400.0, 1);
    const std::vector<double> th = unwrapped_angles(tr);
    if (ratio > 1) {
      // Relaxation rate sqrt((T0/8π)² − 1/4) = 0.0709: e^{−28} after t = 400; AB4 error at
      // dt = 0.02 is far below; bound 1e-8 on the angle.
      EXPECT_NEAR(th.back(), std::acos(4 * M_PI / T0), 1e-8);
    } else {
      // First time θ reaches π/2 − 2π, linearly interpolated between steps (interpolation
      // error dt²|θ''|/(8|θ'|) < 1e-4 at that crossing; AB4 error smaller).
      const double period = 2 * M_PI / std::sqrt(0.25 - std::pow(T0 / (8 * M_PI), 2));
      const double target = M_PI / 2 - 2 * M_PI;
      double t_cross = NAN;
      for (size_t k = 1; k < th.size(); ++k)
        if (th[k] <= target && th[k - 1] > target) {
          t_cross = tr.t[k - 1] + (tr.t[k] - tr.t[k - 1]) * (th[k - 1] - target) / (th[k - 1] - th[k]);
          break;
        }
      EXPECT_NEAR(t_cross, period, 1e-3) << "period " << period;
    }
  }
}

// ---------------------------------------------------------------- integrator accuracy

namespace {
// Bottom-heavy relaxation of the test above (k = 1, θ0 = 2.8): error of e at t = 4.
double relaxation_error(const Scene& base) {
  Simulation sim = make(base);
  sim.advance(4.0, 1'000'000);
  const double theta = 2 * std::atan(std::tan(1.4) * std::exp(-4.0));
  return (sim.state().e.row(0).transpose() - Vec3(std::sin(theta), 0, std::cos(theta))).norm();
}
Scene relaxation_scene() {
  Scene s = one_body(INFINITY, Vec3::Zero(), Vec3(std::sin(2.8), 0, std::cos(2.8)));
  s.G_bh = 12 * M_PI;
  return s;
}
}  // namespace

TEST(Integrators, AdamsBashforthIsFourthOrder) {
  // Halving dt must divide the error by 2⁴; the O(dt) correction to the ratio at these
  // steps (k·dt ≤ 0.1) keeps the observed order within 4 ± 0.3.
  std::vector<double> err;
  for (double dt : {0.1, 0.05, 0.025, 0.0125}) {
    Scene s = relaxation_scene();
    s.dt = dt;
    err.push_back(relaxation_error(s));
  }
  for (size_t k = 1; k < err.size(); ++k) {
    const double order = std::log2(err[k - 1] / err[k]);
    EXPECT_NEAR(order, 4.0, 0.3) << "dt = " << 0.1 / (1 << k);
  }
}

TEST(Integrators, AdaptiveMeetsItsTolerance) {
  // Local errors below tol on a contracting problem add up to at most (steps)·tol; and
  // the error must fall as tol does.
  double previous = INFINITY;
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    Scene s = relaxation_scene();
    s.integrator = IntegratorKind::DoPri5;
    s.tol = tol;
    s.dt = 0.1;
    Simulation sim = make(s);
    sim.advance(4.0, 1'000'000);
    EXPECT_NEAR(sim.state().t, 4.0, 1e-15);
    const double theta = 2 * std::atan(std::tan(1.4) * std::exp(-4.0));
    const double err =
        (sim.state().e.row(0).transpose() - Vec3(std::sin(theta), 0, std::cos(theta))).norm();
    EXPECT_LT(err, sim.state().step * tol) << tol;
    EXPECT_LT(err, previous);
    previous = err;
  }
}

namespace {
// A stiff mode slaved to a slow one: y1' = λ y1 + y2, y2' = −y2, y(0) = (1, 1), with the exact
// solution y2 = e^{−t}, y1 = (1 − q) e^{λt} + q e^{−t}, q = −1/(λ + 1). The ROS2 run to t = 2
// with the Jacobian given as the rank-one term λ e1 e1ᵀ, or none; returns (max-norm global
// error at t = 2, evaluations).
std::pair<double, long> slaved_mode(double lambda, bool with_jacobian, double tol) {
  auto rhs = [lambda](const Eigen::VectorXd& y, double, Eigen::VectorXd& f) {
    f.resize(2);
    f[0] = lambda * y[0] + y[1];
    f[1] = -y[1];
  };
  auto jac = [lambda, with_jacobian](const Eigen::VectorXd&, double, const Eigen::VectorXd&) {
    std::vector<RankOneTerm> j;
    if (with_jacobian) j.push_back({{{0, 1.0}}, lambda});
    return j;
  };
  RosenbrockW2 ros(rhs, [](Eigen::VectorXd&) {}, jac, 1e-3, tol);
  Eigen::VectorXd y = Eigen::VectorXd::Ones(2);
  double t = 0.0;
  while (ros.step(y, t, 2.0)) {
  }
  const double q = -1.0 / (lambda + 1.0);
  const double y1 = (1.0 - q) * std::exp(lambda * 2.0) + q * std::exp(-2.0);
  return {std::max(std::abs(y[0] - y1), std::abs(y[1] - std::exp(-2.0))), ros.evaluations()};
}
}  // namespace

TEST(Integrators, RosenbrockWIsSecondOrderWithAnyJacobian) {
  // Non-stiff (λ = −2): the global error against the evaluations falls as N⁻², the order of
  // ROS2 for any approximate Jacobian (a W-method): with the exact stiff term and with
  // J = 0. The observed order between tol 1e-6 and 1e-9 (N from ~50 to ~1500) is 2 ± 0.35
  // (the step-size controller's transients); a first-order scheme would give 1.
  for (bool jac : {true, false}) {
    const auto [e1, n1] = slaved_mode(-2.0, jac, 1e-6);
    const auto [e2, n2] = slaved_mode(-2.0, jac, 1e-9);
    const double order = std::log(e1 / e2) / std::log(double(n2) / double(n1));
    EXPECT_NEAR(order, 2.0, 0.35) << "Jacobian " << jac << ": errors " << e1 << ", " << e2
                                  << " with " << n1 << ", " << n2 << " evaluations";
  }
}

TEST(Integrators, RosenbrockWIsStableOnAStiffModeItsJacobianCarries) {
  // λ = −1e4: with the stiff direction in J the steps grow past the stability limit once the
  // initial transient has decayed (to h ≈ 0.005–0.01, h|λ| ≈ 50–100, set by the order-1
  // error estimate of the slow mode, (h²/2)|y2| ≤ tol); without it (the negative control)
  // stability needs h|λ| ≲ 2, i.e. ≥ 10⁴ evaluations over t = 2. Both meet the accuracy:
  // global error ≤ 10 tol.
  const auto [err, evals] = slaved_mode(-1e4, true, 1e-5);
  const auto [err0, evals0] = slaved_mode(-1e4, false, 1e-5);
  EXPECT_LT(err, 1e-4);
  EXPECT_LT(err0, 1e-4);
  EXPECT_GT(evals0, 10000);
  EXPECT_LT(5 * evals, evals0) << evals << " against " << evals0;
}

TEST(Integrators, RosenbrockWRestartsBitForBit) {
  // The memory (next step, f at the state) continues exactly as if the run had not stopped.
  // A wrong memory is refused.
  Scene s = relaxation_scene();
  s.integrator = IntegratorKind::RosW;
  s.tol = 1e-6;
  s.dt = 0.05;
  // Runs advance frame by frame (each frame's end clamps a step): both stop at t = 1.
  Simulation a = make(s);
  a.advance(1.0, 1'000'000);
  const Checkpoint c = a.checkpoint();
  a.advance(2.0, 1'000'000);
  Simulation r = make(s);
  r.restore(c);
  r.advance(2.0, 1'000'000);
  EXPECT_EQ(r.state().e, a.state().e);
  EXPECT_EQ(r.state().t, a.state().t);
  IntegratorMemory bad = c.integrator;
  bad.scalars[0] = -1.0;
  Checkpoint cb = c;
  cb.integrator = bad;
  EXPECT_THROW(r.restore(cb), std::invalid_argument);
}

// ---------------------------------------------------------------- guards

namespace {
// Two squirmers swimming head-on in still unbounded fluid, no interaction, no repulsion:
// gap 2 closing at 2·(2/3) = 4/3, contact at t = 1.5.
Scene head_on() {
  Scene s;
  // The resistance passed in (no_interaction) is then the whole model: no far field.
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;
  s.n = 2;
  s.Sq = INFINITY;
  s.J_sq = 0.0;  // no repulsion
  s.domain = DomainKind::Unbounded;
  s.initial = InitialKind::Explicit;
  s.positions.resize(2, 3);
  s.positions << -2, 0, 0, 2, 0, 0;
  s.orientations.resize(2, 3);
  s.orientations << 1, 0, 0, -1, 0, 0;
  return s;
}
}  // namespace

TEST(Guards, FixedStepStopsBeforeOverlapNamingPairGapAndTime) {
  Scene s = head_on();
  s.dt = 0.007;
  Simulation sim = make(s);
  const std::string msg = message_of([&] { sim.advance(3.0, 1); });
  EXPECT_NE(msg.find("particles 0 and 1 overlap at t = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("surface gap"), std::string::npos) << msg;
  EXPECT_NE(msg.find("to t = 1.5"), std::string::npos) << msg;  // the step 1.498 → 1.505
  // The same as an OverlapError: the pair, its gap, and the time of the overlapping state
  // (a stage of the step: contact at t = 1.5, the step from 1.498).
  try {
    make(s).advance(3.0, 1);
    ADD_FAILURE() << "no overlap";
  } catch (const core::OverlapError& e) {
    EXPECT_EQ(e.i, 0);
    EXPECT_EQ(e.j, 1);
    EXPECT_LE(e.gap, 0.0);
    EXPECT_GT(e.time, 1.498);
    EXPECT_LE(e.time, 1.505 + 1e-12);
    EXPECT_EQ(std::string(e.what()), msg);
  }
  // The state is the last accepted one, before contact.
  EXPECT_LT(sim.state().t, 1.5);
  EXPECT_GT(sim.state().t, 1.5 - 0.007);
  EXPECT_GT(smallest_gap(sim.domain().lattice(0.0), sim.state().x).gap, 0.0);
}

TEST(Guards, AdaptiveRetriesUpToContactThenStops) {
  // No repulsion: contact is unavoidable. The adaptive scheme shrinks the step towards the
  // contact time and stops when the step underflows (1e-12 relative).
  Scene s = head_on();
  s.integrator = IntegratorKind::DoPri5;
  s.dt = 0.1;
  Simulation sim = make(s);
  const std::string msg = message_of([&] { sim.advance(3.0, 1); });
  EXPECT_NE(msg.find("underflow"), std::string::npos) << msg;
  EXPECT_NE(msg.find("overlap"), std::string::npos) << msg;
  EXPECT_NEAR(sim.state().t, 1.5, 1e-9);
  EXPECT_LT(sim.state().t, 1.5);
  EXPECT_GT(sim.rejected_steps(), 0);
}

TEST(Guards, NonFiniteValueStopsTheRun) {
  Scene s = head_on();
  Simulation sim(s, [](double) { return hydrodynamics::ResistanceScalars{NAN}; },
                 std::make_shared<forcing::SolitarySquirming>());
  const std::string msg = message_of([&] { sim.advance(1.0, 1); });
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
  EXPECT_EQ(sim.state().t, 0.0);
}

TEST(Guards, SetStateRejectsOverlapAndBadShapes) {
  Simulation sim = make(head_on());
  RowMatX3 x(2, 3), e(2, 3);
  x << 0, 0, 0, 1.5, 0, 0;
  e << 1, 0, 0, 1, 0, 0;
  EXPECT_NE(message_of([&] { sim.set_state(x, e, 0.0); }).find("overlap"), std::string::npos);
  EXPECT_THROW(sim.set_state(RowMatX3::Zero(3, 3), e, 0.0), std::invalid_argument);
}

// ---------------------------------------------------------------- reproducibility

TEST(Reproducibility, SameSceneSameBitsAndRecordEvery) {
  Scene s;
  s.n = 8;
  s.c = 0.05;
  s.Sq = 1.0;
  s.J_sh = 1e-2;
  s.G_bh = 5.0;
  s.gravity = Vec3(-1, 0, 0);
  s.seed = 123;
  s.dt = 1e-3;
  Simulation a = make(s), b = make(s);
  const Trajectory ta = a.advance(0.5, 100), tb = b.advance(0.5, 100);
  ASSERT_EQ(ta.t.size(), 5u);  // 500 steps of 1e-3, every 100th
  EXPECT_EQ(ta.step.back(), 500);
  for (size_t k = 0; k < ta.t.size(); ++k) {
    EXPECT_EQ(ta.x[k], tb.x[k]);
    EXPECT_EQ(ta.e[k], tb.e[k]);
  }
  s.seed = 124;
  EXPECT_NE(make(s).state().x, a.state().x);
}
