// squirmers._core.box: domains (unbounded, Lees–Edwards cube), lattices and the pair search.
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
  auto b = m.def_submodule("box", "Periodic Lees-Edwards cube, Kraynik-Reinelt box and unbounded domain (model.md §4)");
  py::class_<box::Domain>(b, "Domain")
      .def_static("unbounded", &box::Domain::unbounded)
      .def_static("lees_edwards", &box::Domain::lees_edwards, py::arg("side"),
                  py::arg("shear_rate"))
      .def_static("kraynik_reinelt", &box::Domain::kraynik_reinelt, py::arg("side"),
                  py::arg("gradient"), "the Kraynik-Reinelt box of the planar flow u = gradient . x")
      .def("lattice_at", &box::Domain::lattice_at, py::arg("t"), "the lattice of images at time t")
      .def_property_readonly("max_cutoff", &box::Domain::max_cutoff)
      .def_property_readonly("periodic", &box::Domain::periodic)
      .def_property_readonly("side", &box::Domain::side)
      .def_property_readonly("shear_rate", &box::Domain::shear_rate)
      .def("offset", &box::Domain::offset, py::arg("t"))
      .def("lattice", &box::Domain::lattice, py::arg("delta"),
           "the lattice of images at Lees-Edwards offset delta (unbounded: none)");
  py::class_<box::Lattice>(b, "Lattice")
      .def_static("unbounded", &box::Lattice::unbounded)
      .def_static("lees_edwards", &box::Lattice::lees_edwards, py::arg("side"), py::arg("offset"))
      .def_static("triclinic", &box::Lattice::triclinic, py::arg("rows"),
                  "rows a1, a2, a3 (3, 3), lower triangular with a positive diagonal")
      .def_property_readonly("periodic", &box::Lattice::periodic)
      .def_property_readonly("rows", &box::Lattice::rows)
      .def_property_readonly("reciprocal", &box::Lattice::reciprocal)
      .def_property_readonly("volume", &box::Lattice::volume)
      .def_property_readonly("max_cutoff", &box::Lattice::max_cutoff)
      .def("minimum_image", &box::Lattice::minimum_image, py::arg("d"))
      .def("wrap", &box::Lattice::wrap, py::arg("x"));
  b.attr("NO_CUTOFF") = box::kNoCutoff;
  b.def(
      "find_pairs",
      [](const box::Lattice& lattice, box::ConstRefX3 x, double cutoff, bool brute) {
        box::PairList p;
        {
          py::gil_scoped_release release;
          p = brute ? box::find_pairs_brute(lattice, x, cutoff) : box::find_pairs(lattice, x, cutoff);
        }
        return pairs_to_arrays(p);
      },
      py::arg("lattice"), py::arg("x").noconvert(), py::arg("cutoff"), py::arg("brute") = false);
}
