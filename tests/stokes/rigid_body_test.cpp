// Rigid-body resistance and mobility: sphere drag 6 pi a and torque 8 pi a^3 (Stokes 1851; Kim &
// Karrila 1991, §2.2), prolate spheroid drag along and across the axis (Oberbeck 1876; Chwang & Wu
// 1975, J. Fluid Mech. 67, Eqs. 2.16-2.17 written with L = ln((1+e)/(1-e))), symmetry and positive
// definiteness of the resistance matrix, mobility/resistance round trip, translate_to.
#include "stokes/rigid_body.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <numbers>
#include <vector>

#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/isotropic_spheroid.hpp"
#include "tests/support/convergence.hpp"

namespace capsflow {
namespace {

constexpr double kPi = std::numbers::pi;

// Prolate spheroid, semi-axes a > b, e = sqrt(1 - b^2/a^2), L = ln((1 + e) / (1 - e)), mu = 1:
//   F_axial = 16 pi a e^3 / ((1 + e^2) L - 2 e),  F_transverse = 32 pi a e^3 / (2 e + (3 e^2 - 1)
//   L), T_axial = 32 pi a b^2 e^3 / (3 (2 e - (1 - e^2) L)), T_transverse = 32 pi a (a^2 + b^2) e^3
//   / (3 ((1 + e^2) L - 2 e)).
// Checks: e -> 0 gives 6 pi a and 8 pi a^3; e -> 1 gives the slender-body 4 pi a / (ln(2a/b) - 1/2)
// and 8 pi a / (ln(2a/b) + 1/2).
struct SpheroidDrag {
  double axial, transverse, axial_torque, transverse_torque;
};
SpheroidDrag spheroid_drag(double a, double b) {
  const double e = std::sqrt(1.0 - b * b / (a * a));
  const double l = std::log((1.0 + e) / (1.0 - e));
  return {16 * kPi * a * e * e * e / ((1 + e * e) * l - 2 * e),
          32 * kPi * a * e * e * e / (2 * e + (3 * e * e - 1) * l),
          32 * kPi * a * b * b * e * e * e / (3 * (2 * e - (1 - e * e) * l)),
          32 * kPi * a * (a * a + b * b) * e * e * e / (3 * ((1 + e * e) * l - 2 * e))};
}

// The same four resistances of a mesh, about its volume centre, the transverse ones averaged.
SpheroidDrag measured_drag(const SurfaceMesh& mesh) {
  const RigidBody body(mesh, volume_centre(mesh));
  const Matrix6d& r = body.resistance_matrix();
  return {r(2, 2), 0.5 * (r(0, 0) + r(1, 1)), r(5, 5), 0.5 * (r(3, 3) + r(4, 4))};
}

Eigen::Matrix3Xd zero_background(const RigidBody& body) {
  return Eigen::Matrix3Xd::Zero(3, body.nodes().cols());
}

TEST(RigidBody, SphereDragAndTorqueConverge) {
  const double a = 0.7;
  std::vector<double> drag_err, torque_err;
  for (int level = 1; level <= 3; ++level) {
    const RigidBody body(icosphere(level, a), Vec3::Zero());
    const Matrix6d& r = body.resistance_matrix();
    drag_err.push_back(std::abs(r.topLeftCorner<3, 3>().diagonal().mean() / (6 * kPi * a) - 1.0));
    torque_err.push_back(
        std::abs(r.bottomRightCorner<3, 3>().diagonal().mean() / (8 * kPi * a * a * a) - 1.0));
    std::printf("level %d: drag %.3e torque %.3e\n", level, drag_err.back(), torque_err.back());
  }
  // Level 2 (320 triangles, the paper's sphere): drag measured 2.9e-3 (< 0.5%). The torque,
  // measured 2.0e-2, misses 0.5%: it is the polyhedron's torque (mean radius 0.993 a at level 2,
  // and torque ~ a^3), unchanged by a larger near field. Orders measured: drag 2.85, 2.80;
  // torque 1.60, 1.87.
  EXPECT_LT(drag_err[1], 5e-3);
  EXPECT_LT(torque_err[1], 2.5e-2);
  EXPECT_LT(torque_err[2], 6e-3);
  for (double order : testing::observed_orders(drag_err)) EXPECT_GT(order, 1.8);
  for (double order : testing::observed_orders(torque_err)) EXPECT_GT(order, 1.5);
}

TEST(RigidBody, CurvedSphereTorqueConvergesAtThirdOrder) {
  // The same sphere on curved elements (sphere_surface.hpp): the polyhedron's missing volume no
  // longer enters. Measured: drag 7.4e-6, 2.0e-6, 7.6e-7 and torque 3.1e-3, 4.0e-4, 5.2e-5 at
  // levels 1-3 (torque orders 2.95, 2.96); level 2 meets the 0.5 % the issue asks of the paper's
  // sphere.
  const double a = 0.7;
  SingleLayerOptions options;
  options.geometry = SurfaceGeometry::sphere;
  std::vector<double> drag_err, torque_err;
  for (int level = 1; level <= 3; ++level) {
    const RigidBody body(icosphere(level, a, Vec3(0.3, -0.2, 0.5)), Vec3(0.3, -0.2, 0.5), options);
    const Matrix6d& r = body.resistance_matrix();
    drag_err.push_back(std::abs(r.topLeftCorner<3, 3>().diagonal().mean() / (6 * kPi * a) - 1.0));
    torque_err.push_back(
        std::abs(r.bottomRightCorner<3, 3>().diagonal().mean() / (8 * kPi * a * a * a) - 1.0));
    std::printf("curved, level %d: drag %.3e torque %.3e\n", level, drag_err.back(),
                torque_err.back());
    EXPECT_LT((r - r.transpose()).norm(), 1e-12 * r.norm());
  }
  for (double e : drag_err) EXPECT_LT(e, 2e-5);
  EXPECT_LT(torque_err[1], 1e-3);
  for (double order : testing::observed_orders(torque_err)) EXPECT_GT(order, 2.7);
}

TEST(RigidBody, SphereResistanceIsSymmetricPositiveDefiniteAndUncoupled) {
  const RigidBody body(icosphere(2, 1.0, Vec3(0.3, -0.2, 0.5)), Vec3(0.3, -0.2, 0.5));
  const Matrix6d& r = body.resistance_matrix();
  // Collocation breaks the continuum symmetry at O(h^2) (~1e-3 at level 2).
  EXPECT_LT((r - r.transpose()).norm(), 3e-3 * r.norm());
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (r + r.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // Translation-rotation coupling vanishes by symmetry; icosahedral symmetry keeps it at round-off
  // level times the O(h^2) anisotropy.
  EXPECT_LT((r.topRightCorner<3, 3>().norm()), 1e-3 * r.norm());
  EXPECT_LT((r.bottomLeftCorner<3, 3>().norm()), 1e-3 * r.norm());
  // Off-diagonal translation / rotation entries are zero for an isotropic body.
  const Mat3 rt = r.topLeftCorner<3, 3>();
  EXPECT_LT((rt - Mat3(rt.diagonal().asDiagonal())).norm(), 1e-3 * rt.norm());
}

TEST(RigidBody, ProlateSpheroidDragMatchesOberbeckChwangWu) {
  // 3:1 spheroid of unit characteristic length along z, level 3 (1,280 triangles).
  const SpheroidAxes axes = spheroid_axes(3.0);
  const SpheroidDrag exact = spheroid_drag(axes.major, axes.minor);
  const auto [axial, transverse, torque, transverse_torque] =
      measured_drag(prolate_spheroid(3, 3.0, Axis::z));
  std::printf("transverse torque %.5f (exact %.5f)\n", transverse_torque, exact.transverse_torque);
  std::printf(
      "axial %.5f (exact %.5f)  transverse %.5f (exact %.5f)  axial torque %.5f (exact %.5f)\n",
      axial, exact.axial, transverse, exact.transverse, torque, exact.axial_torque);
  // Level 3 on the stretched icosphere: measured errors 6.2e-4 (axial), 6.0e-4 (transverse),
  // 5.1e-3 and 6.2e-3 (axial and transverse torque: flat-element geometry as for the sphere);
  // tolerances 2e-3 for the drags, 1e-2 for the torques.
  EXPECT_NEAR(axial / exact.axial, 1.0, 2e-3);
  EXPECT_NEAR(transverse / exact.transverse, 1.0, 2e-3);
  EXPECT_NEAR(torque / exact.axial_torque, 1.0, 1e-2);
  EXPECT_NEAR(transverse_torque / exact.transverse_torque, 1.0, 1e-2);
  EXPECT_GT(transverse, axial);  // a prolate body falls fastest along its axis
}

TEST(RigidBody, IsotropicSpheroidMeshDragMatchesOberbeckChwangWu) {
  // The same spheroid on the isotropic mesh of level 3 (648 nodes, no ring gap): measured errors
  // 1.00e-3 (axial) and 1.22e-3 (transverse), 1.5e-4 and 2.0e-4 at level 4 (2,544 nodes; the
  // stretched icosphere's 7.8e-5 and 7.6e-5): its tips, where the curvature is, get no smaller
  // elements. The stretched mesh's tolerance, 2e-3.
  const SpheroidAxes axes = spheroid_axes(3.0);
  const SpheroidDrag exact = spheroid_drag(axes.major, axes.minor);
  const SpheroidDrag drag = measured_drag(isotropic_prolate_spheroid(3, 3.0, Axis::z));
  EXPECT_NEAR(drag.axial / exact.axial, 1.0, 2e-3);
  EXPECT_NEAR(drag.transverse / exact.transverse, 1.0, 2e-3);
}

TEST(RigidBody, MobilityInvertsResistanceWithBackgroundFlow) {
  const SurfaceMesh mesh = prolate_spheroid(2, 2.0, Axis::x);
  const RigidBody body(mesh, volume_centre(mesh) + Vec3(0.1, 0.0, -0.05));
  // A shear background, u = (z, 0, 0), at the body's nodes.
  Eigen::Matrix3Xd background = Eigen::Matrix3Xd::Zero(3, mesh.node_count());
  background.row(0) = mesh.nodes.row(2);
  const Vec3 u(0.3, -0.1, 0.2), omega(-0.4, 0.25, 0.6);
  const RigidMotion res = body.resistance(background, u, omega);
  const RigidMotion mob = body.mobility(background, res.force, res.torque);
  EXPECT_LT((mob.velocity - u).norm(), 1e-10);
  EXPECT_LT((mob.angular_velocity - omega).norm(), 1e-10);
  EXPECT_LT((mob.traction - res.traction).norm(), 1e-9 * res.traction.norm());
  EXPECT_LT((mob.force - res.force).norm(), 1e-12 * (1.0 + res.force.norm()));
  // The traction reproduces the rigid motion through the single layer: u_rigid = u_bg + S[f].
  Eigen::Matrix3Xd s_f;
  body.single_layer().apply_self(body.nodes(), res.traction, s_f);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    const Vec3 rigid = u + omega.cross(body.nodes().col(i) - body.reference_point());
    worst = std::max(worst, (background.col(i) + s_f.col(i) - rigid).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(RigidBody, ForceFreeTorqueFreeSphereInShearRotatesWithTheFlow) {
  // Jeffery / Faxen: a free sphere in u = (z, 0, 0) (vorticity (0, 1, 0)) spins at Omega = (0, 1/2,
  // 0).
  const RigidBody body(icosphere(2, 1.0), Vec3::Zero());
  Eigen::Matrix3Xd background = zero_background(body);
  background.row(0) = body.nodes().row(2);
  const RigidMotion m = body.mobility(background, Vec3::Zero(), Vec3::Zero());
  EXPECT_LT(m.velocity.norm(), 1e-6);
  EXPECT_NEAR(m.angular_velocity.y(), 0.5, 5e-3);
  EXPECT_LT(std::abs(m.angular_velocity.x()) + std::abs(m.angular_velocity.z()), 1e-6);
}

TEST(RigidBody, TranslateToMatchesAFreshBuild) {
  const SurfaceMesh mesh = prolate_spheroid(2, 2.5, Axis::y);
  const Vec3 c = volume_centre(mesh);
  RigidBody moved(mesh, c);
  const Vec3 shift(2.0, -1.0, 3.5);
  moved.translate_to(c + shift);
  SurfaceMesh shifted = mesh;
  shifted.nodes.colwise() += shift;
  const RigidBody fresh(shifted, c + shift);
  EXPECT_LT((moved.nodes() - fresh.nodes()).norm(), 1e-13 * fresh.nodes().norm());
  EXPECT_LT((moved.resistance_matrix() - fresh.resistance_matrix()).norm(),
            1e-11 * fresh.resistance_matrix().norm());
  const Vec3 f(0.0, 0.0, -1.0), t(0.1, 0.0, 0.0);
  const RigidMotion a = moved.mobility(zero_background(moved), f, t);
  const RigidMotion b = fresh.mobility(zero_background(fresh), f, t);
  EXPECT_LT((a.velocity - b.velocity).norm(), 1e-11 * b.velocity.norm());
  EXPECT_LT((a.angular_velocity - b.angular_velocity).norm(),
            1e-11 * (1.0 + b.angular_velocity.norm()));
}

TEST(RigidBody, LoadIsExactForLinearTractionOnFlatTriangles) {
  // f(x) = x (linear, hence exactly represented): int f dS and int (x - x_ref) x f dS over the
  // polyhedron, computed independently with the 3-point edge-midpoint rule (exact for quadratics).
  const SurfaceMesh mesh = icosphere(1, 1.0);
  const Vec3 ref(0.2, 0.1, -0.3);
  const RigidBody body(mesh, ref);
  Eigen::Matrix3Xd f(3, mesh.node_count());
  for (Eigen::Index j = 0; j < f.cols(); ++j)
    f.col(j) = Vec3(mesh.nodes(1, j), 2.0 * mesh.nodes(2, j) + 1.0, -mesh.nodes(0, j));
  auto traction = [](const Vec3& x) { return Vec3(x.y(), 2.0 * x.z() + 1.0, -x.x()); };
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  for (Eigen::Index e = 0; e < mesh.triangle_count(); ++e) {
    const Vec3 a = mesh.nodes.col(mesh.triangles(0, e)), b = mesh.nodes.col(mesh.triangles(1, e)),
               c = mesh.nodes.col(mesh.triangles(2, e));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (const Vec3& m : {Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a))}) {
      force += area / 3.0 * traction(m);
      torque += area / 3.0 * (m - ref).cross(traction(m));
    }
  }
  const Vector6d load = body.load(f);
  EXPECT_LT((load.head<3>() - force).norm(), 1e-13 * (1.0 + force.norm()));
  EXPECT_LT((load.tail<3>() - torque).norm(), 1e-13 * (1.0 + torque.norm()));
}

}  // namespace
}  // namespace capsflow
