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

// Spheres at c with every other one moved into contact with a neighbour at surface gap
// `gap` (direction random; kept only if no other pair comes closer than the gap).
dynamics::Configuration touching_pairs(int n, double c, double gap, std::uint64_t seed, double& min_gap) {
  const double L = side(n, c);
  const box::Lattice lat = box::Lattice::lees_edwards(L, 1.0);
  auto conf = dynamics::random_configuration(n, L, true, 1e-2, seed);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  for (int k = 0; k + 1 < n; k += 2) {
    const RowMatX3 saved = conf.x;
    Vec3 d(normal(rng), normal(rng), normal(rng));
    conf.x.row(k + 1) = conf.x.row(k) + ((2.0 + gap) * d.normalized()).transpose();
    if (dynamics::smallest_gap(lat, conf.x).gap < gap * (1 - 1e-9)) conf.x = saved;
  }
  min_gap = dynamics::smallest_gap(lat, conf.x).gap;
  return conf;
}

}  // namespace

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
