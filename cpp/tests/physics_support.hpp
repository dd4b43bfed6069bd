// Shared by the tests of the force balance, the hydrodynamic models and the stress
// (test_stokesian.cpp, test_ewald.cpp, test_stress.cpp, test_assembly.cpp): a scene's
// physics as the two pieces the engine takes (the forcing and the hydrodynamic model), the
// physics with every forcing on, and the consistency of the stress with the engine.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/stress/particle_stress.hpp"

namespace squirmers::test_support {

struct Physics {
  forcing::Forcing forcing;
  hydrodynamics::ModelSpec model;
};

// Shear, both squirming modes (Sq = 1, β = 5), a gravity torque and the repulsion, for the
// hydrodynamic model h with the dense solver.
inline Physics all_forcing(hydrodynamics::ModelKind h) {
  Physics t;
  t.model.kind = h;
  t.model.solver = hydrodynamics::SolverKind::Dense;
  t.forcing.gradient = forcing::simple_shear(1.0);
  t.forcing.B1 = 1.5;
  t.forcing.B2 = 7.5;
  t.forcing.gravity_torque = 2.0;
  t.forcing.alpha1 = 0.01;
  return t;
}

inline dynamics::ForceBalance balance(const box::Domain& dom, const Physics& t,
                                      hydrodynamics::ResistanceFunctions f,
                                      std::shared_ptr<const forcing::SquirmingModel> squirming) {
  return dynamics::ForceBalance(dom, t.forcing, t.model, std::move(f), std::move(squirming));
}

inline stress::StressEvaluator evaluator(const box::Domain& dom, const Physics& t,
                                         hydrodynamics::ResistanceFunctions f,
                                         std::shared_ptr<const forcing::SquirmingModel> squirming) {
  return stress::StressEvaluator(dom, t.forcing, t.model, std::move(f), std::move(squirming));
}

// The stress evaluator's U*, Ω* are the force balance's (two factorisations of cond ~ 1e4:
// 1e-10 relative) and the seven pieces add up to the total (one sum of seven terms: 1e-12
// relative). Returns the evaluated stress for further checks.
inline stress::ParticleStress expect_stress_consistent_with_engine(
    const box::Domain& dom, const Physics& t, box::ConstRefX3 x, box::ConstRefX3 e,
    double delta, const std::string& label) {
  auto model = std::make_shared<forcing::SolitarySquirming>();
  dynamics::ForceBalance fb = balance(dom, t, hydrodynamics::default_resistance(), model);
  core::RowMatX3 U, W;
  fb.solve(x, e, dom.lattice(delta), U, W);
  EXPECT_TRUE(U.allFinite() && W.allFinite()) << label;
  stress::StressEvaluator ev = evaluator(dom, t, hydrodynamics::default_resistance(), model);
  const stress::ParticleStress s = ev.evaluate(x, e, delta);
  const double scale = U.cwiseAbs().maxCoeff();
  EXPECT_LT((s.U - U).cwiseAbs().maxCoeff(), 1e-10 * scale) << label;
  EXPECT_LT((s.W - W).cwiseAbs().maxCoeff(), 1e-10 * scale) << label;
  const stress::RowMatX9 sum = s.strain + s.drag_shear + s.elastic + s.squirm + s.drag_squirm +
                               s.torque + s.drag_torque;
  EXPECT_LT((sum - s.total()).cwiseAbs().maxCoeff(), 1e-12 * sum.cwiseAbs().maxCoeff()) << label;
  // The same object: the stress of the engine's own last configuration equals the stand-alone
  // evaluator's (the same factorisation reused: bit for bit up to the solve order, 1e-12).
  const stress::ParticleStress s2 = stress::evaluate_stress(fb, x, e, dom.lattice(delta));
  EXPECT_LT((s2.total() - s.total()).cwiseAbs().maxCoeff(), 1e-10 * s.total().cwiseAbs().maxCoeff()) << label;
  return s;
}

}  // namespace squirmers::test_support
