#include "model/mesh_continuation.hpp"

#include <cmath>
#include <stdexcept>

#include "mesh/geometry.hpp"

namespace capsflow {

Eigen::VectorXd prolong_state(const CapsuleModel& coarse, const Eigen::VectorXd& y,
                              const CapsuleModel& fine) {
  const Eigen::Matrix3Xi& coarse_triangles = coarse.setup().reference_membrane.triangles;
  const Eigen::Matrix3Xi& fine_triangles = fine.setup().reference_membrane.triangles;
  const Eigen::Index n_coarse = coarse.layout().membrane_nodes();
  const Eigen::Index n_fine = fine.layout().membrane_nodes();
  const Eigen::Index m = coarse_triangles.cols();
  if (y.size() != coarse.layout().size() || !y.allFinite())
    throw std::invalid_argument("prolong_state: y must be a finite state of the coarse capsule (" +
                                std::to_string(coarse.layout().size()) + " entries)");
  const auto not_refined = [] {
    return std::invalid_argument(
        "prolong_state: the fine membrane mesh is not the coarse one refined once "
        "(mesh/icosphere.cpp)");
  };
  if (fine_triangles.cols() != 4 * m || n_fine <= n_coarse) throw not_refined();
  for (Eigen::Index k = 0; k < m; ++k)
    for (int c = 0; c < 3; ++c)
      if (fine_triangles(0, 4 * k + c) != coarse_triangles(c, k)) throw not_refined();

  const auto x = coarse.layout().membrane(y);
  SurfaceMesh surface{Eigen::Matrix3Xd(3, n_fine), fine_triangles};
  surface.nodes.leftCols(n_coarse) = x;
  for (Eigen::Index k = 0; k < m; ++k)
    for (int c = 0; c < 3; ++c) {  // child c's second corner: the midpoint of edge (c, c + 1)
      const int a = coarse_triangles(c, k), b = coarse_triangles((c + 1) % 3, k);
      surface.nodes.col(fine_triangles(1, 4 * k + c)) = 0.5 * (x.col(a) + x.col(b));
    }
  return carried_state(surface, y, fine);
}

Eigen::VectorXd carried_state(const SurfaceMesh& surface, const Eigen::VectorXd& y,
                              const CapsuleModel& fine) {
  const Vec3 centre = volume_centre(surface);
  const double scale = std::cbrt(fine.reference_volume() / enclosed_volume(surface));
  Eigen::VectorXd out(fine.layout().size());
  fine.layout().membrane(out) = (scale * (surface.nodes.colwise() - centre)).colwise() + centre;
  out.tail(7) = y.tail(7);  // sphere centre and orientation
  return out;
}

}  // namespace capsflow
