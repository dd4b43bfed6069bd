// The frame loop, once for both drivers (squirmers.driver.execute and squirmers-run): from
// the store's restart state (or the start) to the end of the run, appending each frame and
// writing a restart state every Settings::restart_every frames and after the last.
//
// Crash safety (docs/runfile.md): a frame is appended and flushed before its restart state;
// on resume the frames after the current restart state are cut and recomputed, bit for bit.
//
// Tests only: SQUIRMERS_TEST_KILL_AT_FRAME=k makes the process SIGKILL itself once frame k is
// appended, before its restart state is written (tests/test_runfile.py).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "squirmers/run/run_store.hpp"
#include "squirmers/run/runner.hpp"

namespace squirmers::run {

struct DriveOptions {
  // Go on with this step from the restart state, the integrator started afresh (after a stop;
  // the store's scene dt becomes dt). The runner must have been built with it.
  std::optional<double> dt;
  // Stop after this many frames as if killed after a restart (tests).
  std::optional<long> stop_after;
  // Called after every frame with its time and the run's t_end.
  std::function<void(double t, double t_end)> progress;
};

// Returns the frames written by this call.
long drive(Runner& runner, RunStore& store, const DriveOptions& options = {});

// Checks the run file's recorded identity against this build and the file's own pair table
// (both drivers, the same messages): the resistance evaluator, and the squirming model the
// scene and the table give. std::invalid_argument naming `path` otherwise.
void check_identity(const std::string& path, const std::string& resistance, const std::string& squirming_model,
                    const dynamics::Scene& scene, const dynamics::PairTablePtr& table);

}  // namespace squirmers::run
