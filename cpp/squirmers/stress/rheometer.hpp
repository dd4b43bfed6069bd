// A run of the engine with the particle stress sampled along the way (model.md §7–8): the
// suspension averages of the seven stress pieces (particle_stress.hpp), of U* and Ω*, and
// the smallest gap, every `sample_every` steps, and full states every `state_every`-th
// sample for the distributions p(r) and p'(θ) computed afterwards (python squirmers.analysis).
#pragma once

#include <memory>
#include <vector>

#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/stress/particle_stress.hpp"

namespace squirmers::stress {

// Samples of one run. M samples, K kept states.
struct RheologyRecord {
  std::vector<double> t;            // (M) sample times
  std::vector<double> pieces;       // (M, 7, 9): particle averages of the seven pieces
  std::vector<double> U, W;         // (M, 3): particle averages of U*, Ω*
  std::vector<double> min_gap;      // (M): smallest surface gap at the sample
  std::vector<double> state_t;      // (K)
  std::vector<core::RowMatX3> x, e; // K × (N, 3) unwrapped positions, orientations
};

// The particle averages of the seven pieces as a 7 × 9 array (rows: strain, drag_shear,
// elastic, squirm, drag_squirm, torque, drag_torque).
Eigen::Matrix<double, kNumPieces, 9, Eigen::RowMajor> average_pieces(const ParticleStress& s);

// StressEvaluator of a scene with the same physics as its Simulation (the engine's default
// resistance functions and the scene's squirming model: the pair table for squirming =
// pairdb, Sq > 0).
StressEvaluator make_evaluator(const dynamics::Scene& scene, dynamics::PairTablePtr table = nullptr,
                               hydrodynamics::FactorisationPolicy factorisation =
                                   hydrodynamics::FactorisationPolicy::Auto);

class Rheometer {
 public:
  // The engine's defaults (as make_evaluator(scene, table)).
  explicit Rheometer(dynamics::Scene scene, dynamics::PairTablePtr table = nullptr);
  Rheometer(dynamics::Scene scene, hydrodynamics::ResistanceFunctions resistance,
            std::shared_ptr<const forcing::SquirmingModel> squirming);

  // Advances to t_end sampling the current state first and then every sample_every steps
  // of the scene's dt (a time interval sample_every·dt for the adaptive integrator), and
  // keeping the state of every state_every-th sample (0: none). Throws
  // core::SimulationError if a step fails (the record so far is lost; the simulation
  // keeps its last accepted state).
  RheologyRecord run(double t_end, long sample_every, long state_every);

  dynamics::Simulation& simulation() { return sim_; }
  // The stress of the current state, with the engine's force balance.
  ParticleStress evaluate_now();

 private:
  dynamics::Simulation sim_;
};

}  // namespace squirmers::stress
