// Mesh transfer (model/mesh_transfer.hpp) between isotropic spheroids of two levels: an affine
// deformation of the coarse capsule arrives on the fine nodes as the same affine map, up to the
// fine nodes' O(h^2) distance from the coarse surface, with the fine reference volume and the
// coarse sphere; a rest-state search from the transferred state finds the direct search's rest
// state; foreign states are refused.
#include "model/mesh_transfer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/simulation_config.hpp"
#include "mesh/geometry.hpp"
#include "model/rest_state.hpp"
#include "run/capsule_from_config.hpp"

namespace capsflow {
namespace {

CapsuleModel isotropic_capsule(int level) {
  return CapsuleModel(make_capsule_setup(parse_simulation_config(
      "", {"capsule.axis=\"x\"", "forcing.type=\"none\"", "mesh.membrane_mesh=\"isotropic\"",
           "mesh.membrane_level=" + std::to_string(level), "mesh.sphere_level=1"})));
}

const Eigen::Vector3d kGravity(0.0, 0.0, -1.0);

TEST(MeshTransfer, CarriesAnAffineDeformationTheVolumeAndTheSphere) {
  const CapsuleModel coarse = isotropic_capsule(2), fine = isotropic_capsule(3);
  // A volume-preserving shear and a translation.
  Mat3 a = Mat3::Identity();
  a(0, 1) = 0.1;
  a(2, 0) = -0.05;
  const Vec3 shift(0.02, -0.03, 0.04);
  Eigen::VectorXd y = coarse.initial_state();
  auto x = coarse.layout().membrane(y);
  x = (a * x).colwise() + shift;
  coarse.layout().set_sphere_centre(y, Vec3(0.01, 0.12, -0.05));
  coarse.layout().set_orientation(y, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3::UnitX())));
  const Eigen::VectorXd out = transfer_state(coarse, y, fine);

  ASSERT_EQ(out.size(), fine.layout().size());
  const SurfaceMesh carried = fine.membrane_surface(out);
  EXPECT_NEAR(enclosed_volume(carried), fine.reference_volume(), 1e-12);
  // Against the affine map of the fine reference nodes, scaled about the volume centre as the
  // transfer scales: measured at most 2.9e-3 (the level-2 mesh's chordal gap, ~h^2 / 8 R).
  const Eigen::Matrix3Xd& reference = fine.setup().reference_membrane.nodes;
  const Eigen::Matrix3Xd affine = (a * reference).colwise() + shift;
  SurfaceMesh exact{affine, carried.triangles};
  const Vec3 centre = volume_centre(exact);
  const double scale = std::cbrt(fine.reference_volume() / enclosed_volume(exact));
  double worst = 0.0;
  for (Eigen::Index i = 0; i < carried.node_count(); ++i)
    worst = std::max(worst,
                     (carried.nodes.col(i) - (centre + scale * (affine.col(i) - centre))).norm());
  std::printf("largest distance from the affine map: %.2e\n", worst);
  EXPECT_LT(worst, 5e-3);
  EXPECT_EQ(out.tail<7>(), y.tail<7>());
}

TEST(MeshTransfer, RestStateSearchFromTheTransferredStateFindsTheSameRestState) {
  const CapsuleModel coarse = isotropic_capsule(1), fine = isotropic_capsule(2);
  const RestState direct = held_rest_state(fine, kGravity, {.tolerance = 1e-7});
  const RestState coarse_rest = held_rest_state(coarse, kGravity, {.tolerance = 1e-7});
  const RestState transferred =
      held_rest_state(fine, kGravity, {.twist_degrees = 0.0, .tolerance = 1e-7},
                      transfer_state(coarse, coarse_rest.y, fine));
  EXPECT_LT(transferred.residual, 1e-6);
  EXPECT_NEAR(transferred.energy, direct.energy, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(transferred.offset[k], direct.offset[k], 1e-6) << k;
  // Not fewer evaluations here (measured 755 against 402 from the 46-node level 1); the transfer
  // pays at level 5, where the search from the reference shape stalls.
}

TEST(MeshTransfer, RefusesForeignStates) {
  const CapsuleModel level1 = isotropic_capsule(1), level2 = isotropic_capsule(2);
  EXPECT_THROW(transfer_state(level2, level1.initial_state(), level2), std::invalid_argument);
  Eigen::VectorXd bad = level1.initial_state();
  bad[0] = NAN;
  EXPECT_THROW(transfer_state(level1, bad, level2), std::invalid_argument);
}

}  // namespace
}  // namespace capsflow
