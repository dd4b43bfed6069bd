// Surface mesh of a unit sphere: curved quadratic (6-node) triangles on a geodesic
// subdivision of the icosahedron, every node on the exact sphere (squirming.md §4).
//
// level n: each icosahedron edge is cut into n, giving 20 n² elements and 40 n² + 2 nodes
// (vertices and edge midpoints, both projected onto the sphere). An optional grading maps
// the polar angle θ about a direction d to θ' = g(θ) (azimuth kept), clustering elements
// near the point facing a partner sphere (see grading below and docs/bem.md).
#pragma once

#include <array>
#include <vector>

#include "squirmers/core/types.hpp"

namespace squirmers::bem {

// Grading towards the pole d. The local element size relative to the ungraded mesh is
// proportional to σ(θ') = sqrt((δ² + 4 sin²(θ'/2)) / (w² + 4 sin²(θ'/2))): about δ/w at the
// pole, growing like the chord 2 sin(θ'/2) (geometric grading) for δ ≪ θ' ≪ w, and flat
// beyond w. delta = 0 means no grading.
struct Grading {
  double delta = 0.0;  // pole length scale (dimensionless, radius 1); 0: uniform mesh
  double width = 1.0;  // width of the graded cap (radians, roughly)
};

struct SphereMesh {
  core::Vec3 centre = core::Vec3::Zero();
  core::RowMatX3 nodes;                      // (N, 3) node positions (on |x − centre| = 1)
  std::vector<std::array<int, 6>> elements;  // (E, 6): vertices v0 v1 v2, midpoints 01 12 20
  int level = 0;
  Grading grading;
  core::Vec3 pole = core::Vec3::UnitZ();     // grading direction d (unit)

  int num_nodes() const { return static_cast<int>(nodes.rows()); }
  int num_elements() const { return static_cast<int>(elements.size()); }
  // Largest chord between an element's vertices, over the elements touching the pole
  // point centre + pole (the element size that must resolve a gap there).
  double pole_element_size() const;
  double max_element_size() const;
};

// Build the mesh of level n ≥ 1 centred at `centre`, graded towards `pole` (unit after
// normalisation). An icosahedron vertex is placed at the pole.
SphereMesh make_sphere_mesh(int level, const core::Vec3& centre, const core::Vec3& pole,
                            const Grading& grading = Grading{});

// The mirror image of `mesh` through the plane with unit normal `d` passing through
// `plane_point`: node i of the result is the image of node i. Element orientation is
// irrelevant (the normal is the exact sphere normal), so elements are copied.
SphereMesh mirror_mesh(const SphereMesh& mesh, const core::Vec3& d, const core::Vec3& plane_point);

}  // namespace squirmers::bem
