#include "squirmers/dynamics/scene.hpp"

#include <cmath>
#include <limits>

#include "squirmers/core/errors.hpp"

namespace squirmers::dynamics {

using core::concat;
using core::require_greater;
using core::require_in;

namespace {
void require_nonneg(const char* name, double v) {
  if (!(std::isfinite(v) && v >= 0.0))
    throw std::invalid_argument(concat(name, " must be finite and >= 0, got ", v));
}

// The densest packing a simple cubic lattice start realises: spacing L/m > 2 with
// L = (4πm³/(3c))^(1/3), i.e. c < π/6.
constexpr double kLatticePacking = M_PI / 6.0;

int cube_root(int n) {
  int m = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n))));
  return m * m * m == n ? m : -1;
}
}  // namespace

void Scene::validate() const {
  if (n < 1 || n > 10'000'000) throw std::invalid_argument(concat("n must lie in [1, 10000000], got ", n));
  require_in("c", c, 1e-12, 0.6);
  if (!(Sq >= 0.0)) throw std::invalid_argument(concat("Sq must be >= 0 (or inf for still fluid), got ", Sq));
  core::require_finite("beta", beta);
  if (G_bh && G_bh_shear)
    throw std::invalid_argument("G_bh and G_bh_shear: give at most one");
  if (G_bh) {
    require_nonneg("G_bh", *G_bh);
    if (!(Sq > 0.0)) throw std::invalid_argument("G_bh needs Sq > 0 (for inert spheres give G_bh_shear)");
  }
  if (G_bh_shear) {
    require_nonneg("G_bh_shear", *G_bh_shear);
    if (!sheared()) throw std::invalid_argument("G_bh_shear needs a finite Sq (shear units)");
  }
  if (!gravity.allFinite() || !(gravity.norm() > 0.0))
    throw std::invalid_argument(concat("gravity must be a finite non-zero vector, got (",
                                       gravity.x(), ", ", gravity.y(), ", ", gravity.z(), ")"));
  if (J_sh && J_sq) throw std::invalid_argument("J_sh and J_sq: give at most one");
  if (J_sh) {
    require_nonneg("J_sh", *J_sh);
    if (!sheared()) throw std::invalid_argument("J_sh needs a finite Sq (shear units); use J_sq");
  }
  if (J_sq) {
    require_nonneg("J_sq", *J_sq);
    if (!(Sq > 0.0)) throw std::invalid_argument("J_sq needs Sq > 0; for inert spheres use J_sh");
  }
  require_greater("alpha2", alpha2, 0.0);
  require_nonneg("initial_min_gap", initial_min_gap);
  if (initial == InitialKind::Lattice && cube_root(n) < 0)
    throw std::invalid_argument(concat("n must be a perfect cube for a lattice start, got ", n));
  if (initial == InitialKind::Lattice && !(c < kLatticePacking))
    throw std::invalid_argument(concat("c must be < pi/6 = ", kLatticePacking,
                                       " (simple cubic close packing) for a lattice start, got ", c));
  if (initial == InitialKind::Explicit) check_explicit_state(n, positions, orientations);
  // χ of the mixed flow u = (y, χx, 0): any scene holds a value in [−1, 1]; the mixed flow
  // excludes 0 (simple shear: flow = "shear").
  if (!(flow_parameter >= -1.0 && flow_parameter <= 1.0))
    throw std::invalid_argument(concat("flow_parameter must lie in [-1, 1], got ", flow_parameter));
  if (flow == FlowKind::Mixed && flow_parameter == 0.0)
    throw std::invalid_argument(
        "flow_parameter must lie in [-1, 1] without 0 for flow = \"mixed\" (chi of u = (y, chi x, "
        "0); chi = 0 is flow = \"shear\"), got 0");
  if (flow == FlowKind::UniaxialExtension && domain == DomainKind::Periodic && sheared())
    throw std::invalid_argument(
        "flow 'uniaxial-extension' needs domain 'unbounded': no periodic lattice stays reproducible "
        "in a three-dimensional extension (Kraynik & Reinelt 1992)");
  require_greater("dt", dt, 0.0);
  require_greater("tol", tol, 0.0);
  // The pair cutoffs must fit every lattice of the run: L/2 in the Lees–Edwards cube, the
  // Kraynik–Reinelt box's smallest max_cutoff (0.4724 L) in planar extension.
  model_spec().validate(make_domain().max_cutoff());
}

void check_explicit_state(int n, box::ConstRefX3 x, box::ConstRefX3 e) {
  if (x.rows() != n)
    throw std::invalid_argument(concat("positions must have shape (n, 3) = (", n, ", 3), got (", x.rows(), ", 3)"));
  if (e.rows() != n)
    throw std::invalid_argument(concat("orientations must have shape (n, 3) = (", n, ", 3), got (", e.rows(), ", 3)"));
  for (int i = 0; i < n; ++i)
    if (!x.row(i).allFinite())
      throw std::invalid_argument(concat("positions[", i, "] must be finite, got (", x(i, 0), ", ", x(i, 1), ", ",
                                         x(i, 2), ")"));
  for (int i = 0; i < n; ++i)
    if (!e.row(i).allFinite() || !(e.row(i).norm() > 0.0))
      throw std::invalid_argument(concat("orientations[", i, "] must be finite and non-zero, got (", e(i, 0), ", ",
                                         e(i, 1), ", ", e(i, 2), ")"));
}

bool Scene::sheared() const { return std::isfinite(Sq); }
bool Scene::uses_pair_table() const { return squirming == SquirmingKind::PairDB && Sq > 0.0; }
double Scene::side() const { return box::cube_side(n, c); }
double Scene::B1() const { return sheared() ? 1.5 * Sq : 1.0; }
double Scene::B2() const { return beta * B1(); }
double Scene::gravity_torque() const {
  if (G_bh_shear) return *G_bh_shear;
  if (G_bh) return 2.0 / 3.0 * B1() * *G_bh;
  return 0.0;
}
double Scene::alpha1() const {
  const Scene s = with_explicit_repulsion();
  return s.J_sh ? *s.J_sh : 2.0 / 3.0 * B1() * *s.J_sq;
}

Scene Scene::with_explicit_repulsion() const {
  Scene s = *this;
  if (!J_sh && !J_sq) (sheared() ? s.J_sh : s.J_sq) = kBaselineRepulsion;
  return s;
}

box::Domain Scene::make_domain() const {
  if (domain != DomainKind::Periodic) return box::Domain::unbounded();
  // Planar extension and the mixed flows in a periodic box: the Kraynik–Reinelt box of the
  // flow (in still fluid the flow is off and the box is the plain cube).
  if ((flow == FlowKind::PlanarExtension || flow == FlowKind::Mixed) && sheared())
    return box::Domain::kraynik_reinelt(side(), forcing().gradient);
  return box::Domain::lees_edwards(side(), sheared() ? 1.0 : 0.0);
}

forcing::Forcing Scene::forcing() const {
  forcing::Forcing f;
  const double rate = sheared() ? 1.0 : 0.0;
  switch (flow) {
    case FlowKind::Shear: f.gradient = forcing::simple_shear(rate); break;
    case FlowKind::PlanarExtension: f.gradient = forcing::planar_extension(rate); break;
    case FlowKind::Mixed: f.gradient = forcing::mixed_planar(rate, flow_parameter); break;
    case FlowKind::UniaxialExtension: f.gradient = forcing::uniaxial_extension(rate); break;
  }
  f.B1 = Sq > 0.0 ? B1() : 0.0;
  f.B2 = Sq > 0.0 ? B2() : 0.0;
  f.gravity_torque = gravity_torque();
  f.g_hat = gravity.normalized();
  f.alpha1 = alpha1();
  f.alpha2 = alpha2;
  return f;
}

hydrodynamics::ModelSpec Scene::model_spec() const {
  hydrodynamics::ModelSpec m;
  m.kind = hydrodynamics;
  m.cutoff = cutoff;
  m.r_lub = r_lub;
  m.solver = solver;
  m.solver_tol = solver_tol;
  m.ewald_tol = ewald_tol;
  return m;
}

}  // namespace squirmers::dynamics
