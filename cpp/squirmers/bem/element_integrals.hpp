// Integrals of the Stokes kernels over one curved element against its shape functions, for
// a collocation point x0 (squirming.md §4). With r = x − x0, |r| = ρ, n = n(x):
//   Stokeslet   G(x0, x) = I/ρ + r rᵀ/ρ³
//   stresslet   K(x0, x) = T_ijk n_k = −6 (r·n) r rᵀ / ρ⁵
// S_k = ∫ N_k G dS, D_k = ∫ N_k K dS, Ksum = ∫ K dS (for the singularity subtraction).
// Quadrature: singular (x0 is node `local` of the element), the reference triangle split at
// x0 and the Duffy rule (n_duffy² = 144 points) on each piece; otherwise the collapsed Gauss
// rule of order 3, 4 or 6 for R = dist(x0, piece)/size(piece) ≥ 6, 3, 1.5, closer pieces
// split into four, recursively. The error estimates and the measured accuracy: docs/bem.md,
// "Method (and why)", "The quadrature".
#pragma once

#include <array>

#include "squirmers/bem/element.hpp"

namespace squirmers::bem {

struct QuadratureSettings {
  int n_duffy = 12;       // Gauss points per direction in each Duffy piece
  double r_far = 6.0;     // R above which the order-3 rule is used
  double r_mid = 3.0;     // R above which the order-4 rule is used
  double r_near = 1.5;    // R above which the order-6 rule is used (below: subdivide)
  int max_depth = 16;     // subdivision depth limit (then the order-6 rule is used)
};

struct ElementIntegrals {
  std::array<core::Mat3, 6> S;
  std::array<core::Mat3, 6> D;
  core::Mat3 Ksum;
  void clear() {
    for (auto& m : S) m.setZero();
    for (auto& m : D) m.setZero();
    Ksum.setZero();
  }
};

// Integrals of element `el` for collocation point x0. `local` is the index (0..5) of x0
// among the element's nodes, or −1 if x0 is not a node of the element. Adds to `out`.
void integrate_element(const Element& el, const core::Vec3& x0, int local,
                       const QuadratureSettings& q, ElementIntegrals& out);

// ∫ N_k dS and ∫ N_k (x − c) dS over the element (for force, torque, stresslet).
void element_moments(const Element& el, std::array<double, 6>& w, std::array<core::Vec3, 6>& wx);

}  // namespace squirmers::bem
