// What drives the particles besides their hydrodynamic interactions (model.md §3, §5, §6):
// the background flow, the squirming modes, the gravity torque of bottom-heavy squirmers and
// the repulsive force. Each term the scene switches off costs nothing (its test is here).
// Units a = μ = 1, γ̇ = 1 in shear (velocities in aγ̇) or B1 = 1 in still fluid.
#pragma once

#include "squirmers/core/tensor.hpp"
#include "squirmers/core/types.hpp"

namespace squirmers::forcing {

// The velocity gradients of the linear background flows, Γ_ij = ∂u∞_i/∂x_j (u∞ = Γ·x, 1/time):
// simple shear u∞ = (γ̇y, 0, 0) (paper 2.2–2.3), E∞ = (γ̇/2)(x̂ŷ + ŷx̂), Ω∞ = −(γ̇/2)ẑ;
// planar extension u∞ = ε̇(x, −y, 0), E∞ = ε̇ diag(1, −1, 0), Ω∞ = 0 (docs/extension.md);
// the mixed planar flows u∞ = γ̇(y, χx, 0), χ ∈ [−1, 1] (χ = 0 simple shear, 1 planar
// extension along the diagonal x = y at rate γ̇, −1 rigid rotation), E∞ = (1 + χ)(γ̇/2)(x̂ŷ +
// ŷx̂), Ω∞ = −(1 − χ)(γ̇/2)ẑ; uniaxial extension u∞ = ε̇(x, −y/2, −z/2).
core::Mat3 simple_shear(double shear_rate);
core::Mat3 planar_extension(double strain_rate);
core::Mat3 mixed_planar(double shear_rate, double chi);
core::Mat3 uniaxial_extension(double strain_rate);

struct Forcing {
  // The background flow's velocity gradient Γ (traceless); zero: still fluid.
  core::Mat3 gradient = core::Mat3::Zero();
  double B1 = 0.0, B2 = 0.0;          // squirming modes (velocity units)
  double gravity_torque = 0.0;        // T0 of T_i = T0 ĝ × e_i (model.md §5)
  core::Vec3 g_hat{0.0, 0.0, -1.0};   // direction of gravity (unit)
  double alpha1 = 0.0;                // repulsion strength α1 (model.md §6; 0: none)
  double alpha2 = 1000.0;             // its range α2

  // std::invalid_argument naming the field and its range.
  void validate() const;
  bool flows() const { return !gradient.isZero(0.0); }
  bool squirms() const { return B1 != 0.0 || B2 != 0.0; }
  bool turns() const { return gravity_torque != 0.0; }
  bool repels() const { return alpha1 > 0.0; }
  // u∞(x) = Γ·x, E∞ = (Γ + Γᵀ)/2 (traceless 5-vector, core/tensor.hpp) and the angular
  // velocity Ω∞ = ½ ∇ × u∞, (Ω∞)_k = ½ ε_kij Γ_ji.
  core::Vec3 u_inf(const core::Vec3& x) const { return gradient * x; }
  core::Vec5 strain() const;
  core::Vec3 omega_inf() const;
};

}  // namespace squirmers::forcing
