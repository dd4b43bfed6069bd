// squirmers._core.run: run settings and the frame loop (Runner) with exact checkpoints.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "squirmers/run/identity.hpp"
#include "squirmers/run/runner.hpp"
#include "squirmers/run/threads.hpp"
#include "squirmers/pairdb/table.hpp"

namespace py = pybind11;
using namespace squirmers;
using namespace squirmers::run;

namespace {
py::dict frame_dict(const Frame& f) {
  py::dict d;
  d["index"] = f.index;
  d["t"] = f.t;
  d["step"] = f.step;
  d["position"] = f.x;
  d["image"] = f.image;
  d["orientation"] = f.e;
  d["edges"] = core::Mat3(f.edges);
  d["offset"] = f.offset;
  d["min_gap"] = f.min_gap;
  d["polar_order"] = core::Vec3(f.polar_order);
  if (f.has_stress) {
    // (7, 3, 3): the pieces' particle averages, in stress.PIECES order.
    py::array_t<double> p({py::ssize_t(stress::kNumPieces), py::ssize_t(3), py::ssize_t(3)});
    std::copy(f.pieces.data(), f.pieces.data() + 9 * stress::kNumPieces, p.mutable_data());
    d["stress_pieces"] = p;
    d["velocity"] = core::Vec3(f.U);
    d["angular_velocity"] = core::Vec3(f.W);
  }
  return d;
}

// Checkpoint <-> dict of numpy arrays and numbers (the run file's restart slot).
py::dict checkpoint_dict(const dynamics::Checkpoint& c) {
  py::dict d;
  d["x"] = c.state.x;
  d["e"] = c.state.e;
  d["t"] = c.state.t;
  d["step"] = c.state.step;
  d["min_gap_seen"] = c.min_gap_seen;
  d["factorisation_state"] = c.factorisation_state;
  d["scalars"] = py::array(py::cast(c.integrator.scalars));
  const auto k = static_cast<py::ssize_t>(c.integrator.vectors.size());
  const py::ssize_t len = 6 * c.state.x.rows();
  py::array_t<double> v({k, len});
  for (py::ssize_t i = 0; i < k; ++i)
    std::copy(c.integrator.vectors[i].data(), c.integrator.vectors[i].data() + len,
              v.mutable_data(i, 0));
  d["vectors"] = v;
  return d;
}

dynamics::Checkpoint checkpoint_from(const py::dict& d) {
  dynamics::Checkpoint c;
  c.state.x = d["x"].cast<core::RowMatX3>();
  c.state.e = d["e"].cast<core::RowMatX3>();
  c.state.t = d["t"].cast<double>();
  c.state.step = d["step"].cast<long>();
  c.min_gap_seen = d["min_gap_seen"].cast<double>();
  c.factorisation_state = d["factorisation_state"].cast<long>();
  c.integrator.scalars = d["scalars"].cast<std::vector<double>>();
  auto v = py::array_t<double, py::array::c_style | py::array::forcecast>(d["vectors"]);
  if (v.ndim() != 2) throw std::invalid_argument("checkpoint vectors must be a 2-d array");
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    c.integrator.vectors.emplace_back(Eigen::Map<const Eigen::VectorXd>(v.data(i, 0), v.shape(1)));
  return c;
}
}  // namespace

squirmers::dynamics::PairTablePtr shared_table(const squirmers::pairdb::PairTable* table);  // bind_dynamics.cpp

void bind_run(py::module_& m) {
  auto r = m.def_submodule("run", "Run settings and the frame loop (docs/runfile.md)");

  r.def("resistance_identity", &resistance_identity,
        "The inert resistance evaluator in use (run files' /parameters/database)");
  r.def("squirming_identity", &squirming_identity, py::arg("scene"), py::arg("table_hash"),
        "The squirming model a scene runs with ('pairdb sha256:<hash>', 'solitary', 'pairdb')");

  r.def("eigen_threads", &eigen_threads, "Threads of Eigen's dense kernels");
  r.def("set_eigen_threads", &set_eigen_threads, py::arg("n"));
  r.def("default_run_threads", &default_run_threads,
        "One thread for engine runs unless OMP_NUM_THREADS is set; returns the previous count");

  py::class_<Settings>(r, "Settings")
      .def(py::init<>())
      .def_readwrite("t_end", &Settings::t_end)
      .def_readwrite("average_from", &Settings::average_from)
      .def_readwrite("frame_interval", &Settings::frame_interval)
      .def_readwrite("restart_every", &Settings::restart_every)
      .def_readwrite("stress", &Settings::stress)
      .def("validate", &Settings::validate, py::arg("scene"))
      .def_property_readonly("frames", &Settings::frames);

  py::class_<Runner>(r, "Runner")
      .def(py::init([](dynamics::Scene scene, Settings settings, const pairdb::PairTable* table) {
             return std::make_unique<Runner>(std::move(scene), settings, shared_table(table));
           }),
           py::arg("scene"), py::arg("settings"), py::arg("pair_table") = nullptr)
      .def_property_readonly("next_index", &Runner::next_index)
      .def_property_readonly("done", &Runner::done)
      .def("next_frame",
           [](Runner& run) {
             Frame f;
             {
               py::gil_scoped_release release;
               f = run.next_frame();
             }
             return frame_dict(f);
           })
      .def("checkpoint", [](Runner& run) { return checkpoint_dict(run.simulation().checkpoint()); })
      .def(
          "restore",
          [](Runner& run, const py::dict& c, long index) { run.restore(checkpoint_from(c), index); },
          py::arg("checkpoint"), py::arg("index"))
      .def(
          "restore_state",
          [](Runner& run, const py::dict& c, long index) {
            run.restore_state(checkpoint_from(c), index);
          },
          py::arg("checkpoint"), py::arg("index"),
          "restore() with the integrator started afresh (a resume with another dt)");
}
