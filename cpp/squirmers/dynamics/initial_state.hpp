// Initial states (model.md §9): random non-overlapping positions by random sequential
// addition with uniform orientations, the simple cubic lattice, or explicit arrays. All
// seeded draws go through dynamics::Random, so a seed gives the same state on every build.
#pragma once

#include <cstdint>

#include "squirmers/box/domain.hpp"

namespace squirmers::dynamics {

struct Configuration {
  core::RowMatX3 x;  // (N, 3) positions, a
  core::RowMatX3 e;  // (N, 3) unit orientations
};

// N centres uniform in the cube [0, L)³, each accepted when its surface gap to every
// earlier one (minimum image if periodic, in the Lees–Edwards lattice at image offset
// `offset`: 0 at t = 0) is ≥ min_gap; orientations uniform on the sphere.
// Throws std::invalid_argument when a sphere cannot be placed in 10⁶ tries.
Configuration random_configuration(int n, double side, bool periodic, double min_gap,
                                   std::uint64_t seed, double offset = 0.0);

// N centres uniform in the cell of any periodic lattice (fractional coordinates uniform in
// [0, 1)³), each accepted when its minimum-image surface gap to every earlier one is
// ≥ min_gap (an O(N) test per trial); orientations uniform. For the sheared cells of the
// mixed-flow boxes (box/kraynik_reinelt.hpp). Same error as above.
Configuration random_configuration_in(const box::Lattice& lattice, int n, double min_gap,
                                      std::uint64_t seed);

// m³ = N centres at ((i + 1/2)h, (j + 1/2)h, (k + 1/2)h), h = L/m; orientations uniform.
Configuration lattice_configuration(int n, double side, std::uint64_t seed);

// Smallest surface gap r/a − 2 over all pairs (minimum image in the lattice), +∞ for N < 2,
// and the pair.
struct GapInfo {
  double gap;
  int i, j;
};
GapInfo smallest_gap(const box::Lattice& lattice, box::ConstRefX3 x);

}  // namespace squirmers::dynamics
