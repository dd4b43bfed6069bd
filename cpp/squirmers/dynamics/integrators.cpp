#include "squirmers/dynamics/integrators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "squirmers/core/errors.hpp"

namespace squirmers::dynamics {

using Eigen::VectorXd;

Integrator::Integrator(RhsFunction rhs, ProjectFunction project)
    : rhs_(std::move(rhs)), project_(std::move(project)) {}

void Integrator::eval(const VectorXd& y, double t, VectorXd& f) {
  if (!y.allFinite())
    throw core::SimulationError(core::concat("non-finite position or orientation at t = ", t));
  ++evaluations_;
  try {
    rhs_(y, t, f);
  } catch (const core::OverlapError& e) {
    throw core::OverlapError(e, t, "");  // the time of the overlapping state
  }
  if (!f.allFinite())
    throw core::SimulationError(core::concat("non-finite velocity at t = ", t));
}

// ---------------------------------------------------------------- Adams–Bashforth 4

AdamsBashforth4::AdamsBashforth4(RhsFunction rhs, ProjectFunction project, double dt)
    : Integrator(std::move(rhs), std::move(project)), dt_(dt) {
  core::require_greater("dt", dt, 0.0);
}

void AdamsBashforth4::reset() {
  history_.clear();
  n_ = 0;
}

namespace {
std::string stopped(double t, double t_new, double h) {
  return core::concat("fixed-step AB4 stopped: step from t = ", t, " to t = ", t_new, " (dt = ", h,
                      ") not taken: ");
}
}  // namespace

bool AdamsBashforth4::step(VectorXd& y, double& t, double t_end) {
  // Whole steps only; the 1e-6·dt slack absorbs round-off in t_end − t.
  if (t + dt_ > t_end + 1e-6 * dt_) return false;
  if (history_.empty()) {
    t0_ = t;
    n_ = 0;
    VectorXd f;
    eval(y, t, f);
    history_.push_front(std::move(f));
  }
  const double h = dt_;
  const double t_new = t0_ + static_cast<double>(n_ + 1) * h;
  VectorXd y_new;
  VectorXd f_new;
  try {
    if (n_ < 3) {
      // Starter: classical RK4 (order 4, so the start does not limit the global order).
      const VectorXd& k1 = history_.front();
      VectorXd k2, k3, k4;
      eval(y + 0.5 * h * k1, t + 0.5 * h, k2);
      eval(y + 0.5 * h * k2, t + 0.5 * h, k3);
      eval(y + h * k3, t_new, k4);
      y_new = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    } else {
      // y_{n+1} = y_n + h/24 (55 f_n − 59 f_{n−1} + 37 f_{n−2} − 9 f_{n−3}).
      y_new = y + (h / 24.0) * (55.0 * history_[0] - 59.0 * history_[1] + 37.0 * history_[2] -
                                9.0 * history_[3]);
    }
    project_(y_new);
    eval(y_new, t_new, f_new);  // also the overlap and finiteness check of the new state
  } catch (const core::OverlapError& e) {
    throw core::OverlapError(e, e.time, stopped(t, t_new, h));
  } catch (const core::SimulationError& e) {
    throw core::SimulationError(stopped(t, t_new, h) + e.what());
  }
  y = std::move(y_new);
  t = t_new;
  ++n_;
  history_.push_front(std::move(f_new));
  if (history_.size() > 4) history_.pop_back();
  return true;
}

// ---------------------------------------------------------------- Dormand–Prince 5(4)

namespace {
// Butcher tableau (Dormand & Prince 1980); row 7 is the 5th-order solution (FSAL).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// b − b̂ (5th minus embedded 4th order weights).
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                 e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
}  // namespace

DormandPrince54::DormandPrince54(RhsFunction rhs, ProjectFunction project, double first_step,
                                 double tol)
    : Integrator(std::move(rhs), std::move(project)), h_(first_step), tol_(tol) {
  core::require_greater("dt", first_step, 0.0);
  core::require_greater("tol", tol, 0.0);
}

void DormandPrince54::reset() { have_k1_ = false; }

bool DormandPrince54::step(VectorXd& y, double& t, double t_end) {
  const double left = t_end - t;
  if (!(left > 1e-12 * std::max(1.0, std::abs(t)))) return false;
  if (!have_k1_) {
    eval(y, t, k1_);
    have_k1_ = true;
  }
  const double h_min = 1e-12 * std::max(1.0, std::abs(t));
  for (;;) {
    const bool clamped = h_ >= left;
    const double h = clamped ? left : h_;
    VectorXd k2, k3, k4, k5, k6, k7, y5;
    double err = 0.0;
    bool failed = false;
    std::string failure;
    try {
      eval(y + h * (a21 * k1_), t + c2 * h, k2);
      eval(y + h * (a31 * k1_ + a32 * k2), t + c3 * h, k3);
      eval(y + h * (a41 * k1_ + a42 * k2 + a43 * k3), t + c4 * h, k4);
      eval(y + h * (a51 * k1_ + a52 * k2 + a53 * k3 + a54 * k4), t + c5 * h, k5);
      eval(y + h * (a61 * k1_ + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), t + h, k6);
      y5 = y + h * (b1 * k1_ + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
      // Renormalising before the last stage changes y5 by O(tol); its effect on the error
      // estimate is O(h·tol), negligible against tol.
      project_(y5);
      eval(y5, t + h, k7);
      err = (h * (e1 * k1_ + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7)).lpNorm<Eigen::Infinity>() /
            tol_;
    } catch (const core::SimulationError& e) {
      failed = true;
      failure = e.what();
    }
    if (!failed && err <= 1.0) {
      // Accept; grow by at most 5 (0.9 safety factor, exponent 1/5 of the 4th-order error).
      const double grow = err > 0.0 ? std::min(5.0, 0.9 * std::pow(err, -0.2)) : 5.0;
      const double h_next = h * grow;
      h_ = clamped ? std::max(h_, h_next) : h_next;
      y = std::move(y5);
      t = clamped ? t_end : t + h;
      k1_ = std::move(k7);
      return true;
    }
    ++rejected_;
    h_ = failed ? 0.25 * h : h * std::max(0.2, 0.9 * std::pow(err, -0.2));
    if (h_ < h_min)
      throw core::SimulationError(core::concat(
          "adaptive Dormand-Prince step underflow at t = ", t, " (step ", h_, "): ",
          failed ? failure : core::concat("error ", err * tol_, " above tol ", tol_)));
  }
}

// ---------------------------------------------------------------- Rosenbrock–W (ROS2)

RosenbrockW2::RosenbrockW2(RhsFunction rhs, ProjectFunction project, JacobianFunction jacobian,
                           double first_step, double tol)
    : Integrator(std::move(rhs), std::move(project)),
      jacobian_(std::move(jacobian)),
      h_(first_step),
      tol_(tol) {
  core::require_greater("dt", first_step, 0.0);
  core::require_greater("tol", tol, 0.0);
}

namespace {
// x ↦ (I − U C Wᵀ)⁻¹ x = x + U (C⁻¹ − WᵀU)⁻¹ Wᵀx for the terms (u_p, w_p, c_p), c_p ≠ 0
// (Woodbury; m × m dense solve; u_p = w_p where a term has no u).
class ShiftedSolver {
 public:
  ShiftedSolver(const std::vector<RankOneTerm>& terms, double gh) {
    for (const auto& term : terms)
      if (term.scale != 0.0) {
        t_.push_back(&term);
        c_.push_back(gh * term.scale);
      }
    const int m = static_cast<int>(t_.size());
    if (m == 0) return;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);  // C⁻¹ − WᵀU
    for (int p = 0; p < m; ++p) {
      a(p, p) = 1.0 / c_[p];
      for (int q = 0; q < m; ++q) a(p, q) -= w_dot_u(*t_[p], *t_[q]);
    }
    lu_.compute(a);
  }
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const {
    const int m = static_cast<int>(t_.size());
    if (m == 0) return x;
    Eigen::VectorXd wx(m);
    for (int p = 0; p < m; ++p) {
      wx[p] = 0.0;
      for (const auto& [i, v] : t_[p]->w) wx[p] += v * x[i];
    }
    const Eigen::VectorXd z = lu_.solve(wx);
    Eigen::VectorXd out = x;
    for (int p = 0; p < m; ++p) {
      if (t_[p]->u.size() > 0)
        out += z[p] * t_[p]->u;
      else
        for (const auto& [i, v] : t_[p]->w) out[i] += v * z[p];
    }
    return out;
  }

 private:
  // w_pᵀ u_q.
  static double w_dot_u(const RankOneTerm& p, const RankOneTerm& q) {
    double s = 0.0;
    if (q.u.size() > 0) {
      for (const auto& [i, v] : p.w) s += v * q.u[i];
      return s;
    }
    for (const auto& [i, u] : p.w)
      for (const auto& [j, v] : q.w)
        if (i == j) s += u * v;
    return s;
  }
  std::vector<const RankOneTerm*> t_;
  std::vector<double> c_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};
}  // namespace

namespace {
// The gap after the increment δy of a marked term: the pair vector (2 + g) d (d read off w's
// +d entries, the second sphere's) plus δ = wᵀ-weighted increment Δx_j − Δx_i, exactly:
// g' = |(2 + g) d + δ| − 2, written without cancellation.
double new_gap(const RankOneTerm& term, const VectorXd& dy) {
  double dd = 0.0;
  Eigen::Vector3d delta;
  for (int k = 0; k < 3; ++k) {
    const int ii = term.w[2 * k].first;                 // (3i + k, −d_k)
    const auto& [jj, dk] = term.w[2 * k + 1];           // (3j + k, +d_k)
    delta[k] = dy[jj] - dy[ii];
    dd += dk * delta[k];
  }
  const double d2 = delta.squaredNorm();
  const double g = term.gap, r = 2.0 + g;
  const double num = g * (4.0 + g) + 2.0 * r * dd + d2;  // |r d + δ|² − 4
  return num / (std::sqrt(r * r + 2.0 * r * dd + d2) + 2.0);
}

// The largest fraction q ≤ 1 of the step that keeps every marked gap above half its value,
// from the gap after the increment δy (q < 1: retry with about q h).
double gap_fraction(const std::vector<RankOneTerm>& terms, const VectorXd& dy) {
  double q = 1.0;
  for (const auto& term : terms) {
    if (!(term.gap > 0.0)) continue;
    const double closed = term.gap - new_gap(term, dy);
    if (closed > 0.5 * term.gap) q = std::min(q, 0.5 * term.gap / closed);
  }
  return q;
}
}  // namespace

bool RosenbrockW2::step(VectorXd& y, double& t, double t_end) {
  const double left = t_end - t;
  if (!(left > 1e-12 * std::max(1.0, std::abs(t)))) return false;
  constexpr double gamma = 1.0 + 0.70710678118654752440;  // 1 + 1/√2
  const double h_min = 1e-12 * std::max(1.0, std::abs(t));
  if (!have_f0_) {
    eval(y, t, f0_);
    have_f0_ = true;
  }
  const std::vector<RankOneTerm> jac = jacobian_(y, t, f0_);
  for (;;) {
    const bool clamped = h_ >= left;
    const double h = clamped ? left : h_;
    VectorXd y2, f2;
    double err = 0.0, q = 1.0;
    bool failed = false;
    std::string failure;
    try {
      const ShiftedSolver solve(jac, gamma * h);
      const VectorXd k1 = solve(f0_);
      q = gap_fraction(jac, h * k1);
      if (q == 1.0) {
        VectorXd f1;
        eval(y + h * k1, t + h, f1);
        const VectorXd k2 = solve(f1 - 2.0 * k1);
        const VectorXd dy = (1.5 * h) * k1 + (0.5 * h) * k2;
        q = gap_fraction(jac, dy);
        y2 = y + dy;
        // Error estimate filtered through (I − γhJ)⁻¹ (Shampine 1982): the embedded
        // first-order solution is not L-stable (its stability function tends to 1 − 1/γ), so
        // without the filter a decaying stiff transient would hold the step down.
        err = solve(VectorXd(0.5 * h * (k1 + k2))).lpNorm<Eigen::Infinity>() / tol_;
        project_(y2);
        // f at the new state: the next step's first stage (first same as last), and the check
        // that the state is valid (no overlap, finite) before the step is taken.
        if (q == 1.0 && err <= 1.0) eval(y2, t + h, f2);
      }
    } catch (const core::SimulationError& e) {
      failed = true;
      failure = e.what();
    }
    if (!failed && q == 1.0 && err <= 1.0) {
      const double grow = err > 0.0 ? std::min(5.0, 0.9 / std::sqrt(err)) : 5.0;
      const double h_next = h * (rejected_last_ ? std::min(1.0, grow) : grow);
      h_ = clamped ? std::max(h_, h_next) : h_next;
      rejected_last_ = false;
      y = std::move(y2);
      t = clamped ? t_end : t + h;
      f0_ = std::move(f2);
      return true;
    }
    ++rejected_;
    rejected_last_ = true;
    h_ = failed    ? 0.25 * h
         : q < 1.0 ? 0.9 * q * h
                   : h * std::max(0.2, 0.9 / std::sqrt(err));
    if (h_ < h_min)
      throw core::SimulationError(core::concat(
          "adaptive Rosenbrock-W step underflow at t = ", t, " (step ", h_, "): ",
          failed     ? failure
          : q < 1.0 ? core::concat("a near-contact gap would close by more than half")
                     : core::concat("error ", err * tol_, " above tol ", tol_)));
  }
}

// ---------------------------------------------------------------- memory (restarts)

void AdamsBashforth4::transform_history(double, const HistoryFix& fix) {
  // history_[k] = f_{n−k}, evaluated at t0 + (n − k)·dt.
  for (size_t k = 0; k < history_.size(); ++k)
    fix(history_[k], t0_ + static_cast<double>(n_ - static_cast<long>(k)) * dt_);
}

IntegratorMemory AdamsBashforth4::memory() const {
  IntegratorMemory m;
  m.scalars = {t0_, static_cast<double>(n_)};
  m.vectors.assign(history_.begin(), history_.end());
  return m;
}

void AdamsBashforth4::restore(const IntegratorMemory& m) {
  if (m.scalars.size() != 2 || m.vectors.size() > 4 || m.scalars[1] < 0)
    throw std::invalid_argument(core::concat("AB4 memory must hold 2 scalars and at most 4 ",
                                             "vectors, got ", m.scalars.size(), " and ",
                                             m.vectors.size()));
  t0_ = m.scalars[0];
  n_ = static_cast<long>(m.scalars[1]);
  history_.assign(m.vectors.begin(), m.vectors.end());
}

IntegratorMemory RosenbrockW2::memory() const {
  // Two scalars, as every scheme's (the run files' restart slots hold two): the next trial
  // step and the flags f0 valid (1) + last step retried (2).
  IntegratorMemory m;
  m.scalars = {h_, (have_f0_ ? 1.0 : 0.0) + (rejected_last_ ? 2.0 : 0.0)};
  if (have_f0_) m.vectors.push_back(f0_);
  return m;
}

void RosenbrockW2::restore(const IntegratorMemory& m) {
  const int flags = m.scalars.size() == 2 ? static_cast<int>(m.scalars[1]) : -1;
  const bool f0 = flags >= 0 && (flags & 1);
  if (m.scalars.size() != 2 || !(m.scalars[0] > 0.0) || flags < 0 || flags > 3 ||
      m.scalars[1] != flags || m.vectors.size() != (f0 ? 1u : 0u))
    throw std::invalid_argument(core::concat("Rosenbrock-W memory must hold 2 scalars (step > 0, ",
                                             "flags 0-3: f0 valid + 2 retried) and f0 if flagged, ",
                                             "got ", m.scalars.size(), " scalars and ",
                                             m.vectors.size(), " vectors"));
  h_ = m.scalars[0];
  have_f0_ = f0;
  rejected_last_ = (flags & 2) != 0;
  if (f0) f0_ = m.vectors[0];
}

IntegratorMemory DormandPrince54::memory() const {
  IntegratorMemory m;
  m.scalars = {h_, have_k1_ ? 1.0 : 0.0};
  if (have_k1_) m.vectors.push_back(k1_);
  return m;
}

void DormandPrince54::restore(const IntegratorMemory& m) {
  const bool k1 = m.scalars.size() == 2 && m.scalars[1] != 0.0;
  if (m.scalars.size() != 2 || !(m.scalars[0] > 0.0) || m.vectors.size() != (k1 ? 1u : 0u))
    throw std::invalid_argument(core::concat("Dormand-Prince memory must hold 2 scalars (step > 0,",
                                             " k1 flag) and k1 if flagged, got ", m.scalars.size(),
                                             " scalars and ", m.vectors.size(), " vectors"));
  h_ = m.scalars[0];
  have_k1_ = k1;
  if (k1) k1_ = m.vectors[0];
}

}  // namespace squirmers::dynamics
