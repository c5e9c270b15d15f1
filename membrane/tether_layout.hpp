#pragma once
// Which reference nodes the springs attach and each one's share of the stiffness (docs/model.md
// §3): W_i, so that node i's spring has stiffness ks W_i, and W_i = 0 for a node left free.
//   region band, node rule:  W_i = A_i s(|xi_i|), xi_i = (X_i - C)[major axis], s = 1 inside
//                            |xi| <= band a1 (edge nodes in, up to 1e-9 a1), 0 outside, or the
//                            cosine ramp of width taper a1 across the edge;
//   region band, clipped:    W_i = int_{|xi| <= band a1} phi_i dS (membrane/band_weights.hpp);
//   region below_plane:      W_i = A_i for Z_i - C_z <= cut_height a_z (up to 1e-9 a_z),
//                            a_z = max_i |Z_i - C_z| (the semi-axis along z of a spheroid meshed
//                            from level 1 on: a1 for the long axis along z, a2 otherwise);
// A_i the reference nodal area, C the sphere's reference centre. Weight node then replaces every
// non-zero W_i by their mean, so the total stiffness ks sum W_i is unchanged and every attached
// node carries the same share.
#include "membrane/tether_parameters.hpp"
#include "mesh/axis.hpp"
#include "mesh/surface_mesh.hpp"

namespace capsflow {

// Throws std::invalid_argument for band < 0, a taper outside [0, 2 band], cut_height outside
// [-1, 1], the clipped edge or a taper with region below_plane or with weight node, a taper with
// the clipped edge, and a region that holds no reference node.
Eigen::VectorXd tether_weights(const SurfaceMesh& reference, const Vec3& sphere_centre,
                               Axis major_axis, double major_semi_axis,
                               const TetherParameters& params);

}  // namespace capsflow
