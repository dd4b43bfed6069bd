// The engine: a scene, its state (positions, orientations, time, step, image offset) and
// the integrator that advances it, over the force balance of model.md §3.
//
// Positions are unwrapped (box/domain.hpp) in shear and the unbounded fluid, and kept in the
// cell in the Kraynik–Reinelt box (wrapped after every step, the integrator's stored
// right-hand sides changed with them: wrap_into_cell); wrapped ones are available for output. The
// right-hand side is dx_i/dt = u∞(x_i) + U*_i, de_i/dt = (Ω∞ + Ω*_i) × e_i (model.md §9).
// Results are bit-for-bit reproducible for a given scene, seed and build: one thread, fixed
// summation order (pairs sorted), seeded initial states.
#pragma once

#include <memory>
#include <vector>

#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/dynamics/integrators.hpp"
#include "squirmers/dynamics/scene.hpp"
#include "squirmers/dynamics/squirming_model.hpp"

namespace squirmers::dynamics {

struct State {
  core::RowMatX3 x;  // (N, 3) unwrapped positions, a
  core::RowMatX3 e;  // (N, 3) unit orientations
  double t = 0.0;    // time (1/γ̇ in shear, a/B1 in still fluid)
  long step = 0;     // accepted steps since the start
  double offset = 0.0;  // Lees–Edwards image offset δ(t)
};

// States recorded by advance(): times, step numbers, (N, 3) positions and orientations, and
// the smallest surface gap of each recorded state (all pairs, minimum image).
struct Trajectory {
  std::vector<double> t;
  std::vector<long> step;
  std::vector<core::RowMatX3> x;
  std::vector<core::RowMatX3> e;
  std::vector<double> min_gap;
};

// Everything a run needs to continue exactly as if it had not stopped: the state, the
// integrator's memory and the smallest gap seen (dynamics::Simulation::checkpoint()).
struct Checkpoint {
  State state;
  IntegratorMemory integrator;
  double min_gap_seen = 0.0;
  long factorisation_state = -1;  // hydrodynamics::Factorisation::state(): Cholesky or LU next
};

// The surface gap below which a pair enters the Rosenbrock–W Jacobian (gap_jacobian.hpp):
// its stiffness λ ∝ ln(1/ε) − 1 is small beyond (docs/dynamics.md).
inline constexpr double kStiffGap = 0.1;

class Simulation {
 public:
  // With the default inert resistance functions and the scene's squirming model
  // (squirming_model.hpp): squirming = pairdb with Sq > 0 needs the pair database's table
  // (the one-argument form then throws std::invalid_argument).
  explicit Simulation(Scene scene, PairTablePtr table = nullptr);
  Simulation(Scene scene, hydrodynamics::ResistanceFunctions resistance,
             std::shared_ptr<const forcing::SquirmingModel> squirming);
  // Any hydrodynamic model (a model added through the interface alone).
  Simulation(Scene scene, std::unique_ptr<hydrodynamics::Model> model,
             std::shared_ptr<const forcing::SquirmingModel> squirming);

  const Scene& scene() const { return scene_; }
  const box::Domain& domain() const { return balance_.domain(); }
  State state() const;
  // Positions (N, 3), orientations (N, 3, normalised here) and time. Throws
  // std::invalid_argument for wrong shapes, non-finite values or overlapping spheres.
  void set_state(box::ConstRefX3 x, box::ConstRefX3 e, double t);
  // Exact restarts: continuing after restore(checkpoint()) gives the same numbers, bit for
  // bit, as not stopping (dense and sparse solvers; the iterative and matrix-free solvers'
  // warm starts are not saved, so they agree to solver_tol: docs/runfile.md). restore()
  // throws std::invalid_argument for a checkpoint of the wrong size or integrator.
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);
  // The image of every position inside [0, L)³ (periodic) or the positions (unbounded).
  core::RowMatX3 wrapped_positions() const;

  // U* and Ω* (N × 3 each) of the current state.
  void velocities(core::RowMatX3& U, core::RowMatX3& W);

  // Advance to t_end, recording the state after every record_every-th step (counted from
  // the start of the run) and the final state. The fixed-step scheme takes whole steps only
  // and stops at the last one not beyond t_end. Throws core::SimulationError if a step
  // cannot be taken; the state is then the last accepted one.
  Trajectory advance(double t_end, long record_every);

  // Smallest surface gap seen in accepted states since construction (∞ if none).
  double min_gap_seen() const { return min_gap_seen_; }
  long evaluations() const { return integrator_->evaluations(); }
  long rejected_steps() const { return integrator_->rejected(); }
  ForceBalance& force_balance() { return balance_; }
  // The lattice of images at the current time.
  box::Lattice lattice() const { return balance_.domain().lattice_at(t_); }

 private:
  // The one constructor the others call: the model given, or made from the scene over
  // `resistance` when null.
  Simulation(Scene&& scene, std::unique_ptr<hydrodynamics::Model> model,
             std::shared_ptr<const forcing::SquirmingModel> squirming,
             hydrodynamics::ResistanceFunctions resistance);
  void rhs(const Eigen::VectorXd& y, double t, Eigen::VectorXd& f);
  static void project(Eigen::VectorXd& y);
  // Kraynik–Reinelt: every position moved to its image in the cell of lattice_at(t), and the
  // integrator's right-hand sides with it (the image x − v(τ) of a particle moved by the
  // lattice vector v = v(t) has dx/dt lower by Γ·v(τ), v(τ) = Φ(τ − t) v; U* is periodic).
  void wrap_into_cell();
  void record(Trajectory& out) const;

  Scene scene_;
  ForceBalance balance_;
  std::unique_ptr<Integrator> integrator_;
  int n_;
  Eigen::VectorXd y_;  // [x row-major (3N), e row-major (3N)]
  double t_ = 0.0;
  long step_ = 0;
  double min_gap_seen_;
  core::RowMatX3 U_, W_;
};

}  // namespace squirmers::dynamics
