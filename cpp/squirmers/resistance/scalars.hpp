// The 22 exact inert two-sphere resistance scalars for equal spheres (resistance.md §1,
// Jeffrey & Onishi 1984 normalisation), as functions of s = r/a > 2.
//
//   exact(s)          reference evaluator: near-contact form for xi = s - 2 < kHandOverXi,
//                     the all-s form (closed-form singular part + subtracted series) up to
//                     s = kFarSeriesFrom, the plain far-field series beyond.
//   default_table()   fast evaluator (Chebyshev pieces), what the engine calls per pair.
//
// Every evaluator throws std::invalid_argument for s <= 2 or non-finite s.
#pragma once

#include <array>
#include <vector>

namespace squirmers::resistance {

inline constexpr int kNumScalars = 22;
enum Scalar : int { XA11, XA12, YA11, YA12, YB11, YB12, XC11, XC12, YC11, YC12, XG11, XG12,
                    YG11, YG12, YH11, YH12, XM11, XM12, YM11, YM12, ZM11, ZM12 };
extern const std::array<const char*, kNumScalars> kScalarNames;
using Scalars = std::array<double, kNumScalars>;

// Below this gap xi = s - 2 exact() uses the near-contact form (lubrication.hpp); chosen from
// the measured error of both forms (docs/resistance.md, benchmarks/near_contact_fit.py).
inline constexpr double kHandOverXi = 0.1;
// From this s on exact() sums the plain far-field series of §2 (at s = 3 its truncation after
// kMaxOrder = 150 terms is (2/3)^150 ~ 4e-27; the all-s closed forms lose digits to
// cancellation as s grows).
inline constexpr double kFarSeriesFrom = 3.0;

// Reference evaluator. Throws std::invalid_argument for s <= 2 or non-finite s.
Scalars exact(double s);

// Resolution of the fast evaluator: Chebyshev pieces of the given degree, `near_pieces`
// uniform in ln xi on [ln kHandOverXi, ln(kTableSplitS - 2)] and `far_pieces` uniform in 1/s on
// [1/kTableMaxS, 1/kTableSplitS]. Trade measured in docs/resistance.md.
struct TableResolution {
  int near_pieces = 8;
  int far_pieces = 16;
  int degree = 10;
};
inline constexpr double kTableSplitS = 4.0;
inline constexpr double kTableMaxS = 1e4;

// Fast evaluator: for xi < kHandOverXi the near-contact form (cheap and exact by definition),
// on [2 + kHandOverXi, kTableMaxS] Chebyshev pieces fitted to exact() (near pieces in ln xi
// with the singular 1/xi and ln xi terms subtracted), beyond kTableMaxS the leading terms of
// the far-field series. Immutable after construction, safe to share between threads.
class Table {
 public:
  explicit Table(const TableResolution& resolution = TableResolution());
  Scalars operator()(double s) const;
  const TableResolution& resolution() const { return resolution_; }

 private:
  struct Region {
    double x0, h;       // pieces [x0 + i h, x0 + (i+1) h] in the region's variable
    int pieces;
    std::vector<double> c;  // [piece][power 0..degree][scalar]: monomials in t in [-1, 1]
  };
  void evaluate(const Region& region, double x, Scalars& out) const;
  TableResolution resolution_;
  Region near_, far_;
};

// The fast evaluator the engine calls per pair per step (default resolution, built on first use).
const Table& default_table();

}  // namespace squirmers::resistance
