#include "squirmers/dynamics/scene_fields.hpp"

#include <climits>
#include <stdexcept>

#include "squirmers/core/errors.hpp"
#include "squirmers/core/names.hpp"

namespace squirmers::dynamics {

namespace {
using core::concat;

const char* kind_name(FieldKind k) {
  switch (k) {
    case FieldKind::Integer: return "an integer";
    case FieldKind::Number: return "a number";
    case FieldKind::OptionalNumber: return "a number or absent";
    case FieldKind::Choice: return "a string";
    case FieldKind::Vector3: return "a 3-vector";
    case FieldKind::Rows: return "an (n, 3) array";
  }
  return "?";
}

// The value of kind T held by v; std::invalid_argument naming the field otherwise.
template <class T>
const T& held(const std::string& name, FieldKind kind, const FieldValue& v) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::invalid_argument(concat(name, " must be ", kind_name(kind)));
}

SceneField number(const char* name, double Scene::*m, const char* doc) {
  return {name, FieldKind::Number, {}, doc, [m](const Scene& s) -> FieldValue { return s.*m; },
          [name, m](Scene& s, const FieldValue& v) { s.*m = held<double>(name, FieldKind::Number, v); }};
}

SceneField optional(const char* name, std::optional<double> Scene::*m, const char* doc) {
  return {name, FieldKind::OptionalNumber, {}, doc,
          [m](const Scene& s) -> FieldValue {
            if (s.*m) return *(s.*m);
            return std::monostate{};
          },
          [name, m](Scene& s, const FieldValue& v) {
            if (std::holds_alternative<std::monostate>(v)) s.*m = std::nullopt;
            else s.*m = held<double>(name, FieldKind::OptionalNumber, v);
          }};
}

template <class E>
SceneField choice(E Scene::*m, const char* doc) {
  const char* name = core::Names<E>::key;
  return {name, FieldKind::Choice, core::choices<E>(), doc,
          [m](const Scene& s) -> FieldValue { return std::string(core::name(s.*m)); },
          [name, m](Scene& s, const FieldValue& v) {
            s.*m = core::parse<E>(held<std::string>(name, FieldKind::Choice, v));
          }};
}

SceneField rows(const char* name, core::RowMatX3 Scene::*m, const char* doc) {
  return {name, FieldKind::Rows, {}, doc,
          [m](const Scene& s) -> FieldValue {
            if ((s.*m).rows() == 0) return std::monostate{};
            return s.*m;
          },
          [name, m](Scene& s, const FieldValue& v) {
            if (std::holds_alternative<std::monostate>(v)) s.*m = core::RowMatX3();
            else s.*m = held<core::RowMatX3>(name, FieldKind::Rows, v);
          }};
}

std::vector<SceneField> make_fields() {
  std::vector<SceneField> f;
  f.push_back({"n", FieldKind::Integer, {}, "number of squirmers N, in [1, 10^7]",
               [](const Scene& s) -> FieldValue { return std::int64_t{s.n}; },
               [](Scene& s, const FieldValue& v) {
                 const std::int64_t n = held<std::int64_t>("n", FieldKind::Integer, v);
                 if (n < 1 || n > INT_MAX) throw std::invalid_argument(concat("n must lie in [1, 10000000], got ", n));
                 s.n = static_cast<int>(n);
               }});
  f.push_back(number("c", &Scene::c,
                     "volume fraction, in [1e-12, 0.6]; sets the cube side L = (4 pi N / (3c))^(1/3)"));
  f.push_back(choice(&Scene::domain,
                     "periodic (Lees-Edwards cube of side L) or unbounded (the start fills a cube of side L)"));
  f.push_back(choice(&Scene::flow,
                     "shear: u = (y, 0, 0), the paper's; planar-extension: u = (x, -y, 0); mixed: "
                     "u = (y, chi x, 0), chi = flow_parameter; uniaxial-extension: u = (x, -y/2, -z/2), "
                     "unbounded domain only; at unit rate when Sq is finite (periodic: the "
                     "Kraynik-Reinelt box; docs/extension.md)"));
  f.push_back(number("flow_parameter", &Scene::flow_parameter,
                     "chi of flow = mixed, in [-1, 1] without 0 (0 < chi: extension dominates, "
                     "chi < 0: rotation; written only for the mixed flow)"));
  f.push_back(number("Sq", &Scene::Sq, "squirming parameter 2 B1 / (3 a rate), >= 0; inf: still fluid"));
  f.push_back(number("beta", &Scene::beta, "B2 / B1, finite (> 0 pullers, < 0 pushers)"));
  f.push_back(choice(&Scene::squirming,
                     "pairdb: pairwise superposition of the squirmer pair database (the paper's model); "
                     "solitary: no squirming interactions"));
  f.push_back(optional("G_bh", &Scene::G_bh,
                       "bottom-heaviness on the squirming scale, >= 0, needs Sq > 0 (at most one of G_bh, G_bh_shear)"));
  f.push_back(optional("G_bh_shear", &Scene::G_bh_shear,
                       "bottom-heaviness G'_bh = G_bh Sq on the shear scale, >= 0, needs a finite Sq"));
  f.push_back({"gravity", FieldKind::Vector3, {}, "direction of gravity g-hat, finite and non-zero (normalised)",
               [](const Scene& s) -> FieldValue { return s.gravity; },
               [](Scene& s, const FieldValue& v) { s.gravity = held<core::Vec3>("gravity", FieldKind::Vector3, v); }});
  f.push_back(optional("J_sh", &Scene::J_sh,
                       "repulsion alpha1 on the shear scale, >= 0, needs a finite Sq; neither J_sh nor "
                       "J_sq: the baseline 1e-2 on the flow's scale; 0: no repulsion"));
  f.push_back(optional("J_sq", &Scene::J_sq, "repulsion alpha1 / ((2/3) B1) on the squirming scale, >= 0, needs Sq > 0"));
  f.push_back(number("alpha2", &Scene::alpha2, "repulsion range (paper 2.6), > 0"));
  f.push_back({"seed", FieldKind::Integer, {}, "seed of the random start (and of lattice orientations), >= 0",
               [](const Scene& s) -> FieldValue { return static_cast<std::int64_t>(s.seed); },
               [](Scene& s, const FieldValue& v) {
                 const std::int64_t seed = held<std::int64_t>("seed", FieldKind::Integer, v);
                 if (seed < 0) throw std::invalid_argument(concat("seed must be >= 0, got ", seed));
                 s.seed = static_cast<std::uint64_t>(seed);
               }});
  f.push_back(choice(&Scene::initial,
                     "random (seeded, gaps >= initial_min_gap), lattice (simple cubic, N a cube) or "
                     "explicit (positions, orientations)"));
  f.push_back(number("initial_min_gap", &Scene::initial_min_gap, "smallest surface gap of a random start, >= 0, in a"));
  f.push_back(rows("positions", &Scene::positions, "explicit start: (N, 3) centres, finite, in a"));
  f.push_back(rows("orientations", &Scene::orientations, "explicit start: (N, 3) directions, finite and non-zero"));
  f.push_back(choice(&Scene::integrator,
                     "ab4 (fixed step dt), dopri5 or rosw (adaptive, absolute tolerance tol, first step dt)"));
  f.push_back(number("dt", &Scene::dt, "time step (ab4) or first trial step, > 0 (docs/dynamics.md)"));
  f.push_back(number("tol", &Scene::tol, "absolute error tolerance per step of the adaptive integrators, > 0"));
  f.push_back(number("cutoff", &Scene::cutoff,
                     "hydrodynamic interaction cutoff (pairwise), centre distance in (2, L/2]; inf: every minimum-image pair"));
  f.push_back(choice(&Scene::solver,
                     "auto (dense without a cutoff, sparse with one), dense, sparse, iterative (CG to "
                     "solver_tol) or matrix-free (stokesian, periodic; docs/matrix_free.md)"));
  f.push_back(number("solver_tol", &Scene::solver_tol, "relative residual of the iterative solvers, in [1e-16, 1e-2]"));
  f.push_back(choice(&Scene::hydrodynamics,
                     "stokesian (default: Ewald-summed far field plus near pairs), pairwise (the "
                     "paper's method; indefinite R) or lubrication (isolated spheres plus near pairs)"));
  f.push_back(number("r_lub", &Scene::r_lub, "near-pair range of stokesian and lubrication, in (2, L/2]"));
  f.push_back(number("ewald_tol", &Scene::ewald_tol, "accuracy of the Ewald-summed far field (stokesian, periodic), in [1e-11, 1e-2]"));
  return f;
}
}  // namespace

const std::vector<SceneField>& scene_fields() {
  static const std::vector<SceneField> fields = make_fields();
  return fields;
}

const SceneField& scene_field(const std::string& name) {
  for (const SceneField& f : scene_fields())
    if (f.name == name) return f;
  std::string allowed;
  for (const SceneField& f : scene_fields()) allowed += (allowed.empty() ? "" : ", ") + f.name;
  throw std::invalid_argument("unknown scene key: " + name + " (allowed: " + allowed + ")");
}

std::vector<std::pair<std::string, FieldValue>> scene_record(const Scene& scene) {
  const Scene s = scene.with_explicit_repulsion();
  std::vector<std::pair<std::string, FieldValue>> out;
  for (const SceneField& f : scene_fields()) {
    FieldValue v = f.get(s);
    if (!std::holds_alternative<std::monostate>(v)) out.emplace_back(f.name, std::move(v));
  }
  return out;
}

}  // namespace squirmers::dynamics
