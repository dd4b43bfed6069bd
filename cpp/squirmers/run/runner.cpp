#include "squirmers/run/runner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "squirmers/core/errors.hpp"
#include "squirmers/dynamics/initial_state.hpp"

namespace squirmers::run {

namespace {
dynamics::Scene checked(dynamics::Scene scene, const Settings& settings) {
  scene.validate();
  settings.validate(scene);
  return scene;
}
}  // namespace

Runner::Runner(dynamics::Scene scene, Settings settings, dynamics::PairTablePtr table)
    : settings_(settings), sim_(checked(std::move(scene), settings), std::move(table)) {}

Frame Runner::next_frame() {
  if (done()) throw std::logic_error("Runner::next_frame: the run is complete");
  double gap;
  if (next_ == 0) {
    const dynamics::State s = sim_.state();
    gap = dynamics::smallest_gap(sim_.lattice(), s.x).gap;
  } else {
    // Record only the final state of the advance (record_every larger than any step count).
    const auto tr = sim_.advance(settings_.frame_time(next_), std::numeric_limits<long>::max());
    gap = tr.min_gap.back();
  }
  Frame f = frame(next_, gap);
  ++next_;
  return f;
}

void Runner::restore(const dynamics::Checkpoint& c, long index) {
  if (index < 0 || index > settings_.frames())
    throw std::invalid_argument(core::concat("restart frame must lie in [0, ", settings_.frames(),
                                             "], got ", index));
  sim_.restore(c);
  next_ = index + 1;
}

void Runner::restore_state(const dynamics::Checkpoint& c, long index) {
  if (next_ != 0) throw std::logic_error("Runner::restore_state: only before the first frame");
  dynamics::Checkpoint fresh = c;
  fresh.integrator = sim_.checkpoint().integrator;  // valid for any state: nothing stepped yet
  restore(fresh, index);
}

Frame Runner::frame(long index, double min_gap) {
  const dynamics::State s = sim_.state();
  const box::Domain& d = sim_.domain();
  const int n = static_cast<int>(s.x.rows());
  Frame f;
  f.index = index;
  f.t = s.t;
  f.step = s.step;
  f.e = s.e;
  f.offset = s.offset;
  f.min_gap = min_gap;
  f.x.resize(n, 3);
  f.image = ImageX3::Zero(n, 3);
  f.edges.setZero();
  const box::Lattice lattice = sim_.lattice();
  // The cell's rows a1, a2, a3 (Lees–Edwards: (L, 0, 0), (δ, L, 0), (0, 0, L)).
  if (d.periodic()) f.edges = lattice.rows();
  for (int i = 0; i < n; ++i) {
    const core::Vec3 xu = s.x.row(i).transpose();
    const core::Vec3 xw = lattice.wrap(xu);
    f.x.row(i) = xw.transpose();
    if (d.periodic()) {
      // xu − xw = i·a1 + j·a2 + k·a3: its fractional coordinates, integers up to rounding.
      const core::Vec3 n_img = lattice.fractional(xu - xw);
      for (int k = 0; k < 3; ++k) f.image(i, k) = static_cast<std::int64_t>(std::nearbyint(n_img[k]));
    }
  }
  f.polar_order = s.e.colwise().sum().transpose() / static_cast<double>(n);
  if (settings_.stress) {
    // The engine's force balance: its last plan is this state (AB4, Dormand–Prince).
    const stress::ParticleStress ps = stress::evaluate_stress(sim_.force_balance(), s.x, s.e, sim_.lattice());
    f.has_stress = true;
    f.pieces = stress::average_pieces(ps);
    f.U = ps.U.colwise().mean().transpose();
    f.W = ps.W.colwise().mean().transpose();
  }
  return f;
}

}  // namespace squirmers::run
