// Surface velocities at the mesh nodes, (N, 3), for the standard problems.
#pragma once

#include "squirmers/bem/sphere_mesh.hpp"

namespace squirmers::bem {

// Rigid motion u = U + Ω × (x − c).
core::RowMatX3 rigid_velocity(const SphereMesh& m, const core::Vec3& U, const core::Vec3& Omega);

// Linear field u = E·(x − c) (E any 3×3; for a sphere held fixed in a strain E∞ the
// disturbance velocity is −E∞·(x − c)).
core::RowMatX3 linear_velocity(const SphereMesh& m, const core::Mat3& E);

// Squirming slip of modes 1 and 2, model.md §2 (paper eq. 2.4):
//   u_s = −B1 P·e − B2 P·E·r̂,  r̂ = x − c,  P = I − r̂r̂,  E = eeᵀ − I/3,
// with e the (normalised) orientation.
core::RowMatX3 squirmer_slip(const SphereMesh& m, const core::Vec3& e, double B1, double B2);

// The mode-2 slip for any symmetric traceless E (the slip is linear in E): u = −P·E·r̂.
// squirmer_slip's mode-2 part is mode2_slip(E = eeᵀ − I/3) times B2.
core::RowMatX3 mode2_slip(const SphereMesh& m, const core::Mat3& E);

}  // namespace squirmers::bem
