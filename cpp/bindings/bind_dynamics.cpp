// squirmers._core.dynamics: the scene, the engine (Simulation) and its recorded trajectory.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/pairdb/table.hpp"

namespace py = pybind11;
using namespace squirmers;
using namespace squirmers::dynamics;

namespace {
// (M, N, 3) float64 array from M (N, 3) matrices.
py::array_t<double> stack(const std::vector<core::RowMatX3>& v, int n) {
  const auto m = static_cast<py::ssize_t>(v.size());
  py::array_t<double> out({m, py::ssize_t(n), py::ssize_t(3)});
  double* p = out.mutable_data();
  for (const auto& a : v) {
    std::copy(a.data(), a.data() + 3 * n, p);
    p += 3 * n;
  }
  return out;
}
}  // namespace

// A pair table argument (None: no table) as the engine's shared table (a copy of its arrays).
PairTablePtr shared_table(const pairdb::PairTable* table) {
  return table ? std::make_shared<const pairdb::PairTable>(*table) : nullptr;
}

namespace {
template <class E>
void bind_names(py::module_& m, const char* python_name) {
  py::enum_<E> e(m, python_name);
  for (const auto& [value, name] : core::Names<E>::table) e.value(name, value);
}
}  // namespace

void bind_dynamics(py::module_& m) {
  auto d = m.def_submodule("dynamics", "Scene, state and integrators (model.md §3, §9)");

  // Enumerations with the names of their core::Names tables (one source for the strings).
  bind_names<DomainType>(d, "DomainType");
  bind_names<FlowType>(d, "FlowType");
  bind_names<InitialType>(d, "InitialType");
  bind_names<IntegratorType>(d, "IntegratorType");
  bind_names<hydrodynamics::SolverKind>(d, "SolverChoice");
  bind_names<SquirmingChoice>(d, "SquirmingChoice");
  bind_names<hydrodynamics::ModelKind>(d, "Hydrodynamics");

  py::class_<Scene>(d, "Scene")
      .def(py::init<>())
      .def_readwrite("n", &Scene::n)
      .def_readwrite("c", &Scene::c)
      .def_readwrite("domain", &Scene::domain)
      .def_readwrite("flow", &Scene::flow)
      .def_readwrite("Sq", &Scene::Sq)
      .def_readwrite("beta", &Scene::beta)
      .def_readwrite("squirming", &Scene::squirming)
      .def_readwrite("G_bh", &Scene::G_bh)
      .def_readwrite("G_bh_shear", &Scene::G_bh_shear)
      .def_readwrite("gravity", &Scene::gravity)
      .def_readwrite("J_sh", &Scene::J_sh)
      .def_readwrite("J_sq", &Scene::J_sq)
      .def_readwrite("alpha2", &Scene::alpha2)
      .def_readwrite("seed", &Scene::seed)
      .def_readwrite("initial", &Scene::initial)
      .def_readwrite("initial_min_gap", &Scene::initial_min_gap)
      .def_readwrite("positions", &Scene::positions)
      .def_readwrite("orientations", &Scene::orientations)
      .def_readwrite("integrator", &Scene::integrator)
      .def_readwrite("dt", &Scene::dt)
      .def_readwrite("tol", &Scene::tol)
      .def_readwrite("cutoff", &Scene::cutoff)
      .def_readwrite("solver", &Scene::solver)
      .def_readwrite("solver_tol", &Scene::solver_tol)
      .def_readwrite("hydrodynamics", &Scene::hydrodynamics)
      .def_readwrite("r_lub", &Scene::r_lub)
      .def_readwrite("ewald_tol", &Scene::ewald_tol)
      .def("validate", &Scene::validate)
      .def_property_readonly("side", &Scene::side)
      .def_property_readonly("B1", &Scene::B1)
      .def_property_readonly("B2", &Scene::B2)
      .def_property_readonly("torque", &Scene::gravity_torque)
      .def_property_readonly("alpha1", &Scene::alpha1)
      .def_property_readonly("uses_pair_table", &Scene::uses_pair_table);

  py::class_<Simulation>(d, "Simulation")
      .def(py::init([](Scene scene, const pairdb::PairTable* table) {
             return std::make_unique<Simulation>(std::move(scene), shared_table(table));
           }),
           py::arg("scene"), py::arg("pair_table") = nullptr)
      .def_property_readonly("scene", &Simulation::scene)
      .def_property_readonly("n", [](const Simulation& s) { return s.scene().n; })
      .def("state",
           [](const Simulation& s) {
             const State st = s.state();
             return py::make_tuple(st.x, st.e, st.t, st.step, st.offset);
           })
      .def("set_state", &Simulation::set_state, py::arg("positions").noconvert(),
           py::arg("orientations").noconvert(), py::arg("t"))
      .def("wrapped_positions", &Simulation::wrapped_positions)
      .def(
          "velocities",
          [](Simulation& s) {
            core::RowMatX3 U, W;
            {
              py::gil_scoped_release release;
              s.velocities(U, W);
            }
            return py::make_tuple(U, W);
          })
      .def(
          "advance",
          [](Simulation& s, double t_end, long record_every) {
            Trajectory tr;
            {
              py::gil_scoped_release release;
              tr = s.advance(t_end, record_every);
            }
            const int n = s.scene().n;
            return py::make_tuple(py::array(py::cast(tr.t)), py::array(py::cast(tr.step)),
                                  stack(tr.x, n), stack(tr.e, n), py::array(py::cast(tr.min_gap)));
          },
          py::arg("t_end"), py::arg("record_every"))
      .def("right_hand_side",
           [](Simulation& s) {
             const Eigen::VectorXd& b = s.force_balance().rhs();
             return Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>(
                 Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>>(
                     b.data(), b.size() / 6, 6));
           })
      .def_property_readonly("min_gap_seen", &Simulation::min_gap_seen)
      .def_property_readonly("evaluations", &Simulation::evaluations)
      .def_property_readonly("rejected_steps", &Simulation::rejected_steps)
      .def("timings",
           [](Simulation& s) {
             const auto& t = s.force_balance().model().timings();
             py::dict out;
             out["pairs"] = t.pairs;
             out["assembly"] = t.assembly;
             out["solve"] = t.solve;
             out["updates"] = t.updates;
             out["iterations"] = t.iterations;
             out["indefinite"] = t.indefinite;
             return out;
           })
      .def("reset_timings", [](Simulation& s) { s.force_balance().model().reset_timings(); });
}
