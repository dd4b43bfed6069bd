// The FTS Rotne–Prager far-field grand mobility M∞ of a periodic suspension on a general
// (triclinic) lattice, by Hasimoto-split Ewald summation (Hasimoto 1959; Beenakker 1986,
// J. Chem. Phys. 85, 1581; Brady, Phillips, Lester & Bossis 1988, J. Fluid Mech. 195, 257):
// the same M∞ as EwaldMobility (ewald_mobility.hpp, kept as the reference; same splitting,
// k = 0 term and self block), built fast enough to rebuild every time step. Units a = μ = 1.
// Two objects: FastEwaldPlan (ξ, tolerance), the cutoffs and the real-space table
// (ewald_real_table.hpp), built once per run (the lattice volume is fixed in Lees–Edwards and
// Kraynik–Reinelt flows, so ξ is too); FastEwald (plan, lattice), the lattice-dependent part,
// rebuilt every step (reduced basis, candidate images by sub-cell, reciprocal vectors with
// their 60 block terms, ewald_kernels.hpp, self block). assemble() sums the real-space images
// with the table and the reciprocal sum as two matrix products (cos and sin of k·x_ij).
// The method, the accuracy and cost tables and the defaults: docs/ewald.md.
#pragma once

#include <vector>

#include "squirmers/hydrodynamics/far_field/ewald_kernels.hpp"
#include "squirmers/hydrodynamics/far_field/ewald_lattice.hpp"
#include "squirmers/hydrodynamics/far_field/ewald_real_table.hpp"
#include "squirmers/box/domain.hpp"

namespace squirmers::hydrodynamics {

// Default splitting ξ·V^{1/3} and tolerance (docs/ewald.md "Defaults").
inline constexpr double kFastEwaldXiSide = 2.5;
inline constexpr double kFastEwaldTolerance = 1e-6;

// Cutoffs of the three truncations: real space |x + n| < r_cut, reciprocal |k| < k_cut,
// table error (absolute, per radial scalar).
struct EwaldCutoffs {
  double r_cut, k_cut, table_error;
};

// The cutoffs for which the relative error max|ΔM| / max|M| stays below tolerance
// (measured, docs/ewald.md "Accuracy"). xi ξ > 0 (1/a), tolerance in [1e-11, 1e-2].
EwaldCutoffs fast_ewald_cutoffs(double xi, double tolerance);

class FastEwaldPlan {
 public:
  // xi ξ > 0 (1/a) and tolerance in [1e-11, 1e-2] (relative, max|ΔM| / max|M|).
  explicit FastEwaldPlan(double xi, double tolerance = kFastEwaldTolerance);
  // Explicit cutoffs (r_cut > 1, k_cut > 0, table_error > 0): for studies of the error.
  FastEwaldPlan(double xi, const EwaldCutoffs& cutoffs);

  double xi() const { return xi_; }
  const EwaldCutoffs& cutoffs() const { return cut_; }
  const EwaldRealTable& table() const { return table_; }
  // The smooth long-range block at r = 0 (erf(ξr)/r), subtracted from the self block.
  const Mat11& long_range_at_origin() const { return long_origin_; }

 private:
  double xi_;
  EwaldCutoffs cut_;
  EwaldRealTable table_;
  Mat11 long_origin_;
};

class FastEwald {
 public:
  // plan (must outlive this object); lattice_rows: rows a1, a2, a3 of the lattice basis
  // (lengths in a; e.g. box::Lattice::lees_edwards(L, δ).rows()).
  FastEwald(const FastEwaldPlan& plan, const core::Mat3& lattice_rows);

  // Dense M∞ (11N × 11N, particle k at rows and columns 11k..11k+10 in the layout of
  // far_field_mobility.hpp, both triangles) for positions x (N × 3, any images).
  void assemble(box::ConstRefX3 x, Eigen::MatrixXd& m) const;

  // M(i, j) for x = x_i − x_j not a lattice vector (target i, source j), and M(i, i).
  Mat11 pair(const core::Vec3& x) const;
  const Mat11& self() const { return self_; }

  const EwaldLattice& lattice() const { return lattice_; }
  double real_cutoff() const { return plan_->cutoffs().r_cut; }
  double reciprocal_cutoff() const { return plan_->cutoffs().k_cut; }
  int reciprocal_vectors() const { return static_cast<int>(k_.size()); }  // half space

 private:
  // Adds the real-space images y + n, |y + n| < r_cut (n = 0 skipped when skip_origin), of a
  // separation y reduced with fractional coordinates u to the terms t; scratch has capacity
  // ≥ max_candidates_.
  void add_real_space(const core::Vec3& y, const core::Vec3& u, bool skip_origin,
                      RealImages& scratch, double* t) const;

  // Real-space candidates by sub-cell: the cell is cut into kSub³ parallelepipeds in the
  // fractional coordinates; sub-cell s (centre c, radius ρ = cell radius / kSub) lists the
  // lattice vectors n (0 included) with |c + n| < r_cut + ρ, i.e. every image that can lie
  // within r_cut of a point of it.
  static constexpr int kSub = 4;
  const FastEwaldPlan* plan_;
  EwaldLattice lattice_;
  std::vector<core::Vec3> candidates_;  // sub-cell by sub-cell
  std::vector<int> sub_start_;          // kSub³ + 1 offsets into candidates_
  int max_candidates_ = 0;
  std::vector<core::Vec3> k_;   // half-space reciprocal vectors, 0 < |k| < k_cut
  Eigen::MatrixXd even_, odd_;  // n_k × 42 and n_k × 18 terms (ewald_kernels.hpp)
  Mat11 self_;
};

}  // namespace squirmers::hydrodynamics
