#include "squirmers/hydrodynamics/matrix_free/matrix_free_model.hpp"

#include <chrono>
#include <limits>
#include <cmath>
#include <utility>

#include "squirmers/core/errors.hpp"
#include "squirmers/core/stopwatch.hpp"

namespace squirmers::hydrodynamics {

using core::seconds_since;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
constexpr int K = kGrand;

// (0, E) in the 11N layout: the strain rows of every particle.
VectorXd strain_vector(int n, const Vec5& e) {
  VectorXd v = VectorXd::Zero(K * n);
  for (int k = 0; k < n; ++k) v.segment<5>(K * k + 6) = e;
  return v;
}
// Velocity part of an 11N vector (6N) and the embedding of a 6N one.
VectorXd velocity_part(const VectorXd& v) {
  const Eigen::Index n = v.size() / K;
  VectorXd u(6 * n);
  for (Eigen::Index k = 0; k < n; ++k) u.segment<6>(6 * k) = v.segment<6>(K * k);
  return u;
}
VectorXd embed_velocity(const VectorXd& u) {
  const Eigen::Index n = u.size() / 6;
  VectorXd v = VectorXd::Zero(K * n);
  for (Eigen::Index k = 0; k < n; ++k) v.segment<6>(K * k) = u.segment<6>(6 * k);
  return v;
}
void require_converged(const KrylovResult& r, const char* what, double tol) {
  if (!r.converged)
    throw core::SimulationError(core::concat(
        "matrix-free stokesian: ", what, " did not converge in ", r.iterations,
        " iterations (relative residual ", r.residual, " > ", tol,
        "); raise solver_tol or ewald_tol, or use solver 'dense'"));
}
}  // namespace

MatrixFreeModel::MatrixFreeModel(const ModelSpec& spec, ResistanceFunctions exact)
    : Model(spec.factorisation),
      exact_(std::move(exact)),
      r_lub_(spec.r_lub),
      tol_(spec.solver_tol),
      far_(spec.ewald_tol) {
  if (!exact_) throw std::invalid_argument("resistance functions must not be empty");
}

void MatrixFreeModel::update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) {
  if (!lattice.periodic())
    throw std::invalid_argument("solver 'matrix-free' needs a periodic domain (use solver 'dense' in the unbounded fluid)");
  list_pairs(x, e, lattice);
  const auto t0 = std::chrono::steady_clock::now();
  far_.update(x, lattice);
  near_pairs_ = make_near_pairs(pairs_, r_lub_, &exact_, false, true);
  // L: the near pairs' uu blocks (6N × 6N, both triangles); Ŝ = L + P M̃⁻¹ Pᵀ (lower).
  const Mat11& self = far_.self_block();
  self_llt_.compute(self);
  if (self_llt_.info() != Eigen::Success)
    throw core::SimulationError("matrix-free stokesian: the self block of M∞ is not positive definite");
  m0_ = self(0, 0);
  const Eigen::Matrix<double, 6, 6> self_resistance = self.inverse().topLeftCorner<6, 6>();
  std::vector<Eigen::Triplet<double>> tl, ts;
  tl.reserve(144 * near_pairs_.pairs.size());
  ts.reserve(72 * near_pairs_.pairs.size() + 21 * n_);
  for (size_t q = 0; q < near_pairs_.pairs.size(); ++q) {
    const auto& p = near_pairs_.pairs[q];
    const int idx[2] = {p.i, p.j};
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c)
        for (int col = 0; col < 6; ++col)
          for (int row = 0; row < 6; ++row) {
            const int r = 6 * idx[a] + row, s = 6 * idx[c] + col;
            const double value = near_pairs_.delta[q](K * a + row, K * c + col);
            tl.emplace_back(r, s, value);
            if (r >= s && p.r < kMatrixFreeNearResistanceRange) ts.emplace_back(r, s, value);
          }
  }
  for (int k = 0; k < n_; ++k)
    for (int col = 0; col < 6; ++col)
      for (int row = col; row < 6; ++row) ts.emplace_back(6 * k + row, 6 * k + col, self_resistance(row, col));
  l_.resize(6 * n_, 6 * n_);
  l_.setFromTriplets(tl.begin(), tl.end());
  Eigen::SparseMatrix<double> s(6 * n_, 6 * n_);
  s.setFromTriplets(ts.begin(), ts.end());
  schur_.compute(s);
  if (schur_.info() != Eigen::Success)
    throw core::SimulationError("matrix-free stokesian: the near-field preconditioner L + P M̃⁻¹ Pᵀ is not positive definite");
  // M_near: sparse Cholesky of the near part of M∞ (M̃ alone if it is not positive definite).
  near_far_.compute(far_.near_part(kMatrixFreeNearMobilityRange));
  near_far_ok_ = near_far_.info() == Eigen::Success;
  build_collective_modes(x, lattice);
  // Caches of the last update become warm starts.
  if (strain_) warm_strain_ = strain_->lambda;
  if (!squirm_.empty()) warm_squirm_ = squirm_.begin()->second.lambda;
  strain_.reset();
  squirm_.clear();
  solved_.clear();
  timings_.assembly += seconds_since(t0);
}

VectorXd MatrixFreeModel::self_inverse(const VectorXd& v) const {
  VectorXd z(v.size());
  for (Eigen::Index k = 0; k < v.size() / K; ++k) z.segment<K>(K * k) = self_llt_.solve(v.segment<K>(K * k));
  return z;
}

void MatrixFreeModel::build_collective_modes(box::ConstRefX3 x, const box::Lattice& lattice) {
  const EwaldLattice el(lattice.rows());
  double shortest = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) shortest = std::min(shortest, el.reciprocal().row(a).norm());
  const std::vector<core::Vec3> ks = el.reciprocal_half_points(kMatrixFreeCollectiveShells * shortest * (1 + 1e-9));
  const int m = 4 * static_cast<int>(ks.size());
  wave_modes_.setZero(K * n_, m);
  VectorXd d(m);
  const double xi = far_.xi();
  for (size_t q = 0; q < ks.size(); ++q) {
    const core::Vec3& k = ks[q];
    const double k2 = k.squaredNorm(), af = 1.0 - k2 / 6.0;
    const double g = 2.0 * (1.0 + k2 / (4 * xi * xi)) * std::exp(-k2 / (4 * xi * xi)) * af * af / (lattice.volume() * k2);
    const core::Vec3 p1 = k.unitOrthogonal(), p2 = k.normalized().cross(p1);
    for (int i = 0; i < n_; ++i) {
      const double th = k.dot(x.row(i).transpose()), c = std::cos(th), s = std::sin(th);
      wave_modes_.block<3, 1>(K * i, 4 * q) = c * p1;
      wave_modes_.block<3, 1>(K * i, 4 * q + 1) = s * p1;
      wave_modes_.block<3, 1>(K * i, 4 * q + 2) = c * p2;
      wave_modes_.block<3, 1>(K * i, 4 * q + 3) = s * p2;
    }
    d.segment<4>(4 * q).setConstant(g);
  }
  wave_modes_solved_.resize(K * n_, m);
  for (int c = 0; c < m; ++c) {
    const VectorXd col = wave_modes_.col(c);
    wave_modes_solved_.col(c) = near_far_ok_ ? VectorXd(near_far_.solve(col)) : self_inverse(col);
  }
  Eigen::MatrixXd cap = wave_modes_.transpose() * wave_modes_solved_;
  cap.diagonal() += d.cwiseInverse();
  capacitance_.compute(cap);
}

VectorXd MatrixFreeModel::near_mobility_inverse(const VectorXd& v) const {
  // (A + U D Uᵀ)⁻¹ v = A⁻¹v − A⁻¹U (D⁻¹ + Uᵀ A⁻¹ U)⁻¹ Uᵀ A⁻¹ v.
  VectorXd z = near_far_ok_ ? VectorXd(near_far_.solve(v)) : self_inverse(v);
  if (wave_modes_.cols() > 0) z -= wave_modes_solved_ * capacitance_.solve(VectorXd(wave_modes_.transpose() * z));
  return z;
}

VectorXd MatrixFreeModel::far_solve(const VectorXd& v, VectorXd& x0, double tol, const char* what) const {
  const auto t0 = std::chrono::steady_clock::now();
  const LinearOperator a = [this](const VectorXd& x, VectorXd& y) { far_.apply(x, y); };
  const LinearOperator m = [this](const VectorXd& r, VectorXd& z) { z = near_mobility_inverse(r); };
  if (x0.size() != v.size()) m(v, x0);
  const KrylovResult r = conjugate_gradient(a, m, v, x0, tol, kMatrixFreeMaxIterations);
  timings_.iterations += r.iterations;
  last_far_ = r.iterations;
  timings_.solve += seconds_since(t0);
  require_converged(r, what, tol);
  return x0;
}

VectorXd MatrixFreeModel::near_times(const VectorXd& v) const {
  VectorXd g = VectorXd::Zero(v.size());
  for (size_t q = 0; q < near_pairs_.pairs.size(); ++q) {
    const auto& p = near_pairs_.pairs[q];
    Eigen::Matrix<double, 2 * K, 1> vp;
    vp << v.segment<K>(K * p.i), v.segment<K>(K * p.j);
    const Eigen::Matrix<double, 2 * K, 1> w = near_pairs_.delta[q] * vp;
    g.segment<K>(K * p.i) += w.head<K>();
    g.segment<K>(K * p.j) += w.tail<K>();
  }
  return g;
}

VectorXd MatrixFreeModel::far_inverse(const VectorXd& v) const {
  VectorXd x0 = warm_other_;
  far_solve(v, x0, std::min(tol_, kMatrixFreeExactTol), "the far-field solve M∞ λ = v");
  warm_other_ = x0;
  return x0;
}

const VectorXd& MatrixFreeModel::strain_response(const Vec5& e, double tol) const {
  if (!strain_ || strain_->e != e || strain_->tol > tol) {
    VectorXd x0 = strain_ && strain_->e == e ? strain_->lambda : warm_strain_;
    far_solve(strain_vector(n_, e), x0, tol, "the far-field strain solve M∞ λ = (0, E)");
    strain_ = Cached{e, tol, x0};
  }
  return strain_->lambda;
}

void MatrixFreeModel::add_strain_force(const Vec5& e, Eigen::Ref<VectorXd> fl) const {
  // Φ:E = ((M∞)⁻¹ (0, E))_u + Σ_near (R2B − R2B∞)_ue E.
  const VectorXd g = strain_response(e, tol_) + near_times(strain_vector(n_, e));
  fl += velocity_part(g);
}

void MatrixFreeModel::add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                                    Eigen::Ref<VectorXd> fl, RowMatX5* stresslet) const {
  // The squirming model and the near pairs as the lubrication model has them (R_far = the
  // isolated spheres), then the far field's (M∞)⁻¹ V minus the isolated part (near_pairs.hpp).
  add_near_blocks(near_pairs_, squirming.uses_pairs(), true);
  hydrodynamics::add_squirming(nullptr, near_pairs_, squirming, e_, B1, B2, fl, stresslet);
  const VectorXd v = squirming_velocity(e_, B1, B2);
  // The force balance's right-hand side at solver_tol, the stress's (stresslet wanted) exact.
  const double tol = stresslet ? std::min(tol_, kMatrixFreeExactTol) : tol_;
  auto it = squirm_.find({B1, B2});
  if (it == squirm_.end() || it->second.tol > tol) {
    VectorXd x0 = it != squirm_.end() ? it->second.lambda : warm_squirm_;
    far_solve(v, x0, tol, "the far-field squirming solve M∞ λ = V");
    it = squirm_.insert_or_assign({B1, B2}, Cached{Vec5::Zero(), tol, x0}).first;
  }
  const Mat11 iso = far_mobility_self().inverse();
  for (int k = 0; k < n_; ++k) {
    const Eigen::Matrix<double, K, 1> g = it->second.lambda.segment<K>(K * k) - iso * v.segment<K>(K * k);
    fl.segment<6>(6 * k) += g.head<6>();
    if (stresslet) stresslet->row(k) += g.tail<5>().transpose();
  }
  if (squirming.uses_pairs())  // the far partners' B1 source dipoles, as in the dense model
    add_far_source_dipoles(lattice_, x_, e_, pairs_, r_lub_, r_lub_, B1, fl, stresslet);
}

void MatrixFreeModel::solve(const MatrixXd& b, MatrixXd& u, bool exact) {
  const auto t0 = std::chrono::steady_clock::now();
  const double tol = exact ? std::min(tol_, kMatrixFreeExactTol) : tol_;
  const Eigen::Index nl = K * n_, nu = 6 * n_;
  // A (λ, U) = ((M λ − Pᵀ U)/m0, P λ + L U); K⁻¹ (r1, r2) = (z1, Ŝ⁻¹(r2 − P z1)), z1 = m0 M_near⁻¹ r1.
  VectorXd ml;
  const LinearOperator a = [&](const VectorXd& x, VectorXd& y) {
    const VectorXd lambda = x.head(nl), vu = x.tail(nu);
    far_.apply(lambda, ml);
    y.resize(nl + nu);
    y.head(nl) = (ml - embed_velocity(vu)) / m0_;
    y.tail(nu) = velocity_part(lambda) + l_ * vu;
  };
  const LinearOperator m = [&](const VectorXd& r, VectorXd& z) {
    z.resize(nl + nu);
    z.head(nl) = m0_ * near_mobility_inverse(r.head(nl));
    z.tail(nu) = schur_.solve(VectorXd(r.tail(nu) - velocity_part(z.head(nl))));
  };
  u.resize(b.rows(), b.cols());
  warm_saddle_.resize(std::max<size_t>(warm_saddle_.size(), b.cols()));
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    VectorXd rhs = VectorXd::Zero(nl + nu);
    rhs.tail(nu) = b.col(c);
    VectorXd& x = warm_saddle_[c];
    if (x.size() != rhs.size()) x.resize(0);
    const KrylovResult r = gmres(a, m, rhs, x, tol, kMatrixFreeMaxIterations, kMatrixFreeRestart);
    timings_.iterations += r.iterations;
    if (c == 0) last_saddle_ = r.iterations;
    if (!r.converged) {
      timings_.solve += seconds_since(t0);
      require_converged(r, "the saddle-point solve (GMRES)", tol);
    }
    u.col(c) = x.tail(nu);
    solved_.emplace_back(x.tail(nu), x.head(nl));
  }
  timings_.solve += seconds_since(t0);
}

void MatrixFreeModel::strain_stresslet(const Vec5& e, RowMatX5& s) const {
  // R_grand·(0, E): its strain rows are R_SE:E.
  const VectorXd g = strain_response(e, std::min(tol_, kMatrixFreeExactTol)) + near_times(strain_vector(n_, e));
  s.resize(n_, 5);
  for (int k = 0; k < n_; ++k) s.row(k) = g.segment<5>(K * k + 6).transpose();
}

void MatrixFreeModel::velocity_stresslets(const MatrixXd& u, std::vector<RowMatX5>& s) const {
  // R_grand·(U, 0): its strain rows are −S = R_SU·U; (M∞)⁻¹ (U, 0) is the saddle point's λ
  // when U is one of this update's solutions.
  s.assign(u.cols(), RowMatX5::Zero(n_, 5));
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    const VectorXd uc = u.col(c), v = embed_velocity(uc);
    const VectorXd* lambda = nullptr;
    for (const auto& [us, ls] : solved_)
      if (us.size() == uc.size() && us == uc) lambda = &ls;
    const VectorXd g = (lambda ? *lambda : far_inverse(v)) + near_times(v);
    for (int k = 0; k < n_; ++k) s[c].row(k) = -g.segment<5>(K * k + 6).transpose();
  }
}

long MatrixFreeModel::memory() const {
  long near = static_cast<long>(near_pairs_.pairs.size()) * static_cast<long>(sizeof(Mat22) + sizeof(box::Pair));
  near += static_cast<long>(l_.nonZeros()) * 12;
  const long factor = (static_cast<long>(schur_.matrixL().nestedExpression().nonZeros()) +
                       static_cast<long>(near_far_.matrixL().nestedExpression().nonZeros())) * 12;
  return far_.memory() + near + factor;
}

}  // namespace squirmers::hydrodynamics
