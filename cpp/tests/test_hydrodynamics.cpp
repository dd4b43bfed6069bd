// The hydrodynamic model interface (hydrodynamics/model.hpp): a model added through the
// interface alone runs in the engine and the stress; the stress of a run is three more
// right-hand sides on the engine's own model object (its plan reused, lubrication sparse);
// the factory and the factorisation policy.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "squirmers/core/errors.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/hydrodynamics/pairwise/pairwise_model.hpp"
#include "squirmers/stress/particle_stress.hpp"
#include "physics_support.hpp"

using namespace squirmers;
using core::Mat3;
using core::RowMatX3;
using core::RowMatX5;
using core::Vec3;
using core::Vec5;

namespace {

// Isolated spheres: R = diag(6π, 8π), Φ = 0, R_SU = 0, R_SE = (20/3)π, squirming without
// interactions. Written against the public interface only.
class IsolatedSpheres final : public hydrodynamics::Model {
 public:
  IsolatedSpheres() : Model(hydrodynamics::FactorisationPolicy::Auto) {}
  void update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) override {
    list_pairs(x, e, lattice);
  }
  double pair_range() const override { return 3.0; }
  void add_strain_force(const Vec5&, Eigen::Ref<Eigen::VectorXd>) const override {}
  void add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                     Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const override {
    squirming.add(e_, box::PairList{}, B1, B2, fl, stresslet);
  }
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& u, bool) override {
    u = b;
    for (int k = 0; k < n_; ++k) {
      u.middleRows<3>(6 * k) /= 6.0 * M_PI;
      u.middleRows<3>(6 * k + 3) /= 8.0 * M_PI;
    }
  }
  void strain_stresslet(const Vec5& e, RowMatX5& s) const override {
    s.resize(n_, 5);
    for (int k = 0; k < n_; ++k) s.row(k) = (20.0 / 3.0 * M_PI * e).transpose();
  }
  void velocity_stresslets(const Eigen::MatrixXd& u, std::vector<RowMatX5>& s) const override {
    s.assign(u.cols(), RowMatX5::Zero(n_, 5));
  }
};

dynamics::Scene dilute_squirmers() {
  dynamics::Scene sc;
  sc.n = 8;
  sc.c = 0.01;  // L = 15: spheres far apart, every pair beyond the model's range
  sc.Sq = 1.0;
  sc.beta = 5.0;
  sc.squirming = dynamics::SquirmingKind::Solitary;
  sc.J_sh = 0.0;  // no repulsion
  sc.initial_min_gap = 2.0;
  sc.dt = 1e-3;
  return sc;
}

}  // namespace

TEST(ModelInterface, ATrivialModelRunsInTheEngineAndTheStress) {
  // Isolated squirmers in shear (Sq = 1: B1 = 1.5, β = 5): each swims at U* = (2/3)B1 e
  // and turns with the vorticity, Ω* = 0 (model.md §2); its particle stress is the
  // isolated sphere's (20/3)πE∞ plus the solitary stresslet 4πB2(ee − I/3) (1.4). Exact
  // constants and one division: 1e-14 relative. The negative control: the pairwise model
  // of the same dilute scene is not isolated (its far-field coupling moves U* by > 1e-4).
  const dynamics::Scene sc = dilute_squirmers();
  dynamics::Simulation sim(sc, std::make_unique<IsolatedSpheres>(),
                           std::make_shared<forcing::SolitarySquirming>());
  RowMatX3 U, W;
  sim.velocities(U, W);
  const dynamics::State s0 = sim.state();
  EXPECT_LT((U - sc.B1() * 2.0 / 3.0 * s0.e).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(W.cwiseAbs().maxCoeff(), 1e-14);
  sim.advance(0.05, 1000);
  EXPECT_GT(sim.evaluations(), 0);
  const dynamics::State s = sim.state();
  const stress::ParticleStress p = stress::evaluate_stress(sim.force_balance(), s.x, s.e, sim.lattice());
  for (int k = 0; k < sc.n; ++k) {
    const Vec3 e = s.e.row(k).transpose();
    Mat3 want = 4.0 * M_PI * sc.B2() * (e * e.transpose() - Mat3::Identity() / 3.0);
    want(0, 1) += 10.0 * M_PI / 3.0;
    want(1, 0) += 10.0 * M_PI / 3.0;
    EXPECT_LT((stress::from_row9(p.total().row(k)) - want).cwiseAbs().maxCoeff(), 1e-12 * want.norm());
  }
  dynamics::Simulation pairwise(sc);
  RowMatX3 Up, Wp;
  pairwise.velocities(Up, Wp);
  EXPECT_GT((Up - sc.B1() * 2.0 / 3.0 * pairwise.state().e).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(ModelInterface, TheStressReusesTheEnginesPlanAndLubricationSolvesSparse) {
  // A lubrication force balance evaluated, then the stress at the same configuration: the
  // model is not planned again (one update), its solver is the sparse Cholesky (Auto), and
  // the pieces equal those of the same physics solved densely (two direct factorisations
  // of cond ~ 1e4: 1e-10 relative). Stress at another configuration plans again.
  const int n = 27;
  const double L = box::cube_side(n, 0.2);
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  const auto conf = dynamics::random_configuration(n, L, true, 1e-3, 3);
  test_support::Physics t = test_support::all_forcing(hydrodynamics::ModelKind::Lubrication);
  t.model.solver = hydrodynamics::SolverKind::Auto;
  dynamics::ForceBalance fb = test_support::balance(dom, t, hydrodynamics::default_resistance(),
                                                    std::make_shared<forcing::SolitarySquirming>());
  const auto& model = dynamic_cast<const hydrodynamics::PairwiseModel&>(fb.model());
  EXPECT_EQ(model.solver(), hydrodynamics::SolverKind::Sparse);
  RowMatX3 U, W;
  fb.solve(conf.x, conf.e, dom.lattice(0.0), U, W);
  const stress::ParticleStress s = stress::evaluate_stress(fb, conf.x, conf.e, dom.lattice(0.0));
  EXPECT_EQ(fb.model().timings().updates, 1);
  test_support::Physics td = t;
  td.model.solver = hydrodynamics::SolverKind::Dense;
  stress::StressEvaluator dense = test_support::evaluator(dom, td, hydrodynamics::default_resistance(),
                                                          std::make_shared<forcing::SolitarySquirming>());
  const stress::ParticleStress sd = dense.evaluate(conf.x, conf.e, 0.0);
  EXPECT_LT((s.total() - sd.total()).cwiseAbs().maxCoeff(), 1e-10 * sd.total().cwiseAbs().maxCoeff());
  EXPECT_LT((s.U - U).cwiseAbs().maxCoeff(), 1e-10 * U.cwiseAbs().maxCoeff());
  RowMatX3 moved = conf.x;
  moved(0, 0) += 1e-3;
  stress::evaluate_stress(fb, moved, conf.e, dom.lattice(0.0));
  EXPECT_EQ(fb.model().timings().updates, 2);
}

TEST(ModelInterface, FactoryAndPolicy) {
  hydrodynamics::ModelSpec spec;
  spec.kind = hydrodynamics::ModelKind::Lubrication;
  spec.cutoff = 3.0;  // a cutoff belongs to the pairwise model
  EXPECT_THROW(hydrodynamics::make_model(spec, hydrodynamics::default_resistance()), std::invalid_argument);
  spec.cutoff = box::kNoCutoff;
  spec.r_lub = 2.0;
  EXPECT_THROW(hydrodynamics::make_model(spec, hydrodynamics::default_resistance()), std::invalid_argument);
  // Cholesky policy refuses an indefinite R; Auto falls back to LU and remembers it.
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(3, 3);
  r(2, 2) = -1.0;
  hydrodynamics::Factorisation chol(hydrodynamics::FactorisationPolicy::Cholesky);
  EXPECT_THROW(chol.factor(r), core::SimulationError);
  hydrodynamics::Factorisation autop(hydrodynamics::FactorisationPolicy::Auto);
  autop.factor(r);
  EXPECT_TRUE(autop.last_was_lu());
  EXPECT_EQ(autop.state(), 0);
  const Eigen::MatrixXd x = autop.solve(Eigen::MatrixXd::Ones(3, 2));
  EXPECT_DOUBLE_EQ(x(2, 1), -1.0);
  autop.factor(Eigen::MatrixXd::Identity(3, 3));  // LU again: the retry is not yet due
  EXPECT_TRUE(autop.last_was_lu());
  EXPECT_EQ(autop.indefinite(), 2);
}
