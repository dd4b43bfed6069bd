#include "squirmers/run/drive.hpp"

#include <csignal>
#include <cstdlib>
#include <stdexcept>

#include "squirmers/pairdb/table.hpp"
#include "squirmers/run/identity.hpp"

namespace squirmers::run {

namespace {
// The frame after whose append the run kills itself (tests), or -1.
long kill_frame() {
  const char* v = std::getenv("SQUIRMERS_TEST_KILL_AT_FRAME");
  if (!v) return -1;
  char* end = nullptr;
  const long k = std::strtol(v, &end, 10);
  if (end == v || *end != '\0')
    throw std::invalid_argument(std::string("SQUIRMERS_TEST_KILL_AT_FRAME must be a frame index, got '") + v + "'");
  return k;
}
}  // namespace

long drive(Runner& runner, RunStore& store, const DriveOptions& options) {
  const long kill_at = kill_frame();
  if (const auto r = store.restart()) {
    store.truncate(r->frame + 1);
    if (options.dt) {
      // A restart state with the fresh integrator suits either step, so a kill before the
      // new dt is written leaves a run that goes on with the old one.
      runner.restore_state(r->checkpoint, r->frame);
      store.write_restart(runner.simulation().checkpoint(), r->frame);
    } else {
      runner.restore(r->checkpoint, r->frame);
    }
  } else {
    store.truncate(0);
  }
  if (options.dt) store.write_dt(*options.dt);
  const long every = runner.settings().restart_every;
  long done = 0;
  while (!runner.done()) {
    const Frame f = runner.next_frame();
    store.append(f);
    if (f.index == kill_at) std::raise(SIGKILL);
    if (f.index % every == 0 || runner.done()) store.write_restart(runner.simulation().checkpoint(), f.index);
    if (options.progress) options.progress(f.t, runner.settings().t_end);
    ++done;
    if (options.stop_after && done >= *options.stop_after) break;
  }
  return done;
}

void check_identity(const std::string& path, const std::string& resistance, const std::string& squirming_model,
                    const dynamics::Scene& scene, const dynamics::PairTablePtr& table) {
  if (resistance != resistance_identity())
    throw std::invalid_argument(path + ": database resistance is '" + resistance + "' but this build has '" +
                                resistance_identity() + "'");
  if (scene.uses_pair_table() && !table)
    throw std::invalid_argument(path + ": scene squirming = pairdb but the run file carries no pair database "
                                "(/parameters/pairdb missing)");
  const std::string expected = squirming_identity(scene, table ? table->content_hash() : "");
  if (squirming_model != expected)
    throw std::invalid_argument(path + ": database squirming_model is '" + squirming_model +
                                "' but the scene and the run file's pair database give '" + expected + "'");
}

}  // namespace squirmers::run
