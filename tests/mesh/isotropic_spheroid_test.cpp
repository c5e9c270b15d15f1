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
#include "mesh/geometry.hpp"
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
  // Measured at aspect 3, levels 2-5, with and without the band's ring gap: smallest angle
  // 40.3-41.9 deg, longest / shortest edge in a triangle at most 1.5; the stretched icosphere: 19.6
  // deg and 2.95 at level 3.
  for (int level = 2; level <= 5; ++level) {
    for (double ring_gap : {0.0, 0.5}) {
      const MeshQuality q = mesh_quality(isotropic_prolate_spheroid(level, 3.0, Axis::x, ring_gap));
      EXPECT_GT(q.min_angle_deg, 38.0) << level << " " << ring_gap;
      EXPECT_LT(q.max_edge_ratio, 1.6) << level << " " << ring_gap;
      EXPECT_LT(q.max_edge_length / q.min_edge_length, 1.8) << level << " " << ring_gap;
    }
  }
  const MeshQuality stretched = mesh_quality(prolate_spheroid(3, 3.0, Axis::x));
  EXPECT_LT(stretched.min_angle_deg, 25.0);
  EXPECT_GT(stretched.max_edge_ratio, 2.5);
}

// The nodal areas (a third of each triangle) of the nodes with |xi| <= 0.5 a1, against the exact
// area of that band of the spheroid, 2 pi a2 int sqrt(a2^2 + (a1^2 - a2^2) (1 - u^2)) du over
// |u| <= 0.5 (u = xi / a1; Simpson's rule with 2,000 intervals, error ~1e-14).
double band_area_error(const SurfaceMesh& mesh, double aspect, double band) {
  const SpheroidAxes axes = spheroid_axes(aspect);
  const Eigen::VectorXd w = nodal_areas(mesh);
  double inside = 0.0;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i)
    if (std::abs(mesh.nodes(0, i)) <= band * axes.major * (1.0 + 1e-9)) inside += w[i];
  const auto f = [&](double u) {
    return std::sqrt(axes.minor * axes.minor +
                     (axes.major * axes.major - axes.minor * axes.minor) * (1.0 - u * u));
  };
  const int n = 2000;
  const double du = 2.0 * band / n;
  double simpson = f(-band) + f(band);
  for (int k = 1; k < n; ++k) simpson += (k % 2 == 1 ? 4.0 : 2.0) * f(-band + k * du);
  const double exact = 2.0 * std::numbers::pi * axes.minor * simpson * du / 3.0;
  return inside / exact - 1.0;
}

TEST(IsotropicSpheroid, PutsTheSpringBandsEdgeBetweenRingsSoThatNodalAreasTileTheBand) {
  // Measured, levels 3 / 4 / 5, with the gap | without it | the stretched icosphere:
  //   aspect 3, band 0.5:  -6.5e-4 / -7.2e-5 / -1.0e-4 | -5.8e-2 / 2.0e-2 / 1.3e-2 | -1.1e-2 /
  //   -2.5e-3 / 2.0e-3 aspect 3, band 0.25: -5.1e-3 / -1.5e-4 / -3.2e-4 | 7.4e-2 / -4.1e-2 / 1.8e-2
  //   | -4.0e-2 / -1.9e-2 / -4.7e-3 aspect 2, band 0.3:  -2.1e-3 / -1.2e-3 / -2.4e-4 | 2.5e-3 /
  //   -1.3e-2 / 2.2e-2 | 6.0e-3 / -1.7e-2 / 1.4e-3
  // Without the gap the edge falls anywhere between two rings, an error of O(h).
  for (const auto& [aspect, band] :
       {std::pair{3.0, 0.5}, std::pair{3.0, 0.25}, std::pair{2.0, 0.3}}) {
    for (int level = 3; level <= 5; ++level) {
      const double with_gap =
          band_area_error(isotropic_prolate_spheroid(level, aspect, Axis::x, band), aspect, band);
      const double icosphere =
          band_area_error(prolate_spheroid(level, aspect, Axis::x), aspect, band);
      EXPECT_LT(std::abs(with_gap), std::abs(icosphere)) << aspect << " " << band << " " << level;
      if (level == 3) continue;
      const double without =
          band_area_error(isotropic_prolate_spheroid(level, aspect, Axis::x), aspect, band);
      EXPECT_LT(std::abs(with_gap), 1.5e-3) << aspect << " " << band << " " << level;
      EXPECT_GT(std::abs(without), 5.0 * std::abs(with_gap))
          << aspect << " " << band << " " << level;
    }
  }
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
