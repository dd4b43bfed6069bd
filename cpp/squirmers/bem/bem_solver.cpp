#include "squirmers/bem/bem_solver.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "squirmers/core/errors.hpp"

namespace squirmers::bem {
namespace {

using core::Mat3;
using core::RowMatX3;
using core::Vec3;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void require_centre(const char* name, const Vec3& c) {
  for (int k = 0; k < 3; ++k) core::require_finite(name, c[k]);
}

}  // namespace

BemSolver::BemSolver(int level, const Vec3& centre, const QuadratureSettings& q) {
  require_centre("centre", centre);
  meshes_.push_back(make_sphere_mesh(level, centre, Vec3::UnitZ()));
  assemble(q);
}

BemSolver::BemSolver(int level, const Vec3& c1, const Vec3& c2, const Grading& grading,
                     const QuadratureSettings& q) {
  require_centre("c1", c1);
  require_centre("c2", c2);
  const double r = (c2 - c1).norm();
  core::require_greater("separation |c2 - c1| (gap r - 2)", r, 2.0);
  const Vec3 d = (c2 - c1) / r;
  mirror_ = Mat3::Identity() - 2.0 * d * d.transpose();
  meshes_.push_back(make_sphere_mesh(level, c1, d, grading));
  meshes_.push_back(mirror_mesh(meshes_[0], d, 0.5 * (c1 + c2)));
  assemble(q);
}

BemSolver::~BemSolver() = default;
BemSolver::BemSolver(BemSolver&&) noexcept = default;

const SphereMesh& BemSolver::mesh(int alpha) const {
  core::require_in("alpha", alpha, 0, num_spheres() - 1);
  return meshes_[alpha];
}

double BemSolver::matrix_bytes() const {
  return 8.0 * (d11_.size() + de_.size() + sp_.size() + sm_.size());
}

void BemSolver::assemble(const QuadratureSettings& q) {
  const auto t0 = Clock::now();
  const SphereMesh& m1 = meshes_[0];
  const int n = m1.num_nodes(), ne = m1.num_elements(), n3 = 3 * n;
  const bool pair = num_spheres() == 2;

  // Moment weights per sphere.
  for (const auto& m : meshes_) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    RowMatX3 wx = RowMatX3::Zero(n, 3);
    for (int e = 0; e < ne; ++e) {
      std::array<double, 6> we;
      std::array<Vec3, 6> wxe;
      element_moments(Element(m, e), we, wxe);
      for (int k = 0; k < 6; ++k) {
        w[m.elements[e][k]] += we[k];
        wx.row(m.elements[e][k]) += wxe[k].transpose();
      }
    }
    w_.push_back(std::move(w));
    wx_.push_back(std::move(wx));
  }

  Eigen::MatrixXd s11 = Eigen::MatrixXd::Zero(n3, n3), sc;
  d11_ = Eigen::MatrixXd::Zero(n3, n3);
  if (pair) {
    sc = Eigen::MatrixXd::Zero(n3, n3);
    de_ = Eigen::MatrixXd::Zero(n3, n3);
  }
  std::vector<Element> el1, el2;
  for (int e = 0; e < ne; ++e) el1.emplace_back(m1, e);
  if (pair)
    for (int e = 0; e < ne; ++e) el2.emplace_back(meshes_[1], e);
  const Mat3 M = mirror_;

#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < n; ++i) {
    const Vec3 x0 = m1.nodes.row(i).transpose();
    const Vec3 ni = x0 - m1.centre;
    ElementIntegrals I;
    Mat3 ksum = Mat3::Zero();
    for (int e = 0; e < ne; ++e) {
      const auto& idx = m1.elements[e];
      int local = -1;
      for (int k = 0; k < 6; ++k)
        if (idx[k] == i) local = k;
      I.clear();
      integrate_element(el1[e], x0, local, q, I);
      for (int k = 0; k < 6; ++k) {
        s11.block<3, 3>(3 * i, 3 * idx[k]) += I.S[k];
        d11_.block<3, 3>(3 * i, 3 * idx[k]) += I.D[k];
      }
      ksum += I.Ksum;
    }
    if (pair) {
      for (int e = 0; e < ne; ++e) {
        const auto& idx = meshes_[1].elements[e];
        I.clear();
        integrate_element(el2[e], x0, -1, q, I);
        for (int k = 0; k < 6; ++k) {
          sc.block<3, 3>(3 * i, 3 * idx[k]) += I.S[k] * M;
          de_.block<3, 3>(3 * i, 3 * idx[k]) += I.D[k] * M;
        }
        ksum += I.Ksum;
      }
    }
    d11_.block<3, 3>(3 * i, 3 * i) -= ksum;
    // Deflation of the null vector f ∝ n (one per sphere, lives in the own block).
    for (int j = 0; j < n; ++j) {
      const Vec3 nj = m1.nodes.row(j).transpose() - m1.centre;
      s11.block<3, 3>(3 * i, 3 * j) += (w_[0][j] * ni) * nj.transpose();
    }
  }
  t_assembly_ = seconds_since(t0);

  const auto t1 = Clock::now();
  if (pair) {
    sm_ = s11 - sc;
    sc.resize(0, 0);
    sp_ = std::move(s11);
    sp_ *= 2.0;
    sp_ -= sm_;  // 2A − (A − C) = A + C
    lup_ = std::make_unique<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>>(sp_);
    lum_ = std::make_unique<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>>(sm_);
  } else {
    sp_ = std::move(s11);
    lup_ = std::make_unique<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>>(sp_);
  }
  t_factor_ = seconds_since(t1);
}

void BemSolver::check_velocity(const char* name, const core::ConstMapX3& u) const {
  if (u.rows() != num_nodes())
    throw std::invalid_argument(core::concat(name, " must have shape (", num_nodes(),
                                             ", 3) (one row per mesh node), got (", u.rows(), ", 3)"));
  if (!u.allFinite()) throw std::invalid_argument(core::concat(name, " must be finite"));
}

Solution BemSolver::solve(core::ConstMapX3 u1) const {
  if (num_spheres() != 1)
    throw std::invalid_argument("solve: a two-sphere solver needs the velocities of both spheres");
  check_velocity("u1", u1);
  const double eightpi = 8.0 * std::acos(-1.0);
  const Eigen::Map<const Eigen::VectorXd> v1(u1.data(), u1.size());
  const Eigen::VectorXd r = d11_ * v1 - eightpi * v1;
  RowMatX3 f(num_nodes(), 3);
  Eigen::Map<Eigen::VectorXd>(f.data(), f.size()) = lup_->solve(r);
  Solution sol;
  sol.moments.push_back(moments(0, f, u1));
  sol.traction.push_back(std::move(f));
  return sol;
}

Solution BemSolver::solve(core::ConstMapX3 u1, core::ConstMapX3 u2) const {
  if (num_spheres() != 2)
    throw std::invalid_argument("solve: a one-sphere solver takes one velocity array");
  check_velocity("u1", u1);
  check_velocity("u2", u2);
  const int n = num_nodes();
  const double eightpi = 8.0 * std::acos(-1.0);
  const RowMatX3 u2m = u2 * mirror_;  // ũ2 = M u2 per node (M symmetric)
  const Eigen::Map<const Eigen::VectorXd> v1(u1.data(), u1.size()), v2(u2m.data(), u2m.size());
  // r1 = D11 u1 + (D12 M) ũ2 − 8π u1 and M r2 = (D12 M) u1 + D11 ũ2 − 8π ũ2.
  const Eigen::VectorXd r1 = d11_ * v1 + de_ * v2 - eightpi * v1;
  const Eigen::VectorXd r2 = de_ * v1 + d11_ * v2 - eightpi * v2;
  const Eigen::VectorXd p = lup_->solve(r1 + r2), m = lum_->solve(r1 - r2);
  RowMatX3 f1(n, 3), g2(n, 3);
  Eigen::Map<Eigen::VectorXd>(f1.data(), f1.size()) = 0.5 * (p + m);
  Eigen::Map<Eigen::VectorXd>(g2.data(), g2.size()) = 0.5 * (p - m);
  RowMatX3 f2 = g2 * mirror_;
  Solution sol;
  sol.moments.push_back(moments(0, f1, u1));
  sol.moments.push_back(moments(1, f2, u2));
  sol.traction.push_back(std::move(f1));
  sol.traction.push_back(std::move(f2));
  return sol;
}

Moments BemSolver::moments(int alpha, const RowMatX3& f, core::ConstMapX3 u) const {
  const auto& w = w_[alpha];
  const auto& wx = wx_[alpha];
  Moments mo;
  double trace = 0.0;
  for (int j = 0; j < num_nodes(); ++j) {
    const Vec3 fj = f.row(j).transpose(), uj = u.row(j).transpose(), xj = wx.row(j).transpose();
    mo.force += w[j] * fj;
    mo.torque += xj.cross(fj);
    mo.stresslet_traction += 0.5 * (xj * fj.transpose() + fj * xj.transpose());
    trace += xj.dot(fj);
    mo.stresslet_velocity -= uj * xj.transpose() + xj * uj.transpose();
  }
  mo.stresslet_traction -= (trace / 3.0) * Mat3::Identity();
  mo.stresslet = mo.stresslet_traction + mo.stresslet_velocity;
  return mo;
}

}  // namespace squirmers::bem
