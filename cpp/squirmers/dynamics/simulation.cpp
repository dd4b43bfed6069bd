#include "squirmers/dynamics/simulation.hpp"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/core/errors.hpp"
#include "squirmers/dynamics/gap_jacobian.hpp"
#include "squirmers/dynamics/initial_state.hpp"

namespace squirmers::dynamics {

using core::RowMatX3;
using Eigen::VectorXd;

namespace {
Scene validated(Scene s) {
  s.validate();
  return s;
}
using MapX3 = Eigen::Map<RowMatX3>;
using CMapX3 = Eigen::Map<const RowMatX3>;
}  // namespace

Simulation::Simulation(Scene scene, PairTablePtr table)
    : Simulation(scene, hydrodynamics::default_resistance(), squirming_model(scene, std::move(table))) {}

Simulation::Simulation(Scene scene, hydrodynamics::ResistanceFunctions resistance,
                       std::shared_ptr<const forcing::SquirmingModel> squirming)
    : Simulation(validated(std::move(scene)), nullptr, std::move(squirming), std::move(resistance)) {}

Simulation::Simulation(Scene scene, std::unique_ptr<hydrodynamics::Model> model,
                       std::shared_ptr<const forcing::SquirmingModel> squirming)
    : Simulation(validated(std::move(scene)), std::move(model), std::move(squirming), nullptr) {}

Simulation::Simulation(Scene&& scene, std::unique_ptr<hydrodynamics::Model> model,
                       std::shared_ptr<const forcing::SquirmingModel> squirming,
                       hydrodynamics::ResistanceFunctions resistance)
    : scene_(std::move(scene)),
      balance_(scene_.make_domain(), scene_.forcing(),
               model ? std::move(model) : hydrodynamics::make_model(scene_.model_spec(), std::move(resistance)),
               std::move(squirming)),
      n_(scene_.n),
      min_gap_seen_(std::numeric_limits<double>::infinity()) {
  auto rhs = [this](const VectorXd& y, double t, VectorXd& f) { this->rhs(y, t, f); };
  switch (scene_.integrator) {
    case IntegratorKind::AB4:
      integrator_ = std::make_unique<AdamsBashforth4>(rhs, &Simulation::project, scene_.dt);
      break;
    case IntegratorKind::DoPri5:
      integrator_ = std::make_unique<DormandPrince54>(rhs, &Simulation::project, scene_.dt, scene_.tol);
      break;
    case IntegratorKind::RosW: {
      auto gaps = std::make_shared<GapJacobian>(hydrodynamics::default_resistance(),
                                                balance_.squirming_ptr(), balance_.forcing(),
                                                kStiffGap);
      auto jacobian = [this, gaps](const VectorXd& y, double t, const VectorXd& f) {
        const CMapX3 x(y.data(), n_, 3), e(y.data() + 3 * n_, n_, 3);
        const box::Lattice lattice = balance_.domain().lattice_at(t);
        // The suspension's mobility at y (the model's plan is the last evaluation's, at y).
        const GapJacobian::Mobility mobility = [&](const Eigen::MatrixXd& B, Eigen::MatrixXd& U) {
          balance_.prepare(x, e, lattice);
          balance_.model().solve(B, U);
        };
        return (*gaps)(x, e, lattice, &f, &mobility);
      };
      integrator_ = std::make_unique<RosenbrockW2>(rhs, &Simulation::project, jacobian, scene_.dt,
                                                   scene_.tol);
      break;
    }
  }
  Configuration c;
  switch (scene_.initial) {
    case InitialKind::Random:
      c = random_configuration(n_, scene_.side(), balance_.domain().periodic(), scene_.initial_min_gap,
                               scene_.seed);
      break;
    case InitialKind::Lattice:
      c = lattice_configuration(n_, scene_.side(), scene_.seed);
      break;
    case InitialKind::Explicit:
      c = {scene_.positions, scene_.orientations};
      break;
  }
  // Kraynik–Reinelt: when the cell at t = 0 is the cube turned about z (planar extension;
  // kraynik_reinelt.hpp), the cube's draws, turned with it, are a start in that cell with the
  // same gaps; a sheared cell (mixed flows) takes its own random draws.
  if (scene_.initial != InitialKind::Explicit && balance_.domain().wraps_positions()) {
    const box::KraynikReinelt& kr = balance_.domain().kraynik_reinelt_box();
    if (kr.start_is_rotation())
      c.x = c.x * kr.start_map();
    else if (scene_.initial == InitialKind::Random)
      c = random_configuration_in(kr.lattice(0.0), n_, scene_.initial_min_gap, scene_.seed);
    else
      throw std::invalid_argument(core::concat(
          "initial must be random or explicit for flow = mixed with flow_parameter in (0, 1) "
          "(its box starts as a sheared cell, not a cube), got lattice"));
  }
  set_state(c.x, c.e, 0.0);
  step_ = 0;
}

State Simulation::state() const {
  State s;
  s.x = CMapX3(y_.data(), n_, 3);
  s.e = CMapX3(y_.data() + 3 * n_, n_, 3);
  s.t = t_;
  s.step = step_;
  s.offset = balance_.domain().offset(t_);
  return s;
}

void Simulation::set_state(box::ConstRefX3 x, box::ConstRefX3 e, double t) {
  check_explicit_state(n_, x, e);
  core::require_finite("t", t);
  const GapInfo g = smallest_gap(balance_.domain().lattice_at(t), x);
  if (!(g.gap > 0.0))
    throw std::invalid_argument(core::concat("positions: spheres ", g.i, " and ", g.j,
                                             " overlap (surface gap ", g.gap, " must be > 0)"));
  y_.resize(6 * n_);
  MapX3(y_.data(), n_, 3) = x;
  MapX3(y_.data() + 3 * n_, n_, 3) = e.rowwise().normalized();
  t_ = t;
  integrator_->reset();
}

RowMatX3 Simulation::wrapped_positions() const {
  const box::Lattice l = lattice();
  RowMatX3 w(n_, 3);
  CMapX3 x(y_.data(), n_, 3);
  for (int i = 0; i < n_; ++i) w.row(i) = l.wrap(x.row(i).transpose()).transpose();
  return w;
}

void Simulation::velocities(RowMatX3& U, RowMatX3& W) {
  balance_.solve(CMapX3(y_.data(), n_, 3), CMapX3(y_.data() + 3 * n_, n_, 3), lattice(), U, W);
}

void Simulation::rhs(const VectorXd& y, double t, VectorXd& f) {
  CMapX3 x(y.data(), n_, 3), e(y.data() + 3 * n_, n_, 3);
  balance_.solve(x, e, balance_.domain().lattice_at(t), U_, W_);
  f.resize(6 * n_);
  MapX3 dx(f.data(), n_, 3), de(f.data() + 3 * n_, n_, 3);
  const core::Vec3 w_inf = balance_.forcing().omega_inf();
  const core::Mat3& gradient = balance_.forcing().gradient;
  for (int i = 0; i < n_; ++i) {
    // dx/dt = U* + Γ·x: in simple shear Γ·x = (γ̇y, 0, 0) exactly (the zero entries add ±0).
    dx.row(i) = U_.row(i) + x.row(i) * gradient.transpose();
    const core::Vec3 w = w_inf + W_.row(i).transpose();
    de.row(i) = w.cross(e.row(i).transpose()).transpose();
  }
}

void Simulation::project(VectorXd& y) {
  const Eigen::Index n = y.size() / 6;
  MapX3 e(y.data() + 3 * n, n, 3);
  e.rowwise().normalize();
}

void Simulation::record(Trajectory& out) const {
  out.t.push_back(t_);
  out.step.push_back(step_);
  out.x.emplace_back(CMapX3(y_.data(), n_, 3));
  out.e.emplace_back(CMapX3(y_.data() + 3 * n_, n_, 3));
  out.min_gap.push_back(
      smallest_gap(lattice(), CMapX3(y_.data(), n_, 3)).gap);
}

Trajectory Simulation::advance(double t_end, long record_every) {
  core::require_finite("t_end", t_end);
  if (record_every < 1)
    throw std::invalid_argument(core::concat("record_every must be >= 1, got ", record_every));
  Trajectory out;
  bool last_recorded = false;
  while (integrator_->step(y_, t_, t_end)) {
    ++step_;
    if (balance_.domain().wraps_positions()) wrap_into_cell();
    // The last evaluation of every step is at the accepted state, so its pair list's
    // smallest gap is that state's.
    min_gap_seen_ = std::min(min_gap_seen_, balance_.min_gap());
    last_recorded = step_ % record_every == 0;
    if (last_recorded) record(out);
  }
  if (!last_recorded) record(out);
  return out;
}

void Simulation::wrap_into_cell() {
  const box::Lattice l = lattice();
  MapX3 x(y_.data(), n_, 3);
  std::vector<std::pair<int, core::Vec3>> moved;
  for (int i = 0; i < n_; ++i) {
    const core::Vec3 xi = x.row(i).transpose();
    const core::Vec3 w = l.wrap(xi);
    if (w != xi) {
      moved.emplace_back(i, xi - w);
      x.row(i) = w.transpose();
    }
  }
  if (moved.empty()) return;
  const core::Mat3& gradient = balance_.forcing().gradient;
  const box::Domain& d = balance_.domain();
  integrator_->transform_history(t_, [&](VectorXd& f, double tau) {
    const core::Mat3 g = gradient * d.image_map(tau - t_);
    for (const auto& [i, v] : moved) f.segment<3>(3 * i) -= g * v;
  });
}

Checkpoint Simulation::checkpoint() const {
  return {state(), integrator_->memory(), min_gap_seen_, balance_.model().factorisation_state()};
}

void Simulation::restore(const Checkpoint& c) {
  if (c.state.x.rows() != n_ || c.state.e.rows() != n_)
    throw std::invalid_argument(core::concat("checkpoint: positions and orientations must have ",
                                             n_, " rows, got ", c.state.x.rows(), " and ",
                                             c.state.e.rows()));
  for (const auto& v : c.integrator.vectors)
    if (v.size() != 6 * n_)
      throw std::invalid_argument(core::concat("checkpoint: integrator vectors must have length ",
                                               6 * n_, ", got ", v.size()));
  integrator_->restore(c.integrator);
  MapX3(y_.data(), n_, 3) = c.state.x;
  MapX3(y_.data() + 3 * n_, n_, 3) = c.state.e;
  t_ = c.state.t;
  step_ = c.state.step;
  min_gap_seen_ = c.min_gap_seen;
  balance_.model().set_factorisation_state(c.factorisation_state);
}

}  // namespace squirmers::dynamics
