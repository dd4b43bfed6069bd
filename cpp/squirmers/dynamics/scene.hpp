// The scene: one validated description of what is simulated (model.md §1), in the paper's
// dimensionless groups. Python mirrors it (python/squirmers/scene.py) and the TOML scene
// files are this structure.
//
// Units: a = μ = 1. With a flow (Sq finite) the time unit is 1/γ̇ (γ̇ = 1; in planar
// extension the strain rate ε̇ = 1 in its place) and B1 = (3/2)Sq (paper 2.10); in still fluid (Sq = +∞, the paper's convention) the time unit is a/B1
// (B1 = 1). B2 = βB1. Gravity torque T0 = (2/3)B1·G_bh (= G'_bh = G_bh·Sq in shear units,
// model.md §5), or G'_bh given directly (needed for inert bottom-heavy spheres, Sq = 0).
// Repulsion α1 = J_sh (shear units) or (2/3)B1·J_sq (paper 3.3); neither given: the paper's
// baseline 10⁻² on the flow's own scale (J_sh in shear, J_sq in still fluid); 0: none.
//
// The defaults are the paper's baseline scene (§3: N = 64, c = 0.1, Sq = 1, β = 5, J_sh =
// 10⁻², α2 = 1000), so `Scene{}`, Python's `Scene()` and an empty scene file are one scene.
// The fields are listed, with their docs, in scene_fields.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "squirmers/box/domain.hpp"
#include "squirmers/forcing/forcing.hpp"
#include "squirmers/hydrodynamics/model.hpp"

namespace squirmers::dynamics {

// The paper's repulsion α1 = 10⁻² on the flow's scale (§3), taken when a scene gives no J.
constexpr double kBaselineRepulsion = 1e-2;

enum class DomainKind { Periodic, Unbounded };
// The background flow at unit rate (forcing.hpp): simple shear, γ̇ = 1 (the paper's), or
// planar extension, E∞ = diag(1, −1, 0) (ε̇ = 1; a periodic box is then the Kraynik–Reinelt
// box, box/kraynik_reinelt.hpp; docs/extension.md), the mixed planar flows u∞ = (y, χx, 0)
// with χ = flow_parameter ∈ [−1, 1] \ {0} (the generalised Kraynik–Reinelt box), or uniaxial
// extension u∞ = (x, −y/2, −z/2) (unbounded domain only: no periodic lattice stays
// reproducible in it, Kraynik & Reinelt 1992).
enum class FlowKind { Shear, PlanarExtension, Mixed, UniaxialExtension };
enum class InitialKind { Random, Lattice, Explicit };
enum class IntegratorKind { AB4, DoPri5, RosW };
// F_sq (model.md §3): PairDB, the paper's model, the pairwise superposition of the squirmer
// pair database (squirming.md §3, forcing::PairSquirming over a pairdb::PairTable);
// Solitary, no squirming interactions (forcing::SolitarySquirming; comparisons, tests).
enum class SquirmingKind { PairDB, Solitary };

struct Scene {
  // Particles and box. c sets the side L = (4πN/(3c))^(1/3) of the periodic cube, and of the
  // region filled by the random or lattice start in the unbounded domain.
  int n = 64;
  double c = 0.1;
  DomainKind domain = DomainKind::Periodic;
  FlowKind flow = FlowKind::Shear;
  double flow_parameter = 0.5;  // χ of the mixed flow (flow = Mixed only)
  // Squirming: Sq = 2B1/(3aγ̇) ≥ 0, or +∞ for still fluid; β = B2/B1.
  double Sq = 1.0;
  double beta = 5.0;
  // The squirming model (dynamics/squirming_model.hpp); PairDB needs a table when Sq > 0.
  SquirmingKind squirming = SquirmingKind::PairDB;
  // Bottom-heaviness: at most one of G_bh (squirming scale, needs Sq > 0) and G_bh_shear
  // (G'_bh, shear scale, needs finite Sq); ĝ the direction of gravity (normalised here).
  std::optional<double> G_bh;
  std::optional<double> G_bh_shear;
  core::Vec3 gravity{0.0, 0.0, -1.0};
  // Repulsion: at most one of J_sh (needs finite Sq) and J_sq (needs Sq > 0); neither: the
  // baseline kBaselineRepulsion on the flow's own scale; α2 its range.
  std::optional<double> J_sh;
  std::optional<double> J_sq;
  double alpha2 = 1000.0;
  // Initial state: random (seeded, non-overlapping, surface gaps ≥ initial_min_gap),
  // simple cubic lattice (n a perfect cube; orientations random from the seed), or explicit
  // arrays (n × 3 positions and orientations; orientations are normalised).
  std::uint64_t seed = 0;
  InitialKind initial = InitialKind::Random;
  double initial_min_gap = 0.01;
  core::RowMatX3 positions;
  core::RowMatX3 orientations;
  // Integrator: fixed-step AB4 (step dt), adaptive Dormand–Prince 5(4), or the adaptive
  // linearly implicit Rosenbrock–W ROS2 with the near-contact gap Jacobian (integrators.hpp,
  // gap_jacobian.hpp); the adaptive ones take the absolute error tolerance tol per step on
  // positions in a and orientations, and dt as the first trial step.
  IntegratorKind integrator = IntegratorKind::AB4;
  // Default from benchmarks/results/pairdb_step.txt (docs/dynamics.md): the pair database's
  // near-contact squirming is stiff; dt = 1e-3 overlaps on the baseline scene, 5e-4 runs.
  double dt = 5e-4;
  double tol = 1e-6;
  // Hydrodynamic interaction cutoff (centre distance > 2; +∞: every minimum-image pair).
  double cutoff = box::kNoCutoff;
  hydrodynamics::SolverKind solver = hydrodynamics::SolverKind::Auto;
  double solver_tol = 1e-10;  // relative residual of the iterative solver
  // Hydrodynamic model (hydrodynamics/model.hpp): stokesian (the default: far field
  // Ewald-summed in the periodic box, positive definite, the one model that meets the exact
  // references; docs/dynamics.md "The default model"), pairwise (the paper's method) or
  // lubrication; r_lub their near-pair range (> 2, ≤ L/2).
  hydrodynamics::ModelKind hydrodynamics = hydrodynamics::ModelKind::Stokesian;
  double r_lub = hydrodynamics::kDefaultLubricationCutoff;
  double ewald_tol = hydrodynamics::kFastEwaldTolerance;  // stokesian, periodic: accuracy of the Ewald M∞

  // Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;

  // Derived quantities (valid after validate()).
  bool sheared() const;       // Sq finite
  bool uses_pair_table() const;  // squirming = PairDB and Sq > 0
  double side() const;        // L
  double B1() const;
  double B2() const;
  double gravity_torque() const;  // T0
  double alpha1() const;
  // This scene with the baseline repulsion written out as the key it means (J_sh = 10⁻² when
  // sheared, J_sq = 10⁻² in still fluid) when neither J_sh nor J_sq is given.
  Scene with_explicit_repulsion() const;
  box::Domain make_domain() const;
  forcing::Forcing forcing() const;
  hydrodynamics::ModelSpec model_spec() const;
};


// An explicit state's checks (Scene::validate for an explicit start, Simulation::set_state):
// shapes (n, 3), finite positions, finite non-zero orientations; std::invalid_argument
// naming the row otherwise.
void check_explicit_state(int n, box::ConstRefX3 x, box::ConstRefX3 e);

}  // namespace squirmers::dynamics

namespace squirmers::core {
template <>
struct Names<dynamics::DomainKind> {
  static constexpr const char* key = "domain";
  static constexpr std::array<std::pair<dynamics::DomainKind, const char*>, 2> table{{{dynamics::DomainKind::Periodic, "periodic"}, {dynamics::DomainKind::Unbounded, "unbounded"}}};
};
template <>
struct Names<dynamics::FlowKind> {
  static constexpr const char* key = "flow";
  static constexpr std::array<std::pair<dynamics::FlowKind, const char*>, 4> table{{{dynamics::FlowKind::Shear, "shear"}, {dynamics::FlowKind::PlanarExtension, "planar-extension"}, {dynamics::FlowKind::Mixed, "mixed"}, {dynamics::FlowKind::UniaxialExtension, "uniaxial-extension"}}};
};
template <>
struct Names<dynamics::InitialKind> {
  static constexpr const char* key = "initial";
  static constexpr std::array<std::pair<dynamics::InitialKind, const char*>, 3> table{{{dynamics::InitialKind::Random, "random"}, {dynamics::InitialKind::Lattice, "lattice"}, {dynamics::InitialKind::Explicit, "explicit"}}};
};
template <>
struct Names<dynamics::IntegratorKind> {
  static constexpr const char* key = "integrator";
  static constexpr std::array<std::pair<dynamics::IntegratorKind, const char*>, 3> table{{{dynamics::IntegratorKind::AB4, "ab4"}, {dynamics::IntegratorKind::DoPri5, "dopri5"}, {dynamics::IntegratorKind::RosW, "rosw"}}};
};
template <>
struct Names<dynamics::SquirmingKind> {
  static constexpr const char* key = "squirming";
  static constexpr std::array<std::pair<dynamics::SquirmingKind, const char*>, 2> table{{{dynamics::SquirmingKind::PairDB, "pairdb"}, {dynamics::SquirmingKind::Solitary, "solitary"}}};
};
}  // namespace squirmers::core
