// Fast Stokesian dynamics (Fiore & Swan 2019, J. Fluid Mech. 878, 544): the stokesian model's
// grand resistance (stokesian/stokesian_model.hpp, near_pairs.hpp)
//     R_grand = (M∞)⁻¹ + Σ_{r < r_lub} (R2B − R2B∞),
// with M∞ never formed: applied in O(N log N) by EwaldOperator (ewald_operator.hpp), the near
// pairs' R2B − R2B∞ held as sparse blocks. Scene: hydrodynamics "stokesian", solver
// "matrix-free" (periodic lattice only); the dense StokesianModel's physics to the solver and
// Ewald tolerances (tested). Units a = μ = 1.
// The force balance R·U* = b is solved as a saddle point in (λ, U*), λ = (M∞)⁻¹ (U*, 0)
// (17N unknowns), by GMRES with a block lower-triangular preconditioner (M_near, Ŝ); the other
// products with (M∞)⁻¹ by CG on M∞. Stopping: relative residual solver_tol, the stress
// min(solver_tol, kMatrixFreeExactTol); core::SimulationError past kMatrixFreeMaxIterations.
// The saddle point, the preconditioner and the measurements: docs/matrix_free.md, "The mixed
// problem".
#pragma once

#include <Eigen/SparseCholesky>
#include <map>
#include <optional>

#include "squirmers/hydrodynamics/matrix_free/ewald_operator.hpp"
#include "squirmers/hydrodynamics/matrix_free/krylov.hpp"
#include "squirmers/hydrodynamics/model.hpp"
#include "squirmers/hydrodynamics/near_pairs.hpp"

namespace squirmers::hydrodynamics {

inline constexpr int kMatrixFreeMaxIterations = 1000;
inline constexpr int kMatrixFreeRestart = 100;   // GMRES restart length
inline constexpr double kMatrixFreeExactTol = 1e-10;
// The CG preconditioner of M∞: its self blocks and the real-space blocks of pairs closer than
// this (centre distance; measured: docs/matrix_free.md, "The mixed problem").
inline constexpr double kMatrixFreeNearMobilityRange = 3.0;
// Long-wave modes added to M_near (below): every wave vector shorter than this many times the
// shortest reciprocal lattice vector (the 13 of a cube's first three shells, 52 columns).
inline constexpr double kMatrixFreeCollectiveShells = 3.0;
// The pairs of L kept in Ŝ (centre distance; L itself keeps every pair to r_lub; measured at
// N = 2048, c = 0.1: docs/matrix_free.md, "The mixed problem").
inline constexpr double kMatrixFreeNearResistanceRange = 2.5;

class MatrixFreeModel final : public Model {
 public:
  MatrixFreeModel(const ModelSpec& spec, ResistanceFunctions exact);

  // Periodic lattices only (std::invalid_argument otherwise).
  void update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) override;
  double pair_range() const override { return r_lub_; }
  void add_strain_force(const Vec5& e, Eigen::Ref<Eigen::VectorXd> fl) const override;
  void add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                     Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const override;
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& u, bool exact = false) override;
  void strain_stresslet(const Vec5& e, RowMatX5& s) const override;
  void velocity_stresslets(const Eigen::MatrixXd& u, std::vector<RowMatX5>& s) const override;

  // (M∞)⁻¹ v and R_grand·v (11N layout), by a far-field solve (tests, benchmarks).
  Eigen::VectorXd far_inverse(const Eigen::VectorXd& v) const;
  Eigen::VectorXd grand_times(const Eigen::VectorXd& v) const { return far_inverse(v) + near_times(v); }
  const EwaldOperator& far_operator() const { return far_; }
  // Iterations of the last saddle-point solve (its first column) and of the last M∞ solve.
  int last_saddle_iterations() const { return last_saddle_; }
  int last_far_iterations() const { return last_far_; }
  // Bytes held by the far-field operator, the near blocks and the preconditioners' factors.
  long memory() const;

 private:
  // λ = (M∞)⁻¹ v (11N) by preconditioned CG from the initial guess in x0 (updated).
  Eigen::VectorXd far_solve(const Eigen::VectorXd& v, Eigen::VectorXd& x0, double tol, const char* what) const;
  // Σ_near (R2B − R2B∞)·v (11N layout).
  Eigen::VectorXd near_times(const Eigen::VectorXd& v) const;
  // (M∞)⁻¹ (0, E) of this update to relative residual tol (cached).
  const Eigen::VectorXd& strain_response(const Vec5& e, double tol) const;
  // M̃⁻¹ v block by block and M_near⁻¹ v (11N).
  Eigen::VectorXd self_inverse(const Eigen::VectorXd& v) const;
  Eigen::VectorXd near_mobility_inverse(const Eigen::VectorXd& v) const;

  ResistanceFunctions exact_;
  double r_lub_, tol_;
  mutable EwaldOperator far_;
  mutable NearPairs near_pairs_;  // far blocks added on demand (squirming with pairs)
  Eigen::SparseMatrix<double> l_;                                   // L (6N × 6N)
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> schur_;  // Ŝ
  Eigen::LLT<Mat11> self_llt_;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> near_far_;  // near part of M∞
  bool near_far_ok_ = false;
  // The long-wave Stokeslet modes U (11N × m, force rows) with weights D: M_near + U D Uᵀ,
  // inverted by Woodbury: A⁻¹U (A = M_near) and the factor of D⁻¹ + Uᵀ A⁻¹ U.
  Eigen::MatrixXd wave_modes_, wave_modes_solved_;
  Eigen::LLT<Eigen::MatrixXd> capacitance_;
  void build_collective_modes(box::ConstRefX3 x, const box::Lattice& lattice);
  double m0_ = 1.0;
  // Caches of this update and warm starts from the last.
  struct Cached {
    Vec5 e;                  // the strain (strain response)
    double tol;              // the residual it was solved to
    Eigen::VectorXd lambda;  // (M∞)⁻¹ v
  };
  mutable std::optional<Cached> strain_;
  mutable std::map<std::pair<double, double>, Cached> squirm_;  // by (B1, B2)
  mutable Eigen::VectorXd warm_strain_, warm_squirm_, warm_other_;
  std::vector<Eigen::VectorXd> warm_saddle_;                        // per column: (λ, U*)
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> solved_;  // (U*, λ) of this update
  int last_saddle_ = 0;
  mutable int last_far_ = 0;
};

}  // namespace squirmers::hydrodynamics
