// Recurrences of resistance.md §2 (Jeffrey & Onishi 1984, eqs. (3.6)-(3.9), (4.6)-(4.8),
// Jeffrey 1992 for G, H, M), specialised to equal spheres (lambda = 1).
#include "squirmers/resistance/far_field_coefficients.hpp"

#include <algorithm>



namespace squirmers::resistance {

const std::array<const char*, kNumFamilies> kFamilyNames = {
    "XA", "YA", "YB", "XC", "YC", "XG", "YG", "YH", "XM", "YM", "ZM"};

namespace {

// The four recurrence shapes of §2. Each is written as
//   P_npq = sum_s [a1 P_{s,q-s,p-n+1} + a2 P_{s,q-s,p-n-1} + a3 V_{s,q-s-2,p-n+1}
//                  + a4 Q_{s,q-s-1,p-n+1}]
//   Q_npq = sum_s [b1 Q_{s,q-s-1,p-n} + b2 P_{s,q-s,p-n}]
//   V_npq = P_npq + c(n) sum_s binom(n,s) P_{s,q-s,p-n-1}
// with the coefficients (functions of n, s) of each family; s runs from s0 to q.
enum class Kind { kX, kXC, kY, kZ };

// P, Q or V on the tetrahedron n >= 1, p, q >= 0, n + p + q <= bound, stored as rows of
// fixed (q, m = n + p) indexed by n = 1..m: every sum over s of §2 reads entries
// (s, m - s, q') with m and q' fixed, i.e. one contiguous row.
template <class Real>
class Tetra {
 public:
  // A row of fixed (q, m): entries n = 1..m, and the range [lo, hi] of its non-zero entries
  // (about two thirds of all entries vanish; skipping them halves the cost).
  struct Row {
    std::vector<Real> v;
    int lo, hi;
  };
  explicit Tetra(int bound) : bound_(bound), rows_(bound + 1) {
    for (int q = 0; q <= bound; ++q) {
      rows_[q].resize(bound - q + 1);
      for (int m = 0; m + q <= bound; ++m) rows_[q][m] = Row{std::vector<Real>(m + 1, Real(0)), m + 1, 0};
    }
  }
  // Row (q, m), or nullptr where it is empty.
  const Row* row(int q, int m) const {
    if (q < 0 || m < 1 || q + m > bound_) return nullptr;
    return &rows_[q][m];
  }
  Real get(int n, int p, int q) const {
    if (n < 1 || p < 0 || q < 0 || n + p + q > bound_) return Real(0);
    return rows_[q][n + p].v[n];
  }
  void set(int n, int p, int q, Real v) {
    Row& r = rows_[q][n + p];
    r.v[n] = v;
    if (v != Real(0)) r.lo = std::min(r.lo, n), r.hi = std::max(r.hi, n);
  }

 private:
  int bound_;
  std::vector<std::vector<Row>> rows_;
};

// sum_{s=s0..s1} c[s] row[s] over the row's non-zero range; zero when the row is empty.
template <class Real>
Real dot(const Real* c, const typename Tetra<Real>::Row* row, int s0, int s1) {
  Real sum = 0;
  if (row == nullptr) return sum;
  const int lo = std::max(s0, row->lo), hi = std::min(s1, row->hi);
  const Real* v = row->v.data();
  for (int s = lo; s <= hi; ++s) sum += c[s] * v[s];
  return sum;
}

template <class Real>
struct Recurrence {
  Kind kind;
  int start_p;  // P_n00 = V_n00 = delta(n, start_p) (0: none)
  int start_q;  // Q_n00 = delta(n, start_q) (0: none)
  Tetra<Real> P, Q, V;

  Recurrence(Kind kind_, int start_p_, int start_q_, int bound)
      : kind(kind_), start_p(start_p_), start_q(start_q_), P(bound), Q(bound), V(bound) {
    run(bound);
  }

  // Coefficients of the recurrence for (n, s), 1 <= n, s <= bound, in Real.
  struct Coefficients {
    int stride;
    std::vector<Real> a1, a2, a3, a4, b1, b2, binom;
    explicit Coefficients(Kind kind, int bound)
        : stride(bound + 1),
          a1(stride * stride), a2(a1), a3(a1), a4(a1), b1(a1), b2(a1), binom(a1) {
      // Pascal's triangle C(m, j), m <= 2 bound, exact in Real while it fits the mantissa
      // (beyond, correctly rounded to a relative 1e-19: C(2 bound, bound) ~ 1e90).
      std::vector<std::vector<Real>> pascal(2 * bound + 1);
      for (int m = 0; m <= 2 * bound; ++m) {
        pascal[m].assign(m + 1, Real(1));
        for (int j = 1; j < m; ++j) pascal[m][j] = pascal[m - 1][j - 1] + pascal[m - 1][j];
      }
      const int shift = kind == Kind::kY ? 1 : kind == Kind::kZ ? 2 : 0;  // C(n+s, n+shift)
      for (int n = 1; n <= bound; ++n) {
        for (int s = 1; s <= bound; ++s) {
          const int i = n * stride + s;
          const Real rn = n, rs = s;
          const Real c = (n + shift <= n + s) ? pascal[n + s][n + shift] : Real(0);
          binom[i] = c;
          switch (kind) {
            case Kind::kX:
              a1[i] = c * rn * (2 * rn + 1) * (2 * rn * rs - rn - rs + 2) /
                      (2 * (rn + 1) * (2 * rs - 1) * (rn + rs));
              a2[i] = -c * rn * (2 * rn - 1) / (2 * (rn + 1));
              a3[i] = -c * rn * (4 * rn * rn - 1) / (2 * (rn + 1) * (2 * rs + 1));
              break;
            case Kind::kXC:
              b1[i] = c * rs / (rn + 1);
              break;
            case Kind::kY:
              a1[i] = c * (2 * rn + 1) / (2 * (rn + 1)) *
                      (3 * (rn + rs) - (rn * rs + 1) * (2 * rn * rs - rs - rn + 2)) /
                      (rs * (rn + rs) * (2 * rs - 1));
              a2[i] = c * rn * (2 * rn - 1) / (2 * (rn + 1));
              a3[i] = c * rn * (4 * rn * rn - 1) / (2 * (rn + 1) * (2 * rs + 1));
              a4[i] = -c * 2 * (4 * rn * rn - 1) / (3 * (rn + 1));
              b1[i] = c * rs / (rn + 1);
              b2[i] = -c * 3 / (2 * rn * rs * (rn + 1));
              break;
            case Kind::kZ:
              a1[i] = c * (2 * rn + 1) / (rn + 1) *
                      (rn * rs * (rn + rs - 2 * rn * rs - 2) - 4 * (2 * rn * rs - 4 * rs - 4 * rn + 2)) /
                      (2 * rs * (rn + rs) * (2 * rs - 1));
              a2[i] = c * rn * (2 * rn - 1) / (2 * (rn + 1));
              a3[i] = c * rn * (2 * rn + 1) * (2 * rn - 1) / (2 * (rn + 1) * (2 * rs + 1));
              a4[i] = -c * 2 * (2 * rn + 1) * (2 * rn - 1) / (rn + 1);
              b1[i] = c * rs / (rn + 1);
              b2[i] = -c * 2 / (rn * rs * (rn + 1));
              break;
          }
        }
      }
    }
  };

  void run(int bound) {
    const Coefficients co(kind, bound);
    const int s0 = kind == Kind::kZ ? 2 : 1;  // the Z sums start at s = 2
    // Every term on the right has a smaller p + q than the left side (n, s >= 1), so
    // filling by increasing d = p + q uses only finished entries.
    for (int d = 0; d <= bound; ++d) {
      for (int n = 1; n + d <= bound; ++n) {
        const Real rn = n;
        const Real cv = (kind == Kind::kX ? -2 : 2) * rn / ((rn + 1) * (2 * rn + 3));
        for (int q = 0; q <= d; ++q) {
          const int p = d - q;
          if (q == 0) {
            const Real sp = (p == 0 && n == start_p) ? Real(1) : Real(0);
            P.set(n, p, 0, sp);
            V.set(n, p, 0, sp);
            Q.set(n, p, 0, (p == 0 && n == start_q) ? Real(1) : Real(0));
            continue;
          }
          // Rows (q', m) of P_{s,q-s,.}, Q_{s,q-s-1,.}, V_{s,q-s-2,.}: m = q, q-1, q-2.
          const int i = n * co.stride;
          const auto* p_down = P.row(p - n - 1, q);
          Real sum_p = 0, sum_q = 0, sum_v = 0;
          if (kind != Kind::kXC) {
            sum_p = dot(&co.a1[i], P.row(p - n + 1, q), s0, q) + dot(&co.a2[i], p_down, s0, q) +
                    dot(&co.a3[i], V.row(p - n + 1, q - 2), s0, q - 2);
            sum_v = dot(&co.binom[i], p_down, s0, q);
          }
          if (kind == Kind::kY || kind == Kind::kZ) {
            sum_p += dot(&co.a4[i], Q.row(p - n + 1, q - 1), s0, q - 1);
            sum_q = dot(&co.b2[i], P.row(p - n, q), s0, q);
          }
          if (kind != Kind::kX) sum_q += dot(&co.b1[i], Q.row(p - n, q - 1), s0, q - 1);
          P.set(n, p, q, sum_p);
          Q.set(n, p, q, sum_q);
          V.set(n, p, q, sum_p + cv * sum_v);
        }
      }
    }
  }

  // a_k = prefactor 2^-k sum_{q=0..k} F_{n0,k-q,q}, F = P or Q (f_k = 4^k a_k, §2 table).
  std::vector<Real> coefficients(bool use_q, int n0, Real prefactor, int max_order) const {
    std::vector<Real> a(max_order + 1);
    Real half_k = 1;
    for (int k = 0; k <= max_order; ++k) {
      Real sum = 0;
      for (int q = 0; q <= k; ++q) sum += use_q ? Q.get(n0, k - q, q) : P.get(n0, k - q, q);
      a[k] = prefactor * half_k * sum;
      half_k /= 2;
    }
    return a;
  }
};

}  // namespace

template <class Real>
std::array<std::vector<Real>, kNumFamilies> compute_far_field_coefficients(int max_order) {
  // Entries reached from (n0, k-q, q), k <= max_order, n0 <= 2, all have n + p + q <= max_order + 2.
  const int bound = max_order + 2;
  std::array<std::vector<Real>, kNumFamilies> a;
  {
    const Recurrence<Real> x1(Kind::kX, 1, 0, bound);  // XA start
    a[kXA] = x1.coefficients(false, 1, Real(1), max_order);
    a[kXG] = x1.coefficients(false, 2, Real(3) / 4, max_order);
  }
  {
    const Recurrence<Real> x2(Kind::kX, 2, 0, bound);  // XM start
    a[kXM] = x2.coefficients(false, 2, Real(1), max_order);
  }
  {
    const Recurrence<Real> xc(Kind::kXC, 0, 1, bound);
    a[kXC] = xc.coefficients(true, 1, Real(1), max_order);
  }
  {
    const Recurrence<Real> y1(Kind::kY, 1, 0, bound);  // YA start
    a[kYA] = y1.coefficients(false, 1, Real(1), max_order);
    a[kYB] = y1.coefficients(true, 1, Real(2), max_order);
    a[kYG] = y1.coefficients(false, 2, Real(3) / 4, max_order);
  }
  {
    const Recurrence<Real> yc(Kind::kY, 0, 1, bound);  // YC start
    a[kYC] = yc.coefficients(true, 1, Real(1), max_order);
    a[kYH] = yc.coefficients(false, 2, Real(-3) / 8, max_order);
  }
  {
    const Recurrence<Real> y2(Kind::kY, 2, 0, bound);  // YM start
    a[kYM] = y2.coefficients(false, 2, Real(1), max_order);
  }
  {
    const Recurrence<Real> z(Kind::kZ, 2, 0, bound);
    a[kZM] = z.coefficients(false, 2, Real(1), max_order);
  }
  return a;
}

template std::array<std::vector<long double>, kNumFamilies> compute_far_field_coefficients<long double>(int);
template std::array<std::vector<__float128>, kNumFamilies> compute_far_field_coefficients<__float128>(int);

const std::array<std::vector<long double>, kNumFamilies>& far_field_coefficients() {
  static const auto coefficients = compute_far_field_coefficients<long double>(kMaxOrder);
  return coefficients;
}

}  // namespace squirmers::resistance
