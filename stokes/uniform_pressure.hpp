#pragma once
// Removing the uniform-pressure part of a single-layer density (solver.remove_uniform_pressure).
// For any closed surface the single layer of the normal vanishes, int_S G(x - y) n(y) dS_y = 0 for
// every x (the Stokeslet is divergence-free), so adding a uniform pressure p n to the density
// changes no velocity (Pozrikidis 1992, §2.3). Its discrete counterpart does not vanish: with
// nodal densities f_i = F_i / A_i a uniform pressure becomes p n_i (n_i = N_i / A_i, N_i =
// int phi_i n dS, the area-weighted nodal normal), and the operator turns that into an O(h^2)
// velocity. A settled capsule's load is almost entirely such a pressure (the membrane's tension
// balancing the volume constraint), so that velocity is the steady drift of the unforced capsule
// (docs/validation.md). This removes it: f_i -> f_i - c n_i with the c that makes what is left
// orthogonal to n_i in the lumped inner product sum_i A_i f_i . g_i. Net force and torque are
// unchanged exactly (sum_i N_i = 0 and sum_i x_i x N_i = 0 on a closed polyhedron).
#include <Eigen/Core>

#include "mesh/surface_mesh.hpp"

namespace capsflow {

// The nodal normals N_i = int_S phi_i n dS of a closed flat-triangle surface, written into
// integrals (3 x N; resized only if its size differs, so a reused buffer allocates nothing).
void nodal_normal_integrals(const SurfaceMesh& surface, Eigen::Matrix3Xd& integrals);

// Subtracts c n_i = c N_i / A_i from density (3 x N, force per area at the nodes) and returns c.
double remove_uniform_pressure(const Eigen::Matrix3Xd& normal_integrals,
                               const Eigen::VectorXd& nodal_area, Eigen::Matrix3Xd& density);

}  // namespace capsflow
