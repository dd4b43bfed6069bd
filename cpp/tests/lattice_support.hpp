// Brute-force reference for the lattice tests (test_box.cpp, test_kraynik_reinelt.cpp).
#pragma once

#include "squirmers/box/lattice.hpp"

namespace squirmers::testing {

// The nearest image of d over the lattice vectors n1 a1 + n2 a2 + n3 a3 with |n1|, |n2| ≤
// in_plane and |n3| ≤ along_a3 (brute force).
inline core::Vec3 nearest_image(const box::Lattice& l, const core::Vec3& d, int in_plane,
                                int along_a3) {
  core::Vec3 best = d;
  for (int a = -in_plane; a <= in_plane; ++a)
    for (int b = -in_plane; b <= in_plane; ++b)
      for (int c = -along_a3; c <= along_a3; ++c) {
        const core::Vec3 v =
            d - (a * l.rows().row(0) + b * l.rows().row(1) + c * l.rows().row(2)).transpose();
        if (v.norm() < best.norm()) best = v;
      }
  return best;
}

}  // namespace squirmers::testing
