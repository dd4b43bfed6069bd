#include "squirmers/box/neighbours.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "squirmers/core/errors.hpp"

namespace squirmers::box {

namespace {

void check_cutoff(const Domain& domain, double cutoff) {
  if (std::isinf(cutoff) && cutoff > 0) return;
  core::require_greater("cutoff", cutoff, 0.0);
  if (domain.periodic() && cutoff > 0.5 * domain.side())
    throw std::invalid_argument(core::concat("cutoff must be <= L/2 = ", 0.5 * domain.side(),
                                             " or infinite, got ", cutoff));
}

void sort_pairs(PairList& pairs) {
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
}

// Particles bucketed by cell: members of cell c are order[start[c] .. start[c+1]).
struct Buckets {
  std::vector<int> start;
  std::vector<int> order;
  void fill(const std::vector<int>& cell_of, int ncells) {
    start.assign(ncells + 1, 0);
    for (int c : cell_of) ++start[c + 1];
    for (int c = 0; c < ncells; ++c) start[c + 1] += start[c];
    order.resize(cell_of.size());
    std::vector<int> next(start.begin(), start.end() - 1);
    for (int p = 0; p < static_cast<int>(cell_of.size()); ++p) order[next[cell_of[p]]++] = p;
  }
};

int cell_index(double v, double h, int n) {
  int c = static_cast<int>(std::floor(v / h));
  return c < 0 ? 0 : (c >= n ? n - 1 : c);
}

// Periodic Lees–Edwards cube with nc ≥ 3 cells of side h = L/nc ≥ cutoff per direction.
// For the layer of cells across the y boundary the x-range is shifted by ∓δ.
PairList periodic_cells(const Domain& domain, ConstRefX3 x, double delta, double cutoff,
                        int nc) {
  const int n = static_cast<int>(x.rows());
  const double L = domain.side();
  const double h = L / nc;
  std::vector<Vec3> w(n);
  std::vector<std::array<int, 3>> cell3(n);
  std::vector<int> cell_of(n);
  for (int p = 0; p < n; ++p) {
    w[p] = domain.wrap(x.row(p).transpose(), delta);
    cell3[p] = {cell_index(w[p].x(), h, nc), cell_index(w[p].y(), h, nc),
                cell_index(w[p].z(), h, nc)};
    cell_of[p] = (cell3[p][0] * nc + cell3[p][1]) * nc + cell3[p][2];
  }
  Buckets buckets;
  buckets.fill(cell_of, nc * nc * nc);
  auto mod = [nc](int c) { return ((c % nc) + nc) % nc; };
  PairList pairs;
  for (int i = 0; i < n; ++i) {
    const Vec3 xi = x.row(i).transpose();
    for (int dy = -1; dy <= 1; ++dy) {
      int cy = cell3[i][1] + dy;
      double xs = w[i].x();
      if (cy == nc) {  // the layer above is the bottom layer's image displaced by +δ
        cy = 0;
        xs -= delta;
      } else if (cy == -1) {
        cy = nc - 1;
        xs += delta;
      }
      const int cx0 = static_cast<int>(std::floor(xs / h));
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = mod(cx0 + dx);
        for (int dz = -1; dz <= 1; ++dz) {
          const int cz = mod(cell3[i][2] + dz);
          const int c = (cx * nc + cy) * nc + cz;
          for (int k = buckets.start[c]; k < buckets.start[c + 1]; ++k) {
            const int j = buckets.order[k];
            if (j <= i) continue;
            const Vec3 d = domain.separation(xi, x.row(j).transpose(), delta);
            const double r = d.norm();
            if (r < cutoff) pairs.push_back({i, j, d, r});
          }
        }
      }
    }
  }
  return pairs;
}

// Unbounded fluid: cells on the bounding box, side h ≥ cutoff, at most ~8N + 27 cells.
PairList unbounded_cells(const Domain& domain, ConstRefX3 x, double cutoff) {
  const int n = static_cast<int>(x.rows());
  const Vec3 lo = x.colwise().minCoeff().transpose();
  const Vec3 hi = x.colwise().maxCoeff().transpose();
  double h = cutoff;
  std::array<int, 3> nc{};
  for (;;) {
    long total = 1;
    for (int k = 0; k < 3; ++k) {
      nc[k] = 1 + static_cast<int>(std::floor((hi[k] - lo[k]) / h));
      total *= nc[k];
    }
    if (total <= 8L * n + 27) break;
    h *= 1.5;
  }
  std::vector<std::array<int, 3>> cell3(n);
  std::vector<int> cell_of(n);
  for (int p = 0; p < n; ++p) {
    for (int k = 0; k < 3; ++k) cell3[p][k] = cell_index(x(p, k) - lo[k], h, nc[k]);
    cell_of[p] = (cell3[p][0] * nc[1] + cell3[p][1]) * nc[2] + cell3[p][2];
  }
  Buckets buckets;
  buckets.fill(cell_of, nc[0] * nc[1] * nc[2]);
  PairList pairs;
  for (int i = 0; i < n; ++i) {
    const Vec3 xi = x.row(i).transpose();
    for (int cx = std::max(0, cell3[i][0] - 1); cx <= std::min(nc[0] - 1, cell3[i][0] + 1); ++cx)
      for (int cy = std::max(0, cell3[i][1] - 1); cy <= std::min(nc[1] - 1, cell3[i][1] + 1);
           ++cy)
        for (int cz = std::max(0, cell3[i][2] - 1); cz <= std::min(nc[2] - 1, cell3[i][2] + 1);
             ++cz) {
          const int c = (cx * nc[1] + cy) * nc[2] + cz;
          for (int k = buckets.start[c]; k < buckets.start[c + 1]; ++k) {
            const int j = buckets.order[k];
            if (j <= i) continue;
            const Vec3 d = domain.separation(xi, x.row(j).transpose(), 0.0);
            const double r = d.norm();
            if (r < cutoff) pairs.push_back({i, j, d, r});
          }
        }
  }
  return pairs;
}

}  // namespace

PairList find_pairs_brute(const Domain& domain, ConstRefX3 x, double delta,
                          double cutoff) {
  check_cutoff(domain, cutoff);
  const int n = static_cast<int>(x.rows());
  PairList pairs;
  if (std::isinf(cutoff)) pairs.reserve(static_cast<size_t>(n) * (n - 1) / 2);
  for (int i = 0; i < n; ++i) {
    const Vec3 xi = x.row(i).transpose();
    for (int j = i + 1; j < n; ++j) {
      const Vec3 d = domain.separation(xi, x.row(j).transpose(), delta);
      const double r = d.norm();
      if (r < cutoff) pairs.push_back({i, j, d, r});
    }
  }
  return pairs;
}

PairList find_pairs(const Domain& domain, ConstRefX3 x, double delta, double cutoff) {
  check_cutoff(domain, cutoff);
  if (std::isinf(cutoff) || x.rows() < 2) return find_pairs_brute(domain, x, delta, cutoff);
  PairList pairs;
  if (domain.periodic()) {
    const int nc = static_cast<int>(std::floor(domain.side() / cutoff));
    if (nc < 3) return find_pairs_brute(domain, x, delta, cutoff);
    pairs = periodic_cells(domain, x, delta, cutoff, nc);
  } else {
    pairs = unbounded_cells(domain, x, cutoff);
  }
  sort_pairs(pairs);
  return pairs;
}

}  // namespace squirmers::box
