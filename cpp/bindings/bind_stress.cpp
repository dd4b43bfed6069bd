// squirmers._core.stress: the particle stress of a configuration (StressEvaluator) and runs
// with the stress sampled along the way (Rheometer). model.md §7–8.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/pairdb/table.hpp"
#include "squirmers/stress/rheometer.hpp"

namespace py = pybind11;
using namespace squirmers;
using namespace squirmers::stress;

namespace {
// The pieces as (N, 9) arrays, U*, Ω* (N, 3) and the smallest gap.
py::dict to_dict(const ParticleStress& s) {
  py::dict d;
  for (int k = 0; k < kNumPieces; ++k) d[kPieceNames[k]] = s.piece(k);
  d["U"] = s.U;
  d["W"] = s.W;
  d["min_gap"] = s.min_gap;
  return d;
}

py::array_t<double> vector_array(const std::vector<double>& v, std::vector<py::ssize_t> shape) {
  py::array_t<double> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}
}  // namespace

dynamics::PairTablePtr shared_table(const pairdb::PairTable* table);  // bind_dynamics.cpp

void bind_stress(py::module_& m) {
  auto s = m.def_submodule("stress", "Particle stress, its decomposition and sampled runs");
  s.attr("PIECES") = std::vector<std::string>(kPieceNames.begin(), kPieceNames.end());
  // {name: the pieces it sums}: the three contributions and the stresslet (particle_stress.hpp).
  auto pieces_of = [](const PieceSum& sum) {
    std::vector<std::string> out;
    for (int k = 0; k < kNumPieces; ++k)
      if (sum.has[k]) out.emplace_back(kPieceNames[k]);
    return out;
  };
  py::dict sums;
  for (const PieceSum& c : kContributions) sums[c.name] = pieces_of(c);
  s.attr("CONTRIBUTIONS") = sums;
  s.attr("STRESSLET") = pieces_of(kStresslet);

  py::class_<StressEvaluator>(s, "StressEvaluator")
      .def(py::init([](const dynamics::Scene& scene, const std::string& factorisation,
                       const pairdb::PairTable* table) {
             using hydrodynamics::FactorisationPolicy;
             FactorisationPolicy how;
             if (factorisation == "auto")
               how = FactorisationPolicy::Auto;
             else if (factorisation == "cholesky")
               how = FactorisationPolicy::Cholesky;
             else if (factorisation == "lu")
               how = FactorisationPolicy::LU;
             else
               throw std::invalid_argument(
                   "factorisation must be 'auto', 'cholesky' or 'lu', got '" + factorisation +
                   "'");
             return make_evaluator(scene, shared_table(table), how);
           }),
           py::arg("scene"), py::arg("factorisation") = "auto", py::arg("pair_table") = nullptr)
      .def(
          "evaluate_at",
          [](StressEvaluator& ev, box::ConstRefX3 x, box::ConstRefX3 e, double t) {
            ParticleStress p;
            {
              py::gil_scoped_release release;
              p = ev.evaluate_at(x, e, t);
            }
            return to_dict(p);
          },
          py::arg("positions").noconvert(), py::arg("orientations").noconvert(), py::arg("t"))
      .def_property_readonly("domain", &StressEvaluator::domain);

  py::class_<Rheometer>(s, "Rheometer")
      // The scene's squirming model: the pair table for squirming = pairdb (Sq > 0).
      .def(py::init([](dynamics::Scene scene, const pairdb::PairTable* table) {
             return std::make_unique<Rheometer>(std::move(scene), shared_table(table));
           }),
           py::arg("scene"), py::arg("pair_table") = nullptr)
      .def(
          "run",
          [](Rheometer& r, double t_end, long sample_every, long state_every) {
            RheologyRecord rec;
            {
              py::gil_scoped_release release;
              rec = r.run(t_end, sample_every, state_every);
            }
            const auto m = static_cast<py::ssize_t>(rec.t.size());
            const auto k = static_cast<py::ssize_t>(rec.state_t.size());
            const auto n = static_cast<py::ssize_t>(r.simulation().scene().n);
            py::array_t<double> x({k, n, py::ssize_t(3)}), e({k, n, py::ssize_t(3)});
            for (py::ssize_t i = 0; i < k; ++i) {
              std::copy(rec.x[i].data(), rec.x[i].data() + 3 * n, x.mutable_data() + 3 * n * i);
              std::copy(rec.e[i].data(), rec.e[i].data() + 3 * n, e.mutable_data() + 3 * n * i);
            }
            py::dict d;
            d["t"] = vector_array(rec.t, {m});
            d["pieces"] = vector_array(rec.pieces, {m, py::ssize_t(kNumPieces), 3, 3});
            d["U"] = vector_array(rec.U, {m, 3});
            d["W"] = vector_array(rec.W, {m, 3});
            d["min_gap"] = vector_array(rec.min_gap, {m});
            d["state_t"] = vector_array(rec.state_t, {k});
            d["positions"] = x;
            d["orientations"] = e;
            return d;
          },
          py::arg("t_end"), py::arg("sample_every"), py::arg("state_every"))
      .def("evaluate_now",
           [](Rheometer& r) {
             ParticleStress p;
             {
               py::gil_scoped_release release;
               p = r.evaluate_now();
             }
             return to_dict(p);
           })
      .def("state",
           [](Rheometer& r) {
             const dynamics::State st = r.simulation().state();
             return py::make_tuple(st.x, st.e, st.t, st.step, st.offset);
           })
      .def_property_readonly("min_gap_seen",
                             [](Rheometer& r) { return r.simulation().min_gap_seen(); })
      .def_property_readonly("evaluations",
                             [](Rheometer& r) { return r.simulation().evaluations(); })
      .def_property_readonly("rejected_steps",
                             [](Rheometer& r) { return r.simulation().rejected_steps(); });
}
