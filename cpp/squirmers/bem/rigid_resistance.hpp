// The 22 inert two-sphere resistance functions (resistance.md §1, Jeffrey–Onishi
// normalisation) computed by the BEM from seven problems on one factorisation, sphere 2
// held at rest and sphere 1 translating along d and ⊥ d, rotating about d and ⊥ d, and
// held in a strain of the dd, d⊥ and ⊥⊥ types.
#pragma once

#include <array>

#include "squirmers/bem/bem_solver.hpp"

namespace squirmers::bem {

// Order: XA11, XA12, YA11, YA12, YB11, YB12, XC11, XC12, YC11, YC12, XG11, XG12, YG11,
// YG12, YH11, YH12, XM11, XM12, YM11, YM12, ZM11, ZM12. Requires a two-sphere solver.
std::array<double, 22> rigid_resistance(const BemSolver& solver);

// Names in that order.
const std::array<const char*, 22>& resistance_names();

}  // namespace squirmers::bem
