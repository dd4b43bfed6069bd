// squirmers-run RUN.h5: run or resume a run file prepared by `squirmers run --prepare` (or
// left by an interrupted `squirmers run`), without Python, with the same engine and frame
// loop (run::Runner) as the Python driver, so it writes the same numbers. --dt DT resumes
// with the step DT from the restart state, the integrator started afresh (after a stop).
//
// Tests only: SQUIRMERS_TEST_KILL_AT_FRAME=k makes the run SIGKILL itself once frame k is
// appended, before its restart state is written (tests/test_runfile.py).
//
// Exit status: 0 done, 1 the simulation stopped (overlap, non-finite value), 2 bad input
// (not a run file, invalid scene, database missing, corrupt or mismatched, unwritable file).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "squirmers/core/errors.hpp"
#include "squirmers/io/run_file.hpp"
#include "squirmers/run/identity.hpp"
#include "squirmers/run/runner.hpp"
#include "squirmers/run/threads.hpp"

using namespace squirmers;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: squirmers-run [--quiet] [--dt DT] RUN.h5\n"
               "  Runs or resumes the run file RUN.h5 (prepared with `squirmers run SCENE -o RUN.h5"
               " --prepare`);\n  --dt DT: resume with the step DT (after a stop).\n");
  return 2;
}

// One progress line per second of wall time: simulated time, rate, time left.
class Progress {
 public:
  Progress(double t_end, bool quiet) : t_end_(t_end), quiet_(quiet), start_(clock::now()), last_(start_) {}
  void update(double t, double t0, bool final) {
    if (quiet_) return;
    const auto now = clock::now();
    if (!final && std::chrono::duration<double>(now - last_).count() < 1.0) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = wall > 0 ? (t - t0) / wall : 0.0;
    const double left = rate > 0 ? (t_end_ - t) / rate : 0.0;
    std::fprintf(stderr, "t = %.6g / %.6g (%5.1f%%)  %.3g time units/s  %.0f s left\n", t, t_end_,
                 100.0 * t / t_end_, rate, left);
  }

 private:
  using clock = std::chrono::steady_clock;
  double t_end_;
  bool quiet_;
  clock::time_point start_, last_;
};

// The frame after whose append the run kills itself (tests), or -1.
long kill_frame() {
  const char* v = std::getenv("SQUIRMERS_TEST_KILL_AT_FRAME");
  if (!v) return -1;
  char* end = nullptr;
  const long k = std::strtol(v, &end, 10);
  if (end == v || *end != '\0')
    throw std::invalid_argument(std::string("SQUIRMERS_TEST_KILL_AT_FRAME must be a frame index, got '") +
                                v + "'");
  return k;
}

int run_file(const std::string& path, bool quiet, std::optional<double> dt) {
  io::RunFile file(path);
  const std::string resistance = file.database("resistance");
  if (resistance != run::resistance_identity())
    throw std::invalid_argument(path + ": database resistance is '" + resistance +
                                "' but this build has '" + run::resistance_identity() + "'");
  // The squirmer pair database travels in the run file: no package data is read.
  dynamics::Scene scene = file.scene();
  if (dt) scene.dt = *dt;
  const dynamics::PairTablePtr table = file.pair_table();
  if (scene.uses_pair_table() && !table)
    throw std::invalid_argument(path + ": scene squirming = pairdb but the run file carries no "
                                "pair database (/parameters/pairdb missing)");
  const std::string model = file.database("squirming_model");
  const std::string expected = run::squirming_identity(scene, table ? table->content_hash() : "");
  if (model != expected)
    throw std::invalid_argument(path + ": database squirming_model is '" + model +
                                "' but the scene and the run file's pair database give '" +
                                expected + "'");
  run::Runner runner(scene, file.settings(), table);  // validates the new dt
  if (const auto r = file.restart()) {
    file.truncate(r->frame + 1);
    if (dt) {
      runner.restore_state(r->checkpoint, r->frame);
      file.write_restart(runner.simulation().checkpoint(), r->frame);
    } else {
      runner.restore(r->checkpoint, r->frame);
    }
  } else {
    file.truncate(0);
  }
  if (dt) file.write_dt(*dt);
  const long kill_at = kill_frame();
  const long every = runner.settings().restart_every;
  const double t0 = runner.simulation().state().t;
  Progress progress(runner.settings().t_end, quiet);
  while (!runner.done()) {
    const run::Frame f = runner.next_frame();
    file.append(f);
    if (f.index == kill_at) std::raise(SIGKILL);
    if (f.index % every == 0 || runner.done()) file.write_restart(runner.simulation().checkpoint(), f.index);
    progress.update(f.t, t0, runner.done());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool quiet = false;
  std::optional<double> dt;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quiet") == 0) quiet = true;
    else if (std::strcmp(argv[i], "--dt") == 0) {
      if (i + 1 == argc) return usage();
      char* end = nullptr;
      dt = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0') {
        std::fprintf(stderr, "squirmers-run: --dt must be a number, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0) return usage(), 0;
    else if (path.empty()) path = argv[i];
    else return usage();
  }
  if (path.empty()) return usage();
  run::default_run_threads();
  try {
    return run_file(path, quiet, dt);
  } catch (const core::SimulationError& e) {
    std::fprintf(stderr, "squirmers-run: simulation stopped: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "squirmers-run: %s\n", e.what());
    return 2;
  }
}
