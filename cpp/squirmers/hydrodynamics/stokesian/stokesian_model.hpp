// Stokesian dynamics (Durlofsky, Brady & Bossis 1987; Brady, Phillips, Lester & Bossis 1988):
//     R_grand = (M∞)⁻¹ + Σ_{r < r_lub} (R2B − R2B∞)                       (near_pairs.hpp)
// with M∞ the FTS Rotne–Prager far-field mobility over every pair (far_field/
// far_field_mobility.hpp) or, in a periodic lattice, over every image by Ewald summation
// (far_field/fast_ewald.hpp: its plan built once, for ξ = kFastEwaldXiSide/V^{1/3} and the
// tolerance ewald_tol, the lattice part every update). The most accurate model (Appendices
// A and B, docs/dynamics.md); dense.
// The mixed problem R·U* = rhs, R = S⁻¹ + L (S the Schur complement of M∞ on the strain
// block, far_field_resistance.hpp; L the near pairs' sparse uu blocks of R2B − R2B∞), is
// solved as (I + S·L)·U* = S·rhs: one LU per update, no S⁻¹ and no R_grand formed (the
// method and its cost: docs/dynamics.md, "Hydrodynamic models", "Cost per force-balance solve").
// Pairs listed: those closer than r_lub in a periodic lattice (the Ewald sum needs no list),
// every pair in the unbounded fluid. Built lazily after update(): M∞ and its Schur complement
// on first need, the LU on the first solve.
#pragma once

#include <optional>

#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"
#include "squirmers/hydrodynamics/model.hpp"
#include "squirmers/hydrodynamics/near_pairs.hpp"

namespace squirmers::hydrodynamics {

class StokesianModel final : public Model {
 public:
  StokesianModel(const ModelSpec& spec, ResistanceFunctions exact);

  void update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) override;
  // r_lub in a periodic lattice, ∞ in the unbounded fluid (of the last update; r_lub before).
  double pair_range() const override { return range_; }
  void add_strain_force(const Vec5& e, Eigen::Ref<Eigen::VectorXd> fl) const override;
  void add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                     Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const override;
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& u, bool exact = false) override;
  void strain_stresslet(const Vec5& e, RowMatX5& s) const override;
  void velocity_stresslets(const Eigen::MatrixXd& u, std::vector<RowMatX5>& s) const override;

 private:
  const FarFieldResistance& far() const;  // (M∞)⁻¹ of this update
  const NearPairs& near_pairs() const;   // with the R2B − R2B∞ blocks
  // R_grand·v (11N) for v in the 11N layout (particle k at 11k: (U*, Ω*) then −E).
  Eigen::VectorXd grand_times(const Eigen::VectorXd& v) const;

  ResistanceFunctions exact_;
  double r_lub_, range_, ewald_tol_;
  std::optional<FastEwaldPlan> plan_;  // of the lattice volume of the first periodic update
  mutable std::optional<FarFieldResistance> far_;
  mutable std::optional<NearPairs> near_pairs_;
  std::optional<Eigen::PartialPivLU<Eigen::MatrixXd>> lu_;  // of I + S·L
  Eigen::SparseMatrix<double> l_;                            // L (6N × 6N)
};

}  // namespace squirmers::hydrodynamics
