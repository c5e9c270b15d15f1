// The single layer's Verlet lists (stokes/near_neighbour_lists.hpp) against a brute-force search:
// they hold every point within rho + skin of each node and every element within sqrt(close2)
// longest edges + skin; a translation keeps them valid; a deformation within the criterion keeps
// every point of the current balls and every current candidate in them; one beyond it is refused.
#include "stokes/near_neighbour_lists.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/isotropic_spheroid.hpp"
#include "stokes/triangle_quadrature.hpp"

namespace capsflow {
namespace {

constexpr double kClose2 = 1.0;
constexpr double kNearDistance = 3.0;

// What the single layer hands the lists: its blending radii (near_distance x the longest edge at
// each node), the blended point set (Radon's 7 points per element, then the nodes), the centroids
// and the squared longest edges.
struct MeshGeometry {
  Eigen::Matrix3Xd nodes, points, centroids;
  Eigen::VectorXd rho, diameter2;
  NearNeighbourLists::Geometry view() const {
    return {nodes, rho, points, centroids, diameter2, kClose2};
  }
};

bool covers(const NearNeighbourLists& lists, const MeshGeometry& g) {
  return lists.covers(g.nodes, g.rho);
}

MeshGeometry geometry_of(const SurfaceMesh& mesh) {
  const Eigen::Index n = mesh.node_count(), m = mesh.triangle_count();
  MeshGeometry g;
  g.nodes = mesh.nodes;
  g.points.resize(3, 7 * m + n);
  g.centroids.resize(3, m);
  g.diameter2.resize(m);
  g.rho = Eigen::VectorXd::Zero(n);
  const TriangleRule7& rule = radon_rule7();
  for (Eigen::Index e = 0; e < m; ++e) {
    const Vec3 c[3] = {mesh.nodes.col(mesh.triangles(0, e)), mesh.nodes.col(mesh.triangles(1, e)),
                       mesh.nodes.col(mesh.triangles(2, e))};
    g.centroids.col(e) = (c[0] + c[1] + c[2]) / 3.0;
    g.diameter2[e] = std::max(
        {(c[1] - c[0]).squaredNorm(), (c[2] - c[1]).squaredNorm(), (c[0] - c[2]).squaredNorm()});
    for (int k = 0; k < 3; ++k)
      g.rho[mesh.triangles(k, e)] =
          std::max(g.rho[mesh.triangles(k, e)], kNearDistance * std::sqrt(g.diameter2[e]));
    for (int q = 0; q < 7; ++q) {
      const auto& l = rule.barycentric[q];
      g.points.col(7 * e + q) = l[0] * c[0] + l[1] * c[1] + l[2] * c[2];
    }
  }
  g.points.rightCols(n) = mesh.nodes;
  return g;
}

// Counts what the lists miss of the brute-force sets within rho + extra of each node, and the
// elements within sqrt(close2) longest edges + extra.
int missing(const NearNeighbourLists& lists, const MeshGeometry& g, double extra) {
  int missed = 0;
  for (Eigen::Index t = 0; t < g.nodes.cols(); ++t) {
    const int ti = static_cast<int>(t);
    const PointRange* ball = lists.ball(ti);
    const int* candidates = lists.candidates(ti);
    for (Eigen::Index p = 0; p < g.points.cols(); ++p) {
      if ((g.points.col(p) - g.nodes.col(t)).norm() >= g.rho[t] + extra) continue;
      bool listed = false;
      for (int r = 0; r < lists.ball_count(ti); ++r)
        listed = listed || (ball[r].begin <= p && p < ball[r].end);
      missed += !listed;
    }
    for (Eigen::Index e = 0; e < g.centroids.cols(); ++e) {
      const double limit = std::sqrt(kClose2 * g.diameter2[e]) + extra;
      if ((g.centroids.col(e) - g.nodes.col(t)).norm() >= limit) continue;
      missed += !std::binary_search(candidates, candidates + lists.candidate_count(ti),
                                    static_cast<int>(e));
    }
  }
  return missed;
}

TEST(NearNeighbourLists, HoldEveryPointAndCandidateWithinTheSkin) {
  const SurfaceMesh mesh = isotropic_prolate_spheroid(2, 3.0, Axis::z);
  const MeshGeometry g = geometry_of(mesh);
  NearNeighbourLists lists;
  EXPECT_FALSE(covers(lists, g));
  lists.build(g.view());
  EXPECT_EQ(lists.builds(), 1);
  EXPECT_TRUE(covers(lists, g));
  const double skin = NearNeighbourLists::kSkinFraction * g.rho.minCoeff();
  EXPECT_EQ(missing(lists, g, skin * (1.0 - 1e-9)), 0);
  for (Eigen::Index t = 0; t < g.nodes.cols(); ++t)
    for (int r = 0; r < lists.ball_count(static_cast<int>(t)); ++r) {
      EXPECT_EQ(lists.ball(static_cast<int>(t))[r].begin % NearNeighbourLists::kBlock, 0);
      EXPECT_EQ(lists.ball(static_cast<int>(t))[r].end % NearNeighbourLists::kBlock, 0);
    }
}

TEST(NearNeighbourLists, CoverTranslatedAndSlightlyDeformedNodesButNotMore) {
  const SurfaceMesh mesh = isotropic_prolate_spheroid(2, 3.0, Axis::z);
  const MeshGeometry g = geometry_of(mesh);
  NearNeighbourLists lists;
  lists.build(g.view());
  const double skin = NearNeighbourLists::kSkinFraction * g.rho.minCoeff();

  SurfaceMesh translated = mesh;
  translated.nodes.colwise() += Vec3(5.0, -3.0, 2.0);
  EXPECT_TRUE(covers(lists, geometry_of(translated)));

  // A smooth shear whose relative displacements use most of the skin: still covered, and then the
  // current balls and candidates are inside the lists.
  const auto sheared = [&](double amplitude) {
    SurfaceMesh s = mesh;
    for (Eigen::Index i = 0; i < s.node_count(); ++i) {
      const Vec3 x = mesh.nodes.col(i);
      s.nodes.col(i) += amplitude * Vec3(std::sin(2.0 * x.z()), 0.5 * x.x(), x.y() * x.y());
    }
    return s;
  };
  const double small = 0.1 * skin;
  const MeshGeometry deformed = geometry_of(sheared(small));
  ASSERT_TRUE(covers(lists, deformed));
  EXPECT_EQ(missing(lists, deformed, 0.0), 0);

  EXPECT_FALSE(covers(lists, geometry_of(sheared(10.0 * skin))));
}

}  // namespace
}  // namespace capsflow
