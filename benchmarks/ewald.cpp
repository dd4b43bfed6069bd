// The Ewald-summed periodic far-field mobility (cpp/squirmers/hydrodynamics/far_field/ewald_mobility.hpp):
// accuracy and cost against the splitting parameter ξL and the cutoff tolerance, the cost at
// N = 64 against the minimum-image sum and in a whole Stokesian force-balance solve, and the
// smallest eigenvalue against the minimum-image M∞ (benchmarks/results/stokesian.txt §2).
//
// Build: cmake -S . -B build/bench -G Ninja -DSQUIRMERS_BENCHMARKS=ON && cmake --build build/bench
//   (or against the C++ test build: g++ -O3 -std=c++17 -DNDEBUG -fopenmp -Icpp -I/usr/include/eigen3
//    benchmarks/ewald.cpp build/cpp/libsquirmers_core.a -o build/ewald_bench)
// Run:   OMP_NUM_THREADS=1 build/bench/ewald > benchmarks/results/ewald.txt
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/hydrodynamics/far_field/ewald_mobility.hpp"
#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/dynamics/initial_state.hpp"

using namespace squirmers;
using hydrodynamics::EwaldMobility;
using hydrodynamics::EwaldParameters;
using core::RowMatX3;
using core::Vec3;
using Eigen::MatrixXd;

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
template <class F>
double median_ms(int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    f();
    t.push_back(1e3 * (now() - t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
// Random sequential addition in the Lees–Edwards box at offset delta (gaps ≥ 1e-3).
RowMatX3 rsa(int n, double c, std::uint64_t seed, double delta_over_L, double& L) {
  L = box::cube_side(n, c);
  return dynamics::random_configuration(n, L, true, 1e-3, seed, delta_over_L * L).x;
}
double max_abs(const MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

int main() {
  std::printf("# OMP_NUM_THREADS=1 benchmarks/ewald.cpp (g++ -O3, Release core)\n");
  std::printf("# machine: 2-core x86_64, Intel(R) Xeon(R) Processor; shared with other jobs "
              "(load 4-6): absolute times ~2-3x a quiet machine's, ratios from one run\n\n");

  // 1. Accuracy and cost against ξL and the tolerance.
  {
    double L;
    const RowMatX3 x = rsa(64, 0.1, 3, 0.3, L);
    MatrixXd ref, m;
    EwaldMobility(L, 0.3 * L, EwaldParameters{3.0, 1e-14}).assemble(x, ref);
    std::printf("## 1. N = 64, c = 0.1, delta = 0.3L: relative error max|M - M_ref| / max|M_ref| "
                "(M_ref: xiL = 3, tolerance 1e-14) and assembly cost (median of 3, ms)\n");
    std::printf("  xiL  tolerance   rel.error   r_cut/L  k-vectors(half)      ms\n");
    for (double xs : {2.0, 2.5, 3.0, 3.5, 4.0, 5.0})
      for (double tol : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
        const EwaldParameters p{xs, tol};
        const double ms = median_ms(3, [&] { EwaldMobility(L, 0.3 * L, p).assemble(x, m); });
        const EwaldMobility e(L, 0.3 * L, p);
        std::printf("%5.1f  %9.0e  %10.2e  %8.2f  %15d  %7.1f\n", xs, tol,
                    max_abs(m - ref) / max_abs(ref), e.real_cutoff() / L, e.reciprocal_vectors(), ms);
      }
    std::printf("\n");
  }

  // 2. Cost at N = 64 with the defaults: Ewald M∞ against the minimum-image M∞, and one
  //    Stokesian ForceBalance::solve (shear) periodic (Ewald) against unbounded (pairs).
  {
    std::printf("## 2. Cost at N = 64 (defaults: xiL = %.1f, tolerance %.0e), median of 5, ms\n",
                hydrodynamics::kDefaultEwaldXiSide, hydrodynamics::kDefaultEwaldTolerance);
    std::printf("    c   Ewald M_inf   min-image M_inf   solve periodic (Ewald)   solve unbounded\n");
    for (double c : {0.1, 0.3}) {
      double L;
      const RowMatX3 x = rsa(64, c, 7, 0.0, L);
      const RowMatX3 e = dynamics::random_configuration(64, L, true, 1e-3, 7).e;
      MatrixXd m;
      const double t_ew = median_ms(5, [&] { EwaldMobility(L, 0.0).assemble(x, m); });
      const box::Domain per = box::Domain::lees_edwards(L, 1.0);
      const auto pairs = box::find_pairs(per.lattice(0.0), x, box::kNoCutoff);
      const double t_mi = median_ms(5, [&] { hydrodynamics::assemble_far_mobility(64, pairs, m); });
      forcing::Forcing f;
      f.gradient = forcing::simple_shear(1.0);
      hydrodynamics::ModelSpec spec;
      spec.kind = hydrodynamics::ModelKind::Stokesian;
      RowMatX3 U, W;
      dynamics::ForceBalance fp(per, f, spec, hydrodynamics::default_resistance(),
                                std::make_shared<forcing::SolitarySquirming>());
      dynamics::ForceBalance fu(box::Domain::unbounded(), f, spec, hydrodynamics::default_resistance(),
                                std::make_shared<forcing::SolitarySquirming>());
      // A new configuration each repeat (a copy moved by 1e-12): the model plans afresh.
      RowMatX3 y = x;
      const double t_sp = median_ms(5, [&] { y(0, 0) += 1e-12; fp.solve(y, e, per.lattice(0.0), U, W); });
      const double t_su = median_ms(5, [&] { y(0, 0) += 1e-12; fu.solve(y, e, box::Lattice::unbounded(), U, W); });
      std::printf("%5.2f  %12.1f  %16.2f  %23.1f  %16.1f\n", c, t_ew, t_mi, t_sp, t_su);
    }
    std::printf("\n");
  }

  // 3. Smallest eigenvalue (x 6π) of the Ewald M∞, N = 64, worst of seeds 1-3, δ = 0 and 0.37L.
  {
    std::printf("## 3. Smallest eigenvalue (x 6pi) of the Ewald M_inf (11N), N = 64, worst of seeds 1-3, "
                "gaps >= 1e-3 (minimum-image M_inf: benchmarks/results/stokesian.txt section 2)\n");
    std::printf("     c   delta = 0   delta = 0.37L\n");
    for (double c : {0.05, 0.1, 0.2, 0.3}) {
      double lo[2] = {1e300, 1e300};
      for (int d = 0; d < 2; ++d)
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          double L;
          const double dl = d == 0 ? 0.0 : 0.37;
          const RowMatX3 x = rsa(64, c, seed, dl, L);
          MatrixXd m;
          EwaldMobility(L, dl * L).assemble(x, m);
          const double ev = Eigen::SelfAdjointEigenSolver<MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues()(0);
          lo[d] = std::min(lo[d], 6 * M_PI * ev);
        }
      std::printf("  %.2f  %10.4f  %14.4f\n", c, lo[0], lo[1]);
    }
  }
  return 0;
}
