#include "squirmers/hydrodynamics/matrix_free/ewald_operator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "squirmers/core/errors.hpp"
#include "squirmers/core/stopwatch.hpp"

namespace squirmers::hydrodynamics {

using core::seconds_since;
using core::Vec3;
using Eigen::VectorXd;

namespace {
// k_cut of the real-space-only plan: no wave vector is that short.
constexpr double kNoWaveVectors = 1e-300;
}  // namespace

Gridding matrix_free_gridding(double tolerance) {
  core::require_in("ewald_tol", tolerance, 1e-11, 1e-2);
  // Measured at N = 64, c = 0.1, δ = 0.3L, the grid at k_cut (docs/matrix_free.md
  // "Accuracy"): aliasing 10^{−4.3 − 10 (s/h − 0.8)}, truncation 0.25 e^{−m_s²/2}.
  const double b = 0.25 * tolerance;
  return {std::max(0.6, 0.8 + (-4.3 - std::log10(b)) / 10.0), std::sqrt(2.0 * std::log(0.25 / b)), 1.0};
}

EwaldOperator::EwaldOperator(double tolerance) : tol_(tolerance) {
  core::require_in("ewald_tol", tolerance, 1e-11, 1e-2);
}

void EwaldOperator::update(box::ConstRefX3 x, const box::Lattice& lattice) {
  if (!lattice.periodic()) throw std::invalid_argument("the matrix-free far field needs a periodic lattice");
  const auto t0 = std::chrono::steady_clock::now();
  n_ = static_cast<int>(x.rows());
  // ξ and the plans depend on N and the volume only (fixed in Lees–Edwards flow).
  if (!real_plan_ || lattice.volume() != volume_) {
    volume_ = lattice.volume();
    xi_ = kMatrixFreeXiDensity * std::cbrt(n_ / volume_);
    // Half the tolerance (at least the table's floor, 1e-11) to fast_ewald_cutoffs.
    cut_ = fast_ewald_cutoffs(xi_, std::max(0.5 * tol_, 1e-11));
    real_plan_ = std::make_unique<FastEwaldPlan>(xi_, EwaldCutoffs{cut_.r_cut, kNoWaveVectors, cut_.table_error});
  }
  // Self blocks: the whole sum's M_ii (reference FastEwald) and its real-space part.
  const FastEwaldPlan full_plan(xi_, cut_);
  self_ = FastEwald(full_plan, lattice.rows()).self();
  const FastEwald real_only(*real_plan_, lattice.rows());
  self_real_ = real_only.self();
  // Real-space blocks M(i, j) (target i, source j, x_i − x_j = −rij). With r_cut ≤ L_min/2
  // each pair has at most one image within r_cut, the minimum image of the cell list, and its
  // block comes from the table as in FastEwald::add_real_space; in a smaller cell (N of a few
  // hundred) every pair takes FastEwald's sum over its images.
  pairs_.clear();
  blocks_.clear();
  distance_.clear();
  if (cut_.r_cut <= lattice.max_cutoff()) {
    const box::PairList pairs = box::find_pairs(lattice, x, cut_.r_cut);
    pairs_.reserve(pairs.size());
    blocks_.reserve(pairs.size());
    RealImages image(1);
    for (const auto& p : pairs) {
      const Vec3 d = -p.rij / p.r;
      image.n = 1;
      image.x[0] = d.x(), image.y[0] = d.y(), image.z[0] = d.z();
      real_plan_->table().eval(p.r, 1.0 / p.r, image.f.data(), image.capacity);
      PairTerms t{};
      add_real_images(image, t.data());
      pairs_.emplace_back(p.i, p.j);
      distance_.push_back(p.r);
      blocks_.push_back(block_from_terms(t.data()));
    }
  } else {
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) {
        pairs_.emplace_back(i, j);
        distance_.push_back(lattice.minimum_image((x.row(j) - x.row(i)).transpose()).norm());
        blocks_.push_back(real_only.pair((x.row(i) - x.row(j)).transpose()));
      }
  }
  // Wave space.
  const EwaldLattice ewald_lattice(lattice.rows());
  const Gridding gridding = matrix_free_gridding(tol_);
  wave_.emplace(xi_, ewald_lattice,
                spectral_ewald_grid(xi_, cut_.k_cut, ewald_lattice, gridding.width, gridding.shape,
                                    gridding.oversampling));
  wave_->set_positions(x);
  seconds_.plan = seconds_since(t0);
}

void EwaldOperator::apply(const VectorXd& v, VectorXd& y) {
  if (v.size() != kGrand * n_)
    throw std::invalid_argument(core::concat("far-field operand must have size 11N = ", kGrand * n_, ", got ", v.size()));
  auto t0 = std::chrono::steady_clock::now();
  y.resize(kGrand * n_);
  for (int i = 0; i < n_; ++i) y.segment<kGrand>(kGrand * i).noalias() = self_real_ * v.segment<kGrand>(kGrand * i);
  for (size_t q = 0; q < pairs_.size(); ++q) {
    const auto [i, j] = pairs_[q];
    y.segment<kGrand>(kGrand * i).noalias() += blocks_[q] * v.segment<kGrand>(kGrand * j);
    y.segment<kGrand>(kGrand * j).noalias() += blocks_[q].transpose() * v.segment<kGrand>(kGrand * i);
  }
  seconds_.real += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  wave_->apply(v, y);
  seconds_.wave += seconds_since(t0);
  ++seconds_.applies;
}

Eigen::SparseMatrix<double> EwaldOperator::near_part(double r_max) const {
  std::vector<Eigen::Triplet<double>> t;
  const auto add = [&t](int r0, int c0, const Mat11& b, bool lower_only) {
    for (int c = 0; c < kGrand; ++c)
      for (int r = lower_only ? c : 0; r < kGrand; ++r) t.emplace_back(r0 + r, c0 + c, b(r, c));
  };
  for (int i = 0; i < n_; ++i) add(kGrand * i, kGrand * i, self_, true);
  for (size_t q = 0; q < pairs_.size(); ++q)
    if (distance_[q] < r_max) add(kGrand * pairs_[q].second, kGrand * pairs_[q].first, blocks_[q].transpose(), false);
  Eigen::SparseMatrix<double> m(kGrand * n_, kGrand * n_);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

long EwaldOperator::memory() const {
  return static_cast<long>(blocks_.size() * (sizeof(Mat11) + sizeof(std::pair<int, int>))) +
         (wave_ ? wave_->memory() : 0);
}

}  // namespace squirmers::hydrodynamics
