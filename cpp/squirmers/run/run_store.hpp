// Where a run's frames and restart states go: the run file (docs/runfile.md), written by
// io::RunFile (the HDF5 C library, squirmers-run) or by python/squirmers/runfile.py's RunFile
// (h5py, through the bindings). run::drive (drive.hpp) is the one frame loop over either.
#pragma once

#include <optional>

#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/run/runner.hpp"

namespace squirmers::run {

struct Restart {
  dynamics::Checkpoint checkpoint;
  long frame;  // the frame this state belongs to
};

class RunStore {
 public:
  virtual ~RunStore() = default;
  // The current restart state, none before the first frame.
  virtual std::optional<Restart> restart() = 0;
  virtual void truncate(long frames) = 0;  // cut every element to `frames` rows
  virtual void append(const Frame& f) = 0;  // one row in every element present, then flush
  // Into the slot not in use, flushed, then made current (flushed): a kill at any moment
  // leaves the previous state intact.
  virtual void write_restart(const dynamics::Checkpoint& c, long frame) = 0;
  // The scene's step dt from now on (a resume with another step), flushed.
  virtual void write_dt(double dt) = 0;
};

}  // namespace squirmers::run
