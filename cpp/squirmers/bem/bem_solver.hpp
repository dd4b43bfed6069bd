// Stokes boundary element solver for one sphere or two equal spheres (radius a = 1,
// viscosity μ = 1), squirming.md §4. Direct (single + double layer) formulation for the
// exterior flow, collocated at the nodes of curved quadratic elements (element.hpp): for x0
// on a surface, the traction f = σ·n unknown (n into the fluid), the surface velocity u given,
//     ½ u(x0) = −(1/8π) ∫ G(x0, x)·f(x) dS + (1/8π) PV∫ u(x)·K(x0, x) dS      (all surfaces),
// singularity-subtracted to the collocation system
//     Σ_j S_ij f_j = Σ_j D_ij u_j − 8π u_i,   D_ii includes −∫_all K(x_i, x) dS,
// with a rank-one deflation of the single layer's null vector f ∝ n. Two spheres: sphere 2's
// mesh mirrors sphere 1's, so the system splits into two half-size LU factorisations.
// One factorisation serves any number of right-hand sides (solve()).
// The subtraction, the deflation, the mirror split and why: docs/bem.md, "Method (and why)".
#pragma once

#include <Eigen/LU>
#include <memory>
#include <vector>

#include "squirmers/bem/element_integrals.hpp"
#include "squirmers/bem/sphere_mesh.hpp"

namespace squirmers::bem {

// Force, torque and stresslet (paper eq. 1.3) of one sphere, moments about its centre,
// in units μ = a = 1 times the velocity scale of the boundary data.
struct Moments {
  core::Vec3 force = core::Vec3::Zero();   // ∫ f dS
  core::Vec3 torque = core::Vec3::Zero();  // ∫ (x − c) × f dS
  core::Mat3 stresslet = core::Mat3::Zero();           // traction part + velocity part
  core::Mat3 stresslet_traction = core::Mat3::Zero();  // ∫ ½[(x−c)f + f(x−c)] − ⅓(x−c)·f I
  core::Mat3 stresslet_velocity = core::Mat3::Zero();  // −∫ (u n + n u) dS
};

struct Solution {
  std::vector<core::RowMatX3> traction;  // per sphere, (N, 3) nodal tractions f = σ·n
  std::vector<Moments> moments;          // per sphere
};

class BemSolver {
 public:
  // One sphere of radius 1 at `centre`, uniform mesh of the given level (sphere_mesh.hpp).
  BemSolver(int level, const core::Vec3& centre, const QuadratureSettings& q = {});
  // Two spheres of radius 1 at c1, c2 (gap |c2 − c1| − 2 > 0); sphere 1's mesh is graded
  // towards sphere 2 with `grading`, sphere 2's is its mirror image.
  BemSolver(int level, const core::Vec3& c1, const core::Vec3& c2, const Grading& grading,
            const QuadratureSettings& q = {});
  ~BemSolver();
  BemSolver(BemSolver&&) noexcept;

  int num_spheres() const { return static_cast<int>(meshes_.size()); }
  const SphereMesh& mesh(int alpha) const;
  int num_nodes() const { return meshes_[0].num_nodes(); }       // per sphere
  int num_unknowns() const { return 3 * num_nodes() * num_spheres(); }
  double assembly_seconds() const { return t_assembly_; }
  double factor_seconds() const { return t_factor_; }
  // Bytes held by the assembled and factorised matrices.
  double matrix_bytes() const;

  // Surface velocities at the mesh nodes, (N, 3) per sphere (one argument for a one-sphere
  // solver, two for a pair); returns tractions and moments. The velocity is interpolated
  // quadratically between nodes, like the traction.
  Solution solve(core::ConstMapX3 u1) const;
  Solution solve(core::ConstMapX3 u1, core::ConstMapX3 u2) const;
  Solution solve(const core::RowMatX3& u1) const { return solve(cmap(u1)); }
  Solution solve(const core::RowMatX3& u1, const core::RowMatX3& u2) const {
    return solve(cmap(u1), cmap(u2));
  }

  // Moments of sphere α from nodal traction f and velocity u, (N, 3) each.
  Moments moments(int alpha, const core::RowMatX3& f, core::ConstMapX3 u) const;

 private:
  static core::ConstMapX3 cmap(const core::RowMatX3& a) { return {a.data(), a.rows(), 3}; }
  void check_velocity(const char* name, const core::ConstMapX3& u) const;
  void assemble(const QuadratureSettings& q);
  std::vector<SphereMesh> meshes_;
  core::Mat3 mirror_ = core::Mat3::Identity();
  // Per sphere: w_j = ∫ N_j dS (N) and wx_j = ∫ N_j (x − c) dS (N, 3).
  std::vector<Eigen::VectorXd> w_;
  std::vector<core::RowMatX3> wx_;
  Eigen::MatrixXd d11_, de_;  // double layer: own block, partner block times M (3N × 3N)
  Eigen::MatrixXd sp_, sm_;   // single layer A + C and A − C, factorised in place
  std::unique_ptr<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>> lup_, lum_;
  double t_assembly_ = 0.0, t_factor_ = 0.0;
};

}  // namespace squirmers::bem
