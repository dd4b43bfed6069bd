// The matrix-free Stokesian model (cpp/squirmers/hydrodynamics/matrix_free/, docs/matrix_free.md):
// its far-field action against the dense fast Ewald M∞, the whole model (velocities and the
// seven stress pieces) against the dense StokesianModel, the iteration count as gaps close,
// the failure message, and the scene validation. Each accuracy test has a control that must
// fail its bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics_support.hpp"
#include "synthetic_table.hpp"
#include "squirmers/core/errors.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"
#include "squirmers/hydrodynamics/matrix_free/ewald_operator.hpp"
#include "squirmers/hydrodynamics/matrix_free/matrix_free_model.hpp"
#include "squirmers/stress/particle_stress.hpp"

using namespace squirmers;
using core::RowMatX3;
using core::Vec3;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using hydrodynamics::kGrand;

namespace {

double side(int n, double c) { return std::cbrt(4 * M_PI * n / (3 * c)); }

// The reference M∞: the dense fast Ewald at tolerance 1e-11 (its error ≤ 3e-12 relative,
// docs/ewald.md "Accuracy").
MatrixXd reference_mobility(const RowMatX3& x, const box::Lattice& lattice) {
  const double L = std::cbrt(lattice.volume());
  const hydrodynamics::FastEwaldPlan plan(hydrodynamics::kFastEwaldXiSide / L, 1e-11);
  MatrixXd m;
  hydrodynamics::FastEwald(plan, lattice.rows()).assemble(x, m);
  return m;
}

// Columns of the 11 components of particles 0, N/2, N − 1: M∞ e_c by the operator, and the
// largest error relative to max|M| (the definition of the Ewald tolerance).
template <class Apply>
double column_error(const MatrixXd& ref, int n, Apply apply) {
  double err = 0.0;
  for (int k : {0, n / 2, n - 1})
    for (int c = 0; c < kGrand; ++c) {
      VectorXd e = VectorXd::Zero(kGrand * n), y;
      e[kGrand * k + c] = 1.0;
      apply(e, y);
      err = std::max(err, (y - ref.col(kGrand * k + c)).cwiseAbs().maxCoeff());
    }
  return err / ref.cwiseAbs().maxCoeff();
}

// Spheres at c with every other one moved along the line to its nearest neighbour until
// their surface gap is `gap` (kept only if no other pair comes closer than the gap).
dynamics::Configuration touching_pairs(int n, double c, double gap, std::uint64_t seed, double& min_gap) {
  const double L = side(n, c);
  const box::Lattice lat = box::Domain::lees_edwards(L, 1.0).lattice(0.0);
  auto conf = dynamics::random_configuration(n, L, true, 1e-2, seed);
  for (int k = 0; k < n; k += 2) {
    const box::PairList near = box::find_pairs(lat, conf.x, 4.0);
    const box::Pair* best = nullptr;
    for (const auto& p : near)
      if ((p.i == k || p.j == k) && (!best || p.r < best->r)) best = &p;
    if (!best) continue;
    const Vec3 towards = (best->i == k ? 1.0 : -1.0) * best->rij / best->r;  // from k to partner
    const RowMatX3 saved = conf.x;
    conf.x.row(k) += ((best->r - 2.0 - gap) * towards).transpose();
    if (dynamics::smallest_gap(lat, conf.x).gap < gap * (1 - 1e-9)) conf.x = saved;
  }
  min_gap = dynamics::smallest_gap(lat, conf.x).gap;
  return conf;
}

}  // namespace

TEST(MatrixFreeFarField, FourierTransformIsTheDft) {
  // Two interleaved real fields on a 4 × 6 × 10 grid against the direct sum
  // Σ_g f e^{−2πi m·g/n} (rounding of 240 terms of size ≤ 1: 1e-13), and the inverse
  // back to the fields (1e-14). Control: the transform of the other field differs.
  const int n[3] = {4, 6, 10}, fields = 2;
  hydrodynamics::RealFft3d fft(n[0], n[1], n[2], fields);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  std::vector<double> f(fields * fft.points()), back(f.size());
  for (double& v : f) v = uni(rng);
  std::vector<std::complex<double>> s(fields * fft.modes());
  fft.forward(f.data(), s.data());
  double err = 0.0, other = 0.0;
  for (int c = 0; c < fields; ++c)
    for (int m0 = 0; m0 < n[0]; ++m0)
      for (int m1 = 0; m1 < n[1]; ++m1)
        for (int m2 = 0; m2 < fft.half(); ++m2) {
          std::complex<double> sum = 0.0;
          for (int g0 = 0; g0 < n[0]; ++g0)
            for (int g1 = 0; g1 < n[1]; ++g1)
              for (int g2 = 0; g2 < n[2]; ++g2) {
                const double ph = -2 * M_PI * (double(m0 * g0) / n[0] + double(m1 * g1) / n[1] + double(m2 * g2) / n[2]);
                sum += f[fields * ((g0 * n[1] + g1) * n[2] + g2) + c] * std::polar(1.0, ph);
              }
          const long q = (m0 * n[1] + m1) * fft.half() + m2;
          err = std::max(err, std::abs(s[c * fft.modes() + q] - sum));
          other = std::max(other, std::abs(s[(1 - c) * fft.modes() + q] - sum));
        }
  EXPECT_LT(err, 1e-13);
  EXPECT_GT(other, 1e-2);
  fft.inverse(s.data(), back.data());
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(back[i], f[i], 1e-14);
}

TEST(MatrixFreeFarField, ActionMeetsEwaldTolerance) {
  // M∞ e_c against the dense reference for random configurations at c = 0.05 and 0.3 in a
  // sheared cell (δ = 0.3L), at three tolerances: the relative error (max|ΔM| / max|M|, the
  // ewald_tol definition) must stay below the tolerance. Controls: without the wave-space
  // part, or with half the gridding support, the error exceeds it.
  const int n = 64;
  for (double c : {0.05, 0.3})
    for (double tol : {1e-4, 1e-6, 1e-9}) {
      const double L = side(n, c);
      const box::Lattice lat = box::Lattice::lees_edwards(L, 0.3 * L);
      const auto conf = dynamics::random_configuration(n, L, true, 1e-3, 7, 0.3 * L);
      const MatrixXd ref = reference_mobility(conf.x, lat);
      hydrodynamics::EwaldOperator op(tol);
      op.update(conf.x, lat);
      const double err = column_error(ref, n, [&](const VectorXd& v, VectorXd& y) { op.apply(v, y); });
      std::printf("c = %.2f tol = %.0e: error %.2e (xi %.3f, r_cut %.2f, grid %d %d %d, support %d)\n", c, tol,
                  err, op.xi(), op.real_cutoff(), op.wave().grid().n[0], op.wave().grid().n[1],
                  op.wave().grid().n[2], op.wave().grid().support[0]);
      EXPECT_LT(err, tol) << "c = " << c << ", tol = " << tol;

      // Control 1: the same sum without its wave-space part.
      hydrodynamics::SpectralEwald wave(op.xi(), hydrodynamics::EwaldLattice(lat.rows()), op.wave().grid());
      wave.set_positions(conf.x);
      const double no_wave = column_error(ref, n, [&](const VectorXd& v, VectorXd& y) {
        op.apply(v, y);
        VectorXd w = VectorXd::Zero(v.size());
        wave.apply(v, w);
        y -= w;
      });
      EXPECT_GT(no_wave, 10 * tol) << "c = " << c;
      // Control 2: the Gaussian truncated one standard deviation shorter (its truncation
      // error 0.25 e^{−(m_s − 1)²/2} ≫ the quarter tolerance it was given).
      hydrodynamics::SpectralEwaldGrid coarse = op.wave().grid();
      const auto gridding = hydrodynamics::matrix_free_gridding(tol);
      coarse = hydrodynamics::spectral_ewald_grid(op.xi(), op.reciprocal_cutoff(),
                                                  hydrodynamics::EwaldLattice(lat.rows()), gridding.width,
                                                  gridding.shape - 1.0, gridding.oversampling);
      hydrodynamics::SpectralEwald rough(op.xi(), hydrodynamics::EwaldLattice(lat.rows()), coarse);
      rough.set_positions(conf.x);
      const double coarse_err = column_error(ref, n, [&](const VectorXd& v, VectorXd& y) {
        op.apply(v, y);
        VectorXd w = VectorXd::Zero(v.size());
        wave.apply(v, w);
        y -= w;
        rough.apply(v, y);
      });
      EXPECT_GT(coarse_err, tol) << "c = " << c << ", tol = " << tol;
    }
}

namespace {

// Largest entry difference over the largest entry of the reference.
template <class A, class B>
double relative(const A& a, const B& ref) {
  return (a - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

// Velocities (U*, Ω* as 6N) and the stress of one configuration with every forcing on
// (test_support::all_forcing), for the model spec `t`.
struct Outcome {
  MatrixXd uw;
  stress::ParticleStress s;
};
Outcome evaluate(const test_support::Physics& t, const dynamics::Configuration& conf, const box::Domain& dom,
                 std::shared_ptr<const forcing::SquirmingModel> squirming) {
  dynamics::ForceBalance fb = test_support::balance(dom, t, hydrodynamics::default_resistance(), squirming);
  RowMatX3 U, W;
  fb.solve(conf.x, conf.e, dom.lattice(0.0), U, W);
  Outcome o;
  o.uw.resize(U.rows(), 6);
  o.uw << U, W;
  o.s = stress::evaluate_stress(fb, conf.x, conf.e, dom.lattice(0.0));
  return o;
}

}  // namespace

TEST(MatrixFreeModel, EqualsDenseStokesian) {
  // The engine's velocities and the seven stress pieces with solver 'matrix-free' against the
  // dense StokesianModel, at N = 64 and 216, c = 0.1, shear + squirming (Sq = 1, β = 5,
  // solitary and the synthetic pair table) + gravity torque + repulsion. Both far fields at
  // ewald_tol ε = 1e-9 (each M∞ within ε max|M| of the exact sum, so within 2ε of each
  // other) and solver_tol 1e-11. Bound: a relative perturbation δ of M∞ changes (M∞)⁻¹, and
  // so R = ((M∞)⁻¹)_uu + L and the stress products, by at most κ(M∞) δ, κ(M∞) ≤ 10 at c = 0.1
  // (eigenvalues 0.15/6π … 1.5/6π, docs/dynamics.md); the stress pieces take one more product
  // with (M∞)⁻¹: 2 κ · 2ε = 4e-8 (measured, printed: ≤ 2.5e-9). Control: the lubrication
  // model (the same near field without the far-field interactions) differs by more than 1e-3.
  const dynamics::PairTablePtr table = synthetic_table();
  for (int n : {64, 216}) {
    const double c = 0.1, L = side(n, c);
    const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
    const auto conf = dynamics::random_configuration(n, L, true, 1e-2, 3);
    for (bool pairs : {false, true}) {
      std::shared_ptr<const forcing::SquirmingModel> squirming;
      if (pairs)
        squirming = std::make_shared<forcing::PairSquirming>([table](double r) { return table->values(r); });
      else
        squirming = std::make_shared<forcing::SolitarySquirming>();
      test_support::Physics dense = test_support::all_forcing(hydrodynamics::ModelKind::Stokesian);
      dense.model.ewald_tol = 1e-9;
      dense.model.solver_tol = 1e-11;
      test_support::Physics mf = dense;
      mf.model.solver = hydrodynamics::SolverKind::MatrixFree;
      test_support::Physics lub = dense;
      lub.model.kind = hydrodynamics::ModelKind::Lubrication;
      lub.model.solver = hydrodynamics::SolverKind::Sparse;
      const Outcome a = evaluate(dense, conf, dom, squirming), b = evaluate(mf, conf, dom, squirming),
                    l = evaluate(lub, conf, dom, squirming);
      const auto pieces = [](const stress::ParticleStress& s) {
        return std::vector<stress::RowMatX9>{s.strain, s.drag_shear, s.elastic, s.squirm,
                                             s.drag_squirm, s.torque, s.drag_torque};
      };
      const auto pa = pieces(a.s), pb = pieces(b.s), pl = pieces(l.s);
      const double du = relative(b.uw, a.uw), dl = relative(l.uw, a.uw);
      std::printf("N = %d, %s: velocities %.1e (control %.1e); pieces", n, pairs ? "pair table" : "solitary", du, dl);
      EXPECT_LT(du, 4e-8) << "N = " << n;
      EXPECT_GT(dl, 1e-3) << "N = " << n;
      double worst_control = 0.0;
      for (size_t k = 0; k < pa.size(); ++k) {
        const double scale = std::max(pa[k].cwiseAbs().maxCoeff(), 1e-300);
        const double d = (pb[k] - pa[k]).cwiseAbs().maxCoeff() / scale;
        std::printf(" %.1e", d);
        EXPECT_LT(d, 4e-8) << "N = " << n << ", piece " << k;
        if (pa[k].cwiseAbs().maxCoeff() > 0) worst_control = std::max(worst_control, (pl[k] - pa[k]).cwiseAbs().maxCoeff() / scale);
      }
      std::printf(" (control %.1e)\n", worst_control);
      EXPECT_GT(worst_control, 1e-3);
      EXPECT_LT(relative(b.s.U, a.s.U), 4e-8);
    }
  }
}

TEST(MatrixFreeModel, IterationsBoundedAsGapsClose) {
  // c = 0.3, half the spheres paired at surface gaps 1e-6 against the same construction at
  // gaps 1e-2: the lubrication singularities sit in the preconditioner's Ŝ, so GMRES needs
  // about as many iterations (bound: 1.5 × + 5) and the saddle-point residual meets
  // solver_tol. Control: the gap really is 1e-6 (the near-field resistance is ~1/gap, 1e4
  // times stiffer than at 1e-2), checked on the configuration.
  const int n = 64;
  const double c = 0.3, L = side(n, c);
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  int iterations[2];
  for (int g = 0; g < 2; ++g) {
    const double gap = g == 0 ? 1e-2 : 1e-6;
    double min_gap = 0.0;
    const auto conf = touching_pairs(n, c, gap, 5, min_gap);
    EXPECT_LT(min_gap, 1.01 * gap);
    EXPECT_GT(min_gap, 0.99 * gap);
    hydrodynamics::ModelSpec spec;
    spec.kind = hydrodynamics::ModelKind::Stokesian;
    spec.solver = hydrodynamics::SolverKind::MatrixFree;
    hydrodynamics::MatrixFreeModel model(spec, hydrodynamics::default_resistance());
    model.update(conf.x, conf.e, dom.lattice(0.0));
    VectorXd b = VectorXd::Zero(6 * n);
    model.add_strain_force(hydrodynamics::Vec5(0, 0, 1.0 / std::sqrt(2.0), 0, 0), b);
    MatrixXd u;
    model.solve(b, u);
    iterations[g] = model.last_saddle_iterations();
    std::printf("gap %.0e: %d GMRES iterations, %d CG iterations (strain)\n", gap, iterations[g],
                model.last_far_iterations());
  }
  EXPECT_LE(iterations[1], 1.5 * iterations[0] + 5);
}

TEST(MatrixFreeModel, NonConvergenceIsReported) {
  // A tolerance below rounding cannot be met: core::SimulationError naming the solve.
  // Control: the default tolerance converges (no throw).
  const int n = 64;
  const double L = side(n, 0.1);
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  const auto conf = dynamics::random_configuration(n, L, true, 1e-2, 9);
  for (double tol : {1e-10, 1e-16}) {
    hydrodynamics::ModelSpec spec;
    spec.kind = hydrodynamics::ModelKind::Stokesian;
    spec.solver = hydrodynamics::SolverKind::MatrixFree;
    spec.solver_tol = tol;
    hydrodynamics::MatrixFreeModel model(spec, hydrodynamics::default_resistance());
    model.update(conf.x, conf.e, dom.lattice(0.0));
    const MatrixXd b = MatrixXd::Random(6 * n, 1);
    MatrixXd u;
    if (tol > 1e-12) {
      EXPECT_NO_THROW(model.solve(b, u));
      continue;
    }
    try {
      model.solve(b, u);
      ADD_FAILURE() << "solve at solver_tol 1e-16 converged";
    } catch (const core::SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find("saddle-point solve (GMRES) did not converge"), std::string::npos) << e.what();
    }
  }
}

TEST(MatrixFreeModel, SceneValidation) {
  // 'matrix-free' is a stokesian solver for a periodic domain: refused for the other models
  // and in the unbounded fluid, accepted with a lattice (control).
  hydrodynamics::ModelSpec spec;
  spec.solver = hydrodynamics::SolverKind::MatrixFree;
  for (auto kind : {hydrodynamics::ModelKind::Pairwise, hydrodynamics::ModelKind::Lubrication}) {
    spec.kind = kind;
    EXPECT_THROW(spec.validate(10.0), std::invalid_argument);
  }
  spec.kind = hydrodynamics::ModelKind::Stokesian;
  EXPECT_THROW(spec.validate(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_NO_THROW(spec.validate(10.0));
  EXPECT_EQ(core::name(hydrodynamics::SolverKind::MatrixFree), std::string("matrix-free"));
  auto model = hydrodynamics::make_model(spec, hydrodynamics::default_resistance());
  const auto conf = dynamics::random_configuration(8, 10.0, false, 0.5, 1);
  EXPECT_THROW(model->update(conf.x, conf.e, box::Lattice::unbounded()), std::invalid_argument);
  EXPECT_THROW(hydrodynamics::EwaldOperator(0.5), std::invalid_argument);
}
