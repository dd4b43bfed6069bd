// squirmers._core.box: domains (unbounded, Lees–Edwards cube) and the pair search.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "squirmers/box/neighbours.hpp"

namespace py = pybind11;
using namespace squirmers;

namespace {
// Pairs as arrays: i (P,), j (P,) int64, rij (P, 3) float64, r (P,).
py::tuple pairs_to_arrays(const box::PairList& pairs) {
  const auto n = static_cast<py::ssize_t>(pairs.size());
  py::array_t<long long> i(n), j(n);
  py::array_t<double> rij({n, py::ssize_t(3)}), r(n);
  auto ii = i.mutable_unchecked<1>(), jj = j.mutable_unchecked<1>();
  auto rr = rij.mutable_unchecked<2>();
  auto dd = r.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const auto& p = pairs[static_cast<size_t>(k)];
    ii(k) = p.i;
    jj(k) = p.j;
    for (int c = 0; c < 3; ++c) rr(k, c) = p.rij[c];
    dd(k) = p.r;
  }
  return py::make_tuple(i, j, rij, r);
}
}  // namespace

void bind_box(py::module_& m) {
  auto b = m.def_submodule("box", "Periodic Lees-Edwards cube and unbounded domain (model.md §4)");
  py::class_<box::Domain>(b, "Domain")
      .def_static("unbounded", &box::Domain::unbounded)
      .def_static("lees_edwards", &box::Domain::lees_edwards, py::arg("side"),
                  py::arg("shear_rate"))
      .def_property_readonly("periodic", &box::Domain::periodic)
      .def_property_readonly("side", &box::Domain::side)
      .def_property_readonly("shear_rate", &box::Domain::shear_rate)
      .def("offset", &box::Domain::offset, py::arg("t"))
      .def("separation", &box::Domain::separation, py::arg("xi"), py::arg("xj"), py::arg("delta"))
      .def("wrap", &box::Domain::wrap, py::arg("x"), py::arg("delta"));
  b.attr("NO_CUTOFF") = box::kNoCutoff;
  b.def(
      "find_pairs",
      [](const box::Domain& d, box::ConstRefX3 x, double delta, double cutoff, bool brute) {
        box::PairList p;
        {
          py::gil_scoped_release release;
          p = brute ? box::find_pairs_brute(d, x, delta, cutoff)
                    : box::find_pairs(d, x, delta, cutoff);
        }
        return pairs_to_arrays(p);
      },
      py::arg("domain"), py::arg("x").noconvert(), py::arg("delta"), py::arg("cutoff"),
      py::arg("brute") = false);
}
