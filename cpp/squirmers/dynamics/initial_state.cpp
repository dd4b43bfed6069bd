#include "squirmers/dynamics/initial_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#include <limits>

#include "squirmers/box/neighbours.hpp"
#include "squirmers/core/errors.hpp"
#include "squirmers/dynamics/random.hpp"

namespace squirmers::dynamics {

using core::Vec3;

namespace {
// The error of a random start that cannot place sphere p of n in max_tries trials.
std::invalid_argument too_dense(int n, double volume, double min_gap, int p, long max_tries) {
  return std::invalid_argument(core::concat(
      "c = ", n * 4.0 * M_PI / 3.0 / volume, " with initial_min_gap = ", min_gap,
      " is too dense for random placement: sphere ", p, " of ", n, " not placed in ", max_tries,
      " tries"));
}
}  // namespace

Configuration random_configuration(int n, double side, bool periodic, double min_gap,
                                   std::uint64_t seed, double offset) {
  core::require_finite("offset", offset);
  // The offset in [0, L) (δ and δ + L are one lattice: the same draws either way).
  const double shift = periodic ? offset - side * std::floor(offset / side) : 0.0;
  const box::Lattice lattice =
      periodic ? box::Lattice::lees_edwards(side, shift) : box::Lattice::unbounded();
  Random rng(seed);
  Configuration c;
  c.x.resize(n, 3);
  c.e.resize(n, 3);
  const double r_min2 = (2.0 + min_gap) * (2.0 + min_gap);
  // Cell grid of side ≥ 2 + min_gap so a trial is compared with its 27 neighbouring cells
  // only (unbounded: the same grid without wrap-around; images are not involved).
  const int nc = std::max(1, static_cast<int>(std::floor(side / (2.0 + min_gap))));
  const double h = side / nc;
  std::vector<std::vector<int>> cells(static_cast<size_t>(nc) * nc * nc);
  auto cell_of = [&](double v) { return std::min(nc - 1, static_cast<int>(v / h)); };
  // Across the y boundary the images are displaced by ±offset in x: the cells around the
  // trial in the layer above (below) are those around x − offset (x + offset).
  auto wrap = [&](double v) { return v - side * std::floor(v / side); };
  const long max_tries = 1'000'000;
  for (int p = 0; p < n; ++p) {
    long tries = 0;
    for (;; ++tries) {
      if (tries >= max_tries) throw too_dense(n, side * side * side, min_gap, p, max_tries);
      const Vec3 trial(rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side));
      const int cx = cell_of(trial.x()), cy = cell_of(trial.y()), cz = cell_of(trial.z());
      const int cx_above = cell_of(wrap(trial.x() - shift)), cx_below = cell_of(wrap(trial.x() + shift));
      // The distinct cells around the trial (fewer than 27 when the grid is small).
      std::array<size_t, 27> ids{};
      int m = 0;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            int ix = cx + dx, iy = cy + dy, iz = cz + dz;
            if (periodic && iy >= nc) ix = cx_above + dx;
            if (periodic && iy < 0) ix = cx_below + dx;
            if (periodic) {
              ix = (ix + nc) % nc;
              iy = (iy + nc) % nc;
              iz = (iz + nc) % nc;
            } else if (ix < 0 || iy < 0 || iz < 0 || ix >= nc || iy >= nc || iz >= nc) {
              continue;
            }
            ids[m++] = (static_cast<size_t>(ix) * nc + iy) * nc + iz;
          }
      std::sort(ids.begin(), ids.begin() + m);
      m = static_cast<int>(std::unique(ids.begin(), ids.begin() + m) - ids.begin());
      bool ok = true;
      for (int k = 0; k < m && ok; ++k)
        for (int q : cells[ids[k]])
          if (lattice.minimum_image(c.x.row(q).transpose() - trial).squaredNorm() < r_min2) {
            ok = false;
            break;
          }
      if (ok) {
        c.x.row(p) = trial.transpose();
        cells[(static_cast<size_t>(cx) * nc + cy) * nc + cz].push_back(p);
        break;
      }
    }
  }
  for (int p = 0; p < n; ++p) c.e.row(p) = rng.unit_vector().transpose();
  return c;
}

Configuration random_configuration_in(const box::Lattice& lattice, int n, double min_gap,
                                      std::uint64_t seed) {
  if (!lattice.periodic()) throw std::invalid_argument("random_configuration_in needs a periodic lattice");
  if (!(min_gap >= 0.0)) throw std::invalid_argument(core::concat("initial_min_gap must be >= 0, got ", min_gap));
  Random rng(seed);
  Configuration c;
  c.x.resize(n, 3);
  c.e.resize(n, 3);
  const double r_min2 = (2.0 + min_gap) * (2.0 + min_gap);
  const long max_tries = 1'000'000;
  for (int p = 0; p < n; ++p) {
    for (long tries = 0;; ++tries) {
      if (tries >= max_tries) throw too_dense(n, lattice.volume(), min_gap, p, max_tries);
      const Vec3 s(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
      const Vec3 trial = lattice.rows().transpose() * s;
      bool ok = true;
      for (int q = 0; q < p && ok; ++q)
        ok = lattice.minimum_image(c.x.row(q).transpose() - trial).squaredNorm() >= r_min2;
      if (ok) {
        c.x.row(p) = trial.transpose();
        break;
      }
    }
  }
  for (int p = 0; p < n; ++p) c.e.row(p) = rng.unit_vector().transpose();
  return c;
}

Configuration lattice_configuration(int n, double side, std::uint64_t seed) {
  const int m = static_cast<int>(std::lround(std::cbrt(static_cast<double>(n))));
  if (m * m * m != n)
    throw std::invalid_argument(core::concat("n must be a perfect cube for a lattice, got ", n));
  const double h = side / m;
  if (!(h > 2.0))
    throw std::invalid_argument(core::concat("lattice spacing L/m = ", h, " must be > 2"));
  Random rng(seed);
  Configuration c;
  c.x.resize(n, 3);
  c.e.resize(n, 3);
  int p = 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k, ++p) c.x.row(p) << (i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h;
  for (p = 0; p < n; ++p) c.e.row(p) = rng.unit_vector().transpose();
  return c;
}

GapInfo smallest_gap(const box::Lattice& lattice, box::ConstRefX3 x) {
  GapInfo g{std::numeric_limits<double>::infinity(), -1, -1};
  // Pairs closer than 3a are found by the cell list; if none is, fall back to every pair.
  const double cutoff = std::min(3.0, lattice.max_cutoff());
  box::PairList pairs = box::find_pairs(lattice, x, cutoff);
  if (pairs.empty()) pairs = box::find_pairs_brute(lattice, x, box::kNoCutoff);
  for (const auto& p : pairs)
    if (p.r - 2.0 < g.gap) g = {p.r - 2.0, p.i, p.j};
  return g;
}

}  // namespace squirmers::dynamics
