// Relative motion of two free equal spheres in a pure strain (Batchelor & Green 1972;
// resistance.md §5): dr/dt = E.r - [A dd + B (I - dd)].E.r.
#pragma once

#include "squirmers/resistance/scalars.hpp"

namespace squirmers::resistance {

struct BatchelorGreen {
  double A, B;
};

// A(s) = (4/3)(XG11 - XG12) / (s (XA11 - XA12)); B(s) = 2w/s with (w, omega) solving the
// force- and torque-free conditions of §5. f: the 22 scalars at s.
BatchelorGreen batchelor_green(double s, const Scalars& f);

}  // namespace squirmers::resistance
