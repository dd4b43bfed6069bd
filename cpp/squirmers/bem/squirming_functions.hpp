// The 22 squirmer-pair functions of squirming.md §1 at one separation: sphere 1 squirms,
// sphere 2 is inert, both held. Five solves on the solver's factorisation: mode 1 (B1 = 1)
// with e = d and e = t ⊥ d; mode 2 (B2 = 1) with E = dd − I/3, dt + td and t t2 + t2 t.
//   F_α = X^F1_α c0 d + Y^F1_α P·e,  L_α = Y^L1_α d × e,
//   S_α = X^S1_α c0 (dd − I/3) + Y^S1_α (d(P·e) + (P·e)d)              (mode 1, μaB1, μa²B1)
//   F_α = X^F2_α E_dd d + Y^F2_α E_d⊥,  L_α = Y^L2_α d × E_d⊥,
//   S_α = X^S2_α (3/2)E_dd (dd − I/3) + Y^S2_α (dE_d⊥ + E_d⊥d) + Z^S2_α E_⊥⊥    (mode 2)
#pragma once

#include <array>

#include "squirmers/bem/bem_solver.hpp"

namespace squirmers::bem {

// Order: XF1_1, XF1_2, YF1_1, YF1_2, YL1_1, YL1_2, XS1_1, XS1_2, YS1_1, YS1_2,
//        XF2_1, XF2_2, YF2_1, YF2_2, YL2_1, YL2_2, XS2_1, XS2_2, YS2_1, YS2_2, ZS2_1, ZS2_2.
std::array<double, 22> squirming_functions(const BemSolver& solver);
const std::array<const char*, 22>& squirming_names();

}  // namespace squirmers::bem
