// Cost of the matrix-free Stokesian model (cpp/squirmers/hydrodynamics/matrix_free/,
// docs/matrix_free.md) against the dense one: seconds per force-balance evaluation (shear
// γ̇ = 1 and squirming Sq = 1, β = 5, solitary model; the engine's ForceBalance::solve:
// update, Φ:E, F_sq, the solve) and the peak memory of the process, for one N per run.
//
// Build: cmake -S . -B build/cpp -G Ninja -DSQUIRMERS_BENCHMARKS=ON && cmake --build build/cpp
// Run:   OMP_NUM_THREADS=1 build/cpp/matrix_free N {matrix-free|dense} [c] [ewald_tol] [solver_tol] [warm]
//        (benchmarks/results/matrix_free.txt: one process per line, so that the peak memory
//        is that N's)
// Evaluations: a cold one (plans, no warm start), then `warm` (default 3) after moving every
// sphere by dt·U* with dt = 1e-3 (a time step: the solves start from the last solution);
// reported the cold time and the median of the warm ones, and the totals of all.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/hydrodynamics/matrix_free/matrix_free_model.hpp"
#include "squirmers/hydrodynamics/pair/default_resistance.hpp"

using namespace squirmers;

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// CPU seconds of this process (one thread: the machine is shared, wall time includes waits).
double cpu() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: matrix_free N {matrix-free|dense} [c] [ewald_tol] [solver_tol] [warm]\n");
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const bool mf = std::string(argv[2]) == "matrix-free";
  const double c = argc > 3 ? std::atof(argv[3]) : 0.1;
  hydrodynamics::ModelSpec spec;
  spec.kind = hydrodynamics::ModelKind::Stokesian;
  spec.solver = mf ? hydrodynamics::SolverKind::MatrixFree : hydrodynamics::SolverKind::Dense;
  if (argc > 4) spec.ewald_tol = std::atof(argv[4]);
  if (argc > 5) spec.solver_tol = std::atof(argv[5]);
  const int evaluations = 1 + (argc > 6 ? std::atoi(argv[6]) : 3);
  const double L = std::cbrt(4 * M_PI * n / (3 * c));
  forcing::Forcing f;
  f.gradient = forcing::simple_shear(1.0);
  f.B1 = 1.5;  // Sq = 1
  f.B2 = 7.5;  // β = 5
  const box::Domain dom = box::Domain::lees_edwards(L, 1.0);
  auto conf = dynamics::random_configuration(n, L, true, 1e-2, 1);
  dynamics::ForceBalance fb(dom, f, spec, hydrodynamics::default_resistance(),
                            std::make_shared<forcing::SolitarySquirming>());
  core::RowMatX3 U, W;
  std::vector<double> warm;
  double cold = 0.0, wall = 0.0;
  for (int k = 0; k < evaluations; ++k) {
    const double t = 1e-3 * k;
    const double t0 = cpu(), w0 = now();
    fb.solve(conf.x, conf.e, dom.lattice(t), U, W);
    const double dt = cpu() - t0;
    wall += now() - w0;
    if (k == 0)
      cold = dt;
    else
      warm.push_back(dt);
    conf.x += 1e-3 * U;
  }
  std::sort(warm.begin(), warm.end());
  if (warm.empty()) warm.push_back(std::nan(""));
  const auto& tm = fb.model().timings();
  std::printf("N %6d  c %.2f  %-11s ewald_tol %.0e solver_tol %.0e  cpu: cold %8.3f s  warm %8.3f s  peak %8.1f MiB  (wall, all: %.2f s)",
              n, c, argv[2], spec.ewald_tol, spec.solver_tol, cold, warm[warm.size() / 2], peak_mib(), wall);
  std::printf("  | %d evaluations: pairs %.3f assembly %.3f solve %.3f s, iterations %ld", evaluations, tm.pairs,
              tm.assembly, tm.solve, tm.iterations);
  if (mf) {
    const auto& m = dynamic_cast<const hydrodynamics::MatrixFreeModel&>(fb.model());
    const auto& op = m.far_operator();
    const auto& g = op.wave().grid();
    std::printf(" (M∞ applications %ld: real %.3f wave %.3f s, FFT %s); xi %.3f r_cut %.2f pairs/particle %.1f grid %dx%dx%d "
                "support %d; model memory %.1f MiB",
                op.seconds().applies, op.seconds().real, op.seconds().wave, hydrodynamics::RealFft3d::backend(), op.xi(), op.real_cutoff(),
                static_cast<double>(op.real_pairs()) / n, g.n[0], g.n[1], g.n[2], g.support[0], m.memory() / 1048576.0);
  }
  std::printf("\n");
  return 0;
}
