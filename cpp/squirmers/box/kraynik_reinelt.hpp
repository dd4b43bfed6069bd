// The Kraynik–Reinelt lattice of planar extension (Kraynik & Reinelt 1992, Int. J. Multiphase
// Flow 18, 1045; Todd & Daivis 1998, Phys. Rev. Lett. 81, 1118) and its generalisation to
// the mixed planar flows (Dobson 2014, J. Chem. Phys. 141, 184103; Hunt 2016, Mol. Simul. 42,
// 347): the periodic images of a box of volume L³ in a planar flow u∞ = Γ·x, Γ traceless
// with a 2 × 2 block G in x–y (z neutral). Lengths in a, times in the flow's unit.
//
// The images move with the flow, so the in-plane basis (columns a1, a2 of A) deforms as
// A(t) = e^{Gt} A0, and a3 = (0, 0, L). For a traceless G, G² = d I with d = −det G, and
//     e^{Gτ} = cosh(sτ) I + sinh(sτ)/s G   (d = s² > 0: extension dominates, hyperbolic),
//     e^{Gτ} = cos(ωτ) I + sin(ωτ)/ω G     (d = −ω² < 0: rotation dominates, elliptic);
// d = 0 (simple shear) is the Lees–Edwards cube's (box/domain.hpp), refused here.
// - Hyperbolic: with V the eigenvectors of G (columns, eigenvalues ±s) and W those of the
//   unimodular M = [[2, 1], [1, 1]] (eigenvalues λ^{±1}, λ = (3 + √5)/2), A0 = V W⁻¹ (scaled
//   to area L², right-handed) gives e^{GT} A0 = V diag(λ, λ⁻¹) W⁻¹ = A0 M at the strain period
//   T = ln λ / s: the lattice returns to itself, its basis an integer combination of the
//   first. Planar extension G = diag(ε̇, −ε̇) has V = I and A0 = Wᵀ, the cube of side L turned
//   by θ = atan(λ − 2) = 31.72° about z (rows a1 = L(cos θ, −sin θ, 0), a2 = L(sin θ, cos θ, 0)).
// - Elliptic: e^{GT} = I at T = 2π/ω, with A0 = L I (the cube): the box deforms and returns.
// lattice(t) is the lattice of e^{Gτ} A0, τ = t mod T: the remap is a change of basis, not of
// the images, so nothing that depends on the images jumps. Its in-plane rows are taken to the
// Lagrange–Gauss reduced basis (shortest first, |a1·a2| ≤ |a1|²/2, right-handed), so that
// max_cutoff() (half the shortest image distance, or L/2) stays as large as the lattice
// allows: ≥ smallest_max_cutoff() (0.4724 L in planar extension).
#pragma once

#include "squirmers/box/lattice.hpp"

namespace squirmers::box {

class KraynikReinelt {
 public:
  // Box of side L > 0 in the flow of velocity gradient Γ (finite, traceless to 1e-12 |Γ|,
  // planar: no z row or column, and not simple shear, det G ≠ 0); std::invalid_argument
  // naming what is wrong otherwise.
  KraynikReinelt(double side, const core::Mat3& gradient);

  // T: the strain period ln λ / s (hyperbolic) or the rotation period 2π/ω (elliptic).
  double period() const { return period_; }
  // The rows a_i(0) of the box at t = 0.
  const core::Mat3& initial_rows() const { return rows0_; }
  // a_i(0)/L: a rotation of the cube's rows when start_is_rotation() (planar extension, the
  // elliptic flows), so a cube configuration x turns into this box's as x·(a_i(0)/L).
  core::Mat3 start_map() const { return rows0_ / side_; }
  bool start_is_rotation() const;
  // e^{Γτ}: carries a lattice vector (a vector between images) over a time τ.
  core::Mat3 image_map(double tau) const;
  // The lattice at time t (any finite t; t and t + kT give the same lattice).
  Lattice lattice(double t) const;
  // The smallest max_cutoff() of lattice(t) over a period (sampled at 4096 times, less 1e-3
  // relative for the sampling: a lower bound).
  double smallest_max_cutoff() const { return smallest_max_cutoff_; }

 private:
  double side_;
  core::Mat3 gradient_;
  bool hyperbolic_;
  double rate_;  // s or ω
  double period_;
  core::Mat3 rows0_;
  double smallest_max_cutoff_;
};

}  // namespace squirmers::box
