// squirmers._core.bem: the Stokes BEM for one or two spheres (cpp/squirmers/bem/).
// Arrays: (N, 3) float64 C-contiguous velocities are read without copies; results are new
// arrays. Long calls (assembly + factorisation, solves) release the GIL.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "squirmers/bem/bem_solver.hpp"
#include "squirmers/bem/boundary_velocity.hpp"
#include "squirmers/bem/resolution.hpp"
#include "squirmers/bem/rigid_resistance.hpp"
#include "squirmers/bem/squirming_functions.hpp"
#include "squirmers/core/errors.hpp"

namespace py = pybind11;
using squirmers::core::ConstMapX3;
using squirmers::core::Mat3;
using squirmers::core::RowMatX3;
using squirmers::core::Vec3;
namespace bem = squirmers::bem;

namespace {

using CArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

ConstMapX3 as_map(const char* name, const CArray& a) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(squirmers::core::concat(name, " must have shape (N, 3)"));
  return {a.data(), a.shape(0), 3};
}

py::dict to_dict(const bem::Solution& s, int alpha) {
  const auto& m = s.moments[alpha];
  py::dict d;
  d["traction"] = s.traction[alpha];
  d["force"] = m.force;
  d["torque"] = m.torque;
  d["stresslet"] = m.stresslet;
  d["stresslet_traction"] = m.stresslet_traction;
  d["stresslet_velocity"] = m.stresslet_velocity;
  return d;
}

py::list to_list(const bem::Solution& s) {
  py::list out;
  for (size_t a = 0; a < s.moments.size(); ++a) out.append(to_dict(s, static_cast<int>(a)));
  return out;
}

}  // namespace

void bind_bem(py::module_& parent) {
  auto m = parent.def_submodule("bem", "Stokes boundary element solver for one or two spheres");
  m.attr("DEFAULT_PAIR_LEVEL") = bem::kDefaultPairLevel;
  m.attr("DEFAULT_SINGLE_LEVEL") = bem::kDefaultSingleLevel;
  m.attr("MIN_GAP") = bem::kMinGap;
  m.def("required_level", &bem::required_level, py::arg("gap"),
        "Coarsest level that resolves the gap eps = r/a - 2 to the documented accuracy");
  m.def(
      "default_grading",
      [](double gap) {
        const auto g = bem::default_grading(gap);
        return py::make_tuple(g.delta, g.width);
      },
      py::arg("gap"), "(delta, width) of the default mesh grading for the gap");
  m.def("squirming_names", [] {
    py::list l;
    for (const char* n : bem::squirming_names()) l.append(n);
    return l;
  });
  m.def("resistance_names", [] {
    py::list l;
    for (const char* n : bem::resistance_names()) l.append(n);
    return l;
  });

  py::class_<bem::BemSolver>(m, "BemSolver")
      .def(py::init([](int level, const Vec3& centre) {
             return bem::BemSolver(level, centre);
           }),
           py::arg("level"), py::arg("centre"), py::call_guard<py::gil_scoped_release>(),
           "One sphere of radius 1 at centre, uniform mesh")
      .def(py::init([](int level, const Vec3& c1, const Vec3& c2, double delta, double width) {
             bem::Grading g;
             g.delta = delta;
             g.width = width;
             return bem::BemSolver(level, c1, c2, g);
           }),
           py::arg("level"), py::arg("c1"), py::arg("c2"), py::arg("delta"), py::arg("width"),
           py::call_guard<py::gil_scoped_release>(),
           "Two spheres of radius 1 at c1, c2; sphere 1 graded towards sphere 2 (delta = 0: "
           "uniform)")
      .def_property_readonly("num_spheres", &bem::BemSolver::num_spheres)
      .def_property_readonly("num_nodes", &bem::BemSolver::num_nodes)
      .def_property_readonly("num_unknowns", &bem::BemSolver::num_unknowns)
      .def_property_readonly("assembly_seconds", &bem::BemSolver::assembly_seconds)
      .def_property_readonly("factor_seconds", &bem::BemSolver::factor_seconds)
      .def_property_readonly("matrix_bytes", &bem::BemSolver::matrix_bytes)
      .def("nodes", [](const bem::BemSolver& s, int a) { return RowMatX3(s.mesh(a).nodes); },
           py::arg("alpha"), "(N, 3) node positions of sphere alpha")
      .def("centre", [](const bem::BemSolver& s, int a) { return Vec3(s.mesh(a).centre); },
           py::arg("alpha"))
      .def("elements",
           [](const bem::BemSolver& s, int a) {
             const auto& el = s.mesh(a).elements;
             py::array_t<int> out({static_cast<py::ssize_t>(el.size()), py::ssize_t{6}});
             auto r = out.mutable_unchecked<2>();
             for (size_t e = 0; e < el.size(); ++e)
               for (int k = 0; k < 6; ++k) r(e, k) = el[e][k];
             return out;
           },
           py::arg("alpha"), "(E, 6) node indices of the quadratic elements")
      .def("pole_element_size",
           [](const bem::BemSolver& s) { return s.mesh(0).pole_element_size(); })
      .def("max_element_size", [](const bem::BemSolver& s) { return s.mesh(0).max_element_size(); })
      .def(
          "solve",
          [](const bem::BemSolver& s, const CArray& u1, std::optional<CArray> u2) {
            const ConstMapX3 m1 = as_map("u1", u1);
            bem::Solution sol;
            if (u2) {
              const ConstMapX3 m2 = as_map("u2", *u2);
              py::gil_scoped_release release;
              sol = s.solve(m1, m2);
            } else {
              py::gil_scoped_release release;
              sol = s.solve(m1);
            }
            return to_list(sol);
          },
          py::arg("u1"), py::arg("u2") = py::none(),
          "Tractions and force/torque/stresslet per sphere for nodal velocities (N, 3)")
      .def("rigid_resistance", [](const bem::BemSolver& s) { return bem::rigid_resistance(s); },
           py::call_guard<py::gil_scoped_release>(), "The 22 resistance functions (resistance.md §1)")
      .def("squirming_functions",
           [](const bem::BemSolver& s) { return bem::squirming_functions(s); },
           py::call_guard<py::gil_scoped_release>(),
           "The 22 squirmer-pair functions (squirming.md §1)")
      .def("mode2_slip",
           [](const bem::BemSolver& s, int a, const Mat3& E) { return bem::mode2_slip(s.mesh(a), E); },
           py::arg("alpha"), py::arg("E"))
      .def("rigid_velocity",
           [](const bem::BemSolver& s, int a, const Vec3& U, const Vec3& W) {
             return bem::rigid_velocity(s.mesh(a), U, W);
           },
           py::arg("alpha"), py::arg("U"), py::arg("Omega"))
      .def("linear_velocity",
           [](const bem::BemSolver& s, int a, const Mat3& E) {
             return bem::linear_velocity(s.mesh(a), E);
           },
           py::arg("alpha"), py::arg("E"))
      .def("squirmer_slip",
           [](const bem::BemSolver& s, int a, const Vec3& e, double B1, double B2) {
             return bem::squirmer_slip(s.mesh(a), e, B1, B2);
           },
           py::arg("alpha"), py::arg("e"), py::arg("B1"), py::arg("B2"));
}
