#include "squirmers/hydrodynamics/matrix_free/krylov.hpp"

#include <cmath>
#include <vector>

namespace squirmers::hydrodynamics {

using Eigen::VectorXd;

KrylovResult conjugate_gradient(const LinearOperator& a, const LinearOperator& m, const VectorXd& b,
                                VectorXd& x, double tol, int max_iterations) {
  KrylovResult out;
  const double bn = b.norm();
  if (x.size() != b.size()) x = VectorXd::Zero(b.size());
  if (bn == 0.0) {
    x.setZero();
    out.converged = true;
    return out;
  }
  VectorXd r(b.size()), z, p, q;
  a(x, q);
  r = b - q;
  m(r, z);
  p = z;
  double rz = r.dot(z);
  while (true) {
    out.residual = r.norm() / bn;
    if (out.residual <= tol) {
      out.converged = true;
      return out;
    }
    if (out.iterations >= max_iterations) return out;
    a(p, q);
    ++out.iterations;
    const double alpha = rz / p.dot(q);
    x += alpha * p;
    r -= alpha * q;
    m(r, z);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
}

KrylovResult gmres(const LinearOperator& a, const LinearOperator& m, const VectorXd& b, VectorXd& x,
                   double tol, int max_iterations, int restart) {
  KrylovResult out;
  const double bn = b.norm();
  if (x.size() != b.size()) x = VectorXd::Zero(b.size());
  if (bn == 0.0) {
    x.setZero();
    out.converged = true;
    return out;
  }
  const Eigen::Index n = b.size();
  std::vector<VectorXd> v(restart + 1);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(restart + 1, restart);
  VectorXd cs(restart), sn(restart), g(restart + 1), w, z, ax;
  while (true) {
    // True residual of the current x.
    a(x, ax);
    VectorXd r = b - ax;
    const double beta = r.norm();
    out.residual = beta / bn;
    if (out.residual <= tol) {
      out.converged = true;
      return out;
    }
    if (out.iterations >= max_iterations) return out;
    v[0] = r / beta;
    g.setZero();
    g[0] = beta;
    int j = 0;
    for (; j < restart && out.iterations < max_iterations; ++j) {
      m(v[j], z);
      a(z, w);
      ++out.iterations;
      // Modified Gram–Schmidt.
      for (int i = 0; i <= j; ++i) {
        h(i, j) = v[i].dot(w);
        w -= h(i, j) * v[i];
      }
      h(j + 1, j) = w.norm();
      v[j + 1] = h(j + 1, j) > 0.0 ? VectorXd(w / h(j + 1, j)) : VectorXd::Zero(n);
      // Givens rotations.
      for (int i = 0; i < j; ++i) {
        const double t = cs[i] * h(i, j) + sn[i] * h(i + 1, j);
        h(i + 1, j) = -sn[i] * h(i, j) + cs[i] * h(i + 1, j);
        h(i, j) = t;
      }
      const double d = std::hypot(h(j, j), h(j + 1, j));
      cs[j] = d > 0.0 ? h(j, j) / d : 1.0;
      sn[j] = d > 0.0 ? h(j + 1, j) / d : 0.0;
      h(j, j) = d;
      h(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      if (std::abs(g[j + 1]) <= 0.5 * tol * bn || h(j, j) == 0.0) {
        ++j;
        break;
      }
    }
    // x += M⁻¹ V y, H y = g (upper triangular j × j).
    const VectorXd y = h.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
    VectorXd vy = VectorXd::Zero(n);
    for (int i = 0; i < j; ++i) vy += y[i] * v[i];
    m(vy, z);
    x += z;
  }
}

}  // namespace squirmers::hydrodynamics
