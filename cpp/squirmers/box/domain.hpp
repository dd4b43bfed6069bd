// Domains of model.md §4: the unbounded fluid, the cube of side L periodic in x and z
// with Lees–Edwards images in y (the image above is displaced by +δ(t) in x, δ = γ̇Lt mod L),
// and the Kraynik–Reinelt box of planar extension (box/kraynik_reinelt.hpp).
//
// In shear, positions are integrated unwrapped: an image displaced by (δ + nL, L, 0) moves
// with +γ̇L in x, exactly the background flow u∞ = (γ̇y, 0, 0) at its height, so the equations
// of motion are the same for every image and no particle ever has to be moved between images
// during a run. In extension the images move with the flow too, but unwrapped positions
// would grow as e^{ε̇t}: the engine keeps them in the cell (wraps_positions(),
// dynamics/simulation.hpp). The lattice of images at time t is lattice_at(t)
// (box/lattice.hpp: minimum image, wrapping). Lengths in a.
#pragma once

#include <cmath>

#include <optional>

#include "squirmers/box/kraynik_reinelt.hpp"
#include "squirmers/box/lattice.hpp"
#include "squirmers/core/types.hpp"

namespace squirmers::box {

using core::Vec3;
// (N, 3) row-major positions: a matrix, a map over numpy memory or a block, without copies.
using ConstRefX3 = Eigen::Ref<const core::RowMatX3>;

enum class DomainKind { Unbounded, LeesEdwards, KraynikReinelt };

// Side L of the cube holding n spheres of radius 1 at volume fraction c: c = n(4π/3)/L³
// (model.md §1).
inline double cube_side(int n, double c) { return std::cbrt(4.0 * M_PI * n / (3.0 * c)); }

class Domain {
 public:
  // The unbounded fluid: separations are plain differences.
  static Domain unbounded();
  // Periodic cube of side L (> 0) with Lees–Edwards images sheared at rate shear_rate
  // (aγ̇ units; 0 gives a plain periodic cube).
  static Domain lees_edwards(double side, double shear_rate);
  // The Kraynik–Reinelt box of side L (> 0) in the planar flow of velocity gradient Γ
  // (planar extension, the mixed planar flows; box/kraynik_reinelt.hpp for what is refused).
  static Domain kraynik_reinelt(double side, const core::Mat3& gradient);

  DomainKind kind() const { return kind_; }
  bool periodic() const { return kind_ != DomainKind::Unbounded; }
  // Positions are kept in the cell (Kraynik–Reinelt) rather than unwrapped.
  bool wraps_positions() const { return kind_ == DomainKind::KraynikReinelt; }
  double side() const { return side_; }
  double shear_rate() const { return shear_rate_; }  // γ̇ (Lees–Edwards; 0 otherwise)

  // Image offset δ(t) = (γ̇ L t) mod L in [0, L); 0 for the other domains.
  double offset(double t) const;

  // The lattice of images at offset δ (the Lees–Edwards cube), or the unbounded fluid.
  // Kraynik–Reinelt: std::logic_error (use lattice_at).
  Lattice lattice(double delta) const;
  // The lattice of images at time t: lattice(offset(t)), or the Kraynik–Reinelt lattice
  // of time t.
  Lattice lattice_at(double t) const {
    return kind_ == DomainKind::KraynikReinelt ? extension_->lattice(t) : lattice(offset(t));
  }
  // The largest pair cutoff every lattice of the run allows: L/2, or the Kraynik–Reinelt
  // smallest_max_cutoff() (∞ unbounded).
  double max_cutoff() const;
  // Φ(τ), the map that carries a lattice vector (a vector between images) over a time τ as
  // the images move with the flow: Lees–Edwards I + γ̇τ x̂ŷᵀ, Kraynik–Reinelt e^{Γτ}
  // (diag(e^{ε̇τ}, e^{−ε̇τ}, 1) in planar extension), unbounded I.
  core::Mat3 image_map(double tau) const;
  // The Kraynik–Reinelt box (std::logic_error for the other domains).
  const KraynikReinelt& kraynik_reinelt_box() const;

 private:
  Domain(DomainKind kind, double side, double shear_rate);
  DomainKind kind_;
  double side_;
  double shear_rate_;
  std::optional<KraynikReinelt> extension_;
};

}  // namespace squirmers::box
