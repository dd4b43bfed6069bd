// Geometry of a curved quadratic (6-node) triangle on a unit sphere and its shape
// functions. The surface point is the projection of the quadratic interpolant of the node
// positions, x(ξ, η) = c + y/|y|, y = Σ N_k (X_k − c): every point lies on the exact sphere
// and the normal is exactly n = x − c.
#pragma once

#include <array>
#include <vector>

#include "squirmers/bem/quadrature.hpp"
#include "squirmers/bem/sphere_mesh.hpp"

namespace squirmers::bem {

// Quadratic Lagrange shape functions on the reference triangle; node order v0 (0,0),
// v1 (1,0), v2 (0,1), m01 (½,0), m12 (½,½), m20 (0,½).
inline std::array<double, 6> shape6(double xi, double eta) {
  const double l = 1.0 - xi - eta;
  return {l * (2 * l - 1), xi * (2 * xi - 1), eta * (2 * eta - 1), 4 * l * xi, 4 * xi * eta, 4 * eta * l};
}

// Local parameters (ξ, η) of the six nodes.
inline std::array<double, 2> node_param(int k) {
  static const double p[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  return {p[k][0], p[k][1]};
}

struct SurfacePoint {
  std::array<double, 6> N;  // shape functions
  core::Vec3 x;             // position
  core::Vec3 n;             // outward unit normal (into the fluid)
  double jac;               // |∂x/∂ξ × ∂x/∂η|
};

// The six node positions of one element relative to the sphere centre, and the surface
// points of the whole-element Gauss rules of orders 3, 4 and 6 (they do not depend on the
// collocation point, so the far-field integrals reuse them).
struct Element {
  std::array<core::Vec3, 6> X;  // X_k − c
  core::Vec3 c;
  std::array<std::vector<SurfacePoint>, 7> rule;  // rule[n]: points of triangle_rule(n), n = 3, 4, 6

  Element(const SphereMesh& m, int e) : c(m.centre) {
    for (int k = 0; k < 6; ++k) X[k] = m.nodes.row(m.elements[e][k]).transpose() - c;
    for (int n : {3, 4, 6})
      for (const auto& t : triangle_rule(n)) rule[n].push_back(eval(t.xi, t.eta));
  }

  core::Vec3 position(double xi, double eta) const {
    const auto N = shape6(xi, eta);
    core::Vec3 y = core::Vec3::Zero();
    for (int k = 0; k < 6; ++k) y += N[k] * X[k];
    return c + y.normalized();
  }

  SurfacePoint eval(double xi, double eta) const {
    SurfacePoint p;
    p.N = shape6(xi, eta);
    const double l = 1.0 - xi - eta;
    const double dxi[6] = {-(4 * l - 1), 4 * xi - 1, 0.0, 4 * (l - xi), 4 * eta, -4 * eta};
    const double deta[6] = {-(4 * l - 1), 0.0, 4 * eta - 1, -4 * xi, 4 * xi, 4 * (l - eta)};
    core::Vec3 y = core::Vec3::Zero(), yx = core::Vec3::Zero(), ye = core::Vec3::Zero();
    for (int k = 0; k < 6; ++k) {
      y += p.N[k] * X[k];
      yx += dxi[k] * X[k];
      ye += deta[k] * X[k];
    }
    const double r = y.norm();
    p.n = y / r;
    // ∂(y/|y|) = (I − n nᵀ) ∂y / |y|
    const core::Vec3 xx = (yx - p.n * p.n.dot(yx)) / r, xe = (ye - p.n * p.n.dot(ye)) / r;
    p.jac = xx.cross(xe).norm();
    p.x = c + p.n;
    return p;
  }
};

}  // namespace squirmers::bem
