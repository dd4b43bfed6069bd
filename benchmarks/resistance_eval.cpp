// Fast evaluator (resistance::Table) against the exact one: nanoseconds per pair for all 22
// scalars and maximum error, at several table resolutions (docs/resistance.md).
// Build: cmake -DSQUIRMERS_BENCHMARKS=ON ...; run: build/cpp/resistance_eval
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "squirmers/resistance/far_field_coefficients.hpp"
#include "squirmers/resistance/lubrication.hpp"
#include "squirmers/resistance/pair_matrix.hpp"
#include "squirmers/resistance/scalars.hpp"

using namespace squirmers::resistance;
using Clock = std::chrono::steady_clock;

namespace {

// Median over `repeats` of the time per call of f over the sample, in ns.
template <class F>
double ns_per_call(F&& f, const std::vector<double>& s, int repeats) {
  std::vector<double> t;
  double sink = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    for (double x : s) sink += f(x)[XA11];
    t.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / s.size());
  }
  if (sink == 42.0) std::printf(" ");  // keep the loop
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// max over the grid and the 22 scalars of |fast - exact| / max(1, |exact|), and the worst
// relative error where |exact| >= 1e-6.
struct Err {
  double mixed = 0, rel = 0, at_s = 0;
  int at_i = 0;
};
Err error(const Table& t, const std::vector<double>& grid, const std::vector<Scalars>& ref) {
  Err e;
  for (size_t k = 0; k < grid.size(); ++k) {
    const Scalars f = t(grid[k]);
    for (int i = 0; i < kNumScalars; ++i) {
      const double d = std::fabs(f[i] - ref[k][i]);
      const double m = d / std::max(1.0, std::fabs(ref[k][i]));
      if (m > e.mixed) e.mixed = m, e.at_s = grid[k], e.at_i = i;
      if (std::fabs(ref[k][i]) >= 1e-6) e.rel = std::max(e.rel, d / std::fabs(ref[k][i]));
    }
  }
  return e;
}

}  // namespace

int main() {
  const int repeats = 7;
  auto t0 = Clock::now();
  far_field_coefficients();
  std::printf("far-field coefficients to order %d (long double recurrence): %.2f s\n", kMaxOrder,
              std::chrono::duration<double>(Clock::now() - t0).count());

  // Error grid: s - 2 log-spaced over [1e-8, 1e4] (20001 points) plus 20001 uniform in s on
  // [2, 6] (the range of close pairs in a suspension).
  std::vector<double> grid;
  for (int k = 0; k <= 20000; ++k) grid.push_back(2 + std::pow(10.0, -8 + 12.0 * k / 20000));
  for (int k = 1; k <= 20001; ++k) grid.push_back(2 + 4.0 * k / 20001);
  t0 = Clock::now();
  std::vector<Scalars> ref;
  for (double s : grid) ref.push_back(exact(s));
  const double exact_total = std::chrono::duration<double>(Clock::now() - t0).count();

  // Timing samples: 1e5 values, (a) s - 2 log-uniform on [1e-8, 1e4], (b) uniform s in [2.01, 6].
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<double> log_sample(100000), near_sample(100000);
  for (auto& x : log_sample) x = 2 + std::pow(10.0, -8 + 12 * u01(rng));
  for (auto& x : near_sample) x = 2.01 + 3.99 * u01(rng);

  std::printf("exact(): %.0f ns per call on the error grid (mean)\n", 1e9 * exact_total / grid.size());
  std::printf("exact(): %.0f ns per call, uniform s in [2.01, 6] (median of %d)\n",
              ns_per_call([](double s) { return exact(s); }, std::vector<double>(near_sample.begin(), near_sample.begin() + 20000), repeats),
              repeats);
  std::printf("near_contact(): %.1f ns per call (xi < %.2g)\n",
              ns_per_call([](double s) { return near_contact(s - 2); },
                          std::vector<double>(near_sample.size(), 2.05), repeats),
              kHandOverXi);
  std::printf("\nTable: near_pieces (ln xi on [ln %.2g, ln %.2g]), far_pieces (1/s on [1/%.0e, 1/%.0f]), degree\n",
              kHandOverXi, kTableSplitS - 2, kTableMaxS, kTableSplitS);
  std::printf("error = max |fast - exact| / max(1, |exact|) over 40002 points; rel = max relative error where |exact| >= 1e-6\n");
  std::printf("%6s %5s %6s | %9s %9s %14s | %8s %11s %11s\n", "near", "far", "degree", "error", "rel", "worst at",
              "build ms", "ns log-unif", "ns s in 2-6");
  const TableResolution resolutions[] = {{2, 4, 6}, {4, 8, 8}, {8, 16, 10}, {16, 32, 12}, {4, 16, 12}};
  for (const auto& r : resolutions) {
    t0 = Clock::now();
    const Table t(r);
    const double build = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    const Err e = error(t, grid, ref);
    const double ns_log = ns_per_call(t, log_sample, repeats), ns_near = ns_per_call(t, near_sample, repeats);
    const bool is_default = r.near_pieces == TableResolution().near_pieces &&
                            r.far_pieces == TableResolution().far_pieces && r.degree == TableResolution().degree;
    std::printf("%6d %5d %6d | %9.1e %9.1e %5s s=%-8.4g | %8.1f %11.1f %11.1f%s\n", r.near_pieces, r.far_pieces,
                r.degree, e.mixed, e.rel, kScalarNames[e.at_i], e.at_s, build, ns_log, ns_near,
                is_default ? "  <- default" : "");
  }

  // The tensors of one pair from given scalars (what the engine does after the lookup).
  const Scalars f = default_table()(2.3);
  std::vector<squirmers::core::Vec3> dirs;
  for (int k = 0; k < 1000; ++k)
    dirs.push_back(2.3 * squirmers::core::Vec3(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5).normalized());
  std::vector<double> tb;
  double sink = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t1 = Clock::now();
    for (const auto& d : dirs) sink += pair_blocks(d, f).M[0][1](0, 0);
    tb.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t1).count() / dirs.size());
  }
  std::sort(tb.begin(), tb.end());
  std::printf("\npair_blocks (all A, B, C, G, H, M blocks of a pair from the scalars): %.0f ns (median of %d)%s\n",
              tb[tb.size() / 2], repeats, sink == 42.0 ? " " : "");
  return 0;
}
