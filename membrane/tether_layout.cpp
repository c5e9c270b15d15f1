#include "membrane/tether_layout.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "membrane/band_weights.hpp"
#include "mesh/geometry.hpp"

namespace capsflow {
namespace {

// Nodes within this fraction of a1 (a_z) outside the band's edge (the plane) count as on it, so
// inside (the node rule; the clipped edge and the taper are continuous in the node positions and
// need no margin).
constexpr double kEdgeTolerance = 1e-9;

void check(const TetherParameters& params) {
  if (!(std::isfinite(params.band) && params.band >= 0.0))
    throw std::invalid_argument("spring band must be finite and >= 0, got " +
                                std::to_string(params.band));
  if (!(std::isfinite(params.taper) && params.taper >= 0.0 && params.taper <= 2.0 * params.band))
    throw std::invalid_argument("spring band taper must be in [0, 2 band] = [0, " +
                                std::to_string(2.0 * params.band) + "], got " +
                                std::to_string(params.taper));
  if (params.taper > 0.0 && params.clip_to_band)
    throw std::invalid_argument("a tapered spring band takes the node rule, not the clipped edge");
  if (!(std::isfinite(params.cut_height) && std::abs(params.cut_height) <= 1.0))
    throw std::invalid_argument("spring cut height must be in [-1, 1], got " +
                                std::to_string(params.cut_height));
  const bool shaped_edge = params.clip_to_band || params.taper > 0.0;
  if (shaped_edge && params.region == TetherRegion::below_plane)
    throw std::invalid_argument(
        "the clipped edge and the taper shape the band's edge: the region below a plane has none");
  if (shaped_edge && params.weight == TetherWeight::node)
    throw std::invalid_argument(
        "equal spring weights per node take the node rule's whole areas: no clipped edge or taper");
}

// The band's weights (docs/model.md §3): each node's share of the band's area, its hat function's
// integral over the band (clipped), or its nodal area times the band's profile s(|xi|), a step or
// the cosine ramp of `taper`.
Eigen::VectorXd band_weights(const SurfaceMesh& reference, const Vec3& sphere_centre,
                             Axis major_axis, double major_semi_axis,
                             const TetherParameters& params) {
  const int axis = static_cast<int>(major_axis);
  const double half_width = params.band * major_semi_axis;
  if (params.clip_to_band)
    return band_nodal_weights(reference, sphere_centre, major_axis, half_width);
  // |xi| <= band a1 with the edge widened by round-off: icosphere-derived spheroids put 8 nodes
  // exactly on |xi| = 0.5 a1 at every level, and without the margin the last bit of their
  // coordinate (which axis carries the band, a mesh read from a file) decided membership.
  const double node_rule_edge = half_width + kEdgeTolerance * major_semi_axis;
  const double ramp_start = (params.band - 0.5 * params.taper) * major_semi_axis;
  const double ramp_width = params.taper * major_semi_axis;
  Eigen::VectorXd weights = nodal_areas(reference);
  for (Eigen::Index i = 0; i < reference.node_count(); ++i) {
    const double xi = std::abs(reference.nodes(axis, i) - sphere_centre[axis]);
    const double ramp =
        ramp_width > 0.0 ? (xi - ramp_start) / ramp_width : (xi > node_rule_edge ? 1.0 : 0.0);
    weights[i] *= ramp <= 0.0   ? 1.0
                  : ramp >= 1.0 ? 0.0
                                : 0.5 * (1.0 + std::cos(std::numbers::pi * ramp));
  }
  return weights;
}

Eigen::VectorXd below_plane_weights(const SurfaceMesh& reference, const Vec3& sphere_centre,
                                    double cut_height) {
  const Eigen::ArrayXd height = reference.nodes.row(2).array() - sphere_centre.z();
  const double extent = height.abs().maxCoeff();
  const double plane = (cut_height + kEdgeTolerance) * extent;
  Eigen::VectorXd weights = nodal_areas(reference);
  for (Eigen::Index i = 0; i < reference.node_count(); ++i)
    if (height[i] > plane) weights[i] = 0.0;
  return weights;
}

}  // namespace

Eigen::VectorXd tether_weights(const SurfaceMesh& reference, const Vec3& sphere_centre,
                               Axis major_axis, double major_semi_axis,
                               const TetherParameters& params) {
  check(params);
  Eigen::VectorXd weights =
      params.region == TetherRegion::band
          ? band_weights(reference, sphere_centre, major_axis, major_semi_axis, params)
          : below_plane_weights(reference, sphere_centre, params.cut_height);
  const Eigen::Index attached = (weights.array() > 0.0).count();
  if (attached == 0)
    throw std::invalid_argument(params.region == TetherRegion::band
                                    ? "the spring band |xi| <= " + std::to_string(params.band) +
                                          " a1 holds no membrane node: widen it or refine the mesh"
                                    : "no membrane node lies below the spring cut plane at " +
                                          std::to_string(params.cut_height) + " a_z: raise it");
  if (params.weight == TetherWeight::node) {
    const double share = weights.sum() / static_cast<double>(attached);
    for (Eigen::Index i = 0; i < weights.size(); ++i)
      if (weights[i] > 0.0) weights[i] = share;
  }
  return weights;
}

}  // namespace capsflow
