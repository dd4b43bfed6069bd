// The reference Ewald sum (the engine uses the fast one, fast_ewald.hpp, tested against this):
// the FTS Rotne–Prager grand mobility M∞ (far_field_mobility.hpp: same 11-component layout,
// signs and self blocks) of the periodic Lees–Edwards lattice, summed over every image by
// Ewald splitting (Beenakker 1986, J. Chem. Phys. 85, 1581; Brady, Phillips, Lester & Bossis
// 1988, J. Fluid Mech. 195, 257). Units a = μ = 1.
// Lattice rows a1 = (L, 0, 0), a2 = (δ, L, 0), a3 = (0, 0, L) (box::Domain: L = side,
// δ = offset(t)). Every block, an operator on h = r (fts_operator_blocks.hpp), is split by
// Hasimoto's φ(k) = (1 + k²/4ξ²) e^{−k²/4ξ²}: real space (erfc-screened, images |x + n| < α/ξ),
// reciprocal space (|k| < 2αξ, k = 0 dropped) and the self block; α from the tolerance
// (ewald_alpha). The result does not depend on ξ (tested to the stated tolerance).
// The splitting, the k = 0 term, the self block and the measured error: docs/dynamics.md,
// "Ewald summation (periodic box)".
#pragma once

#include <vector>

#include "squirmers/hydrodynamics/far_field/far_field_mobility.hpp"
#include "squirmers/hydrodynamics/far_field/radial_jet.hpp"
#include "squirmers/box/domain.hpp"

namespace squirmers::hydrodynamics {

// Default splitting parameter ξL and tolerance, chosen from benchmarks/results/ewald.txt
// (docs/dynamics.md "Ewald summation").
inline constexpr double kDefaultEwaldXiSide = 3.0;
inline constexpr double kDefaultEwaldTolerance = 1e-8;

struct EwaldParameters {
  double xi_side = kDefaultEwaldXiSide;       // ξL, > 0
  double tolerance = kDefaultEwaldTolerance;  // in [1e-15, 1e-2]
  void validate() const;
};

// α with e^{−α²} α⁴ (1 + (2αξ)⁴/36) = tolerance: the slowest-decaying real-space and
// reciprocal terms, e^{−α²} times powers of α, times the largest Faxén factor at the
// reciprocal cutoff k = 2αξ ((1 − k²/6)², a = 1; likewise ξ⁴ ∇⁴ in real space).
double ewald_alpha(double tolerance, double xi);

class EwaldMobility {
 public:
  // side L > 0, delta the Lees–Edwards offset δ (any real: δ and δ + L give one lattice).
  EwaldMobility(double side, double delta, EwaldParameters p = {});

  // M(i, j) for x = x_i − x_j not a lattice vector (target i, source j): the sum over the
  // images of j.
  Mat11 pair(const core::Vec3& x) const;
  // M(i, i): the isolated sphere plus its own images.
  const Mat11& self() const { return self_; }

  // Dense M∞ (11N × 11N, particle k at rows 11k..11k+10, both triangles) for positions x (N × 3).
  void assemble(box::ConstRefX3 x, Eigen::MatrixXd& m) const;

  double real_cutoff() const { return r_cut_; }
  double reciprocal_cutoff() const { return k_cut_; }
  int reciprocal_vectors() const { return static_cast<int>(k_.size()); }  // half space

 private:
  Mat11 real_sum(const core::Vec3& x, bool skip_origin) const;
  double side_, delta_, xi_, r_cut_, k_cut_;
  std::vector<core::Vec3> k_;     // half-space reciprocal vectors, 0 < |k| < k_cut
  std::vector<Mat11> t_re_, t_im_;  // 2 Re, 2 Im of the reciprocal block T(k)
  Mat11 self_;
};

// The operator block (fts_operator_blocks.hpp) at x from the jet in s = r²/2 of g = Dh
// (radial_jet.hpp): unbounded_jet gives far_mobility_cross, screened_jet the Ewald real
// space, long_range_jet_at_zero at x = 0 the smooth part at the origin.
Mat11 operator_block_from_jet(const Jet& g, const core::Vec3& x);

}  // namespace squirmers::hydrodynamics
