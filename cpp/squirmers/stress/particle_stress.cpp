#include "squirmers/stress/particle_stress.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "squirmers/core/errors.hpp"
#include "squirmers/forcing/repulsion.hpp"

namespace squirmers::stress {

using core::Mat3;
using core::RowMatX5;
using core::Vec3;

namespace {
// (N, 5) stresslet 5-vectors → (N, 9) tensors.
RowMatX9 tensors(const RowMatX5& s) {
  RowMatX9 out(s.rows(), 9);
  for (Eigen::Index i = 0; i < s.rows(); ++i) out.row(i) = to_row9(core::from_vec5(s.row(i).transpose()));
  return out;
}
}  // namespace

ParticleStress evaluate_stress(dynamics::ForceBalance& balance, box::ConstRefX3 x,
                               box::ConstRefX3 e, const box::Lattice& lattice) {
  const int n = static_cast<int>(x.rows());
  if (e.rows() != n)
    throw std::invalid_argument(core::concat("orientations must have shape (", n, ", 3), got (",
                                             e.rows(), ", 3)"));
  balance.prepare(x, e, lattice);
  hydrodynamics::Model& model = balance.model();
  const forcing::Forcing& f = balance.forcing();
  ParticleStress out;
  out.min_gap = model.min_gap();

  // U* by linearity, one factorisation and three right-hand sides (6N × 3):
  // [Φ:E∞ + F_rep | F_sq | F_tor]; S_sq alongside F_sq.
  RowMatX5 s_sq;
  const Eigen::MatrixXd b = balance.right_hand_sides(s_sq);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(6 * n, 3);
  if (!b.isZero(0.0)) model.solve(b, u, /*exact=*/true);
  if (!u.allFinite()) throw core::SimulationError("non-finite velocity from the solve");
  out.U.resize(n, 3);
  out.W.resize(n, 3);
  for (int k = 0; k < n; ++k) {
    out.U.row(k) = u.block<3, 3>(6 * k, 0).rowwise().sum().transpose();
    out.W.row(k) = u.block<3, 3>(6 * k + 3, 0).rowwise().sum().transpose();
  }

  // S = R_SE:E∞ − R_SU·U*_part + S_sq (model.md §7).
  RowMatX5 s_e;
  model.strain_stresslet(f.strain(), s_e);
  std::vector<RowMatX5> s_u;
  model.velocity_stresslets(u, s_u);
  out.strain = tensors(s_e);
  out.drag_shear = tensors(s_u[0]);
  out.drag_squirm = tensors(s_u[1]);
  out.drag_torque = tensors(s_u[2]);
  out.squirm = tensors(s_sq);

  // S'_ab = (1/2) ε_abk T_k (the sign: docs/stress.md, "Spec correction: the sign of S'").
  out.torque = RowMatX9::Zero(n, 9);
  for (int k = 0; k < n; ++k) {
    const Vec3 t = b.block<3, 1>(6 * k + 3, 2);
    Mat3 m;
    m << 0.0, t.z(), -t.y(), -t.z(), 0.0, t.x(), t.y(), -t.x(), 0.0;
    out.torque.row(k) = to_row9(0.5 * m);
  }

  // J (2.9): the pair's −r_ij F_ij = −|F| r d d (r_ij = −rij, F_ij = −|F| d), half to each.
  out.elastic = RowMatX9::Zero(n, 9);
  if (f.repels()) {
    const double range = forcing::repulsion_range(f.alpha2);
    for (const auto& p : balance.repulsion_pairs()) {
      if (p.r >= range) continue;
      const double fmag = forcing::repulsion_magnitude(f.alpha1, f.alpha2, p.r - 2.0);
      const Mat3 half = (-0.5 * fmag / p.r) * (p.rij * p.rij.transpose());
      out.elastic.row(p.i) += to_row9(half);
      out.elastic.row(p.j) += to_row9(half);
    }
  }
  return out;
}

StressEvaluator::StressEvaluator(box::Domain domain, forcing::Forcing forcing,
                                 const hydrodynamics::ModelSpec& spec,
                                 hydrodynamics::ResistanceFunctions exact,
                                 std::shared_ptr<const forcing::SquirmingModel> squirming)
    : balance_(std::move(domain), forcing, spec, std::move(exact), std::move(squirming)) {}

ParticleStress StressEvaluator::evaluate(box::ConstRefX3 x, box::ConstRefX3 e, double delta) {
  core::require_finite("delta", delta);
  return evaluate_stress(balance_, x, e, balance_.domain().lattice(delta));
}

ParticleStress StressEvaluator::evaluate_at(box::ConstRefX3 x, box::ConstRefX3 e, double t) {
  core::require_finite("t", t);
  return evaluate_stress(balance_, x, e, balance_.domain().lattice_at(t));
}

}  // namespace squirmers::stress
