// The compiled module squirmers._core: one submodule per area, each registered by its
// bind_<area>.cpp. Errors: std::invalid_argument -> ValueError (pybind11 default),
// squirmers::core::SimulationError -> RuntimeError, core::OverlapError -> OverlapError (a
// SimulationError) with the attributes i, j, gap and time.
#include <pybind11/pybind11.h>

#include "squirmers/core/errors.hpp"

namespace py = pybind11;

void bind_bem(py::module_& m);
void bind_resistance(py::module_& m);
void bind_box(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_run(py::module_& m);
void bind_stress(py::module_& m);
void bind_pairdb(py::module_& m);
void bind_stokesian(py::module_& m);
void bind_bispherical(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "squirmers C++ core (see ARCHITECTURE.md)";
  static py::exception<squirmers::core::SimulationError> simulation_error(m, "SimulationError",
                                                                          PyExc_RuntimeError);
  static py::exception<squirmers::core::OverlapError> overlap_error(m, "OverlapError",
                                                                    simulation_error.ptr());
  // Tried before the translators registered earlier (pybind11 goes from the last).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const squirmers::core::OverlapError& e) {
      py::object err = py::object(overlap_error)(e.what());  // an instance of the class
      err.attr("i") = e.i;
      err.attr("j") = e.j;
      err.attr("gap") = e.gap;
      err.attr("time") = e.time;
      PyErr_SetObject(overlap_error.ptr(), err.ptr());
    } catch (const squirmers::core::SimulationError& e) {
      py::set_error(simulation_error, e.what());
    }
  });
  bind_bem(m);
  bind_resistance(m);
  bind_box(m);
  bind_dynamics(m);
  bind_run(m);
  bind_stress(m);
  bind_pairdb(m);
  bind_stokesian(m);
  bind_bispherical(m);
}
