// squirmers._core.run: run settings and the frame loop (Runner) with exact checkpoints.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "squirmers/dynamics/scene_fields.hpp"
#include "squirmers/run/drive.hpp"
#include "squirmers/run/identity.hpp"
#include "squirmers/run/progress.hpp"
#include "squirmers/run/run_layout.hpp"
#include "squirmers/run/runner.hpp"
#include "squirmers/run/threads.hpp"
#include "squirmers/pairdb/table.hpp"

namespace py = pybind11;
using namespace squirmers;
using namespace squirmers::run;

namespace {
// A frame as {"index", "t", "step", "elements": {path: value in its frame shape}} (the
// values both writers append: run_layout.hpp's frame_value).
py::dict frame_dict(const Frame& f) {
  py::dict d;
  d["index"] = f.index;
  d["t"] = f.t;
  d["step"] = f.step;
  py::dict elements;
  const long n = static_cast<long>(f.x.rows());
  for (const Element& e : run_elements()) {
    if (e.stress_only && !f.has_stress) continue;
    const std::vector<std::int64_t> shape = frame_shape(e, n);
    const std::vector<double> v = frame_value(f, e);
    py::array_t<double> a(std::vector<py::ssize_t>(shape.begin(), shape.end()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    elements[e.path] = e.integer ? py::object(a.attr("astype")("int64")) : py::object(a);
  }
  d["elements"] = elements;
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
py::object restart_to_python(const std::optional<Restart>& r) {
  if (!r) return py::none();
  return py::make_tuple(checkpoint_dict(r->checkpoint), r->frame);
}

// A RunStore implemented in Python (squirmers.runfile.RunFile): run::drive calls its methods
// with the frame, the checkpoint and the restart as dicts, holding the GIL for each call.
class PyRunStore : public RunStore {
 public:
  std::optional<Restart> restart() override {
    py::gil_scoped_acquire gil;
    const py::object r = call("restart")();
    if (r.is_none()) return std::nullopt;
    const auto t = r.cast<py::tuple>();
    return Restart{checkpoint_from(t[0].cast<py::dict>()), t[1].cast<long>()};
  }
  void truncate(long frames) override {
    py::gil_scoped_acquire gil;
    call("truncate")(frames);
  }
  void append(const Frame& f) override {
    py::gil_scoped_acquire gil;
    call("append")(frame_dict(f));
  }
  void write_restart(const dynamics::Checkpoint& c, long frame) override {
    py::gil_scoped_acquire gil;
    call("write_restart")(checkpoint_dict(c), frame);
  }
  void write_dt(double dt) override {
    py::gil_scoped_acquire gil;
    call("write_dt")(dt);
  }

 private:
  py::function call(const char* name) {
    py::function fn = py::get_override(static_cast<const RunStore*>(this), name);
    if (!fn) throw std::logic_error(std::string("RunStore subclass lacks ") + name);
    return fn;
  }
};
}  // namespace

squirmers::dynamics::PairTablePtr shared_table(const squirmers::pairdb::PairTable* table);  // bind_dynamics.cpp
squirmers::dynamics::FieldValue field_from_python(const squirmers::dynamics::SceneField& f,
                                                  const py::object& v);  // bind_dynamics.cpp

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

  r.attr("RUN_FILE_FORMAT") = kRunFileFormat;
  r.def(
      "elements_for",
      [](const std::vector<std::string>& record, bool periodic, bool stress, long n) {
        py::list out;
        for (const Element& e : elements_for(record, periodic, stress))
          out.append(py::make_tuple(e.path, frame_shape(e, n), e.integer ? "int64" : "float64"));
        return out;
      },
      py::arg("record"), py::arg("periodic"), py::arg("stress"), py::arg("n"),
      "The run file's elements for a run: (path, per-frame shape, dtype), in file order");
  r.def("element_paths", [] {
    std::vector<std::string> out;
    for (const Element& e : run_elements()) out.emplace_back(e.path);
    return out;
  }, "Every element a run file may hold, in file order");
  r.def(
      "scene_from_record",
      [](const py::list& record) {
        std::vector<std::pair<std::string, dynamics::FieldValue>> rec;
        for (const auto& item : record) {
          const auto t = item.cast<py::tuple>();
          const std::string name = t[0].cast<std::string>();
          rec.emplace_back(name, field_from_python(dynamics::scene_field(name), t[1]));
        }
        return scene_from_record(rec);
      },
      py::arg("record"), "The scene of a run file's /parameters/scene record [(name, value)]");
  r.def(
      "check_identity",
      [](const std::string& path, const std::string& resistance, const std::string& squirming_model,
         const dynamics::Scene& scene, const pairdb::PairTable* table) {
        check_identity(path, resistance, squirming_model, scene, shared_table(table));
      },
      py::arg("path"), py::arg("resistance"), py::arg("squirming_model"),
        py::arg("scene"), py::arg("table"),
        "ValueError naming the file unless its recorded identity matches this build and its table");

  py::class_<RunStore, PyRunStore>(r, "RunStore").def(py::init<>());
  r.def(
      "drive",
      [](Runner& runner, RunStore& store, std::optional<double> dt, std::optional<long> stop_after,
         const py::object& progress) {
        DriveOptions o;
        o.dt = dt;
        o.stop_after = stop_after;
        if (!progress.is_none())
          o.progress = [progress](double t, double t_end) {
            py::gil_scoped_acquire gil;
            progress(t, t_end);
          };
        py::gil_scoped_release release;
        return drive(runner, store, o);
      },
      py::arg("runner"), py::arg("store"), py::arg("dt") = py::none(), py::arg("stop_after") = py::none(),
      py::arg("progress") = py::none(),
      "The frame loop (run/drive.hpp) into a RunStore; returns the frames written");

  py::class_<Progress>(r, "Progress")
      .def(py::init<double, double, bool, double>(), py::arg("t_end"), py::arg("t_start"), py::arg("tty"),
           py::arg("every"))
      .def("update", &Progress::update, py::arg("t"), "The text to write after a frame at t ('' if none)");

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
