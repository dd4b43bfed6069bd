// One interface for the hydrodynamic models (issue 12; libMobility's interchangeable solvers,
// finufft's plan/execute split). A model holds the grand resistance of one configuration,
// per particle the map (U*, Ω*, −E) ↦ (F, L, −S) with blocks
//     [[R, Φ], [R_SU, R_SE]]   (R: 6N × 6N, Φ = R_SUᵀ, R_SE: 5N × 5N),
// and offers, without forming more of it than it needs:
//   update(x, e, lattice)   plan: list the pairs, assemble and factorise;
//   add_strain_force        Φ:E∞ on the right-hand side;
//   add_squirming           F_sq (and S_sq) of held squirmers, shaped by the model's far field;
//   solve(B, U)             execute: R·U = B for several right-hand sides;
//   strain_stresslet, velocity_stresslets   R_SE:E and −R_SU·U for the stress (model.md §7).
// The engine (dynamics::ForceBalance) and the stress (stress::evaluate) use the same object:
// the stress is three more right-hand sides on the factorisation of the engine's last update.
//
// Models: pairwise (the paper's pairwise-additive R), lubrication (isolated spheres + near
// pairs' R2B − R2B∞), stokesian (Ewald-summed far field + near pairs). How to add one:
// ARCHITECTURE.md. Units a = μ = 1; 6N vectors hold (F; L) or (U*; Ω*) of particle k at 6k,
// 5-vectors the traceless basis of core/tensor.hpp.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "squirmers/box/lattice.hpp"
#include "squirmers/box/neighbours.hpp"
#include "squirmers/core/names.hpp"
#include "squirmers/core/tensor.hpp"
#include "squirmers/forcing/squirming.hpp"
#include "squirmers/hydrodynamics/factorisation.hpp"
#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"
#include "squirmers/hydrodynamics/pair/pair_blocks.hpp"

namespace squirmers::hydrodynamics {

// The hydrodynamic model of a scene (key `hydrodynamics`).
enum class ModelKind { Pairwise, Stokesian, Lubrication };

// How R·U = B is solved. Auto: dense without a cutoff, sparse direct with one (pairwise),
// sparse for lubrication, dense for stokesian. Iterative: conjugate gradients on the sparse R,
// incomplete-Cholesky preconditioned, warm-started, to relative residual solver_tol.
// MatrixFree: stokesian in a periodic lattice without forming M∞, GMRES on the saddle-point
// problem to relative residual solver_tol (matrix_free/matrix_free_model.hpp).
enum class SolverKind { Auto, Dense, Sparse, Iterative, MatrixFree };

}  // namespace squirmers::hydrodynamics

namespace squirmers::core {
template <>
struct Names<hydrodynamics::ModelKind> {
  static constexpr const char* key = "hydrodynamics";
  static constexpr std::array<std::pair<hydrodynamics::ModelKind, const char*>, 3> table{{{hydrodynamics::ModelKind::Pairwise, "pairwise"}, {hydrodynamics::ModelKind::Stokesian, "stokesian"}, {hydrodynamics::ModelKind::Lubrication, "lubrication"}}};
};
template <>
struct Names<hydrodynamics::SolverKind> {
  static constexpr const char* key = "solver";
  static constexpr std::array<std::pair<hydrodynamics::SolverKind, const char*>, 5> table{{{hydrodynamics::SolverKind::Auto, "auto"}, {hydrodynamics::SolverKind::Dense, "dense"}, {hydrodynamics::SolverKind::Sparse, "sparse"}, {hydrodynamics::SolverKind::Iterative, "iterative"}, {hydrodynamics::SolverKind::MatrixFree, "matrix-free"}}};
};
}  // namespace squirmers::core

namespace squirmers::hydrodynamics {

// Default r_lub (centre distance, in a), chosen from the r_lub study of docs/dynamics.md
// "Hydrodynamic models".
inline constexpr double kDefaultLubricationCutoff = 4.0;

// What make_model builds: the model, its pair range and its solver.
struct ModelSpec {
  ModelKind kind = ModelKind::Pairwise;
  double cutoff = box::kNoCutoff;  // pairwise: interaction cutoff (> 2; ∞: every pair)
  double r_lub = kDefaultLubricationCutoff;  // stokesian, lubrication: near-pair range (> 2)
  SolverKind solver = SolverKind::Auto;
  double solver_tol = 1e-10;       // relative residual of the iterative solver
  // stokesian in a periodic lattice: the relative accuracy max|ΔM∞|/max|M∞| of its Ewald
  // sum (far_field/fast_ewald.hpp; default from docs/ewald.md), in [1e-11, 1e-2].
  double ewald_tol = kFastEwaldTolerance;
  FactorisationPolicy factorisation = FactorisationPolicy::Auto;
  // std::invalid_argument naming the field and its allowed range (for a domain with this
  // lattice's max_cutoff, ∞ if unbounded; NaN: domain not known, its checks skipped).
  void validate(double max_cutoff = std::numeric_limits<double>::quiet_NaN()) const;
};

// Seconds spent and counts, accumulated over calls.
struct Timings {
  double pairs = 0.0;     // neighbour search
  double assembly = 0.0;  // resistance scalars, R (or M∞), right-hand sides
  double solve = 0.0;     // factorisation and substitution
  long updates = 0;       // update() calls
  long iterations = 0;    // conjugate-gradient iterations (iterative solver)
  long indefinite = 0;    // solves where R was not positive definite (LU used)
};

class Model {
 public:
  virtual ~Model() = default;

  // Plan for positions x (N, 3, unwrapped allowed), unit orientations e (N, 3) and the
  // lattice of images at this instant: list the pairs closer than pair_range(), refuse
  // touching or overlapping spheres (core::OverlapError), assemble and factorise.
  virtual void update(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice) = 0;
  // Centre distance below which update() lists pairs (∞: every minimum-image pair).
  virtual double pair_range() const = 0;

  // Φ:E (6N) added to fl for the uniform strain e (5-vector).
  virtual void add_strain_force(const Vec5& e, Eigen::Ref<Eigen::VectorXd> fl) const = 0;
  // F_sq, L_sq (6N) added to fl and, if stresslet is given, S_sq (N × 5) added to it, for
  // held squirmers of modes B1, B2 with the last update's orientations (squirming.md §3 for
  // a model that uses pairs, over this model's pairs).
  virtual void add_squirming(const forcing::SquirmingModel& squirming, double B1, double B2,
                             Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet) const = 0;

  // U (6N × k) with R·U = B for the k columns of B. exact: a direct solve also where the
  // model iterates (the stress wants the exact solution). Throws core::SimulationError when
  // the solve fails (CG not converged, R singular, or not positive definite under
  // FactorisationPolicy::Cholesky).
  virtual void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& u, bool exact = false) = 0;

  // R_SE:E per particle (N × 5), the isolated spheres' (20/3)πE included.
  virtual void strain_stresslet(const Vec5& e, RowMatX5& s) const = 0;
  // −R_SU·u_c (N × 5) into s[c] for each velocity column u_c of u (6N × k).
  virtual void velocity_stresslets(const Eigen::MatrixXd& u, std::vector<RowMatX5>& s) const = 0;

  // The last update's pairs (r < pair_range(), sorted) and their smallest gap (∞ if none).
  const box::PairList& pairs() const { return pairs_; }
  double min_gap() const { return min_gap_; }
  int size() const { return n_; }
  const Timings& timings() const { return timings_; }
  void reset_timings() { timings_ = Timings{}; }
  // The factorisation policy's memory (Factorisation::state), for exact restarts.
  long factorisation_state() const { return factorisation_.state(); }
  void set_factorisation_state(long s) { factorisation_.set_state(s); }

 protected:
  explicit Model(FactorisationPolicy policy) : factorisation_(policy) {}
  // Lists the pairs closer than pair_range() into pairs_ (timed), checks the gaps, keeps
  // x, e and the lattice.
  void list_pairs(box::ConstRefX3 x, box::ConstRefX3 e, const box::Lattice& lattice);

  box::PairList pairs_;
  double min_gap_ = std::numeric_limits<double>::infinity();
  int n_ = 0;
  core::RowMatX3 x_, e_;  // positions and orientations of the last update
  box::Lattice lattice_ = box::Lattice::unbounded();
  mutable Timings timings_;  // also accumulated by the lazy assembly of const methods
  Factorisation factorisation_;
};

// Centre distance below which a squirmer's B1 source dipole is added to its far partners
// (forcing::add_source_dipoles; beyond it F changes by < 6π(B1/3)/10³ ≈ 0.01 B1, 5e-4 of
// the squirmer's thrust), capped by the lattice's L/2.
inline constexpr double kSourceDipoleRange = 10.0;

// The far partners of the last update (r_lub ≤ r < min(kSourceDipoleRange, L/2)) with the B1
// source dipoles of their squirmers (the stokesian model's far field; listed: the pairs the
// model lists, closer than listed_range).
void add_far_source_dipoles(const box::Lattice& lattice, box::ConstRefX3 x, box::ConstRefX3 e,
                            const box::PairList& listed, double listed_range, double r_lub,
                            double B1, Eigen::Ref<Eigen::VectorXd> fl, RowMatX5* stresslet);

// The model of a spec over the exact inert two-sphere functions `exact` (resistance.md; the
// pairwise model sums them, the others use them for the near-pair corrections).
std::unique_ptr<Model> make_model(const ModelSpec& spec, ResistanceFunctions exact);

}  // namespace squirmers::hydrodynamics
