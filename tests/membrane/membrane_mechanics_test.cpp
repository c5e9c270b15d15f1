#include "membrane/membrane_mechanics.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <iostream>

#include "mesh/icosphere.hpp"
#include "tests/membrane/membrane_test_support.hpp"

namespace capsflow {
namespace {

MembraneParameters paper_parameters() {  // docs/model.md §7 with Bo = 1
  return {make_constitutive_law("skalak", 1.0, 1.0), {0.1, SpontaneousCurvature::reference, 0.0}};
}

// forces() overwrites its output with in-plane + bending, and equals -dE/dx of energy().
TEST(MembraneMechanics, ForcesOverwriteAndAreMinusTheTotalEnergyGradient) {
  const SurfaceMesh ref = prolate_spheroid(2, 3.0, Axis::z);
  const MembraneMechanics mech(ref, paper_parameters());
  const Eigen::Matrix3Xd x = testing::perturbed(ref.nodes, 0.03);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Constant(3, x.cols(), 123.0);
  mech.forces(x, f);
  Eigen::Matrix3Xd parts = Eigen::Matrix3Xd::Zero(3, x.cols());
  mech.in_plane().add_forces(x, parts);
  mech.bending().add_forces(x, parts);
  EXPECT_LT((f - parts).cwiseAbs().maxCoeff(), 1e-14 * parts.cwiseAbs().maxCoeff());
  EXPECT_NEAR(mech.energy(x), mech.in_plane().energy(x) + mech.bending().energy(x), 1e-14);
  const Eigen::Matrix3Xd numeric =
      testing::numerical_forces([&](const Eigen::Matrix3Xd& y) { return mech.energy(y); }, x);
  EXPECT_LT(testing::relative_max_error(f, numeric), 1e-6);
}

// The reference spheroid is stress-free in-plane and in bending (default spontaneous curvature).
TEST(MembraneMechanics, ReferenceSpheroidIsForceFree) {
  const SurfaceMesh ref = prolate_spheroid(4, 3.0, Axis::z);
  const MembraneMechanics mech(ref, paper_parameters());
  Eigen::Matrix3Xd f;
  mech.forces(ref.nodes, f);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-14);
  Eigen::Matrix2Xd stretches, tensions;
  mech.principal_stretches(ref.nodes, stretches);
  mech.principal_tensions(ref.nodes, tensions);
  EXPECT_LT((stretches.array() - 1.0).abs().maxCoeff(), 1e-13);
  EXPECT_LT(tensions.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MembraneMechanics, WithSpringsAddsTheSpringForcesAndSphereLoad) {
  const SurfaceMesh ref = prolate_spheroid(3, 3.0, Axis::z);
  const MembraneMechanics mech(ref, paper_parameters());
  const TetherSprings springs(ref, Vec3::Zero(), 0.25, Axis::z, spheroid_axes(3.0).major, {100.0});
  const Eigen::Matrix3Xd x = testing::perturbed(ref.nodes, 0.02);
  const Vec3 c(0.01, 0.0, -0.02);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05, Vec3::UnitX()));
  Eigen::Matrix3Xd total, membrane;
  Vec3 sf, st, sf2, st2;
  mech.forces(x, springs, c, q, total, sf, st);
  mech.forces(x, membrane);
  springs.add_forces(x, c, q, membrane, sf2, st2);
  EXPECT_LT((total - membrane).cwiseAbs().maxCoeff(), 1e-14 * membrane.cwiseAbs().maxCoeff());
  EXPECT_EQ(sf, sf2);
  EXPECT_EQ(st, st2);
}

// The forces run in parallel over elements and nodes but gather each node's terms in one fixed
// order (NodeCorners), so the thread count does not change a bit.
TEST(MembraneMechanics, ForcesAreBitwiseTheSameForAnyThreadCount) {
  const SurfaceMesh ref = prolate_spheroid(3, 3.0, Axis::z);
  const MembraneMechanics mech(ref, paper_parameters());
  const Eigen::Matrix3Xd x = testing::perturbed(ref.nodes, 0.03);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  Eigen::Matrix3Xd serial;
  mech.forces(x, serial);
  for (int count : {2, 3}) {
    omp_set_num_threads(count);
    Eigen::Matrix3Xd parallel;
    mech.forces(x, parallel);
    EXPECT_EQ((parallel - serial).cwiseAbs().maxCoeff(), 0.0) << count << " threads";
  }
  omp_set_num_threads(threads);
  EXPECT_GT(serial.cwiseAbs().maxCoeff(), 0.0);
}

// Time of one force call at level 4 (2,562 nodes, 5,120 triangles), the paper's membrane. The
// bound is loose (shared CI machines); the measured time is printed for docs/membrane.md.
TEST(MembraneMechanics, ForceCallAtLevelFourIsFast) {
  const SurfaceMesh ref = prolate_spheroid(4, 3.0, Axis::z);
  const MembraneMechanics mech(ref, paper_parameters());
  const Eigen::Matrix3Xd x = testing::perturbed(ref.nodes, 0.005);
  Eigen::Matrix3Xd f(3, x.cols());
  mech.forces(x, f);
  const int calls = 500;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) mech.forces(x, f);
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
      calls;
  std::cout << "[table] force_call_level4_us " << us << "\n";
  RecordProperty("force_call_level4_us", std::to_string(us));
  EXPECT_LT(us, 5000.0);
}

}  // namespace
}  // namespace capsflow
