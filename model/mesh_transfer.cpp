#include "model/mesh_transfer.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "mesh/point_surface_distance.hpp"
#include "model/mesh_continuation.hpp"

namespace capsflow {
namespace {

// Barycentric weights of the point q of triangle (a, b, c).
Vec3 barycentric(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e0 = b - a, e1 = c - a, d = q - a;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = d.dot(e0), d21 = d.dot(e1);
  const double det = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / det, w = (d00 * d21 - d01 * d20) / det;
  return {1.0 - v - w, v, w};
}

}  // namespace

Eigen::VectorXd transfer_state(const CapsuleModel& coarse, const Eigen::VectorXd& y,
                               const CapsuleModel& fine) {
  if (y.size() != coarse.layout().size() || !y.allFinite())
    throw std::invalid_argument("transfer_state: y must be a finite state of the coarse capsule (" +
                                std::to_string(coarse.layout().size()) + " entries)");
  const SurfaceMesh& from = coarse.setup().reference_membrane;
  const SurfaceMesh& to = fine.setup().reference_membrane;
  const auto x = coarse.layout().membrane(y);
  const Eigen::Matrix3Xd displacement = x - from.nodes;
  SurfaceMesh surface = to;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < to.node_count(); ++i) {
    const Vec3 p = to.nodes.col(i);
    double best = std::numeric_limits<double>::infinity();
    Vec3 moved = p;
    for (Eigen::Index k = 0; k < from.triangle_count(); ++k) {
      const Vec3 a = from.nodes.col(from.triangles(0, k)), b = from.nodes.col(from.triangles(1, k)),
                 c = from.nodes.col(from.triangles(2, k));
      const Vec3 q = closest_point_on_triangle(p, a, b, c);
      const double d2 = (q - p).squaredNorm();
      if (d2 >= best) continue;
      best = d2;
      const Vec3 w = barycentric(q, a, b, c);
      moved = p + w[0] * displacement.col(from.triangles(0, k)) +
              w[1] * displacement.col(from.triangles(1, k)) +
              w[2] * displacement.col(from.triangles(2, k));
    }
    surface.nodes.col(i) = moved;
  }
  return carried_state(surface, y, fine);
}

}  // namespace capsflow
