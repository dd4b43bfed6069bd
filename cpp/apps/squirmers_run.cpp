// squirmers-run RUN.h5: run or resume a run file prepared by `squirmers run --prepare` (or
// left by an interrupted `squirmers run`), without Python, with the same engine and frame
// loop (run::drive) as the Python driver, so it writes the same numbers. --dt DT resumes
// with the step DT from the restart state, the integrator started afresh (after a stop).
// (SQUIRMERS_TEST_KILL_AT_FRAME: see run/drive.hpp.)
//
// Exit status: 0 done, 1 the simulation stopped (overlap, non-finite value), 2 bad input
// (not a run file, invalid scene, database missing, corrupt or mismatched, unwritable file).
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "squirmers/core/errors.hpp"
#include "squirmers/io/run_file.hpp"
#include "squirmers/run/drive.hpp"
#include "squirmers/run/progress.hpp"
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

int run_file(const std::string& path, bool quiet, std::optional<double> dt) {
  io::RunFile file(path);
  // The squirmer pair database travels in the run file: no package data is read.
  dynamics::Scene scene = file.scene();
  if (dt) scene.dt = *dt;
  const dynamics::PairTablePtr table = file.pair_table();
  run::check_identity(path, file.database("resistance"), file.database("squirming_model"), scene, table);
  run::Runner runner(scene, file.settings(), table);  // validates the new dt
  const auto restart = file.restart();
  run::Progress progress(runner.settings().t_end, restart ? restart->checkpoint.state.t : 0.0, false, 1.0);
  run::DriveOptions options;
  options.dt = dt;
  if (!quiet) options.progress = [&](double t, double) { std::fputs(progress.update(t).c_str(), stderr); };
  run::drive(runner, file, options);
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
