// The single layer's uniform-pressure null space and its removal (stokes/uniform_pressure.hpp).
#include "stokes/uniform_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "stokes/single_layer.hpp"

namespace capsflow {
namespace {

// A prolate spheroid, sheared and bent so that no symmetry hides an error.
SurfaceMesh deformed_spheroid(int level) {
  SurfaceMesh mesh = prolate_spheroid(level, 3.0, Axis::z);
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    auto x = mesh.nodes.col(i);
    x(0) += 0.1 * x(2) + 0.05 * x(2) * x(2);
    x(1) += 0.05 * std::sin(2.0 * x(0));
  }
  return mesh;
}

Eigen::Matrix3Xd normal_integrals(const SurfaceMesh& mesh) {
  Eigen::Matrix3Xd integrals;
  nodal_normal_integrals(mesh, integrals);
  return integrals;
}

Eigen::Matrix3Xd nodal_normals(const SurfaceMesh& mesh) {
  return normal_integrals(mesh).array().rowwise() / nodal_areas(mesh).transpose().array();
}

// On a closed polyhedron sum_i N_i = int n dS = 0 and sum_i x_i . N_i = int x . n dS = 3 V
// (phi_i sum to one and interpolate x exactly), so both hold to round-off.
TEST(UniformPressure, NodalNormalIntegralsCloseTheSurfaceAndGiveItsVolume) {
  const SurfaceMesh mesh = deformed_spheroid(2);
  const Eigen::Matrix3Xd integrals = normal_integrals(mesh);
  EXPECT_LT(integrals.rowwise().sum().norm(), 1e-14);
  const double three_volume = (mesh.nodes.array() * integrals.array()).sum();
  EXPECT_NEAR(three_volume, 3.0 * enclosed_volume(mesh), 1e-13);
}

// A density p n_i + g with g orthogonal to n_i loses exactly p n_i, and its net force
// sum_i A_i f_i and torque sum_i A_i x_i x f_i stay as they were.
TEST(UniformPressure, RemovalTakesOutTheUniformPressureAndKeepsForceAndTorque) {
  const SurfaceMesh mesh = deformed_spheroid(2);
  const Eigen::VectorXd area = nodal_areas(mesh);
  const Eigen::Matrix3Xd normal = nodal_normals(mesh);
  Eigen::Matrix3Xd g(3, mesh.node_count());
  for (Eigen::Index i = 0; i < g.cols(); ++i) {
    const Eigen::Vector3d x = mesh.nodes.col(i);
    g.col(i) = Eigen::Vector3d(std::cos(x(2)), x(0) * x(1), 1.0 + x(2));
  }
  const double along = (g.array() * normal.array()).colwise().sum().matrix().dot(area) /
                       (normal.array().square()).colwise().sum().matrix().dot(area);
  g -= along * normal;
  Eigen::Matrix3Xd density = g + 2.5 * normal;
  auto force_and_torque = [&](const Eigen::Matrix3Xd& f) {
    Eigen::Matrix<double, 6, 1> r = Eigen::Matrix<double, 6, 1>::Zero();
    for (Eigen::Index i = 0; i < f.cols(); ++i) {
      r.head<3>() += area(i) * f.col(i);
      r.tail<3>() += area(i) * mesh.nodes.col(i).cross(f.col(i));
    }
    return r;
  };
  const Eigen::Matrix<double, 6, 1> before = force_and_torque(density);
  EXPECT_NEAR(remove_uniform_pressure(normal_integrals(mesh), area, density), 2.5, 1e-12);
  EXPECT_LT((density - g).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((force_and_torque(density) - before).norm(), 1e-12);
}

// What the removal takes away is a discretisation error: the exact single layer of the normal is
// zero, the discrete one of the nodal normals falls at second order in the mesh size once the mesh
// resolves the shape (area-weighted rms of S n_i at levels 1-5, measured: 4.7e-3, 1.4e-3, 5.7e-4,
// 1.07e-4, 2.36e-5, orders 1.7, 1.3, 2.4, 2.2; pre-asymptotic below level 3, so 3-5 are checked).
TEST(UniformPressure, SingleLayerOfTheNodalNormalsVanishesAtSecondOrder) {
  double previous = 0.0;
  for (int level = 3; level <= 5; ++level) {
    const SurfaceMesh mesh = deformed_spheroid(level);
    SingleLayerOperator op(mesh);
    Eigen::Matrix3Xd velocity;
    op.apply_self(mesh.nodes, nodal_normals(mesh), velocity);
    const Eigen::VectorXd area = nodal_areas(mesh);
    const double rms = std::sqrt(velocity.colwise().squaredNorm().dot(area) / area.sum());
    std::printf("level %d: rms |S n| = %.3e\n", level, rms);
    if (level > 3) {
      EXPECT_GT(std::log2(previous / rms), 1.8) << "level " << level;
    }
    previous = rms;
  }
}

}  // namespace
}  // namespace capsflow
