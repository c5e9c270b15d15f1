// Verification: polyhedral area and volume converge to the smooth surface's with order 2
// (chordal error O(h^2)) over icosphere levels 2-5.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/isotropic_spheroid.hpp"
#include "tests/support/convergence.hpp"

namespace capsflow {
namespace {

constexpr double kPi = std::numbers::pi;

// Prolate spheroid, semi-axes a > b: S = 2 pi b^2 (1 + a / (b e) asin e), e^2 = 1 - b^2 / a^2.
double prolate_area(double a, double b) {
  const double e = std::sqrt(1.0 - b * b / (a * a));
  return 2.0 * kPi * b * b * (1.0 + a / (b * e) * std::asin(e));
}

void expect_second_order(const std::vector<double>& errors) {
  for (double order : testing::observed_orders(errors)) {
    EXPECT_GT(order, 1.9);
    EXPECT_LT(order, 2.1);
  }
}

TEST(GeometryConvergence, SphereAreaAndVolumeAreSecondOrder) {
  std::vector<double> area_err, volume_err;
  for (int level = 2; level <= 5; ++level) {
    const SurfaceMesh mesh = icosphere(level, 1.5);
    area_err.push_back(std::abs(surface_area(mesh) / (4 * kPi * 2.25) - 1.0));
    volume_err.push_back(std::abs(enclosed_volume(mesh) / (4 * kPi * 3.375 / 3) - 1.0));
  }
  expect_second_order(area_err);
  expect_second_order(volume_err);
  EXPECT_LT(area_err.back(), 1e-3);
}

TEST(GeometryConvergence, SpheroidAreaAndVolumeAreSecondOrderTaylorParameterExact) {
  const SpheroidAxes axes = spheroid_axes(3.0);
  const double exact_taylor = (axes.major - axes.minor) / (axes.major + axes.minor);
  std::vector<double> area_err, volume_err, taylor_err;
  for (int level = 2; level <= 5; ++level) {
    const SurfaceMesh mesh = prolate_spheroid(level, 3.0, Axis::z);
    area_err.push_back(std::abs(surface_area(mesh) / prolate_area(axes.major, axes.minor) - 1.0));
    volume_err.push_back(std::abs(enclosed_volume(mesh) / (4 * kPi / 3) - 1.0));
    taylor_err.push_back(std::abs(taylor_parameter(mesh) - exact_taylor));
  }
  expect_second_order(area_err);
  expect_second_order(volume_err);
  // The icosphere's second moment is exactly isotropic (icosahedral symmetry), and stretching
  // maps it to diag(a1^2, a2^2, a2^2) times the same factor: D is exact up to round-off.
  for (double err : taylor_err) EXPECT_LT(err, 1e-12);
}

TEST(GeometryConvergence, IsotropicSpheroidAreaAndVolumeAreSecondOrderInTheNodeSpacing) {
  // The isotropic mesh's node count grows by about, not exactly, 4 per level, so the order is
  // taken against its spacing h ~ N^(-1/2).
  const SpheroidAxes axes = spheroid_axes(3.0);
  std::vector<double> area_err, volume_err, spacing;
  for (int level = 2; level <= 5; ++level) {
    const SurfaceMesh mesh = isotropic_prolate_spheroid(level, 3.0, Axis::x);
    area_err.push_back(std::abs(surface_area(mesh) / prolate_area(axes.major, axes.minor) - 1.0));
    volume_err.push_back(std::abs(enclosed_volume(mesh) / (4 * kPi / 3) - 1.0));
    spacing.push_back(1.0 / std::sqrt(static_cast<double>(mesh.node_count())));
  }
  for (std::size_t k = 0; k + 1 < spacing.size(); ++k) {
    const double log_h = std::log(spacing[k] / spacing[k + 1]);
    for (const auto* err : {&area_err, &volume_err}) {
      const double order = std::log((*err)[k] / (*err)[k + 1]) / log_h;
      EXPECT_GT(order, 1.85) << k;
      EXPECT_LT(order, 2.15) << k;
    }
  }
}

TEST(Geometry, VolumeCentreAndSecondMomentOfShiftedSphere) {
  const Vec3 centre(10.0, -3.0, 7.0);
  const SurfaceMesh mesh = icosphere(3, 2.0, centre);
  EXPECT_LT((volume_centre(mesh) - centre).norm(), 1e-12);
  // Uniform ball: M = V r^2 / 5 I; polyhedral error O(h^2) ~ 1e-2 at level 3.
  const Mat3 m = volume_second_moment(mesh);
  const double exact = enclosed_volume(mesh) * 4.0 / 5.0;
  EXPECT_NEAR(m(0, 0) / exact, 1.0, 1e-2);
  EXPECT_NEAR(m(0, 1) / exact, 0.0, 1e-12);
  EXPECT_LT(taylor_parameter(mesh), 1e-12);
}

TEST(Geometry, NodalAreasSumToSurfaceArea) {
  const SurfaceMesh mesh = prolate_spheroid(3, 2.0, Axis::y);
  EXPECT_NEAR(nodal_areas(mesh).sum(), surface_area(mesh), 1e-12 * surface_area(mesh));
}

}  // namespace
}  // namespace capsflow
