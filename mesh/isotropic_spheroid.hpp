#pragma once
// A prolate spheroid meshed with triangles of one size and near-equilateral shape, as an
// alternative to the stretched icosphere (mesh/icosphere.hpp), whose elements on a 3:1 spheroid
// are stretched 3:1 at the equator. Nodes lie on rings of equal meridian spacing h sqrt(3) / 2,
// each ring holding round(2 pi r / h) nodes, odd rings turned by half a spacing, one node at each
// pole; neighbouring rings are joined by a sweep in azimuth and the triangulation is then made
// Delaunay by edge flips (mesh/delaunay_flips.hpp). h is chosen so that the mesh has about as many
// nodes as the icosphere of the same level, 10 4^L + 2 (within a few per cent). Every node lies on
// the analytic spheroid of unit characteristic length (docs/model.md §1). The meshes of successive
// levels are not nested.
#include "mesh/axis.hpp"
#include "mesh/surface_mesh.hpp"

namespace capsflow {

// level in [0, 8], aspect = a1 / a2 >= 1; throws std::invalid_argument outside. With
// 0 < ring_gap < 1 the circles at axial coordinate +-ring_gap a1 fall midway between two rings, the
// spacing adjusted on either side: the spring band's edge, so that the barycentric nodal areas of
// the nodes with |xi| <= ring_gap a1 cover the band to O(h^2) instead of O(h) for an edge at an
// arbitrary place between rings (membrane/tether_layout.hpp).
SurfaceMesh isotropic_prolate_spheroid(int level, double aspect, Axis axis, double ring_gap = 0.0);

}  // namespace capsflow
