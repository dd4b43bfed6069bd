// Stokesian and lubrication dynamics (cpp/squirmers/hydrodynamics/near_pairs.hpp): the far-field
// accuracy of inv(M∞ pair) against R2B, the size of the near correction R2B − R2B∞ against r,
// positive definiteness (minimum-image M∞ in a periodic box against the unbounded domain),
// the cost per force-balance solve at N = 64 (pairwise, stokesian by Schur complement and by
// explicit inverse, lubrication) and of lubrication at N = 512, 4096, and the effect of r_lub
// on the static viscosity of random configurations.
//
// Build: cmake -S . -B build/bench -G Ninja -DSQUIRMERS_BENCHMARKS=ON && cmake --build build/bench
// Run:   OMP_NUM_THREADS=1 build/bench/stokesian > benchmarks/results/stokesian.txt
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/dynamics/force_balance.hpp"
#include "squirmers/hydrodynamics/near_pairs.hpp"
#include "squirmers/dynamics/initial_state.hpp"
#include "squirmers/resistance/scalars.hpp"
#include "squirmers/stress/particle_stress.hpp"

using namespace squirmers;
using hydrodynamics::ModelKind;
using Eigen::MatrixXd;

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double min_eig(const MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues()(0);
}
double side(int n, double c) { return std::cbrt(4 * M_PI * n / (3 * c)); }

// Median seconds of one ForceBalance::solve (shear, squirming B1 = 1.5, B2 = 7.5).
double solve_time(hydrodynamics::ModelKind h, int n, double c, double r_lub, int reps,
                  hydrodynamics::SolverKind lub_solver = hydrodynamics::SolverKind::Sparse) {
  const bool per = h != ModelKind::Stokesian;
  const double L = side(n, c);
  const auto conf = dynamics::random_configuration(n, L, per, 1e-3, 1);
  forcing::Forcing f;
  f.gradient = forcing::simple_shear(1.0);
  f.B1 = 1.5;
  f.B2 = 7.5;
  hydrodynamics::ModelSpec spec;
  spec.kind = h;
  spec.r_lub = r_lub;
  spec.solver = h == ModelKind::Lubrication ? lub_solver : hydrodynamics::SolverKind::Dense;
  core::RowMatX3 U, W;
  std::vector<double> ts;
  for (int k = 0; k < reps; ++k) {
    // A fresh engine per repeat: no warm start of CG, no reused sparse analysis.
    dynamics::ForceBalance fb(per ? box::Domain::lees_edwards(L, 1.0) : box::Domain::unbounded(), f,
                              spec, hydrodynamics::default_resistance(),
                              std::make_shared<forcing::SolitarySquirming>());
    const double t0 = now();
    fb.solve(conf.x, conf.e, fb.domain().lattice(0.0), U, W);
    ts.push_back(now() - t0);
  }
  return median(ts);
}

// The explicit-inverse alternative to the Schur complement: LLT of the 11N M∞, M⁻¹ = solve(I),
// near corrections, R (6N) extracted and factorised.
double explicit_inverse_time(int n, double c, int reps) {
  const double L = side(n, c);
  const auto conf = dynamics::random_configuration(n, L, false, 1e-3, 1);
  const auto fn = hydrodynamics::default_resistance();
  std::vector<double> ts;
  for (int k = 0; k < reps; ++k) {
    const double t0 = now();
    const auto pairs = box::find_pairs(box::Domain::unbounded().lattice(0.0), conf.x, box::kNoCutoff);
    MatrixXd m;
    hydrodynamics::assemble_far_mobility(n, pairs, m);
    MatrixXd g = m.llt().solve(MatrixXd::Identity(11 * n, 11 * n));
    const auto near = hydrodynamics::make_near_pairs(pairs, hydrodynamics::kDefaultLubricationCutoff, &fn);
    for (size_t q = 0; q < near.pairs.size(); ++q) hydrodynamics::add_pair_block(near.pairs[q], near.delta[q], g);
    MatrixXd r(6 * n, 6 * n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) r.block<6, 6>(6 * a, 6 * b) = g.block<6, 6>(11 * a, 11 * b);
    const Eigen::VectorXd u = r.llt().solve(Eigen::VectorXd::Ones(6 * n));
    ts.push_back(now() - t0 + 0.0 * u(0));
  }
  return median(ts);
}

// Mean H_xy of inert spheres held in a configuration (static viscosity: η = 1 + (3/4π)H c).
double mean_hxy(hydrodynamics::ModelKind h, const dynamics::Configuration& conf, double L, double r_lub) {
  const bool per = h != ModelKind::Stokesian;
  forcing::Forcing f;
  f.gradient = forcing::simple_shear(1.0);
  hydrodynamics::ModelSpec spec;
  spec.kind = h;
  spec.r_lub = r_lub;
  stress::StressEvaluator ev(per ? box::Domain::lees_edwards(L, 1.0) : box::Domain::unbounded(), f,
                             spec, hydrodynamics::default_resistance(),
                             std::make_shared<forcing::SolitarySquirming>());
  const auto s = ev.evaluate(conf.x, conf.e, 0.0);
  return s.total().col(1).mean();
}
}  // namespace

int main() {
  std::printf("# benchmarks/stokesian.cpp (OMP_NUM_THREADS=1); machine: 2-core x86_64\n");
  // 1. Far-field accuracy.
  std::printf("\n## 1. inv(M∞ of an isolated pair) against the exact R2B: max over the 22 "
              "functions of |R2B − R2B∞| (JO-normalised scalars) and the worst function\n");
  std::printf("%8s %14s %8s\n", "s", "max|R2B-R2B∞|", "worst");
  for (double s : {2.0001, 2.001, 2.01, 2.1, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0, 10.0, 16.0, 32.0}) {
    const auto ex = resistance::exact(s), far = hydrodynamics::far_pair_scalars(s);
    int worst = 0;
    double mx = 0;
    for (int k = 0; k < resistance::kNumScalars; ++k)
      if (std::abs(ex[k] - far[k]) > mx) mx = std::abs(ex[k] - far[k]), worst = k;
    std::printf("%8.4f %14.4e %8s\n", s, mx, resistance::kScalarNames[worst]);
  }
  std::printf("# order of the error, log2(err(16)/err(32)) per function:\n#");
  {
    const auto e16 = resistance::exact(16.0), e32 = resistance::exact(32.0);
    const auto f16 = hydrodynamics::far_pair_scalars(16.0), f32 = hydrodynamics::far_pair_scalars(32.0);
    for (int k = 0; k < resistance::kNumScalars; ++k)
      std::printf(" %s %.2f", resistance::kScalarNames[k],
                  std::log2(std::abs(e16[k] - f16[k]) / std::abs(e32[k] - f32[k])));
    std::printf("\n");
  }

  // 2. Definiteness.
  std::printf("\n## 2. Smallest eigenvalue (x 6π) of the minimum-image far-field mobility M∞ "
              "(11N, self block 1/6π = 1 in these units), N = 64, worst of seeds 1-3, gaps ≥ 1e-3;\n"
              "##    stokesian R_grand (unbounded) and lubrication R_grand (periodic, r_lub = 4) / 6π\n");
  std::printf("%6s %18s %12s %18s %18s %16s\n", "c", "M∞ periodic", "#negative", "M∞ unbounded",
              "R_grand stokesian", "R_grand lubric.");
  const auto fn = hydrodynamics::default_resistance();
  for (double c : {0.05, 0.1, 0.2, 0.3}) {
    const int n = 64;
    const double L = side(n, c);
    double mp = 1e9, mu = 1e9, gs = 1e9, gl = 1e9;
    int neg = 0;
    for (int seed = 1; seed <= 3; ++seed) {
      for (bool per : {true, false}) {
        const auto conf = dynamics::random_configuration(n, L, per, 1e-3, seed);
        const auto dom = per ? box::Domain::lees_edwards(L, 1.0) : box::Domain::unbounded();
        const auto pairs = box::find_pairs(dom.lattice(0.0), conf.x, box::kNoCutoff);
        MatrixXd m;
        hydrodynamics::assemble_far_mobility(n, pairs, m);
        const auto ev = Eigen::SelfAdjointEigenSolver<MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues();
        if (per) {
          mp = std::min(mp, ev(0) * 6 * M_PI);
          int k = 0;
          while (k < ev.size() && ev(k) < 0) ++k;
          neg = std::max(neg, k);
          const auto near = hydrodynamics::make_near_pairs(box::find_pairs(dom.lattice(0.0), conf.x, 4.0), 4.0, &fn);
          MatrixXd g = MatrixXd::Zero(11 * n, 11 * n);
          for (int q = 0; q < n; ++q) g.block<11, 11>(11 * q, 11 * q) = hydrodynamics::far_mobility_self().inverse();
          for (size_t q = 0; q < near.pairs.size(); ++q) hydrodynamics::add_pair_block(near.pairs[q], near.delta[q], g);
          gl = std::min(gl, min_eig(g) / (6 * M_PI));
        } else {
          mu = std::min(mu, ev(0) * 6 * M_PI);
          const hydrodynamics::FarFieldResistance far(n, m);
          gs = std::min(gs, min_eig(hydrodynamics::stokesian_grand(n, far, hydrodynamics::make_near_pairs(pairs, 4.0, &fn))) / (6 * M_PI));
        }
      }
    }
    std::printf("%6.2f %18.4f %12d %18.4f %18.4f %16.4f\n", c, mp, neg, mu, gs, gl);
  }

  // 3. Cost.
  std::printf("\n## 3. Cost of one ForceBalance::solve (shear + squirming, c = 0.1), median ms of "
              "repeats on a fresh engine (same configuration)\n");
  std::printf("%-44s %6s %10s\n", "model", "N", "ms/solve");
  std::printf("%-44s %6d %10.2f\n", "pairwise, dense, every pair (periodic)", 64,
              1e3 * solve_time(ModelKind::Pairwise, 64, 0.1, 4.0, 21));
  std::printf("%-44s %6d %10.2f\n", "stokesian, Schur complement (unbounded)", 64,
              1e3 * solve_time(ModelKind::Stokesian, 64, 0.1, 4.0, 11));
  std::printf("%-44s %6d %10.2f\n", "stokesian, explicit 11N inverse (unbounded)", 64,
              1e3 * explicit_inverse_time(64, 0.1, 5));
  for (int n : {64, 512, 4096})
    for (double rl : {3.0, 4.0}) {
      std::printf("lubrication, sparse Cholesky, r_lub = %.1f      %6d %10.2f\n", rl, n,
                  1e3 * solve_time(ModelKind::Lubrication, n, 0.1, rl, n > 1000 ? (rl > 3 ? 1 : 3) : 11));
      // Conjugate gradients (incomplete Cholesky, tol 1e-10), started from zero.
      std::printf("lubrication, CG + IC(0),      r_lub = %.1f      %6d %10.2f\n", rl, n,
                  1e3 * solve_time(ModelKind::Lubrication, n, 0.1, rl, n > 1000 ? 3 : 11,
                                   hydrodynamics::SolverKind::Iterative));
    }

  // 4. r_lub and the static viscosity.
  std::printf("\n## 4. Mean H_xy of 64 inert spheres held in random configurations (RSA, gaps ≥ 0), "
              "c = 0.1, 10 realisations: lubrication (periodic) and stokesian (unbounded cluster) "
              "against r_lub\n");
  std::printf("%8s %16s %16s\n", "r_lub", "lubrication", "stokesian");
  const int n = 64;
  const double c = 0.1, L = side(n, c);
  std::vector<dynamics::Configuration> per_c, unb_c;
  for (int seed = 1; seed <= 10; ++seed) {
    per_c.push_back(dynamics::random_configuration(n, L, true, 0.0, seed));
    unb_c.push_back(dynamics::random_configuration(n, L, false, 0.0, seed));
  }
  for (double rl : {2.2, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 6.9}) {
    double hl = 0, hs = 0;
    for (int k = 0; k < 10; ++k) {
      hl += mean_hxy(ModelKind::Lubrication, per_c[k], L, rl) / 10;
      hs += mean_hxy(ModelKind::Stokesian, unb_c[k], L, rl) / 10;
    }
    std::printf("%8.2f %16.4f %16.4f\n", rl, hl, hs);
  }
  return 0;
}
