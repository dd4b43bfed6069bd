// squirmers._core.dynamics: the scene, the engine (Simulation) and its recorded trajectory.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <type_traits>

#include "squirmers/dynamics/scene_fields.hpp"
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

// A scene field's value as Python: None, int, float, str, a 3-tuple or an (n, 3) array.
py::object field_to_python(const FieldValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return py::none();
        else if constexpr (std::is_same_v<T, core::Vec3>) return py::make_tuple(x.x(), x.y(), x.z());
        else return py::cast(x);
      },
      v);
}

}  // namespace

// A Python value for field f, by its kind; std::invalid_argument (ValueError) naming the
// field: a whole number for n and seed (8.5 is refused, 8.0 taken), a number, None for an
// absent optional or explicit array, a string for a choice, a 3-vector, an (n, 3) array.
FieldValue field_from_python(const SceneField& f, const py::object& v) {
  const std::string repr = py::repr(v);
  const bool absent = v.is_none();
  auto number = [&]() -> double {
    if (py::isinstance<py::str>(v) || py::isinstance<py::bool_>(v) || absent)
      throw std::invalid_argument(f.name + " must be a number, got " + repr);
    try {
      return py::float_(v).cast<double>();
    } catch (const py::error_already_set&) {
      throw std::invalid_argument(f.name + " must be a number, got " + repr);
    }
  };
  switch (f.kind) {
    case FieldKind::Integer: {
      const double x = number();
      if (!(std::isfinite(x) && x == std::floor(x) && std::abs(x) < 9.2e18))
        throw std::invalid_argument(f.name + " must be a whole number, got " + repr);
      return py::isinstance<py::int_>(v) ? v.cast<std::int64_t>() : static_cast<std::int64_t>(x);
    }
    case FieldKind::Number: return number();
    case FieldKind::OptionalNumber:
      if (absent) return std::monostate{};
      return number();
    case FieldKind::Choice: {
      if (!py::isinstance<py::str>(v)) {
        std::string allowed;
        for (const auto& c : f.choices) allowed += (allowed.empty() ? "" : ", ") + c;
        throw std::invalid_argument(f.name + " must be one of " + allowed + "; got " + repr);
      }
      return v.cast<std::string>();
    }
    case FieldKind::Vector3: {
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
      if (!a || a.ndim() != 1 || a.shape(0) != 3)
        throw std::invalid_argument(f.name + " must be a 3-vector, got " + repr);
      return core::Vec3(a.at(0), a.at(1), a.at(2));
    }
    case FieldKind::Rows: {
      if (absent) return std::monostate{};
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
      if (!a || a.ndim() != 2 || a.shape(1) != 3)
        throw std::invalid_argument(f.name + " must have shape (n, 3), got " +
                                    (a ? std::string(py::str(py::tuple(a.attr("shape")))) : repr));
      return core::RowMatX3(Eigen::Map<const core::RowMatX3>(a.data(), a.shape(0), 3));
    }
  }
  return std::monostate{};
}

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
  bind_names<DomainKind>(d, "DomainKind");
  bind_names<FlowKind>(d, "FlowKind");
  bind_names<InitialKind>(d, "InitialKind");
  bind_names<IntegratorKind>(d, "IntegratorKind");
  bind_names<hydrodynamics::SolverKind>(d, "SolverKind");
  bind_names<SquirmingKind>(d, "SquirmingKind");
  bind_names<hydrodynamics::ModelKind>(d, "ModelKind");

  // The scene's fields as properties, from the one field table (scene_fields.hpp): Python
  // values in, checked by the field's kind, and out.
  py::class_<Scene> scene(d, "Scene");
  scene.def(py::init<>())
      .def("validate", &Scene::validate)
      .def_property_readonly("side", &Scene::side)
      .def("make_domain", &Scene::make_domain, "the scene's domain (box.Domain)")
      .def_property_readonly(
          "forcing_gradient", [](const Scene& s) { return s.forcing().gradient; },
          "the background flow's velocity gradient (3, 3; zero in still fluid)")
      .def_property_readonly("B1", &Scene::B1)
      .def_property_readonly("B2", &Scene::B2)
      .def_property_readonly("gravity_torque", &Scene::gravity_torque)
      .def_property_readonly("alpha1", &Scene::alpha1)
      .def_property_readonly("uses_pair_table", &Scene::uses_pair_table);
  for (const SceneField& f : scene_fields())
    scene.def_property(
        f.name.c_str(), py::cpp_function([&f](const Scene& s) { return field_to_python(f.get(s)); }),
        py::cpp_function([&f](Scene& s, const py::object& v) { f.set(s, field_from_python(f, v)); }),
        f.doc.c_str());
  d.def(
      "scene_fields",
      [] {
        const Scene defaults;
        py::list out;
        for (const SceneField& f : scene_fields()) {
          py::dict e;
          e["name"] = f.name;
          e["kind"] = core::name(f.kind);
          e["choices"] = f.choices;
          e["doc"] = f.doc;
          e["default"] = field_to_python(f.get(defaults));
          out.append(e);
        }
        return out;
      },
      "The scene's fields in file order: name, kind (integer, number, optional, choice, vector3, rows), "
      "choices, doc, default (Scene())");
  d.def(
      "scene_record",
      [](const Scene& s) {
        py::list out;
        for (const auto& [name, value] : scene_record(s)) out.append(py::make_tuple(name, field_to_python(value)));
        return out;
      },
      py::arg("scene"),
      "The scene as written to files: (name, value) of every field that has a value, the baseline "
      "repulsion written out as the key it means");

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
      .def(
          "set_state",
          [](Simulation& s, const py::object& x, const py::object& e, double t) {
            // Arrays converted as the scene's explicit start is (field kind Rows), then the
            // engine's checks (check_explicit_state, overlaps).
            auto rows = [](const char* name, const py::object& v) {
              const FieldValue f = field_from_python(scene_field(name), v);
              if (std::holds_alternative<std::monostate>(f))
                throw std::invalid_argument(std::string(name) + " must have shape (n, 3), got None");
              return std::get<core::RowMatX3>(f);
            };
            s.set_state(rows("positions", x), rows("orientations", e), t);
          },
          py::arg("positions"), py::arg("orientations"), py::arg("t"))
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
