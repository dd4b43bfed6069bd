// The near pairs of Stokesian and lubrication dynamics (Durlofsky, Brady & Bossis 1987;
// Brady & Bossis 1988; Banchio & Brady 2003; Kumar & Higdon 2010): both models add, for every
// pair closer than r_lub, the exact two-sphere grand resistance minus its far-field part,
//     R_grand = R_far + Σ_{r < r_lub} (R2B − R2B∞),
// R_far = (M∞)⁻¹ (stokesian) or the isolated spheres (lubrication), R2B the exact pair
// (resistance.md, the 22 JO functions) and R2B∞ = inv(M∞ of the isolated pair) (grand_pair.hpp).
// R_grand maps (U*, Ω*, −E) ↦ (F, L, −S) per particle (11 components, far_field_mobility.hpp).
// Squirming: a held squirmer is a rigid sphere whose surface velocity has the mean −U_s and
// the symmetric first moment −E_s, U_s = (2/3)B1 e, E_s = (3/5)B2 (ee − I/3); with
// V = (U_s, 0, E_s), (F_sq, L_sq, S_sq) = R_grand·V, and with a squirming model that uses
// pairs the near pairs take its exact pair result,
//     (F_sq, L_sq, S_sq) = R_far·V + Σ_{r < r_lub} [F_sq,2B − R2B∞·V_pair].
// The sign of E_s, the solitary model and the far B1 source dipole: docs/dynamics.md,
// "Hydrodynamic models", the "Squirming" paragraph.
#pragma once

#include <vector>

#include "squirmers/forcing/squirming.hpp"
#include "squirmers/hydrodynamics/far_field/far_field_resistance.hpp"
#include "squirmers/hydrodynamics/pair/grand_pair.hpp"

namespace squirmers::hydrodynamics {

// The pairs closer than r_lub with, per pair, the scalars of R2B∞ − isolated (far_scalars) and,
// when the exact functions are given, of R2B (exact); blocks (22 × 22, d from i to j) on
// request: far = pair_grand(far_scalars), delta = R2B − R2B∞. Each pair's scalars are
// evaluated once.
struct NearPairs {
  box::PairList pairs;
  std::vector<ResistanceScalars> far_scalars, exact;
  std::vector<Mat22> far, delta;
  // The scalars R2B − R2B∞ + isolated of pair k (lubrication_scalars): what the pairwise
  // assembly of the lubrication model sums.
  ResistanceScalars lubrication(size_t k) const { return lubrication_scalars(exact[k], far_scalars[k]); }
};
NearPairs make_near_pairs(const box::PairList& pairs, double r_lub, const ResistanceFunctions* exact,
                     bool far_blocks = true, bool delta_blocks = true);
// Adds the blocks a NearPairs was built without (far; delta needs the exact scalars).
void add_near_blocks(NearPairs& near, bool far_blocks, bool delta_blocks);

// Adds a pair's 22 × 22 block to an 11N × 11N matrix.
void add_pair_block(const box::Pair& p, const Mat22& block, Eigen::MatrixXd& grand);

// The stokesian R_grand = (M∞)⁻¹ + Σ delta (11N × 11N dense, both triangles): the reference
// for tests; the model never forms it.
Eigen::MatrixXd stokesian_grand(int n, const FarFieldResistance& far, const NearPairs& near);

// The squirmers' intrinsic far-field velocities V (11N: (U_s, 0, E_s) per particle) for
// orientations e (N × 3).
Eigen::VectorXd squirming_velocity(box::ConstRefX3 e, double B1, double B2);

// Adds F_sq to fl (6N: (F; L) at 6k) and, when stresslet is not null, S_sq to its rows (N × 5),
// with R_far = (M∞)⁻¹ when far is given (stokesian) and the isolated spheres otherwise
// (lubrication). model.add is called with near.pairs; the solitary model needs near.delta,
// the pair model near.far.
void add_squirming(const FarFieldResistance* far, const NearPairs& near,
                   const forcing::SquirmingModel& model, box::ConstRefX3 e, double B1, double B2,
                   Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet);

}  // namespace squirmers::hydrodynamics
