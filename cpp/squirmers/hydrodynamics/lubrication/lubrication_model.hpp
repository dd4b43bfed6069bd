// Fast lubrication dynamics (Banchio & Brady 2003; Kumar & Higdon 2010): the isolated spheres
// plus, for every pair closer than r_lub, the exact pair minus its far-field part,
//     R_grand = isolated spheres + Σ_{r < r_lub} (R2B − R2B∞)      (near_pairs.hpp),
// assembled pairwise like the paper's model (pairwise/pairwise_model.hpp) from the pair
// scalars R2B − R2B∞ + isolated. Positive definite (docs/dynamics.md), sparse: the model
// for large N without a far field (Appendix B k = 2.2 instead of 5). Squirming with the near
// pairs' correction of near_pairs.hpp. Solver Auto: sparse Cholesky.
#pragma once

#include "squirmers/hydrodynamics/near_pairs.hpp"
#include "squirmers/hydrodynamics/pairwise/pairwise_model.hpp"

namespace squirmers::hydrodynamics {

class LubricationModel final : public PairwiseModel {
 public:
  // spec.r_lub: the near-pair range; `exact`: the exact two-sphere functions.
  LubricationModel(const ModelSpec& spec, ResistanceFunctions exact);

  void add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                     Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const override;

 private:
  void evaluate_scalars(std::vector<ResistanceScalars>& out) const override;
  const NearPairs& near_pairs() const;
  mutable NearPairs near_pairs_;  // of the last update (built with the scalars)
};

}  // namespace squirmers::hydrodynamics
