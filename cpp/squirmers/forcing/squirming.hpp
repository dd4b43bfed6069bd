// F_sq of model.md §3: force, torque and stresslet on the squirmers held fixed in still
// fluid, due to their squirming. One interface, two implementations:
//   SolitarySquirming — no squirming interactions: F_i = 4πμaB1 e_i, L_i = 0,
//     S_i = 4πμa²B2 (e_i e_i − I/3) (model.md §2; exact for an isolated squirmer);
//   PairSquirming — the pairwise superposition of squirming.md §3 over the 22 pair
//     functions of squirming.md §1, taken from any provider (the engine's: the pair
//     database, pairdb::PairTable; scene squirming = "pairdb").
// Units a = μ = 1: forces in μaB, torques and stresslets in μa²B.
#pragma once

#include <array>
#include <functional>

#include "squirmers/core/tensor.hpp"
#include "squirmers/box/neighbours.hpp"

namespace squirmers::forcing {

// Symmetric traceless tensors as 5-vectors (core/tensor.hpp).
using core::from_vec5;
using core::Mat5;
using core::RowMatX5;
using core::to_vec5;
using core::Vec5;

class SquirmingModel {
 public:
  virtual ~SquirmingModel() = default;
  // Whether add() reads the pair list (the solitary model does not).
  virtual bool uses_pairs() const = 0;
  // Adds to fl (6N: F_i at 6i, L_i at 6i+3) and, when stresslet is not null, to its rows
  // (N × 5, core/tensor.hpp basis) the squirming terms of squirmers with unit orientations
  // e (N × 3) and modes B1, B2. pairs: the interacting pairs (minimum image).
  virtual void add(box::ConstRefX3 e, const box::PairList& pairs, double B1, double B2,
                   Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const = 0;
};

class SolitarySquirming final : public SquirmingModel {
 public:
  bool uses_pairs() const override { return false; }
  void add(box::ConstRefX3 e, const box::PairList& pairs, double B1, double B2,
           Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const override;
};

// The 22 squirming pair functions of squirming.md §1 at centre distance r (in a), for the
// squirmer (α = 1) then its inert partner (α = 2), 11 each in this order.
enum SquirmFn : int { XF1, YF1, YL1, XS1, YS1, XF2, YF2, YL2, XS2, YS2, ZS2 };
inline constexpr int kSquirmPerSphere = 11;
using SquirmPairValues = std::array<double, 2 * kSquirmPerSphere>;  // [α = 1 | α = 2]
using SquirmPairFunctions = std::function<SquirmPairValues(double r)>;

class PairSquirming final : public SquirmingModel {
 public:
  explicit PairSquirming(SquirmPairFunctions functions);
  bool uses_pairs() const override { return true; }
  void add(box::ConstRefX3 e, const box::PairList& pairs, double B1, double B2,
           Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const override;

 private:
  SquirmPairFunctions functions_;
};

// The free squirmers' B1 source dipoles seen by their partners beyond the near pairs
// (docs/dynamics.md "Hydrodynamic models", benchmarks/results/stokesian_squirming_far.txt): a
// held squirmer's far field is that of the rigid sphere moving at −U_s (the far-field models'
// picture) plus the free squirmer's potential dipole
//     u(x) = (B1 a³/3r³)(3(e·x̂)x̂ − e),    x from the squirmer to the point,
// which a partner feels through Faxén's laws, exactly for this harmonic u: F += 6πu,
// S += (20π/3) sym∇u, L += 0 (no vorticity). Adds both directions of every listed pair with
// r ≥ r_min to fl (6N) and, if given, the stresslet rows (N × 5).
void add_source_dipoles(box::ConstRefX3 e, const box::PairList& pairs, double r_min, double B1,
                        Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet);

// Force, torque and stresslet on sphere α of a pair (squirming.md §1): f holds that sphere's
// 11 functions, e the squirmer's orientation, d the unit vector from the squirmer to its
// partner. Exposed for tests.
struct SquirmPairResult {
  core::Vec3 force;
  core::Vec3 torque;
  core::Mat3 stresslet;
};
SquirmPairResult squirm_pair_sphere(const double* f, const core::Vec3& e, const core::Vec3& d,
                                    double B1, double B2);

}  // namespace squirmers::forcing
