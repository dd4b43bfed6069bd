// The stiff part of the equations of motion near contact, for the linearly implicit
// integrator (integrators.hpp, RosenbrockW2): a pair at small surface gap ε relaxes along its
// line of centres at the rate
//     λ = ∂ṙ/∂r,   ṙ = d·(U_j − U_i),
// computed for the isolated pair (the exact two-sphere resistance, the scene's squirming and
// repulsion, the orientations held) by a central difference in r. The Jacobian of the
// positions is J ≈ Σ_pairs (λ/2) w wᵀ, w = (−d at i, +d at j), so J w = λw (with a mobility,
// the many-body form below). Pairs closer than max_gap enter, with λ < 0 (relaxing) in J and
// the others with scale 0 (their gap kept for the gap guard). Units a = μ = 1, rates in the
// scene's time unit. Why the pair alone sets λ near contact (λ ≈ −120 … −360 on the baseline
// scene): docs/dynamics.md, "Time integration" and "Measured: the step pair-database
// squirmers need".
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "squirmers/box/lattice.hpp"
#include "squirmers/dynamics/integrators.hpp"
#include "squirmers/forcing/forcing.hpp"
#include "squirmers/forcing/squirming.hpp"
#include "squirmers/hydrodynamics/pair/pair_blocks.hpp"

namespace squirmers::dynamics {

class GapJacobian {
 public:
  // Pairs closer than max_gap (surface gap, > 0) are stiff candidates.
  GapJacobian(hydrodynamics::ResistanceFunctions exact,
              std::shared_ptr<const forcing::SquirmingModel> squirming, forcing::Forcing forcing,
              double max_gap);

  // The rank-one terms of J for the position slots (3i + k of the state [x | e]) of
  // positions x and orientations e (N × 3) in the lattice; with f (the state's dy/dt, its
  // first 3N entries the velocities) each pair's λ is loaded_rate at its actual ṙ.
  //
  // With mobility (the suspension's own: forces and torques B, 6N × m, per sphere [F | T],
  // to velocities U = R⁻¹B, 6N × m, per sphere [U | Ω]) a pair's term is many-body: a pair
  // force δF w_p moves every sphere by M w_p δF, so with the pair's own stiffness
  // a_p = λ_p / m_p (λ_p the loaded rate, m_p the isolated pair's normal mobility),
  //     J = Σ_p a_p (M w_p) w_pᵀ,    u_p = [M w_p positions | Ω_i × e_i],
  // which for an isolated pair (M w_p = (m_p/2) w_p) is the rank-one term above. A doublet
  // pressed against a third sphere thus relaxes through the cluster's mobility.
  using Mobility = std::function<void(const Eigen::MatrixXd& B, Eigen::MatrixXd& U)>;
  std::vector<RankOneTerm> operator()(box::ConstRefX3 x, box::ConstRefX3 e,
                                      const box::Lattice& lattice,
                                      const Eigen::VectorXd* f = nullptr,
                                      const Mobility* mobility = nullptr) const;

  // ṙ of an isolated pair at separation r d (d unit, from i to j) with orientations ei, ej,
  // and λ = ∂ṙ/∂r at fixed d and orientations.
  double normal_velocity(double r, const core::Vec3& d, const core::Vec3& ei,
                         const core::Vec3& ej) const;
  double rate(double r, const core::Vec3& d, const core::Vec3& ei, const core::Vec3& ej) const;
  // m(r) = d·(U_j − U_i) of the isolated pair under unit forces −d on i, +d on j (m ≈ ε/3π
  // near contact).
  double normal_mobility(double r) const;
  // λ of a pair whose actual ṙ differs from the isolated pair's by the load of the rest of the
  // suspension (third bodies, the flow): near contact ṙ = m(r)(F_pair(r) + F_load), so with
  // F_load independent of r, λ = λ_iso + (∂ln m/∂r)(ṙ − ṙ_iso) (≈ λ_iso + (ṙ − ṙ_iso)/ε): a
  // pair pressed together by its neighbours relaxes faster than the isolated pair.
  double loaded_rate(double r, const core::Vec3& d, const core::Vec3& ei, const core::Vec3& ej,
                     double rdot) const;

  double max_gap() const { return max_gap_; }

 private:
  hydrodynamics::ResistanceFunctions exact_;
  std::shared_ptr<const forcing::SquirmingModel> squirming_;
  forcing::Forcing forcing_;
  double max_gap_;
};

}  // namespace squirmers::dynamics
