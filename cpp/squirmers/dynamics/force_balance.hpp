// The equation of motion of model.md §3, solved for the velocities relative to the
// background flow:
//     R·U* = Φ:E∞ + F_sq + F_tor + F_rep,     U* = (U_i − u∞(x_i), Ω_i − Ω∞),
// with R, Φ:E∞ and F_sq from a hydrodynamic model (hydrodynamics/model.hpp: pairwise,
// lubrication or stokesian), F_tor the gravity torque and F_rep the repulsion
// (forcing/), for the forcing of the scene (forcing/forcing.hpp). A term the scene does not
// need costs nothing, and with a vanishing right-hand side U* = 0 exactly, with no assembly
// or solve (the list: docs/dynamics.md, "The equation solved").
// The same object serves the stress (stress/particle_stress.hpp): prepare() plans the model
// unless its last plan was the very same configuration (the engine's last evaluation of a
// step is at the accepted state), and right_hand_sides() gives the three forcing columns of
// the stress split. Units a = μ = 1.
#pragma once

#include <memory>

#include "squirmers/box/domain.hpp"
#include "squirmers/forcing/forcing.hpp"
#include "squirmers/forcing/squirming.hpp"
#include "squirmers/hydrodynamics/model.hpp"

namespace squirmers::dynamics {

class ForceBalance {
 public:
  ForceBalance(box::Domain domain, forcing::Forcing forcing,
               std::unique_ptr<hydrodynamics::Model> model,
               std::shared_ptr<const forcing::SquirmingModel> squirming);
  // The model of spec over the exact inert functions (hydrodynamics::make_model).
  ForceBalance(box::Domain domain, forcing::Forcing forcing, const hydrodynamics::ModelSpec& spec,
               hydrodynamics::ResistanceFunctions exact,
               std::shared_ptr<const forcing::SquirmingModel> squirming);

  // U* (N × 3) and Ω* (N × 3) for positions x and unit orientations e (N × 3) in the lattice
  // of images at this instant. Throws core::OverlapError if two spheres touch or overlap and
  // core::SimulationError if the solve fails.
  void solve(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice, core::RowMatX3& U,
             core::RowMatX3& W);

  // Plans the model for (x, e, lattice) unless its last plan was exactly this configuration.
  void prepare(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice);
  // After prepare: the right-hand sides of the stress split (6N × 3),
  // [Φ:E∞ + F_rep | F_sq | F_tor], and S_sq (N × 5) of the held squirmers.
  Eigen::MatrixXd right_hand_sides(core::RowMatX5& squirming_stresslet) const;
  // After prepare: the pairs within the repulsion range (for the elastic stress J).
  const box::PairList& repulsion_pairs() const;

  // The right-hand side Φ:E∞ + F_sq + F_tor + F_rep (6N) of the last solve.
  const Eigen::VectorXd& rhs() const { return rhs_; }
  // The smallest surface gap of the last plan's pairs (∞ if none within the model's range).
  double min_gap() const { return model_->min_gap(); }

  hydrodynamics::Model& model() { return *model_; }
  const hydrodynamics::Model& model() const { return *model_; }
  const box::Domain& domain() const { return domain_; }
  const forcing::Forcing& forcing() const { return forcing_; }
  const forcing::SquirmingModel& squirming() const { return *squirming_; }
  std::shared_ptr<const forcing::SquirmingModel> squirming_ptr() const { return squirming_; }

 private:
  box::Domain domain_;
  forcing::Forcing forcing_;
  std::unique_ptr<hydrodynamics::Model> model_;
  std::shared_ptr<const forcing::SquirmingModel> squirming_;
  Eigen::VectorXd rhs_;
  // The configuration of the model's last plan.
  core::RowMatX3 plan_x_, plan_e_;
  core::Mat3 plan_lattice_ = core::Mat3::Constant(std::nan(""));
  bool planned_ = false;
  box::PairList repulsion_;  // separate list when the model's pairs stop short of the range
};

}  // namespace squirmers::dynamics
