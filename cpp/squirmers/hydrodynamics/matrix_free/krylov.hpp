// Krylov solvers of the matrix-free Stokesian model (matrix_free_model.hpp), on operators
// given as functions y = A·x: preconditioned conjugate gradients (symmetric positive definite
// A and preconditioner) and restarted GMRES with right preconditioning (any nonsingular A;
// Saad & Schultz 1986; Saad 2003 §9.3.2), which minimises the true residual ‖b − A x‖ over
// each Krylov space, so its stopping test is on the unpreconditioned residual.
#pragma once

#include <Eigen/Dense>
#include <functional>

namespace squirmers::hydrodynamics {

using LinearOperator = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;

struct KrylovResult {
  int iterations = 0;       // operator applications (A) in the iteration proper
  double residual = 0.0;    // ‖b − A x‖ / ‖b‖ at return (true residual)
  bool converged = false;
};

// x (initial guess on entry, size of b or empty for 0) ↦ solution of A x = b with
// ‖b − A x‖ ≤ tol ‖b‖, at most max_iterations applications of A and of the
// preconditioner m (z = M⁻¹ r).
KrylovResult conjugate_gradient(const LinearOperator& a, const LinearOperator& m,
                                const Eigen::VectorXd& b, Eigen::VectorXd& x, double tol,
                                int max_iterations);

// The same for GMRES(restart) with right preconditioning: A M⁻¹ y = b, x = M⁻¹ y.
KrylovResult gmres(const LinearOperator& a, const LinearOperator& m, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x, double tol, int max_iterations, int restart);

}  // namespace squirmers::hydrodynamics
