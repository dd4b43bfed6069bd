// Fast evaluator: Chebyshev pieces fitted to exact() (see scalars.hpp for the regions).
#include <cmath>

#include "squirmers/core/errors.hpp"
#include "squirmers/resistance/all_s_form.hpp"
#include "squirmers/resistance/lubrication.hpp"
#include "squirmers/resistance/scalars.hpp"

namespace squirmers::resistance {

namespace {

// Beyond kTableMaxS the far-field series up to this order: u = 2/s <= 2e-4, so the first
// omitted term is below 0.4 (2e-4)^9 ~ 2e-34, far under double rounding.
constexpr int kFarOrder = 8;

// Fit the function values at the degree+1 Chebyshev points of [x0, x0 + h] and store the
// interpolant as monomial coefficients in t = 2 (x - x0)/h - 1 (degree <= 12 keeps the
// Chebyshev -> monomial conversion well conditioned: coefficients grow at most ~2^degree).
template <class F>
void fit_piece(F&& f, double x0, double h, int degree, double* c) {
  const int n = degree + 1;
  std::vector<Scalars> values(n);
  std::vector<double> nodes(n);
  for (int k = 0; k < n; ++k) {
    nodes[k] = std::cos(M_PI * (k + 0.5) / n);
    values[k] = f(x0 + 0.5 * h * (nodes[k] + 1));
  }
  // Chebyshev coefficients a_j = (2/n) sum_k f(t_k) T_j(t_k) (a_0 halved).
  std::vector<std::vector<double>> cheb(n, std::vector<double>(kNumScalars, 0.0));
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) {
      const double tj = std::cos(j * M_PI * (k + 0.5) / n) * (j == 0 ? 1.0 / n : 2.0 / n);
      for (int i = 0; i < kNumScalars; ++i) cheb[j][i] += tj * values[k][i];
    }
  // T_j as monomials by T_{j+1} = 2t T_j - T_{j-1}.
  std::vector<std::vector<double>> T(n, std::vector<double>(n, 0.0));
  T[0][0] = 1;
  if (n > 1) T[1][1] = 1;
  for (int j = 1; j + 1 < n; ++j)
    for (int p = 0; p < n; ++p)
      T[j + 1][p] = (p > 0 ? 2 * T[j][p - 1] : 0.0) - T[j - 1][p];
  for (int p = 0; p < n; ++p)
    for (int i = 0; i < kNumScalars; ++i) {
      double sum = 0;
      for (int j = 0; j < n; ++j) sum += cheb[j][i] * T[j][p];
      c[p * kNumScalars + i] = sum;
    }
}

}  // namespace

Table::Table(const TableResolution& r) : resolution_(r) {
  if (r.near_pieces < 1 || r.far_pieces < 1)
    throw std::invalid_argument(core::concat("TableResolution: pieces must be >= 1, got ",
                                             r.near_pieces, " and ", r.far_pieces));
  if (r.degree < 1 || r.degree > 12)
    throw std::invalid_argument(core::concat("TableResolution: degree must lie in [1, 12], got ", r.degree));
  const int stride = (r.degree + 1) * kNumScalars;
  // Near region: x = ln xi, values f - (a/xi + b L) (the singular part of lubrication.hpp).
  near_.x0 = std::log(kHandOverXi);
  near_.h = (std::log(kTableSplitS - 2) - near_.x0) / r.near_pieces;
  near_.pieces = r.near_pieces;
  near_.c.assign(static_cast<size_t>(r.near_pieces) * stride, 0.0);
  const auto near_fn = [](double x) {
    const double xi = std::exp(x);
    Scalars f = exact(2 + xi);
    const Scalars sing = singular_part(xi);
    for (int i = 0; i < kNumScalars; ++i) f[i] -= sing[i];
    return f;
  };
  for (int p = 0; p < r.near_pieces; ++p)
    fit_piece(near_fn, near_.x0 + p * near_.h, near_.h, r.degree, &near_.c[p * stride]);
  // Far region: y = 1/s.
  far_.x0 = 1 / kTableMaxS;
  far_.h = (1 / kTableSplitS - far_.x0) / r.far_pieces;
  far_.pieces = r.far_pieces;
  far_.c.assign(static_cast<size_t>(r.far_pieces) * stride, 0.0);
  const auto far_fn = [](double y) { return exact(1 / y); };
  for (int p = 0; p < r.far_pieces; ++p)
    fit_piece(far_fn, far_.x0 + p * far_.h, far_.h, r.degree, &far_.c[p * stride]);
}

void Table::evaluate(const Region& region, double x, Scalars& out) const {
  const double q = (x - region.x0) / region.h;
  int piece = static_cast<int>(q);
  piece = piece < 0 ? 0 : piece >= region.pieces ? region.pieces - 1 : piece;
  const double t = 2 * (q - piece) - 1;
  const int n = resolution_.degree + 1;
  const double* c = &region.c[static_cast<size_t>(piece) * n * kNumScalars];
  for (int i = 0; i < kNumScalars; ++i) out[i] = c[(n - 1) * kNumScalars + i];
  for (int p = n - 2; p >= 0; --p)
    for (int i = 0; i < kNumScalars; ++i) out[i] = out[i] * t + c[p * kNumScalars + i];
}

Scalars Table::operator()(double s) const {
  core::require_greater("s (centre distance / radius)", s, 2.0);
  const double xi = s - 2;
  Scalars f;
  if (xi < kHandOverXi) return near_contact(xi);
  if (s <= kTableSplitS) {
    const double log_xi = std::log(xi), inv_xi = 1 / xi;
    evaluate(near_, log_xi, f);
    for (int i = 0; i < kNumScalars; ++i)  // add back a/xi + b L (L = -ln xi)
      f[i] += kNearContact[i].a * inv_xi - kNearContact[i].b * log_xi;
    return f;
  }
  if (s <= kTableMaxS) {
    evaluate(far_, 1 / s, f);
    return f;
  }
  return default_series_forms().far_series(s, kFarOrder);
}

const Table& default_table() {
  static const Table table;
  return table;
}

}  // namespace squirmers::resistance
