#include "squirmers/hydrodynamics/pairwise/pairwise_model.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include "squirmers/core/errors.hpp"
#include "squirmers/core/stopwatch.hpp"
#include "squirmers/hydrodynamics/pair/resistance_assembly.hpp"

namespace squirmers::hydrodynamics {

using core::seconds_since;

namespace {
SolverKind resolve(SolverKind s, double range) {
  if (s != SolverKind::Auto) return s;
  return std::isinf(range) ? SolverKind::Dense : SolverKind::Sparse;
}
}  // namespace

PairwiseModel::PairwiseModel(const ModelSpec& spec, ResistanceFunctions functions)
    : PairwiseModel(spec, std::move(functions), spec.cutoff) {}

PairwiseModel::PairwiseModel(const ModelSpec& spec, ResistanceFunctions functions, double range)
    : Model(spec.factorisation),
      functions_(std::move(functions)),
      range_(range),
      solver_(resolve(spec.solver, range)),
      solver_tol_(spec.solver_tol) {
  if (!functions_) throw std::invalid_argument("resistance functions must not be empty");
  if (std::isinf(range_) && solver_ != SolverKind::Dense)
    throw std::invalid_argument(core::concat("solver '", core::name(solver_),
                                             "' needs a finite pair range (cutoff)"));
}

void PairwiseModel::update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) {
  list_pairs(x, e, lattice);
  have_scalars_ = false;
  factorised_ = false;
  cg_ready_ = false;
}

void PairwiseModel::evaluate_scalars(std::vector<ResistanceScalars>& out) const {
  out = hydrodynamics::evaluate_scalars(pairs_, functions_);
}

const std::vector<ResistanceScalars>& PairwiseModel::scalars() const {
  if (!have_scalars_) {
    const auto t0 = std::chrono::steady_clock::now();
    evaluate_scalars(scalars_);
    have_scalars_ = true;
    timings_.assembly += seconds_since(t0);
  }
  return scalars_;
}

void PairwiseModel::add_strain_force(const Vec5& e, Eigen::Ref<Eigen::VectorXd> fl) const {
  const auto& f = scalars();
  const auto t0 = std::chrono::steady_clock::now();
  fl += assemble_phi_E(n_, pairs_, f, e);
  timings_.assembly += seconds_since(t0);
}

void PairwiseModel::add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                                  Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const {
  squirming.add(e_, pairs_, B1, B2, fl, stresslet);
}

void PairwiseModel::factorise(bool direct) {
  const auto& f = scalars();
  auto t0 = std::chrono::steady_clock::now();
  const SolverKind kind = solver_ == SolverKind::Iterative && direct ? SolverKind::Sparse : solver_;
  if (kind == SolverKind::Dense) {
    Eigen::MatrixXd r;
    assemble_R_dense(n_, pairs_, f, r);
    timings_.assembly += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    factorisation_.factor(r);
    factorised_ = true;
  } else {
    sparse_ = assemble_R_sparse(n_, pairs_, f);
    timings_.assembly += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    if (kind == SolverKind::Sparse) {
      std::vector<std::pair<int, int>> pattern;
      pattern.reserve(pairs_.size());
      for (const auto& p : pairs_) pattern.emplace_back(p.i, p.j);
      const bool changed = pattern != pattern_;
      if (changed) pattern_ = std::move(pattern);
      factorisation_.factor(sparse_, changed);
      factorised_ = true;
    } else {
      cg_.setTolerance(solver_tol_);
      cg_.setMaxIterations(20 * 6 * n_);
      cg_.compute(sparse_);
      if (cg_.info() != Eigen::Success)
        throw core::SimulationError("incomplete Cholesky preconditioner failed");
      cg_ready_ = true;
    }
  }
  timings_.solve += seconds_since(t0);
  timings_.indefinite = factorisation_.indefinite();
}

void PairwiseModel::solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& u, bool exact) {
  const bool iterate = solver_ == SolverKind::Iterative && !exact;
  if (iterate ? !cg_ready_ : !factorised_) factorise(!iterate);
  const auto t0 = std::chrono::steady_clock::now();
  if (!iterate) {
    u = factorisation_.solve(b);
  } else {
    u.resize(b.rows(), b.cols());
    for (Eigen::Index c = 0; c < b.cols(); ++c) {
      // Warm start from the previous solution (the state changes little between evaluations).
      const Eigen::VectorXd rhs = b.col(c);
      const Eigen::VectorXd x = warm_.size() == rhs.size() ? Eigen::VectorXd(cg_.solveWithGuess(rhs, warm_))
                                                           : Eigen::VectorXd(cg_.solve(rhs));
      timings_.iterations += cg_.iterations();
      if (cg_.info() != Eigen::Success)
        throw core::SimulationError(core::concat("conjugate gradients did not reach relative residual ",
                                                 solver_tol_, " in ", cg_.iterations(),
                                                 " iterations (error ", cg_.error(), ")"));
      u.col(c) = x;
      if (b.cols() == 1) warm_ = x;
    }
  }
  timings_.solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void PairwiseModel::strain_stresslet(const Vec5& e, RowMatX5& s) const {
  const auto& f = scalars();
  s.resize(n_, 5);
  for (int k = 0; k < n_; ++k) s.row(k) = (20.0 / 3.0 * M_PI * e).transpose();
  for (size_t k = 0; k < pairs_.size(); ++k) {
    const auto& p = pairs_[k];
    const PairStresslet blk = pair_stresslet(f[k], p.rij / p.r);
    s.row(p.i) += ((blk.se_self + blk.se_cross) * e).transpose();
    s.row(p.j) += ((blk.se_self + blk.se_cross) * e).transpose();
  }
}

void PairwiseModel::velocity_stresslets(const Eigen::MatrixXd& u, std::vector<RowMatX5>& s) const {
  const auto& f = scalars();
  s.assign(u.cols(), RowMatX5::Zero(n_, 5));
  for (size_t k = 0; k < pairs_.size(); ++k) {
    const auto& p = pairs_[k];
    const PairStresslet blk = pair_stresslet(f[k], p.rij / p.r);
    for (Eigen::Index c = 0; c < u.cols(); ++c) {
      const auto ui = u.block<6, 1>(6 * p.i, c), uj = u.block<6, 1>(6 * p.j, c);
      s[c].row(p.i) -= (blk.su_ii * ui + blk.su_ij * uj).transpose();
      s[c].row(p.j) -= (blk.su_ji * ui + blk.su_jj * uj).transpose();
    }
  }
}

}  // namespace squirmers::hydrodynamics
