// Quadrature rules for the BEM: Gauss–Legendre on [0, 1], the collapsed (Stroud conical)
// product rule on the reference triangle {ξ, η ≥ 0, ξ + η ≤ 1}, and the Duffy rule for a
// sub-triangle whose first vertex carries a 1/r singularity.
#pragma once

#include <array>
#include <vector>

namespace squirmers::bem {

// One point of a rule on the reference triangle: parameters (ξ, η) and weight.
struct TriPoint {
  double xi, eta, w;
};

// n-point Gauss–Legendre rule on [0, 1]: nodes and weights (exact for degree 2n − 1).
void gauss_legendre01(int n, std::vector<double>& x, std::vector<double>& w);

// Collapsed Gauss rule with n × n points on the reference triangle, weights summing to 1/2:
// ξ = u, η = v (1 − u), w = w_u w_v (1 − u). Exact for polynomials of degree 2n − 2.
// Rules are cached (n ≤ 32), so the reference returned stays valid.
const std::vector<TriPoint>& triangle_rule(int n);

// Duffy rule for the triangle (p, a, b) in (ξ, η) space with the singular point p as the
// collapsed vertex: x(s, t) = p + s [(a − p) + t (b − a)], Jacobian s |(a − p) × (b − p)|.
// A 1/r integrand becomes bounded. n × n Gauss points in (s, t).
std::vector<TriPoint> duffy_rule(const std::array<double, 2>& p, const std::array<double, 2>& a,
                                 const std::array<double, 2>& b, int n);

}  // namespace squirmers::bem
