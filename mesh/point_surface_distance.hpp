#pragma once
// Distance from a point to a closed flat-triangle surface, signed by side: how close the rigid
// sphere comes to the membrane (its clearance), which the near-field quadrature between the two
// must resolve, and the check that it stays inside.
#include "mesh/surface_mesh.hpp"

namespace capsflow {

// Closest point of triangle (a, b, c) to p, by the region of the triangle's plane p projects to
// (a vertex, an edge or the face; Ericson, Real-Time Collision Detection, sec. 5.1.5).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Solid angle the closed surface subtends at p divided by 4 pi (Van Oosterom & Strackee 1983 per
// triangle): 1 for a point inside an outward-oriented surface, 0 outside, up to round-off.
double winding_number(const SurfaceMesh& mesh, const Vec3& p);

// Distance from p to the nearest point of the surface, positive inside, negative outside.
double signed_distance_inside(const SurfaceMesh& mesh, const Vec3& p);

}  // namespace capsflow
