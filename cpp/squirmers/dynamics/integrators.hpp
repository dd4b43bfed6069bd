// Time integration of model.md §9 for a flat state y (positions then orientations, 6N):
//   AdamsBashforth4 — the paper's fixed-step fourth-order Adams–Bashforth, started by three
//     classical RK4 steps; one right-hand-side evaluation per step after the start.
//   DormandPrince54 — adaptive Dormand–Prince 5(4) (FSAL, local extrapolation) with a
//     max-norm absolute error tolerance per step.
//   RosenbrockW2 — adaptive linearly implicit Rosenbrock–W method ROS2 (Verwer, Spee, Blom &
//     Hundsdorfer 1999, SIAM J. Sci. Comput. 20, 1456), order 2 for any approximate Jacobian,
//     L-stable for the exact one, with an approximate Jacobian of the stiff directions only
//     (the near-contact gaps, dynamics/gap_jacobian.hpp): two evaluations per step (the
//     last at the new state, reused as the next step's first).
// After every step the projection (renormalising orientations) is applied. A step that
// would overlap two spheres or produce a non-finite number is never taken: the fixed-step
// scheme throws core::SimulationError naming the pair, the gap and the time; the adaptive
// scheme retries with a quarter of the step (and throws only if the step underflows).
#pragma once

#include <deque>
#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace squirmers::dynamics {

// f = dy/dt at (y, t). Throws core::SimulationError (core::OverlapError for overlaps).
using RhsFunction = std::function<void(const Eigen::VectorXd& y, double t, Eigen::VectorXd& f)>;
// Maps y onto the constraint (unit orientations) in place.
using ProjectFunction = std::function<void(Eigen::VectorXd& y)>;

// One term s·w wᵀ of an approximate Jacobian ∂f/∂y, w sparse (index, value) pairs of y.
// gap > 0 marks w as the gradient of a surface gap of that size (wᵀδy = δgap): the
// integrator then refuses a stage that would close it by more than half (below).
// u, when not empty, makes the term s·u wᵀ (u dense over y) instead of s·w wᵀ.
struct RankOneTerm {
  std::vector<std::pair<int, double>> w;
  double scale;
  double gap = 0.0;
  Eigen::VectorXd u;
};
// The stiff part of ∂f/∂y at (y, t) as a sum of rank-one terms (empty: none is stiff), given
// f = f(y, t) as well.
using JacobianFunction = std::function<std::vector<RankOneTerm>(const Eigen::VectorXd& y, double t,
                                                                const Eigen::VectorXd& f)>;

// The integrator's memory, for exact restarts (checkpoints): scalars and 6N-vectors whose
// meaning belongs to the scheme. AB4: {t0, steps since reset} and the last ≤ 4 right-hand
// sides, newest first. DoPri5: {next trial step, k1 valid} and k1 when valid. ROS2: {next
// trial step, flags f0 valid (1) + last step retried (2)} and f0 when valid.
struct IntegratorMemory {
  std::vector<double> scalars;
  std::vector<Eigen::VectorXd> vectors;
};

class Integrator {
 public:
  Integrator(RhsFunction rhs, ProjectFunction project);
  virtual ~Integrator() = default;
  // Forget history (after the state was set from outside).
  virtual void reset() = 0;
  // Advance (y, t) by one step ending at or before t_end. Returns false, changing nothing,
  // when no step fits (fixed step: less than one step left; adaptive: t ≥ t_end).
  virtual bool step(Eigen::VectorXd& y, double& t, double t_end) = 0;
  // Save and restore the memory; restore() throws std::invalid_argument if it does not fit.
  virtual IntegratorMemory memory() const = 0;
  virtual void restore(const IntegratorMemory& m) = 0;
  // A change of variables between steps at time t (the Kraynik–Reinelt wrap of positions,
  // dynamics/simulation.cpp): fix(f, τ) turns every stored right-hand side f, evaluated at
  // time τ, into that of the new variables.
  using HistoryFix = std::function<void(Eigen::VectorXd& f, double tau)>;
  virtual void transform_history(double t, const HistoryFix& fix) = 0;
  long evaluations() const { return evaluations_; }
  long rejected() const { return rejected_; }

 protected:
  void eval(const Eigen::VectorXd& y, double t, Eigen::VectorXd& f);
  RhsFunction rhs_;
  ProjectFunction project_;
  long evaluations_ = 0;
  long rejected_ = 0;
};

class AdamsBashforth4 final : public Integrator {
 public:
  AdamsBashforth4(RhsFunction rhs, ProjectFunction project, double dt);
  void reset() override;
  bool step(Eigen::VectorXd& y, double& t, double t_end) override;
  IntegratorMemory memory() const override;
  void restore(const IntegratorMemory& m) override;
  void transform_history(double t, const HistoryFix& fix) override;

 private:
  double dt_;
  double t0_ = 0.0;   // time of the last reset: t_n = t0 + n·dt exactly
  long n_ = 0;        // steps since reset
  std::deque<Eigen::VectorXd> history_;  // f_n, f_{n−1}, … (front = newest), at most 4
};

// ROS2: with γ = 1 + 1/√2 and J ≈ ∂f/∂y,
//   (I − γhJ) k1 = f(t, y),   (I − γhJ) k2 = f(t + h, y + h k1) − 2 k1,
//   y' = y + (3/2)h k1 + (1/2)h k2;  error estimate (I − γhJ)⁻¹ (h/2)(k1 + k2), the difference
//   to the first-order y + h k1 filtered in the stiff directions (Shampine 1982).
// J = Σ s_p w_p w_pᵀ is solved by the Woodbury identity (I − W C Wᵀ)⁻¹ = I + W (C⁻¹ − WᵀW)⁻¹ Wᵀ,
// C = γh diag(s_p) (terms with s_p = 0 dropped). Step control on the max-norm absolute error
// per step (tol), exponent 1/2, growth ≤ 5, safety 0.9, no growth on the step after a
// rejection. Gap guard: a stage y + δy whose exact new gaps |(2 + g)d + δ| − 2 fall below g/2 for a
// term with a gap is refused before it is evaluated, and retried with the step that halves
// the fastest-closing gap (× 0.9) — near contact the absolute tolerance (≫ the gaps, 1e-5)
// would otherwise step into overlaps, one failed evaluation per accepted step. An
// overlapping or non-finite evaluation is retried with a quarter of the step; the step
// underflows below 1e-12·max(1, |t|).
class RosenbrockW2 final : public Integrator {
 public:
  RosenbrockW2(RhsFunction rhs, ProjectFunction project, JacobianFunction jacobian,
               double first_step, double tol);
  void reset() override { have_f0_ = false; }
  bool step(Eigen::VectorXd& y, double& t, double t_end) override;
  IntegratorMemory memory() const override;
  void restore(const IntegratorMemory& m) override;
  void transform_history(double t, const HistoryFix& fix) override {
    if (have_f0_) fix(f0_, t);
  }
  double next_step() const { return h_; }

 private:
  JacobianFunction jacobian_;
  double h_;
  double tol_;
  bool have_f0_ = false;
  bool rejected_last_ = false;  // the last step was retried: the next may not grow
  Eigen::VectorXd f0_;  // f at the current state (first same as last)
};

class DormandPrince54 final : public Integrator {
 public:
  DormandPrince54(RhsFunction rhs, ProjectFunction project, double first_step, double tol);
  void reset() override;
  bool step(Eigen::VectorXd& y, double& t, double t_end) override;
  IntegratorMemory memory() const override;
  void restore(const IntegratorMemory& m) override;
  void transform_history(double t, const HistoryFix& fix) override {
    if (have_k1_) fix(k1_, t);
  }
  double next_step() const { return h_; }

 private:
  double h_;
  double tol_;
  bool have_k1_ = false;
  Eigen::VectorXd k1_;  // f at the current state (first same as last)
};

}  // namespace squirmers::dynamics
