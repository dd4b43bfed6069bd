#include "squirmers/stress/rheometer.hpp"

#include <utility>

#include "squirmers/core/errors.hpp"
#include "squirmers/hydrodynamics/pair/default_resistance.hpp"

namespace squirmers::stress {

Eigen::Matrix<double, kNumPieces, 9, Eigen::RowMajor> average_pieces(const ParticleStress& s) {
  Eigen::Matrix<double, kNumPieces, 9, Eigen::RowMajor> m;
  for (int k = 0; k < kNumPieces; ++k) m.row(k) = s.piece(k).colwise().mean();
  return m;
}

StressEvaluator make_evaluator(const dynamics::Scene& scene, dynamics::PairTablePtr table,
                               hydrodynamics::FactorisationPolicy factorisation) {
  scene.validate();
  hydrodynamics::ModelSpec spec = scene.model_spec();
  spec.factorisation = factorisation;
  return StressEvaluator(scene.make_domain(), scene.forcing(), spec, hydrodynamics::default_resistance(),
                         dynamics::squirming_model(scene, std::move(table)));
}

Rheometer::Rheometer(dynamics::Scene scene, dynamics::PairTablePtr table)
    : sim_(std::move(scene), std::move(table)) {}

Rheometer::Rheometer(dynamics::Scene scene, hydrodynamics::ResistanceFunctions resistance,
                     std::shared_ptr<const forcing::SquirmingModel> squirming)
    : sim_(std::move(scene), std::move(resistance), std::move(squirming)) {}

ParticleStress Rheometer::evaluate_now() {
  const dynamics::State s = sim_.state();
  return evaluate_stress(sim_.force_balance(), s.x, s.e, sim_.lattice());
}

RheologyRecord Rheometer::run(double t_end, long sample_every, long state_every) {
  core::require_finite("t_end", t_end);
  if (sample_every < 1)
    throw std::invalid_argument(core::concat("sample_every must be >= 1, got ", sample_every));
  if (state_every < 0)
    throw std::invalid_argument(core::concat("state_every must be >= 0, got ", state_every));
  const double interval = sample_every * sim_.scene().dt;
  RheologyRecord rec;
  long count = 0;
  auto sample = [&] {
    const dynamics::State s = sim_.state();
    const ParticleStress p = evaluate_now();
    const auto avg = average_pieces(p);
    rec.t.push_back(s.t);
    rec.pieces.insert(rec.pieces.end(), avg.data(), avg.data() + avg.size());
    const Eigen::RowVector3d u = p.U.colwise().mean(), w = p.W.colwise().mean();
    rec.U.insert(rec.U.end(), u.data(), u.data() + 3);
    rec.W.insert(rec.W.end(), w.data(), w.data() + 3);
    rec.min_gap.push_back(p.min_gap);
    if (state_every > 0 && count % state_every == 0) {
      rec.state_t.push_back(s.t);
      rec.x.push_back(s.x);
      rec.e.push_back(s.e);
    }
    ++count;
  };
  sample();
  // Whole sampling intervals; the fixed-step integrator takes whole steps (its slack of
  // 1e-6·dt absorbs the round-off of t + interval).
  while (sim_.state().t + interval <= t_end + 1e-6 * sim_.scene().dt) {
    sim_.advance(sim_.state().t + interval, sample_every + 1);
    sample();
  }
  return rec;
}

}  // namespace squirmers::stress
