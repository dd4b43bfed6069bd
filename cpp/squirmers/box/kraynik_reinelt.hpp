// The Kraynik–Reinelt lattice of planar extension (Kraynik & Reinelt 1992, Int. J. Multiphase
// Flow 18, 1045; Todd & Daivis 1998, Phys. Rev. Lett. 81, 1118): the periodic images of a box
// of side L (volume L³) in the flow u∞ = ε̇(x, −y, 0), z neutral. Lengths in a.
//
// The images move with the flow, so the basis deforms as a_i(s) = D(s) a_i(0) at strain
// s = ε̇t, D(s) = diag(eˢ, e⁻ˢ, 1). It returns to itself after the strain period
// ε_p = ln λ, λ = (3 + √5)/2 the larger eigenvalue of the unimodular M = [[2, 1], [1, 1]]:
// with the in-plane rows a1(0) = L(cos θ, −sin θ, 0), a2(0) = L(sin θ, cos θ, 0), (cos θ, sin θ)
// the eigenvector of λ (tan θ = λ − 2, θ = 31.72°), a3 = (0, 0, L), the deformed rows are
// integer combinations of the first: a_j(ε_p) = Σ_i M_ji a_i(0) (M (cos θ, sin θ) = λ(cos θ,
// sin θ), M (−sin θ, cos θ) = λ⁻¹(−sin θ, cos θ)). The lattice at strain s is therefore that
// at s mod ε_p: the remap is a change of basis, not of the images, and nothing that depends
// on the images jumps.
//
// lattice(s) takes the in-plane rows D(s mod ε_p) a_{1,2}(0) to their Lagrange–Gauss reduced
// basis (shortest first, |a1·a2| ≤ |a1|²/2, right-handed), so that its max_cutoff() (half
// the shortest image distance, or L/2) stays ≥ smallest_max_cutoff() = 0.4724 L all period.
#pragma once

#include "squirmers/box/lattice.hpp"

namespace squirmers::box {

class KraynikReinelt {
 public:
  // Box of side L > 0 (std::invalid_argument otherwise).
  explicit KraynikReinelt(double side);

  static double strain_period();  // ε_p = ln((3 + √5)/2) = 0.962424
  double side() const { return side_; }
  // The rows a_i(0), rows of a rotation of the cube of side L about z: a_i(0) = L e_i Rᵀ,
  // R = rotation()ᵀ (a cube configuration x turns into this lattice's as x·rotation()).
  const core::Mat3& initial_rows() const { return rows0_; }
  core::Mat3 rotation() const { return rows0_ / side_; }
  // The lattice at strain s (any finite s; s and s + k ε_p give the same lattice).
  Lattice lattice(double strain) const;
  // The smallest max_cutoff() of lattice(s) over a period (sampled at 4096 strains, less
  // 1e-3 relative for the sampling: a lower bound).
  double smallest_max_cutoff() const { return smallest_max_cutoff_; }

 private:
  double side_;
  core::Mat3 rows0_;
  double smallest_max_cutoff_;
};

}  // namespace squirmers::box
