#include "squirmers/hydrodynamics/stokesian/stokesian_model.hpp"

#include <chrono>
#include <utility>

#include <cmath>

#include "squirmers/core/stopwatch.hpp"

namespace squirmers::hydrodynamics {

using core::seconds_since;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
constexpr int K = kGrand;
}  // namespace

StokesianModel::StokesianModel(const ModelSpec& spec, ResistanceFunctions exact)
    : Model(spec.factorisation),
      exact_(std::move(exact)),
      r_lub_(spec.r_lub),
      range_(spec.r_lub),
      ewald_tol_(spec.ewald_tol) {
  if (!exact_) throw std::invalid_argument("resistance functions must not be empty");
}

void StokesianModel::update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) {
  range_ = lattice.periodic() ? r_lub_ : box::kNoCutoff;
  list_pairs(x, e, lattice);
  // The Ewald plan depends on ξ only, i.e. on the lattice volume (fixed by the flow).
  if (lattice.periodic()) {
    const double xi = kFastEwaldXiSide / std::cbrt(lattice.volume());
    if (!plan_ || plan_->xi() != xi) plan_.emplace(xi, ewald_tol_);
  }
  x_ = x;
  lattice_ = lattice;
  far_.reset();
  near_pairs_.reset();
  lu_.reset();
}

const FarFieldResistance& StokesianModel::far() const {
  if (!far_) {
    const auto t0 = std::chrono::steady_clock::now();
    MatrixXd m;
    if (lattice_.periodic())
      FastEwald(*plan_, lattice_.rows()).assemble(x_, m);
    else
      assemble_far_mobility(n_, pairs_, m);
    far_.emplace(n_, m);
    timings_.assembly += seconds_since(t0);
  }
  return *far_;
}

const NearPairs& StokesianModel::near_pairs() const {
  if (!near_pairs_) {
    const auto t0 = std::chrono::steady_clock::now();
    near_pairs_ = make_near_pairs(pairs_, r_lub_, &exact_);
    timings_.assembly += seconds_since(t0);
  }
  return *near_pairs_;
}

void StokesianModel::add_strain_force(const Vec5& e, Eigen::Ref<VectorXd> fl) const {
  // Φ:E = R_ue·E (the grand input is −E: R·U* = F + R_ue·E).
  VectorXd e_stack(5 * n_);
  for (int k = 0; k < n_; ++k) e_stack.segment<5>(5 * k) = e;
  fl += far().ue_times(e_stack);
  const NearPairs& nb = near_pairs();
  for (size_t k = 0; k < nb.pairs.size(); ++k) {
    const auto& p = nb.pairs[k];
    const Mat22& b = nb.delta[k];
    const int idx[2] = {p.i, p.j};
    for (int a = 0; a < 2; ++a)
      fl.segment<6>(6 * idx[a]) += (b.block<6, 5>(K * a, 6) + b.block<6, 5>(K * a, K + 6)) * e;
  }
}

void StokesianModel::add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                                   Eigen::Ref<VectorXd> fl, RowMatX5* stresslet) const {
  near_pairs();
  add_near_blocks(*near_pairs_, squirming.uses_pairs(), true);
  hydrodynamics::add_squirming(&far(), *near_pairs_, squirming, e_, B1, B2, fl, stresslet);
  if (squirming.uses_pairs())  // the solitary model has no squirming interactions
    add_far_source_dipoles(lattice_, x_, e_, pairs_, range_, r_lub_, B1, fl, stresslet);
}

void StokesianModel::solve(const MatrixXd& b, MatrixXd& u, bool) {
  const FarFieldResistance& f = far();
  const NearPairs& nb = near_pairs();
  auto t0 = std::chrono::steady_clock::now();
  if (!lu_) {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(144 * nb.pairs.size());
    for (size_t k = 0; k < nb.pairs.size(); ++k) {
      const auto& p = nb.pairs[k];
      const int idx[2] = {p.i, p.j};
      for (int a = 0; a < 2; ++a)
        for (int c = 0; c < 2; ++c)
          for (int col = 0; col < 6; ++col)
            for (int row = 0; row < 6; ++row)
              t.emplace_back(6 * idx[a] + row, 6 * idx[c] + col, nb.delta[k](K * a + row, K * c + col));
    }
    l_.resize(6 * n_, 6 * n_);
    l_.setFromTriplets(t.begin(), t.end());
    MatrixXd a = f.schur() * l_;
    a.diagonal().array() += 1.0;
    lu_.emplace(a);
  }
  u.resize(b.rows(), b.cols());
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    const VectorXd rhs = b.col(c);
    VectorXd y = lu_->solve(f.schur() * rhs);
    // Refinement: residual of (S⁻¹ + L) y = rhs.
    const VectorXd res = rhs - f.uu_times(y) - l_ * y;
    y += lu_->solve(f.schur() * res);
    u.col(c) = y;
  }
  timings_.solve += seconds_since(t0);
}

VectorXd StokesianModel::grand_times(const VectorXd& v) const {
  VectorXd g = far().apply(v);
  const NearPairs& nb = near_pairs();
  for (size_t k = 0; k < nb.pairs.size(); ++k) {
    const auto& p = nb.pairs[k];
    Eigen::Matrix<double, 2 * K, 1> vp;
    vp << v.segment<K>(K * p.i), v.segment<K>(K * p.j);
    const Eigen::Matrix<double, 2 * K, 1> w = nb.delta[k] * vp;
    g.segment<K>(K * p.i) += w.head<K>();
    g.segment<K>(K * p.j) += w.tail<K>();
  }
  return g;
}

void StokesianModel::strain_stresslet(const Vec5& e, RowMatX5& s) const {
  // R_grand·(0, E): its strain rows are −(−R_SE:E) = R_SE:E (held spheres in the strain E).
  VectorXd v = VectorXd::Zero(K * n_);
  for (int k = 0; k < n_; ++k) v.segment<5>(K * k + 6) = e;
  const VectorXd g = grand_times(v);
  s.resize(n_, 5);
  for (int k = 0; k < n_; ++k) s.row(k) = g.segment<5>(K * k + 6).transpose();
}

void StokesianModel::velocity_stresslets(const MatrixXd& u, std::vector<RowMatX5>& s) const {
  // R_grand·(U, 0): its strain rows are −S = R_SU·U.
  s.assign(u.cols(), RowMatX5::Zero(n_, 5));
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    VectorXd v = VectorXd::Zero(K * n_);
    for (int k = 0; k < n_; ++k) v.segment<6>(K * k) = u.block<6, 1>(6 * k, c);
    const VectorXd g = grand_times(v);
    for (int k = 0; k < n_; ++k) s[c].row(k) = -g.segment<5>(K * k + 6).transpose();
  }
}

}  // namespace squirmers::hydrodynamics
