// The periodic cell of one instant (model.md §4), or the unbounded fluid: a general triclinic
// lattice {n1 a1 + n2 a2 + n3 a3} (basis rows a_i, right-handed: det > 0). It is held as
//     rows = T Q,   T lower triangular with positive diagonal, Q a rotation (rows q_k),
// i.e. in the frame q1, q2, q3 the basis is a1 = (t11, 0, 0), a2 = (t21, t22, 0),
// a3 = (t31, t32, t33) (Gram–Schmidt on a1, a2: q1 ∥ a1, q2 in the a1–a2 plane). Lower-
// triangular rows give Q = I exactly, and then nothing is rotated: the Lees–Edwards cube of
// side L at image offset δ is a1 = (L, 0, 0), a2 = (δ, L, 0), a3 = (0, 0, L) (the image above
// is displaced by +δ in x). The Kraynik–Reinelt lattice of planar extension
// (box/kraynik_reinelt.hpp) has a1, a2 in the x–y plane at angles that change with the strain:
// Q a rotation about z. Lengths in a.
//
// Minimum image, the paper's "cell centred on the squirmer of interest": in the frame of Q,
// the nearest layer along a3, then along a2, then along a1. It is the nearest image of all
// whenever one image is closer than max_cutoff() = min(t11, t22, t33)/2; for the Lees–Edwards
// cube this is the convention of the paper (nearest layer in y, then x shifted by the layer's
// δ, then z).
#pragma once

#include <cmath>

#include "squirmers/core/types.hpp"

namespace squirmers::box {

using core::Vec3;

class Lattice {
 public:
  static Lattice unbounded();
  // Rows a1, a2, a3: finite, right-handed and not degenerate (det > 1e-12 |a1||a2||a3|);
  // std::invalid_argument otherwise.
  static Lattice triclinic(const core::Mat3& rows);
  // The Lees–Edwards cube of side L > 0 at image offset δ (any finite δ: δ and δ + L give
  // the same lattice).
  static Lattice lees_edwards(double side, double offset);

  bool periodic() const { return periodic_; }
  // Rows a1, a2, a3 (zero for the unbounded fluid).
  const core::Mat3& rows() const { return rows_; }
  // T and Q of rows = T Q (above); Q = I (exactly) when the rows are lower triangular.
  const core::Mat3& triangular() const { return tri_; }
  const core::Mat3& frame() const { return frame_; }
  bool aligned() const { return aligned_; }
  // Rows b1, b2, b3 with a_i·b_j = 2π δ_ij (upper triangular); zero if unbounded.
  core::Mat3 reciprocal() const;
  double volume() const;  // t11 t22 t33 = det(rows) (∞ if unbounded)
  // Half the smallest of t11, t22, t33: below it the minimum image is the unique nearest
  // one (∞ if unbounded).
  double max_cutoff() const;
  // Distances between the lattice planes spanned by (a2, a3), (a1, a3), (a1, a2): the cell's
  // widths, V/|a_j × a_k|.
  Vec3 widths() const;

  // The same lattice with size-reduced rows (in the frame of Q): a3 − round(t32/t22) a2, then
  // minus round(t31'/t11) a1, and a2 − round(t21/t11) a1, so that |t_jk| ≤ t_kk/2 below the
  // diagonal (the Lees–Edwards offset δ taken into [−L/2, L/2]): the widest cells.
  Lattice reduced() const;

  // Minimum image of a separation d (see above); d itself if unbounded.
  Vec3 minimum_image(const Vec3& d) const {
    if (!periodic_) return d;
    if (aligned_) return triangular_image(d);
    return frame_.transpose() * triangular_image(frame_ * d);
  }
  // The image of x in the cell {s1 a1 + s2 a2 + s3 a3 : s ∈ [0, 1)³}; x if unbounded.
  Vec3 wrap(const Vec3& x) const;
  // Fractional coordinates s of x (x = s1 a1 + s2 a2 + s3 a3).
  Vec3 fractional(const Vec3& x) const;

 private:
  Lattice(bool periodic, const core::Mat3& rows);
  // The minimum image of v (components in the frame of Q) in the lattice of rows T.
  Vec3 triangular_image(const Vec3& d) const {
    Vec3 v = d;
    const double n3 = std::nearbyint(v.z() * inv_diag_.z());
    v -= n3 * tri_.row(2).transpose();
    const double n2 = std::nearbyint(v.y() * inv_diag_.y());
    v.y() -= n2 * tri_(1, 1);
    v.x() -= n2 * tri_(1, 0);
    v.x() -= std::nearbyint(v.x() * inv_diag_.x()) * tri_(0, 0);
    return v;
  }
  Vec3 wrap_triangular(const Vec3& x) const;
  bool periodic_;
  core::Mat3 rows_;
  core::Mat3 tri_;    // T (lower triangular)
  core::Mat3 frame_;  // Q (rows q_k), rows_ = tri_ * frame_
  bool aligned_;      // Q = I: rows_ = tri_
  Vec3 inv_diag_;     // 1/t11, 1/t22, 1/t33
};

}  // namespace squirmers::box
