// Mesh continuation (model/mesh_continuation.hpp): the carried state keeps the coarse nodes (up to
// the volume scaling about r_c), puts the new ones on their parent edges' midpoints, has the fine
// reference volume and the coarse sphere; a rest-state search from it finds the same held rest
// state as the search from the reference shape; meshes that are not nested are refused.
#include "model/mesh_continuation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "io/simulation_config.hpp"
#include "mesh/geometry.hpp"
#include "model/rest_state.hpp"
#include "run/capsule_from_config.hpp"

namespace capsflow {
namespace {

CapsuleModel capsule(int level, int sphere_level = 1) {
  return CapsuleModel(make_capsule_setup(
      parse_simulation_config("", {"capsule.axis=\"x\"", "forcing.type=\"none\"",
                                   "mesh.membrane_level=" + std::to_string(level),
                                   "mesh.sphere_level=" + std::to_string(sphere_level)})));
}

const Eigen::Vector3d kGravity(0.0, 0.0, -1.0);

TEST(MeshContinuation, CarriesNodesMidpointsVolumeCentreAndSphere) {
  const CapsuleModel coarse = capsule(1), fine = capsule(2);
  Eigen::VectorXd y = coarse.initial_state();
  auto x = coarse.layout().membrane(y);
  for (Eigen::Index i = 0; i < x.cols(); ++i)  // a deformed, displaced, turned state
    x.col(i) += Vec3(0.05 * std::sin(2.0 * x(2, i)), 0.1, 0.03 * x(0, i) * x(1, i));
  coarse.layout().set_sphere_centre(y, Vec3(0.01, 0.12, -0.05));
  coarse.layout().set_orientation(y, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3::UnitX())));
  const Eigen::VectorXd out = prolong_state(coarse, y, fine);

  ASSERT_EQ(out.size(), fine.layout().size());
  const SurfaceMesh carried = fine.membrane_surface(out);
  EXPECT_NEAR(enclosed_volume(carried), fine.reference_volume(), 1e-12);
  const Vec3 centre = volume_centre(carried);
  // Undo the scaling about r_c with the factor that the coarse nodes show.
  const auto coarse_nodes = coarse.layout().membrane(y);
  const Eigen::Index n = coarse_nodes.cols();
  const double scale =
      (carried.nodes.col(0) - centre).norm() / (coarse_nodes.col(0) - centre).norm();
  EXPECT_NEAR(scale, 1.0, 0.05);  // the midpoints lie inside the coarse surface: a little growth
  for (Eigen::Index i = 0; i < n; ++i)
    EXPECT_LT((carried.nodes.col(i) - (centre + scale * (coarse_nodes.col(i) - centre))).norm(),
              1e-12)
        << i;
  // Every new node is the scaled midpoint of one coarse edge, and every coarse edge has one.
  const Eigen::Matrix3Xi& t = coarse.setup().reference_membrane.triangles;
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index k = 0; k < t.cols(); ++k)
    for (int c = 0; c < 3; ++c) edges.insert(std::minmax(t(c, k), t((c + 1) % 3, k)));
  ASSERT_EQ(static_cast<Eigen::Index>(edges.size()), carried.node_count() - n);
  for (Eigen::Index j = n; j < carried.node_count(); ++j) {
    const Vec3 unscaled = centre + (carried.nodes.col(j) - centre) / scale;
    bool found = false;
    for (const auto& [a, b] : edges)
      found =
          found || (unscaled - 0.5 * (coarse_nodes.col(a) + coarse_nodes.col(b))).norm() < 1e-12;
    EXPECT_TRUE(found) << "node " << j;
  }
  EXPECT_EQ(out.tail<7>(), y.tail<7>());
}

// The level-1 held rest state carried to level 2 and polished there is level 2's held rest state.
TEST(MeshContinuation, TheCarriedRestStateRelaxesToTheFineOne) {
  const CapsuleModel coarse = capsule(1), fine = capsule(2);
  const RestState direct = held_rest_state(fine, kGravity, {.tolerance = 1e-7});
  const RestState coarse_rest = held_rest_state(coarse, kGravity, {.tolerance = 1e-7});
  const RestState continued =
      held_rest_state(fine, kGravity, {.twist_degrees = 0.0, .tolerance = 1e-7},
                      prolong_state(coarse, coarse_rest.y, fine));
  EXPECT_LT(continued.residual, 1e-6);
  EXPECT_NEAR(continued.energy, direct.energy, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(continued.offset[k], direct.offset[k], 1e-6) << k;
  // It starts closer: fewer evaluations than from the reference shape.
  EXPECT_LT(continued.evaluations, direct.evaluations);
}

TEST(MeshContinuation, RefusesMeshesThatAreNotNestedAndForeignStates) {
  const CapsuleModel level1 = capsule(1), level2 = capsule(2), level3 = capsule(3);
  EXPECT_THROW(prolong_state(level1, level1.initial_state(), level3), std::invalid_argument);
  EXPECT_THROW(prolong_state(level2, level1.initial_state(), level3), std::invalid_argument);
  Eigen::VectorXd bad = level1.initial_state();
  bad[0] = NAN;
  EXPECT_THROW(prolong_state(level1, bad, level2), std::invalid_argument);
}

}  // namespace
}  // namespace capsflow
