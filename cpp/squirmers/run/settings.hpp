// What a run does besides the scene (scene files' [run] table, run files' /parameters/run):
// how long, over which window the observables are averaged, how often a frame is recorded
// and how often the restart state is saved. Times in the scene's time unit (1/γ̇ in shear,
// a/B1 in still fluid).
#pragma once

#include "squirmers/dynamics/scene.hpp"

namespace squirmers::run {

struct Settings {
  double t_end = 100.0;          // the run covers [0, t_end]
  double average_from = 20.0;    // observables are averaged over [average_from, t_end]
  double frame_interval = 0.1;   // simulated time between recorded frames
  long restart_every = 1;        // frames between saved restart states (the last is always saved)
  bool stress = true;            // evaluate the particle stress (stress::ParticleStress) per frame

  // Throws std::invalid_argument naming the field and its allowed range; t_end must be a
  // whole number of frame intervals and, for the fixed-step integrator, frame_interval a
  // whole number of steps dt (relative slack 1e-9).
  void validate(const dynamics::Scene& scene) const;
  // Frames after the initial one: K = t_end / frame_interval; frame k is at k·frame_interval.
  long frames() const;
  double frame_time(long k) const { return static_cast<double>(k) * frame_interval; }
};

}  // namespace squirmers::run
