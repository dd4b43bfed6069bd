// The periodic FTS far-field mobility M∞ of far_field/fast_ewald.hpp (the same Hasimoto-split
// Ewald sum, k = 0 term and self block) as an operator v ↦ M∞·v in O(N log N), never formed:
// the matrix-free far field of fast Stokesian dynamics (Fiore & Swan 2019, J. Fluid Mech. 878,
// 544, §3). Units a = μ = 1; vectors in the 11N layout of far_field_mobility.hpp (particle k
// at 11k: F, L, D ↦ U, Ω, −E).
//
//   M∞·v = Σ_i [M_ii − T_k(0)] v_i                    self, minus the grid's own k-sum at 0
//        + Σ_{pairs r < r_cut} real-space blocks       sparse, 11 × 11 per pair
//        + wave space                                  spectral Ewald (spectral_ewald.hpp)
// Splitting ξ = kMatrixFreeXiDensity n^{1/3} (n = N/V); the tolerance (relative, as ewald_tol)
// half to fast_ewald_cutoffs, half to the Gaussian gridding (kMatrixFree* below).
// Why that ξ, the images in small cells and the measured gridding: docs/matrix_free.md,
// "Far field: M∞·v in O(N log N)".
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <optional>
#include <vector>

#include "squirmers/box/lattice.hpp"
#include "squirmers/box/neighbours.hpp"
#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"
#include "squirmers/hydrodynamics/matrix_free/spectral_ewald.hpp"

namespace squirmers::hydrodynamics {

// ξ = kMatrixFreeXiDensity · n^{1/3} (measured optimum, docs/matrix_free.md "Cost").
inline constexpr double kMatrixFreeXiDensity = 1.1;

// Gaussian gridding for a relative tolerance (measured, docs/matrix_free.md "Accuracy"): the
// width s/h (h the mean grid spacing) and the truncation m_s (in s) for which the aliasing and
// the truncation error are each a quarter of the tolerance.
struct Gridding {
  double width, shape, oversampling;
};
Gridding matrix_free_gridding(double tolerance);

class EwaldOperator {
 public:
  // tolerance in [1e-11, 1e-2] (relative, as ewald_tol).
  explicit EwaldOperator(double tolerance);

  // Plan for positions x (N × 3, any images) in the periodic lattice: choose ξ (once per
  // lattice volume and N), list the real-space pairs and their blocks, the Gaussian weights.
  void update(box::ConstRefX3 x, const box::Lattice& lattice);
  // y = M∞ · v (11N).
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& y);

  // The diagonal block M_ii of M∞ (the same for every particle).
  const Mat11& self_block() const { return self_; }
  double xi() const { return xi_; }
  double real_cutoff() const { return cut_.r_cut; }
  double reciprocal_cutoff() const { return cut_.k_cut; }
  long real_pairs() const { return static_cast<long>(pairs_.size()); }
  // The self blocks and the real-space blocks of the pairs closer than r_max (minimum
  // image), as the lower triangle of a sparse 11N × 11N matrix: the near part of M∞.
  Eigen::SparseMatrix<double> near_part(double r_max) const;
  const SpectralEwald& wave() const { return *wave_; }
  // Bytes held (pair blocks, grid, weights).
  long memory() const;
  // Seconds in the last update's parts and accumulated in apply's (real, wave).
  struct Seconds { double plan = 0, real = 0, wave = 0; long applies = 0; };
  const Seconds& seconds() const { return seconds_; }

 private:
  double tol_, xi_ = 0.0, volume_ = 0.0;
  int n_ = 0;
  EwaldCutoffs cut_{};
  std::unique_ptr<FastEwaldPlan> real_plan_;  // ξ, r_cut, no wave vectors
  Mat11 self_, self_real_;                    // M_ii and M_ii − Σ_k T(k)
  std::vector<std::pair<int, int>> pairs_;    // i < j, r < r_cut
  std::vector<double> distance_;              // their minimum-image distances
  std::vector<Mat11, Eigen::aligned_allocator<Mat11>> blocks_;  // M(i, j) real space
  std::optional<SpectralEwald> wave_;
  Seconds seconds_;
};

}  // namespace squirmers::hydrodynamics
