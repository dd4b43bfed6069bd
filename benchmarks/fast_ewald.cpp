// The fast Ewald-summed periodic far-field mobility (cpp/squirmers/hydrodynamics/far_field/fast_ewald.hpp)
// against the reference EwaldMobility (ewald_mobility.hpp): the truncation errors against
// their model, accuracy and cost against ξL and the tolerance, cost at N = 64 and 512 side
// by side with the reference and the floor (a dense Cholesky of M), and the effect of the
// tolerance on a physical quantity (mean stresslet of inert spheres in shear).
// docs/ewald.md reads these tables.
//
// Build: cmake -S . -B build/cpp -G Ninja -DSQUIRMERS_BENCHMARKS=ON && cmake --build build/cpp
// Run:   { lscpu; OMP_NUM_THREADS=1 build/cpp/fast_ewald; } > benchmarks/results/fast_ewald.txt
#include "squirmers/hydrodynamics/far_field/fast_ewald.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/hydrodynamics/far_field/ewald_mobility.hpp"
#include "squirmers/hydrodynamics/far_field/far_field_resistance.hpp"
#include "squirmers/hydrodynamics/model.hpp"
#include "squirmers/hydrodynamics/near_pairs.hpp"
#include "squirmers/box/lattice.hpp"
#include "squirmers/box/neighbours.hpp"
#include "squirmers/dynamics/initial_state.hpp"

using namespace squirmers;
using hydrodynamics::EwaldCutoffs;
using hydrodynamics::EwaldMobility;
using hydrodynamics::EwaldParameters;
using hydrodynamics::FastEwald;
using hydrodynamics::FastEwaldPlan;
using core::RowMatX3;
using Eigen::MatrixXd;

namespace {

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_now() {  // this thread's CPU time: excludes waiting for a core on a shared machine
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
struct Timing {
  double wall_ms, cpu_ms;  // medians
};
template <class F>
Timing median_ms(int reps, F&& f) {
  std::vector<double> w, c;
  for (int r = 0; r < reps; ++r) {
    const double w0 = wall_now(), c0 = cpu_now();
    f();
    c.push_back(1e3 * (cpu_now() - c0));
    w.push_back(1e3 * (wall_now() - w0));
  }
  std::sort(w.begin(), w.end());
  std::sort(c.begin(), c.end());
  return {w[w.size() / 2], c[c.size() / 2]};
}
std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}
double max_abs(const MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
double rel_diff(const MatrixXd& a, const MatrixXd& ref) { return max_abs(a - ref) / max_abs(ref); }

// Random sequential addition in the Lees–Edwards box at offset δ (gaps ≥ 1e-3).
RowMatX3 rsa(int n, double c, std::uint64_t seed, double delta_over_L, double& L) {
  L = box::cube_side(n, c);
  return dynamics::random_configuration(n, L, true, 1e-3, seed, delta_over_L * L).x;
}
double images_per_pair(double r_cut, double L) { return 4.0 * M_PI / 3.0 * std::pow(r_cut / L, 3); }

// Mean stresslet S_xy of inert force- and torque-free spheres held at x in simple shear
// (γ̇ = 1, δ = 0) with the stokesian R_grand built on the far-field mobility m:
// U* from R_uu U* = R_ue E∞, S = R_SE E∞ − R_SU U* (particle_stress.cpp, the same blocks).
double mean_sxy(const RowMatX3& x, double L, const MatrixXd& m) {
  const int n = static_cast<int>(x.rows());
  const auto pairs = box::find_pairs(box::Domain::lees_edwards(L, 1.0).lattice(0.0), x, hydrodynamics::kDefaultLubricationCutoff);
  static const hydrodynamics::ResistanceFunctions exact = hydrodynamics::default_resistance();
  const MatrixXd g = hydrodynamics::stokesian_grand(
      n, hydrodynamics::FarFieldResistance(n, m),
      hydrodynamics::make_near_pairs(pairs, hydrodynamics::kDefaultLubricationCutoff, &exact));
  core::Mat3 e = core::Mat3::Zero();
  e(0, 1) = e(1, 0) = 0.5;
  const hydrodynamics::Vec5 e5 = hydrodynamics::to_vec5(e);
  std::vector<int> u, s;
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < 6; ++c) u.push_back(hydrodynamics::grand_u(k, c));
    for (int c = 0; c < 5; ++c) s.push_back(hydrodynamics::grand_e(k, c));
  }
  Eigen::VectorXd es(5 * n);
  for (int k = 0; k < n; ++k) es.segment<5>(5 * k) = e5;
  const MatrixXd ruu = g(u, u), rsu = g(s, u), rse = g(s, s);
  const Eigen::VectorXd ustar = ruu.llt().solve(rsu.transpose() * es);
  const Eigen::VectorXd sv = rse * es - rsu * ustar;
  double sxy = 0.0;  // S_xy = b_3 : S / √2 (core/tensor.hpp: b_3 = (xy + yx)/√2)
  for (int k = 0; k < n; ++k) sxy += sv(5 * k + 2) / std::sqrt(2.0);
  return sxy / n;
}

}  // namespace

int main() {
  std::printf("# OMP_NUM_THREADS=1 benchmarks/fast_ewald.cpp (g++ -O3, Release core, no -march)\n");
  std::printf("# load average at start: %s\n", load_average().c_str());
  std::printf(
      "# times: medians; wall and this thread's CPU time (the machine is shared with other "
      "jobs: wall times include waits for a core, CPU times do not)\n");
  const double xi_side = hydrodynamics::kFastEwaldXiSide, tol0 = hydrodynamics::kFastEwaldTolerance;

  // 1. The truncation errors against their model 2 e^{−α²}(1 + 3(αξ)⁴).
  {
    std::printf(
        "\n## 1. Truncation errors, N = 64, delta = 0.3L, relative max|M - M_ref| / max|M_ref| "
        "(M_ref: EwaldMobility, tolerance 1e-12): real space alone truncated at r_cut = "
        "alpha/xi (k_cut at alpha = 6.5), reciprocal alone at k_cut = 2 alpha xi (r_cut at "
        "alpha = 6.5), against the model bound 2 exp(-alpha^2)(1 + 3 (alpha xi)^4)\n");
    std::printf("     c   xiL   alpha   real error   recip. error   model bound   model/max\n");
    for (double c : {0.05, 0.1, 0.3}) {
      double L;
      const RowMatX3 x = rsa(64, c, 3, 0.3, L);
      const auto lat = box::Lattice::lees_edwards(L, 0.3 * L).rows();
      MatrixXd ref, m;
      EwaldMobility(L, 0.3 * L, EwaldParameters{3.0, 1e-12}).assemble(x, ref);
      for (double xs : {2.0, 2.6, 3.4}) {
        const double xi = xs / L, tight = 6.5;
        for (double a : {3.0, 3.5, 4.0, 4.5, 5.0}) {
          FastEwald(FastEwaldPlan(xi, EwaldCutoffs{a / xi, 2 * tight * xi, 3e-15}), lat)
              .assemble(x, m);
          const double er = rel_diff(m, ref);
          FastEwald(FastEwaldPlan(xi, EwaldCutoffs{tight / xi, 2 * a * xi, 3e-15}), lat)
              .assemble(x, m);
          const double ek = rel_diff(m, ref);
          const double bound = 2.0 * std::exp(-a * a) * (1.0 + 3.0 * std::pow(a * xi, 4));
          std::printf("  %4.2f  %4.1f  %6.1f  %11.2e  %13.2e  %12.2e  %10.1f\n", c, xs, a, er, ek,
                      bound, bound / std::max(er, ek));
        }
      }
    }
  }

  // 2. Accuracy and cost against ξL and the tolerance.
  {
    double L;
    const RowMatX3 x = rsa(64, 0.1, 3, 0.3, L);
    const auto lat = box::Lattice::lees_edwards(L, 0.3 * L).rows();
    MatrixXd ref, m;
    EwaldMobility(L, 0.3 * L, EwaldParameters{3.0, 1e-12}).assemble(x, ref);
    std::printf(
        "\n## 2. N = 64, c = 0.1, delta = 0.3L: relative error against EwaldMobility at 1e-12, "
        "cutoffs, and the per-step cost (FastEwald(plan, lattice) + assemble; median of 5, ms)\n");
    std::printf(
        "  xiL  tolerance   rel.error  r_cut/L  images/pair  k(half)  table intervals"
        "  table error   wall ms    cpu ms\n");
    for (double xs : {2.0, 2.2, 2.4, 2.5, 2.6, 2.8, 3.0, 3.4})
      for (double tol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-10}) {
        const FastEwaldPlan plan(xs / L, tol);
        const Timing t = median_ms(5, [&] { FastEwald(plan, lat).assemble(x, m); });
        const FastEwald e(plan, lat);
        std::printf("%5.1f  %9.0e  %10.2e  %7.2f  %11.1f  %7d  %15d  %11.1e  %8.2f  %8.2f\n", xs,
                    tol, rel_diff(m, ref), e.real_cutoff() / L, images_per_pair(e.real_cutoff(), L),
                    e.reciprocal_vectors(), plan.table().intervals(), plan.table().measured_error(),
                    t.wall_ms, t.cpu_ms);
      }
  }

  // 3. Cost at the defaults, side by side with the reference, and the floor.
  {
    std::printf(
        "\n## 3. Cost at the defaults (xiL = %.1f, tolerance %.0e), side by side in one run: "
        "reference EwaldMobility at its default (xiL = 3, tolerance 1e-8) and at 1e-6; floor: "
        "Eigen LLT of the assembled M (11N x 11N); median of 5 (N = 512: 3), ms\n",
        xi_side, tol0);
    std::printf(
        "     N     c  |  fast: plan (once)  lattice+assemble wall / cpu   rel.err vs ref  |"
        "  ref 1e-8 wall / cpu   ref 1e-6 wall / cpu  |  LLT wall / cpu  |  ratio ref/fast "
        "(cpu)\n");
    for (int n : {64, 512})
      for (double c : {0.1, 0.3}) {
        if (n == 512 && c == 0.3) continue;
        const int reps = n == 64 ? 5 : 3;
        double L;
        const RowMatX3 x = rsa(n, c, 7, 0.0, L);
        const auto lat = box::Lattice::lees_edwards(L, 0.0).rows();
        MatrixXd m, mr;
        const double xi = xi_side / L;
        const Timing tp = median_ms(reps, [&] { FastEwaldPlan p(xi, tol0); });
        const FastEwaldPlan plan(xi, tol0);
        const Timing tf = median_ms(reps, [&] { FastEwald(plan, lat).assemble(x, m); });
        const Timing tr8 = median_ms(reps, [&] { EwaldMobility(L, 0.0).assemble(x, mr); });
        const double err = rel_diff(m, mr);
        const Timing tr6 = median_ms(
            reps, [&] { EwaldMobility(L, 0.0, EwaldParameters{3.0, 1e-6}).assemble(x, mr); });
        const Timing tl = median_ms(reps, [&] { Eigen::LLT<MatrixXd> llt(m); });
        std::printf(
            "  %4d  %4.2f  |  %9.1f  %12.2f / %6.2f  %15.2e  |  %9.1f / %7.1f  %9.1f / %7.1f  |"
            "  %6.1f / %6.1f  |  %6.1f\n",
            n, c, tp.cpu_ms, tf.wall_ms, tf.cpu_ms, err, tr8.wall_ms, tr8.cpu_ms, tr6.wall_ms,
            tr6.cpu_ms, tl.wall_ms, tl.cpu_ms, tr8.cpu_ms / tf.cpu_ms);
      }
  }

  // 3b. Where the time goes: the same assembly without reciprocal part, without real-space
  //     images, and without either (the reduction, phases, writing M).
  {
    const int n = 64;
    double L;
    const RowMatX3 x = rsa(n, 0.1, 7, 0.0, L);
    const auto lat = box::Lattice::lees_edwards(L, 0.0).rows();
    const double xi = xi_side / L;
    const EwaldCutoffs cut = hydrodynamics::fast_ewald_cutoffs(xi, tol0);
    const FastEwaldPlan full(xi, cut), real(xi, EwaldCutoffs{cut.r_cut, 1e-9, cut.table_error}),
        recip(xi, EwaldCutoffs{1.0 + 1e-9, cut.k_cut, cut.table_error}),
        none(xi, EwaldCutoffs{1.0 + 1e-9, 1e-9, cut.table_error});
    MatrixXd m;
    const auto cpu = [&](const FastEwaldPlan& p) {
      return median_ms(9, [&] { FastEwald(p, lat).assemble(x, m); }).cpu_ms;
    };
    const double t_full = cpu(full), t_real = cpu(real), t_recip = cpu(recip), t_none = cpu(none);
    const double t_lattice = median_ms(9, [&] { FastEwald e(full, lat); }).cpu_ms;
    const double pairs = n * (n - 1) / 2.0, images = images_per_pair(cut.r_cut, L);
    const int nk = FastEwald(full, lat).reciprocal_vectors();
    std::printf(
        "\n## 3b. Cost split, N = 64, c = 0.1, defaults (%.1f images and %d k vectors per "
        "pair), median CPU ms of 9\n",
        images, nk);
    std::printf(
        "  total %.2f = base %.2f (%.2f us per pair: reduction, phases, writing M) + real "
        "space %.2f (%.0f ns per image) + reciprocal %.2f (%.1f ns per pair and k); sum of "
        "the parts %.2f; of the total, FastEwald(plan, lattice) alone (k vectors and their terms, "
        "candidates, self block) %.3f\n",
        t_full, t_none, 1e3 * t_none / pairs, t_real - t_none,
        1e6 * (t_real - t_none) / (pairs * images), t_recip - t_none,
        1e6 * (t_recip - t_none) / (pairs * nk), t_real + t_recip - t_none, t_lattice);
  }

  // 4. The tolerance and a physical quantity.
  {
    const int n = 64, reals = 10;
    const double c = 0.1;
    std::printf(
        "\n## 4. Mean stresslet S_xy of %d inert spheres held in %d random configurations "
        "(gaps >= 1e-3, c = %.1f, delta = 0, shear rate 1), stokesian R_grand (r_lub = 4) on "
        "the fast M (default xiL) against the reference (EwaldMobility at 1e-12); the "
        "realisations' standard error for scale\n",
        n, reals, c);
    std::vector<RowMatX3> xs;
    std::vector<double> ref_s;
    double L = 0.0;
    for (int seed = 1; seed <= reals; ++seed) {
      xs.push_back(rsa(n, c, seed, 0.0, L));
      MatrixXd ref;
      EwaldMobility(L, 0.0, EwaldParameters{3.0, 1e-12}).assemble(xs.back(), ref);
      ref_s.push_back(mean_sxy(xs.back(), L, ref));
    }
    double mean = 0.0, var = 0.0;
    for (double v : ref_s) mean += v / reals;
    for (double v : ref_s) var += (v - mean) * (v - mean) / (reals - 1);
    std::printf(
        "# reference <S_xy> = %.8f, standard error of the mean over realisations %.2e "
        "(relative %.2e)\n",
        mean, std::sqrt(var / reals), std::sqrt(var / reals) / mean);
    std::printf("  tolerance   <S_xy> fast   relative difference   max over realisations\n");
    for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8}) {
      const FastEwaldPlan plan(xi_side / L, tol);
      double s = 0.0, worst = 0.0;
      for (int k = 0; k < reals; ++k) {
        MatrixXd m;
        FastEwald(plan, box::Lattice::lees_edwards(L, 0.0).rows()).assemble(xs[k], m);
        const double v = mean_sxy(xs[k], L, m);
        s += v / reals;
        worst = std::max(worst, std::abs(v - ref_s[k]) / std::abs(ref_s[k]));
      }
      std::printf("  %9.0e  %12.8f  %20.2e  %21.2e\n", tol, s, std::abs(s - mean) / std::abs(mean),
                  worst);
    }
  }
  std::printf("\n# load average at end: %s\n", load_average().c_str());
  return 0;
}
