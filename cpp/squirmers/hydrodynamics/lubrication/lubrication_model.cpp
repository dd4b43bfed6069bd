#include "squirmers/hydrodynamics/lubrication/lubrication_model.hpp"

#include <utility>

namespace squirmers::hydrodynamics {

namespace {
ModelSpec sparse_by_default(ModelSpec spec) {
  if (spec.solver == SolverKind::Auto) spec.solver = SolverKind::Sparse;
  return spec;
}
}  // namespace

LubricationModel::LubricationModel(const ModelSpec& spec, ResistanceFunctions exact)
    : PairwiseModel(sparse_by_default(spec), std::move(exact), spec.r_lub) {}

void LubricationModel::evaluate_scalars(std::vector<ResistanceScalars>& out) const {
  // The listed pairs are the near pairs (the pair range is r_lub): their exact and far
  // scalars once, for R and for the squirming.
  near_pairs_ = make_near_pairs(pairs_, pair_range(), &functions(), false, false);
  out.resize(near_pairs_.pairs.size());
  for (size_t k = 0; k < out.size(); ++k) out[k] = near_pairs_.lubrication(k);
}

const NearPairs& LubricationModel::near_pairs() const {
  scalars();  // builds near_pairs_ for this update
  return near_pairs_;
}

void LubricationModel::add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                                     Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const {
  near_pairs();
  add_near_blocks(near_pairs_, squirming.uses_pairs(), !squirming.uses_pairs());
  // No far field: a far squirmer is the isolated sphere with intrinsic velocity V (its source
  // dipole alone, without the Stokeslet it comes with, would not be a better far field).
  hydrodynamics::add_squirming(nullptr, near_pairs_, squirming, e_, B1, B2, fl, stresslet);
}

}  // namespace squirmers::hydrodynamics
