#include "membrane/tether_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

#include "membrane/tether_springs.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"

namespace capsflow {
namespace {

int attached(const Eigen::VectorXd& weights) {
  return static_cast<int>((weights.array() > 0.0).count());
}

// Region below_plane: the nodes with Z_i - C_z <= h a_z, a_z = max |Z_i - C_z|, counted directly
// (with 1e-10 a_z of margin, inside the rule's 1e-9 and far from any node's distance to the plane),
// each with its whole nodal area; h = -1 keeps the lowest node (the pole from level 1 on), h = 1
// every node; for the long axis along x, a_z is the minor semi-axis a2.
TEST(TetherLayout, BelowPlaneAttachesTheNodesUnderTheCut) {
  const SpheroidAxes axes = spheroid_axes(3.0);
  for (int level = 2; level <= 4; ++level)
    for (Axis axis : {Axis::x, Axis::z}) {
      const SurfaceMesh ref = prolate_spheroid(level, 3.0, axis);
      const double a_z = axis == Axis::z ? axes.major : axes.minor;
      EXPECT_NEAR(ref.nodes.row(2).cwiseAbs().maxCoeff(), a_z, 1e-14);
      const Eigen::VectorXd area = nodal_areas(ref);
      for (double h : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
        TetherParameters p{100.0};
        p.region = TetherRegion::below_plane;
        p.cut_height = h;
        const Eigen::VectorXd w = tether_weights(ref, Vec3::Zero(), axis, axes.major, p);
        int count = 0;
        for (Eigen::Index i = 0; i < ref.node_count(); ++i) {
          const bool below = ref.nodes(2, i) <= (h + 1e-10) * a_z;
          count += below;
          EXPECT_EQ(w[i], below ? area[i] : 0.0) << "level " << level << ", h " << h;
        }
        EXPECT_EQ(attached(w), count);
        if (h == -1.0) {
          EXPECT_EQ(count, 1) << "level " << level;
        }
        if (h == 1.0) {
          EXPECT_EQ(count, ref.node_count());
        }
      }
    }
}

// Narrow bands (spring_band 0 to 0.15, the ring of a narrow attachment) at levels 2-4 and every
// axis: the attached nodes are those with |xi| <= band a1 counted directly, at least the ring at
// xi = 0 that every icosphere-derived spheroid has; a band between the nodes is refused.
TEST(TetherLayout, NarrowBandsAttachAtLeastTheRing) {
  const SpheroidAxes axes = spheroid_axes(3.0);
  for (int level = 2; level <= 4; ++level)
    for (Axis axis : {Axis::x, Axis::y, Axis::z}) {
      const SurfaceMesh ref = prolate_spheroid(level, 3.0, axis);
      const int a = static_cast<int>(axis);
      for (double band : {0.0, 0.05, 0.1, 0.15}) {
        const Eigen::VectorXd w =
            tether_weights(ref, Vec3::Zero(), axis, axes.major, TetherParameters{100.0, band});
        int count = 0;
        for (Eigen::Index i = 0; i < ref.node_count(); ++i)
          count += std::abs(ref.nodes(a, i)) <= (band + 1e-10) * axes.major;
        EXPECT_EQ(attached(w), count) << "level " << level << ", band " << band;
        EXPECT_GE(count, 1);
        if (axis == Axis::x)
          std::cout << "[table] narrow_band level " << level << " band " << band << " nodes "
                    << count << "\n";
      }
    }
  // a level-0 icosahedron has no node within 0.01 of z = 0.2
  const SurfaceMesh coarse = icosphere(0);
  try {
    tether_weights(coarse, Vec3(0.0, 0.0, 0.2), Axis::z, 1.0, TetherParameters{100.0, 0.01});
    ADD_FAILURE() << "an empty band was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("holds no membrane node"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TetherSprings(coarse, Vec3(0.0, 0.0, 0.2), 0.1, Axis::z, 1.0, {100.0, 0.01}),
               std::invalid_argument);
}

// Weight node: every attached node gets the mean of the area weights, so the total is the same
// (relative 1e-14) and the attached set too, on the band and below a plane.
TEST(TetherLayout, NodeWeightsShareTheSameTotalEqually) {
  const SurfaceMesh ref = prolate_spheroid(3, 3.0, Axis::x);
  const double a1 = spheroid_axes(3.0).major;
  for (TetherRegion region : {TetherRegion::band, TetherRegion::below_plane}) {
    TetherParameters p{100.0, 0.3};
    p.region = region;
    p.cut_height = -0.2;
    const Eigen::VectorXd area = tether_weights(ref, Vec3::Zero(), Axis::x, a1, p);
    p.weight = TetherWeight::node;
    const Eigen::VectorXd node = tether_weights(ref, Vec3::Zero(), Axis::x, a1, p);
    ASSERT_EQ(attached(node), attached(area));
    EXPECT_NEAR(node.sum(), area.sum(), 1e-14 * area.sum());
    const double share = area.sum() / attached(area);
    for (Eigen::Index i = 0; i < node.size(); ++i) {
      EXPECT_EQ(node[i] > 0.0, area[i] > 0.0);
      if (node[i] > 0.0) {
        EXPECT_NEAR(node[i], share, 1e-15);
      }
    }
    EXPECT_GT(area.maxCoeff() - area.minCoeff(), 0.1 * share);  // the areas do differ
    const TetherSprings springs{ref, Vec3::Zero(), 0.25, Axis::x, a1, p};
    EXPECT_NEAR(springs.stiffness_times_area().sum(), 100.0 * area.sum(), 1e-12 * area.sum());
  }
}

// Combinations without a meaning are refused: a shaped edge (clipped or tapered) below a plane or
// with equal node weights, and a cut height outside [-1, 1].
TEST(TetherLayout, MeaninglessCombinationsThrow) {
  const SurfaceMesh ref = prolate_spheroid(2, 3.0, Axis::z);
  const double a1 = spheroid_axes(3.0).major;
  const auto refused = [&](TetherParameters p) {
    EXPECT_THROW(tether_weights(ref, Vec3::Zero(), Axis::z, a1, p), std::invalid_argument);
  };
  TetherParameters below{100.0};
  below.region = TetherRegion::below_plane;
  TetherParameters node{100.0};
  node.weight = TetherWeight::node;
  for (TetherParameters p : {below, node}) {
    p.clip_to_band = true;
    refused(p);
    p.clip_to_band = false;
    p.taper = 0.2;
    refused(p);
  }
  below.cut_height = 1.5;
  refused(below);
  below.cut_height = std::nan("");
  refused(below);
}

}  // namespace
}  // namespace capsflow
