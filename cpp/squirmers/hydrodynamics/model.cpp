#include "squirmers/hydrodynamics/model.hpp"

#include <chrono>
#include <cmath>

#include "squirmers/core/errors.hpp"
#include "squirmers/hydrodynamics/lubrication/lubrication_model.hpp"
#include "squirmers/hydrodynamics/matrix_free/matrix_free_model.hpp"
#include "squirmers/hydrodynamics/pairwise/pairwise_model.hpp"
#include "squirmers/hydrodynamics/stokesian/stokesian_model.hpp"

namespace squirmers::hydrodynamics {

namespace {
// What bounds the pair cutoffs (box::Domain::max_cutoff).
constexpr const char* kBoxBound =
    " (the box's largest pair cutoff: L/2 in the Lees-Edwards cube, 0.47 L or less in the "
    "Kraynik-Reinelt box)";
}  // namespace

void ModelSpec::validate(double max_cutoff) const {
  // max_cutoff NaN: L unknown here (make_model), so only cutoff > 2 is checked; a NaN cutoff fails.
  if (!(std::isinf(cutoff) && cutoff > 0) && !(cutoff > 2.0 && !(cutoff > max_cutoff)))
    throw std::invalid_argument(core::concat("cutoff must lie in (2, ", max_cutoff,
                                             "] or be inf, got ", cutoff, kBoxBound));
  core::require_in("solver_tol", solver_tol, 1e-16, 1e-2);
  core::require_greater("r_lub", r_lub, 2.0);
  core::require_in("ewald_tol", ewald_tol, 1e-11, 1e-2);
  if (kind != ModelKind::Stokesian && solver == SolverKind::MatrixFree)
    throw std::invalid_argument(core::concat("solver 'matrix-free' applies to hydrodynamics 'stokesian' only, got '",
                                             core::name(kind), "'"));
  if (kind == ModelKind::Pairwise) {
    if ((solver == SolverKind::Sparse || solver == SolverKind::Iterative) && std::isinf(cutoff))
      throw std::invalid_argument(core::concat("solver '", core::name(solver),
                                               "' needs a finite cutoff or hydrodynamics 'lubrication'"));
    return;
  }
  if (!std::isinf(cutoff))
    throw std::invalid_argument(core::concat("cutoff applies to hydrodynamics 'pairwise' only (",
                                             core::name(kind), " uses r_lub); got cutoff = ", cutoff));
  if (r_lub > max_cutoff)
    throw std::invalid_argument(core::concat("r_lub must lie in (2, ", max_cutoff, "], got ", r_lub,
                                             kBoxBound, "; a small box: set r_lub within it, or "
                                             "hydrodynamics = 'pairwise'"));
  if (kind == ModelKind::Stokesian && solver == SolverKind::MatrixFree && std::isinf(max_cutoff))
    throw std::invalid_argument("solver 'matrix-free' needs a periodic domain (the unbounded fluid: 'dense')");
  if (kind == ModelKind::Stokesian && solver != SolverKind::Auto && solver != SolverKind::Dense &&
      solver != SolverKind::MatrixFree)
    throw std::invalid_argument(core::concat("hydrodynamics 'stokesian' needs solver 'auto' or 'dense', got '",
                                             core::name(solver), "' ('matrix-free' too in a periodic domain)"));
}

void Model::list_pairs(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) {
  const auto t0 = std::chrono::steady_clock::now();
  n_ = static_cast<int>(x.rows());
  if (e.rows() != n_)
    throw std::invalid_argument(core::concat("orientations must have shape (", n_, ", 3), got (",
                                             e.rows(), ", 3)"));
  pairs_ = box::find_pairs(lattice, x, pair_range());
  min_gap_ = std::numeric_limits<double>::infinity();
  for (const auto& p : pairs_) {
    if (!(p.r > 2.0)) throw core::OverlapError(p.i, p.j, p.r - 2.0);
    min_gap_ = std::min(min_gap_, p.r - 2.0);
  }
  x_ = x;
  e_ = e;
  lattice_ = lattice;
  ++timings_.updates;
  timings_.pairs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void add_far_source_dipoles(const box::Lattice& lattice, box::ConstRefX3 x, box::ConstRefX3 e,
                            const box::PairList& listed, double listed_range, double r_lub,
                            double B1, Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) {
  const double range = std::min(kSourceDipoleRange, lattice.max_cutoff());
  if (listed_range >= range) {
    forcing::add_source_dipoles(e, listed, r_lub, B1, fl, stresslet);
    return;
  }
  const box::PairList far = box::find_pairs(lattice, x, range);
  forcing::add_source_dipoles(e, far, r_lub, B1, fl, stresslet);
}

std::unique_ptr<Model> make_model(const ModelSpec& spec, ResistanceFunctions exact) {
  spec.validate();
  switch (spec.kind) {
    case ModelKind::Pairwise: return std::make_unique<PairwiseModel>(spec, std::move(exact));
    case ModelKind::Lubrication: return std::make_unique<LubricationModel>(spec, std::move(exact));
    case ModelKind::Stokesian:
      if (spec.solver == SolverKind::MatrixFree) return std::make_unique<MatrixFreeModel>(spec, std::move(exact));
      return std::make_unique<StokesianModel>(spec, std::move(exact));
  }
  throw std::invalid_argument("hydrodynamics must be pairwise, stokesian or lubrication");
}

}  // namespace squirmers::hydrodynamics
