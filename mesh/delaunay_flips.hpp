#pragma once
// Edge flips that make a closed triangulation locally Delaunay: an interior edge ab shared by
// triangles abc and bad is replaced by cd when the angles at c and d opposite it sum to more than
// pi (Lawson's algorithm; de Berg et al., Computational Geometry, §9.1). On a surface the angles
// are those of the flat triangles in space, so the result has the largest smallest angle among
// the triangulations reachable by flips of the given nodes. Orientation is kept.
#include "mesh/surface_mesh.hpp"

namespace capsflow {

// Flips until every edge is locally Delaunay (to 1e-12 in the angle sum) and returns the number
// of flips; an edge whose flip would duplicate an existing edge stays. Throws MeshError if the
// flips have not settled after 100 sweeps over the edges.
int make_delaunay_by_flips(SurfaceMesh& mesh);

}  // namespace capsflow
