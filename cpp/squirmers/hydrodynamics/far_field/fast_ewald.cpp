#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"

#include <algorithm>
#include <cmath>

#include "squirmers/hydrodynamics/far_field/ewald_mobility.hpp"
#include "squirmers/core/errors.hpp"

namespace squirmers::hydrodynamics {

using core::Vec3;

namespace {
// The table starts at r = 1 (spheres overlapping by half a radius); closer images take the
// jets.
constexpr double kTableStart = 1.0;
constexpr int kTile = 8;  // particles per tile: the pairs of two tiles form one matrix product

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void validate_cutoffs(const EwaldCutoffs& c) {
  core::require_greater("ewald r_cut", c.r_cut, 1.0);
  core::require_greater("ewald k_cut", c.k_cut, 0.0);
  core::require_greater("ewald table_error", c.table_error, 0.0);
}

// α with c e^{−α²} (1 + 3(αξ)⁴) = bound, by fixed-point iteration on
// α² = ln(c (1 + 3(αξ)⁴)/bound) (the right side grows like ln α: a contraction).
double truncation_alpha(double c, double bound, double xi) {
  double a = std::sqrt(std::log(c / bound));
  for (int it = 0; it < 50; ++it)
    a = std::sqrt(std::log(c * (1.0 + 3.0 * std::pow(a * xi, 4)) / bound));
  return a;
}
}  // namespace

EwaldCutoffs fast_ewald_cutoffs(double xi, double tolerance) {
  core::require_greater("ewald xi", xi, 0.0);
  core::require_in("ewald tolerance", tolerance, 1e-11, 1e-2);
  // Measured (benchmarks/results/fast_ewald.txt §1, docs/ewald.md "Accuracy"): the relative
  // error of the real-space truncation at r_cut = α/ξ stays below 2 e^{−α²}(1 + 3(αξ)⁴), that
  // of the reciprocal truncation at k_cut = 2αξ below e^{−α²}(1 + 3(αξ)⁴) (margins ≥ 1.8 and
  // ≥ 1.4 over c = 0.05–0.3, ξL = 2–3.4, α = 3–5). Budget: 0.5 of the tolerance to real
  // space, 0.45 to reciprocal space, and the table 1e-3 of it per scalar (relative to 1/6π,
  // the largest entry; above the table's rounding floor).
  const double a_r = truncation_alpha(2.0, 0.5 * tolerance, xi);
  const double a_k = truncation_alpha(1.0, 0.45 * tolerance, xi);
  return {a_r / xi, 2.0 * a_k * xi, std::max(1e-3 * tolerance / (6.0 * M_PI), 2e-15)};
}

FastEwaldPlan::FastEwaldPlan(double xi, double tolerance)
    : FastEwaldPlan(xi, fast_ewald_cutoffs(xi, tolerance)) {}

FastEwaldPlan::FastEwaldPlan(double xi, const EwaldCutoffs& cutoffs)
    : xi_(xi),
      cut_((validate_cutoffs(cutoffs), cutoffs)),
      table_(xi, kTableStart, cutoffs.r_cut, cutoffs.table_error),
      long_origin_(operator_block_from_jet(long_range_jet_at_zero(xi), Vec3::Zero())) {}

FastEwald::FastEwald(const FastEwaldPlan& plan, const core::Mat3& lattice_rows)
    : plan_(&plan), lattice_(lattice_rows) {
  const double r_cut = plan.cutoffs().r_cut, k_cut = plan.cutoffs().k_cut, xi = plan.xi();
  std::vector<Vec3> all = lattice_.direct_points(r_cut + lattice_.cell_radius());
  all.insert(all.begin(), Vec3::Zero());
  const double reach = r_cut + lattice_.cell_radius() / kSub;
  sub_start_.assign(1, 0);
  for (int s1 = 0; s1 < kSub; ++s1)
    for (int s2 = 0; s2 < kSub; ++s2)
      for (int s3 = 0; s3 < kSub; ++s3) {
        const Vec3 u = (Vec3(s1, s2, s3) + Vec3::Constant(0.5)) / kSub - Vec3::Constant(0.5);
        const Vec3 centre = lattice_.basis().transpose() * u;
        for (const Vec3& n : all)
          if ((centre + n).norm() < reach) candidates_.push_back(n);
        sub_start_.push_back(static_cast<int>(candidates_.size()));
        max_candidates_ =
            std::max(max_candidates_, sub_start_.back() - sub_start_[sub_start_.size() - 2]);
      }

  // Reciprocal terms, g = φ(k)/(V k²), φ = (1 + k²/4ξ²) e^{−k²/4ξ²} (Hasimoto 1959).
  k_ = lattice_.reciprocal_half_points(k_cut);
  const int nk = static_cast<int>(k_.size());
  even_.resize(nk, kEvenTerms);
  odd_.resize(nk, kOddTerms);
  double even[kEvenTerms], odd[kOddTerms];
  PairTerms at_origin{};
  for (int q = 0; q < nk; ++q) {
    const double k2 = k_[q].squaredNorm(), u = k2 / (4.0 * xi * xi);
    reciprocal_terms(k_[q], (1.0 + u) * std::exp(-u) / (lattice_.volume() * k2), even, odd);
    for (int e = 0; e < kEvenTerms; ++e) {
      even_(q, e) = even[e];
      at_origin[e] += even[e];
    }
    for (int o = 0; o < kOddTerms; ++o) odd_(q, o) = odd[o];
  }
  // Self: the isolated sphere + its own images + the reciprocal sum at 0 − the smooth
  // long-range part at r = 0 (docs/dynamics.md, "Ewald summation (periodic box)").
  RealImages scratch(max_candidates_);
  add_real_space(Vec3::Zero(), Vec3::Zero(), true, scratch, at_origin.data());
  self_ = far_mobility_self() + block_from_terms(at_origin.data()) - plan.long_range_at_origin();
  self_ = 0.5 * (self_ + self_.transpose()).eval();  // symmetric up to rounding
}

void FastEwald::add_real_space(const Vec3& y, const Vec3& u, bool skip_origin, RealImages& im,
                               double* t) const {
  const EwaldRealTable& table = plan_->table();
  const double r_cut = plan_->cutoffs().r_cut, rc2 = r_cut * r_cut;
  int sub = 0;
  for (int a = 0; a < 3; ++a)
    sub = kSub * sub + std::clamp(static_cast<int>((u[a] + 0.5) * kSub), 0, kSub - 1);
  // Candidates, kept (branch-free) when inside the cutoff.
  int n = 0;
  for (int q = sub_start_[sub]; q < sub_start_[sub + 1]; ++q) {
    const Vec3 z = y + candidates_[q];
    im.x[n] = z.x(), im.y[n] = z.y(), im.z[n] = z.z();
    im.r[n] = z.squaredNorm();
    n += (im.r[n] < rc2) & ((im.r[n] > 0.0) | !skip_origin);
  }
  im.n = n;
  for (int i = 0; i < n; ++i) {
    const double r = std::sqrt(im.r[i]), ir = 1.0 / r;
    im.x[i] *= ir, im.y[i] *= ir, im.z[i] *= ir;
    if (r >= table.r_min()) {
      table.eval(r, ir, &im.f[i], im.capacity);
    } else {
      const RadialScalars exact = radial_scalars(screened_jet(plan_->xi(), r), r);
      for (int s = 0; s < kRadialScalars; ++s) im.f[s * im.capacity + i] = exact[s];
    }
  }
  add_real_images(im, t);
}

Mat11 FastEwald::pair(const Vec3& x) const {
  PairTerms t{};
  RealImages scratch(max_candidates_);
  Vec3 u;
  const Vec3 y = lattice_.reduce(x, &u);
  add_real_space(y, u, false, scratch, t.data());
  for (int q = 0; q < reciprocal_vectors(); ++q) {
    const double th = k_[q].dot(x), c = std::cos(th), s = std::sin(th);
    for (int e = 0; e < kEvenTerms; ++e) t[e] += even_(q, e) * c;
    for (int o = 0; o < kOddTerms; ++o) t[kEvenTerms + o] += odd_(q, o) * s;
  }
  return block_from_terms(t.data());
}

void FastEwald::assemble(box::ConstRefX3 x, Eigen::MatrixXd& m) const {
  const int n = static_cast<int>(x.rows()), nk = reciprocal_vectors();
  m.resize(kGrand * n, kGrand * n);
  for (int i = 0; i < n; ++i) m.block<kGrand, kGrand>(kGrand * i, kGrand * i) = self_;
  // Phases e^{ik·x_i} (N × n_k): cos and sin of k·(x_i − x_j) from products.
  RowMatrix c(n, nk), s(n, nk);
  for (int i = 0; i < n; ++i)
    for (int q = 0; q < nk; ++q) {
      const double th = k_[q].dot(x.row(i).transpose());
      c(i, q) = std::cos(th);
      s(i, q) = std::sin(th);
    }
  // Pairs i < j tile by tile (i in tile I, j in tile J ≥ I): one matrix product each, and
  // the blocks written into two compact patches of m.
  RowMatrix cc(kTile * kTile, nk), sc(kTile * kTile, nk), out(kTile * kTile, kPairTerms);
  RealImages scratch(max_candidates_);
  std::vector<std::pair<int, int>> pairs;
  for (int i0 = 0; i0 < n; i0 += kTile)
    for (int j0 = i0; j0 < n; j0 += kTile) {
      pairs.clear();
      for (int i = i0; i < std::min(n, i0 + kTile); ++i)
        for (int j = std::max(i + 1, j0); j < std::min(n, j0 + kTile); ++j)
          pairs.emplace_back(i, j);
      const int np = static_cast<int>(pairs.size());
      if (np == 0) continue;
      for (int p = 0; p < np; ++p) {  // cos and sin of k·(x_i − x_j)
        const auto [i, j] = pairs[p];
        cc.row(p) = c.row(i).array() * c.row(j).array() + s.row(i).array() * s.row(j).array();
        sc.row(p) = s.row(i).array() * c.row(j).array() - c.row(i).array() * s.row(j).array();
      }
      out.topLeftCorner(np, kEvenTerms).noalias() = cc.topRows(np) * even_;
      out.topRightCorner(np, kOddTerms).noalias() = sc.topRows(np) * odd_;
      for (int p = 0; p < np; ++p) {
        const auto [i, j] = pairs[p];
        Vec3 u;
        const Vec3 y = lattice_.reduce((x.row(i) - x.row(j)).transpose(), &u);
        double* t = out.row(p).data();
        add_real_space(y, u, false, scratch, t);
        scatter_pair_terms(t, i, j, m);
      }
    }
}

}  // namespace squirmers::hydrodynamics
