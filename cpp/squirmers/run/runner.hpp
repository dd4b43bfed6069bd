// The frame loop shared by the Python driver (squirmers.driver) and squirmers-run: both
// call Runner::next_frame() and write what it returns, so they give the same numbers.
//
// Frame 0 is the initial state; frame k (1 ≤ k ≤ K) is the state after advancing to
// t_k = k·frame_interval. The restart state after frame k (Simulation::checkpoint) lets a
// new Runner continue with frame k + 1 exactly as if the run had not stopped.
#pragma once

#include <cstdint>
#include <optional>

#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/run/settings.hpp"
#include "squirmers/stress/rheometer.hpp"

namespace squirmers::run {

using ImageX3 = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

// One recorded frame (H5MD layout of docs/runfile.md).
struct Frame {
  long index = 0;          // k
  double t = 0.0;          // time
  long step = 0;           // integrator steps since the start
  core::RowMatX3 x;        // (N, 3) positions wrapped into the box (unbounded: as they are), a
  ImageX3 image;           // (N, 3) lattice images: unwrapped = x + image · edges
  core::RowMatX3 e;        // (N, 3) unit orientations
  core::Mat3 edges;        // rows: the cell's a1, a2, a3 (Lees–Edwards (L,0,0), (δ,L,0), (0,0,L)); zero if unbounded
  double offset = 0.0;     // Lees–Edwards image offset δ(t), a
  double min_gap = 0.0;    // smallest surface gap r/a − 2 (minimum image), +∞ if N = 1
  core::Vec3 polar_order;  // (1/N) Σ e_i
  // With Settings::stress: the particle averages of the seven stress pieces (rows in the
  // order of stress::ParticleStress, each a row-major 3 × 3; μa³γ̇ per particle) and of U*, Ω*.
  bool has_stress = false;
  Eigen::Matrix<double, stress::kNumPieces, 9, Eigen::RowMajor> pieces;
  core::Vec3 U, W;
};

class Runner {
 public:
  // table: the squirmer pair database (needed when scene.squirming = pairdb and Sq > 0;
  // both drivers read it from the run file's /parameters/pairdb).
  Runner(dynamics::Scene scene, Settings settings, dynamics::PairTablePtr table = nullptr);

  const Settings& settings() const { return settings_; }
  dynamics::Simulation& simulation() { return sim_; }
  long next_index() const { return next_; }
  bool done() const { return next_ > settings_.frames(); }
  // The next frame (frame 0 without stepping). Throws std::logic_error after the last and
  // core::SimulationError when a step cannot be taken.
  Frame next_frame();
  // Continue after frame `index` from its restart state.
  void restore(const dynamics::Checkpoint& c, long index);
  // The same from the restart state's positions, orientations and time with the integrator
  // as this new Runner's, started afresh (its memory belongs to the step dt the run had: a
  // resume with another dt). Only before the first frame.
  void restore_state(const dynamics::Checkpoint& c, long index);

 private:
  Frame frame(long index, double min_gap);
  Settings settings_;
  dynamics::Simulation sim_;
  long next_ = 0;
};

}  // namespace squirmers::run
