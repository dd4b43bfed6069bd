// The particle stress of model.md §7 (paper 2.7–2.9), per particle, and its split into the
// shearing, squirming and bottom-heaviness contributions the paper plots (figures 15, 27, 28):
//   H_i = S_i + S'_i + J_i,
//   S_i  = (R_SE:E∞ − R_SU·U* + S_sq)_i                      stresslet (1.3), by linearity
//   S'_i = +(1/2) ε·T_i, i.e. S'_ab = (1/2) ε_abk T_k      antisymmetric, gravity torque T_i
//   Σ_i J_i = −Σ_pairs r_ij F_ij, r_ij = x_i − x_j         elastic (2.9); half to each of i, j
// U* is split by linearity, one factorisation of R and three right-hand sides: R·U*_sh =
// Φ:E∞ + F_rep, R·U*_sq = F_sq, R·U*_tor = F_tor; shearing = R_SE:E∞ − R_SU·U*_sh + J,
// squirming = S_sq − R_SU·U*_sq, bottom-heaviness = S' − R_SU·U*_tor, adding up to H exactly.
// The + sign of S' corrects model.md §7 and the paper's printed 2.8 (proof by energy:
// docs/stress.md, "Spec correction: the sign of S'"). Units a = μ = 1: stresses in μa³γ̇
// (μa³B1 in still fluid), per particle.
#pragma once

#include <array>
#include <memory>

#include "squirmers/dynamics/force_balance.hpp"

namespace squirmers::stress {

// (N, 9): row i is particle i's 3×3 tensor, row-major (entry (a, b) at 3a + b).
using RowMatX9 = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>;

inline constexpr int kNumPieces = 7;  // order of ParticleStress: strain … drag_torque
// The pieces' names in that order (Python squirmers.stress.PIECES, run files' stress_pieces).
inline constexpr std::array<const char*, kNumPieces> kPieceNames = {
    "strain", "drag_shear", "elastic", "squirm", "drag_squirm", "torque", "drag_torque"};

// The paper's three contributions (figures 15, 27, 28) as the pieces each sums (indices into
// kPieceNames), and the stresslet S: every piece but S' (torque) and J (elastic).
struct PieceSum {
  const char* name;
  std::array<bool, kNumPieces> has;
};
inline constexpr std::array<PieceSum, 3> kContributions = {{
    {"shearing", {true, true, true, false, false, false, false}},
    {"squirming", {false, false, false, true, true, false, false}},
    {"bottom_heaviness", {false, false, false, false, false, true, true}},
}};
inline constexpr PieceSum kStresslet = {"stresslet", {true, true, false, true, true, false, true}};

// The seven pieces of H, each (N, 9). The three contributions are sums of them.
struct ParticleStress {
  RowMatX9 strain;        // R_SE:E∞ (rigid spheres held in the strain)
  RowMatX9 drag_shear;    // −R_SU·U*_sh
  RowMatX9 elastic;       // J
  RowMatX9 squirm;        // S_sq (squirmers held fixed)
  RowMatX9 drag_squirm;   // −R_SU·U*_sq
  RowMatX9 torque;        // S' = (1/2)ε·T
  RowMatX9 drag_torque;   // −R_SU·U*_tor
  core::RowMatX3 U, W;    // U*, Ω* (N, 3): the sums of the three parts
  double min_gap = 0.0;   // smallest surface gap of the listed pairs (∞ if none)

  // Piece k in kPieceNames order.
  const RowMatX9& piece(int k) const {
    const RowMatX9* p[kNumPieces] = {&strain, &drag_shear, &elastic, &squirm, &drag_squirm, &torque, &drag_torque};
    return *p[k];
  }
  RowMatX9 sum(const PieceSum& s) const {
    RowMatX9 out = RowMatX9::Zero(strain.rows(), 9);
    for (int k = 0; k < kNumPieces; ++k)
      if (s.has[k]) out += piece(k);
    return out;
  }
  RowMatX9 shearing() const { return sum(kContributions[0]); }
  RowMatX9 squirming() const { return sum(kContributions[1]); }
  RowMatX9 bottom_heaviness() const { return sum(kContributions[2]); }
  RowMatX9 stresslet() const { return sum(kStresslet); }
  RowMatX9 total() const { return shearing() + squirming() + bottom_heaviness(); }
};

// The particle stress of a configuration with the engine's force balance (the same model
// object: three more right-hand sides on its factorisation when the configuration is the one
// it last planned): positions x (N, 3, unwrapped allowed), unit orientations e (N, 3), the
// lattice of images. Throws core::OverlapError if two spheres touch, core::SimulationError
// if the solve fails. An iterative solver is replaced by a direct one here (the stress wants
// the exact solution).
ParticleStress evaluate_stress(dynamics::ForceBalance& balance, box::ConstRefX3 x,
                               box::ConstRefX3 e, const box::Lattice& lattice);

// The stress of configurations on their own (python squirmers.StressEvaluator): a force
// balance of the given physics (domain, forcing, hydrodynamic model, squirming).
class StressEvaluator {
 public:
  StressEvaluator(box::Domain domain, forcing::Forcing forcing, const hydrodynamics::ModelSpec& spec,
                  hydrodynamics::ResistanceFunctions exact,
                  std::shared_ptr<const forcing::SquirmingModel> squirming);
  // x, e as above; delta the domain's image offset (Lees–Edwards) of this configuration.
  ParticleStress evaluate(box::ConstRefX3 x, box::ConstRefX3 e, double delta);
  // The same at time t, in the domain's lattice of that time (lattice_at(t): Lees–Edwards
  // at offset(t), Kraynik–Reinelt at strain ε̇t).
  ParticleStress evaluate_at(box::ConstRefX3 x, box::ConstRefX3 e, double t);
  const box::Domain& domain() const { return balance_.domain(); }
  dynamics::ForceBalance& force_balance() { return balance_; }

 private:
  dynamics::ForceBalance balance_;
};

// Row-major 9-vector ↔ 3×3.
inline Eigen::Matrix<double, 1, 9> to_row9(const core::Mat3& m) {
  Eigen::Matrix<double, 1, 9> r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r[3 * a + b] = m(a, b);
  return r;
}
inline core::Mat3 from_row9(const Eigen::Ref<const Eigen::Matrix<double, 1, 9>>& r) {
  core::Mat3 m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = r[3 * a + b];
  return m;
}

}  // namespace squirmers::stress
