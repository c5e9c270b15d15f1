#include "mesh/node_corners.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include "mesh/icosphere.hpp"

namespace capsflow {
namespace {

// The gather gives every node its terms in the serial scatter's order: equal bit for bit to
// `for t, c: sum[:, triangles(c, t)] += terms[:, 3 t + c]`, at any thread count.
TEST(NodeCorners, GatherEqualsTheSerialScatterBitForBit) {
  const SurfaceMesh mesh = icosphere(2);
  const Eigen::Index n = mesh.node_count(), m = mesh.triangles.cols();
  const NodeCorners corners(mesh.triangles, n);
  ASSERT_EQ(corners.node_count(), n);
  ASSERT_EQ(corners.end(n - 1), 3 * m);
  Eigen::Matrix3Xd terms = Eigen::Matrix3Xd::Random(3, 3 * m);
  terms.row(1) *= 1e8;  // magnitudes far apart, so that another order would round differently
  const Eigen::Matrix3Xd start = Eigen::Matrix3Xd::Random(3, n);
  Eigen::Matrix3Xd serial = start;
  for (Eigen::Index t = 0; t < m; ++t)
    for (int c = 0; c < 3; ++c) serial.col(mesh.triangles(c, t)) += terms.col(3 * t + c);
  Eigen::Matrix3Xd reversed = start;
  for (Eigen::Index t = m - 1; t >= 0; --t)
    for (int c = 0; c < 3; ++c) reversed.col(mesh.triangles(c, t)) += terms.col(3 * t + c);
  ASSERT_NE((serial - reversed).cwiseAbs().maxCoeff(), 0.0) << "the test needs order to matter";
  const int threads = omp_get_max_threads();
  for (int count : {1, 2, 3}) {
    omp_set_num_threads(count);
    Eigen::Matrix3Xd gathered = start;
    corners.gather_add(terms, gathered);
    EXPECT_EQ((gathered - serial).cwiseAbs().maxCoeff(), 0.0) << count << " threads";
  }
  omp_set_num_threads(threads);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = corners.begin(i); k < corners.end(i); ++k) {
      EXPECT_EQ(mesh.triangles(corners.corner(k) % 3, corners.corner(k) / 3), i);
      if (k > corners.begin(i)) {
        EXPECT_LT(corners.corner(k - 1), corners.corner(k));
      }
    }
}

}  // namespace
}  // namespace capsflow
