// The isotropic spheroid mesh: closed and outward, every node on the analytic spheroid, near the
// icosphere's node count, near-equilateral triangles (against the stretched icosphere's), and the
// Delaunay flips it relies on.
#include "mesh/isotropic_spheroid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "mesh/delaunay_flips.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/topology.hpp"

namespace capsflow {
namespace {

TEST(IsotropicSpheroid, IsClosedWithItsNodesOnTheSpheroidAndTheIcospheresNodeCount) {
  for (double aspect : {1.0, 2.0, 3.0}) {
    const SpheroidAxes axes = spheroid_axes(aspect);
    for (int level = 1; level <= 4; ++level) {
      const SurfaceMesh mesh = isotropic_prolate_spheroid(level, aspect, Axis::y);
      EXPECT_NO_THROW(validate_closed_surface(mesh)) << aspect << " " << level;
      const double icosphere_nodes = 10.0 * std::pow(4.0, level) + 2.0;
      EXPECT_NEAR(mesh.node_count() / icosphere_nodes, 1.0, 0.04) << aspect << " " << level;
      for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
        const Vec3 x = mesh.nodes.col(i);
        const double q = std::pow(x.y() / axes.major, 2) +
                         (x.x() * x.x() + x.z() * x.z()) / (axes.minor * axes.minor);
        ASSERT_NEAR(q, 1.0, 1e-12) << aspect << " " << level << " node " << i;
      }
    }
  }
}

TEST(IsotropicSpheroid, TrianglesStayNearEquilateralWhereTheStretchedIcosphereDoesNot) {
  // Measured at aspect 3, levels 2-5: smallest angle 40.6-41.7 deg, longest / shortest edge in a
  // triangle at most 1.5; the stretched icosphere: 19.6 deg and 2.95 at level 3.
  for (int level = 2; level <= 5; ++level) {
    const MeshQuality q = mesh_quality(isotropic_prolate_spheroid(level, 3.0, Axis::x));
    EXPECT_GT(q.min_angle_deg, 38.0) << level;
    EXPECT_LT(q.max_edge_ratio, 1.6) << level;
    EXPECT_LT(q.max_edge_length / q.min_edge_length, 1.8) << level;
  }
  const MeshQuality stretched = mesh_quality(prolate_spheroid(3, 3.0, Axis::x));
  EXPECT_LT(stretched.min_angle_deg, 25.0);
  EXPECT_GT(stretched.max_edge_ratio, 2.5);
}

TEST(IsotropicSpheroid, RejectsLevelAndAspectOutOfRange) {
  EXPECT_THROW(isotropic_prolate_spheroid(-1, 3.0, Axis::x), std::invalid_argument);
  EXPECT_THROW(isotropic_prolate_spheroid(9, 3.0, Axis::x), std::invalid_argument);
  EXPECT_THROW(isotropic_prolate_spheroid(2, 0.5, Axis::x), std::invalid_argument);
}

// The largest sum of the two angles opposite an edge (pi or less on a locally Delaunay mesh).
double largest_opposite_angle_sum(const SurfaceMesh& mesh) {
  std::map<std::pair<int, int>, double> opposite;  // directed edge -> angle across it
  for (Eigen::Index j = 0; j < mesh.triangle_count(); ++j) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(k, j), b = mesh.triangles((k + 1) % 3, j);
      const Vec3 c = mesh.nodes.col(mesh.triangles((k + 2) % 3, j));
      const Vec3 u = mesh.nodes.col(a) - c, v = mesh.nodes.col(b) - c;
      opposite[{a, b}] = std::atan2(u.cross(v).norm(), u.dot(v));
    }
  }
  double largest = 0.0;
  for (const auto& [edge, angle] : opposite)
    largest = std::max(largest, angle + opposite.at({edge.second, edge.first}));
  return largest;
}

TEST(DelaunayFlips, LeaveADelaunayMeshAloneAndMakeAStretchedOneLocallyDelaunay) {
  SurfaceMesh sphere = icosphere(3);
  const Eigen::Matrix3Xi before = sphere.triangles;
  EXPECT_EQ(make_delaunay_by_flips(sphere), 0);
  EXPECT_EQ(sphere.triangles, before);

  // Stretching the icosphere 3:1 leaves edges whose opposite angles sum past pi.
  SurfaceMesh stretched = prolate_spheroid(3, 3.0, Axis::z);
  EXPECT_GT(largest_opposite_angle_sum(stretched), std::numbers::pi + 0.1);
  EXPECT_GT(make_delaunay_by_flips(stretched), 0);
  EXPECT_NO_THROW(validate_closed_surface(stretched));
  EXPECT_LE(largest_opposite_angle_sum(stretched), std::numbers::pi + 1e-12);
  EXPECT_EQ(make_delaunay_by_flips(stretched), 0);  // settled: a second pass flips nothing
}

}  // namespace
}  // namespace capsflow
