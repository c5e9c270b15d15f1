#include "membrane/tether_springs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "membrane/band_weights.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "tests/membrane/membrane_test_support.hpp"

namespace capsflow {
namespace {

struct TetheredCapsule {
  SurfaceMesh ref = prolate_spheroid(3, 3.0, Axis::z);
  SpheroidAxes axes = spheroid_axes(3.0);
  Vec3 centre{0.1, -0.2, 0.05};
  double radius = 0.25;
  TetherSprings springs{ref, centre, radius, Axis::z, axes.major, {100.0, 0.5}};
};

Eigen::Quaterniond some_rotation(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3(0.2, -1.0, 0.7).normalized()));
}

TEST(TetherSprings, BandAnchorsAndRestLengthsFollowTheReference) {
  const TetheredCapsule s;
  const Eigen::VectorXd area = nodal_areas(s.ref);
  ASSERT_FALSE(s.springs.attached_nodes().empty());
  int band = 0;
  for (Eigen::Index i = 0; i < s.ref.node_count(); ++i)
    if (std::abs(s.ref.nodes(2, i) - s.centre.z()) <= 0.5 * s.axes.major) ++band;
  EXPECT_EQ(static_cast<int>(s.springs.attached_nodes().size()), band);
  for (std::size_t j = 0; j < s.springs.attached_nodes().size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const int i = s.springs.attached_nodes()[j];
    const Vec3 b = s.springs.body_anchors().col(jj);
    EXPECT_NEAR(b.norm(), s.radius, 1e-14);
    EXPECT_NEAR(s.springs.rest_lengths()[jj], (s.ref.nodes.col(i) - s.centre - b).norm(), 1e-14);
    EXPECT_NEAR(s.springs.stiffness_times_area()[jj], 100.0 * area[i], 1e-12);
  }
  EXPECT_NEAR(s.springs.energy(s.ref.nodes, s.centre, Eigen::Quaterniond::Identity()), 0.0, 1e-28);
}

// The node rule's membership must not depend on round-off: icosphere-derived spheroids put 8
// nodes exactly on |xi| = 0.5 a1 at every level, whose computed |xi| lands 1e-16 outside for the
// long axis along x or y and on the edge along z. They are inside (docs/model.md §3: <=) for every
// axis, for a centre moved by 1e-15 either way, and for the mesh turned 90 degrees about its
// axis; the band is mirror symmetric.
TEST(TetherSprings, EdgeNodesAreInsideWhateverTheAxisAndTheRoundOff) {
  const SpheroidAxes axes = spheroid_axes(3.0);
  for (int level = 1; level <= 4; ++level) {
    const SurfaceMesh z_mesh = prolate_spheroid(level, 3.0, Axis::z);
    int strictly_inside = 0, on_edge = 0;
    for (Eigen::Index i = 0; i < z_mesh.node_count(); ++i) {
      const double gap = std::abs(z_mesh.nodes(2, i)) - 0.5 * axes.major;
      if (gap < -1e-12) ++strictly_inside;
      if (std::abs(gap) <= 1e-12) ++on_edge;
    }
    ASSERT_EQ(on_edge, 8) << "level " << level;
    const auto attached = [&](const SurfaceMesh& mesh, Axis axis, const Vec3& centre) {
      const TetherSprings springs{mesh, centre, 0.25, axis, axes.major, {100.0, 0.5}};
      return springs.attached_nodes();
    };
    for (Axis axis : {Axis::x, Axis::y, Axis::z}) {
      const SurfaceMesh mesh = prolate_spheroid(level, 3.0, axis);
      const int a = static_cast<int>(axis);
      for (double shift : {0.0, 1e-15, -1e-15}) {
        Vec3 centre = Vec3::Zero();
        centre[a] = shift;
        const std::vector<int> nodes = attached(mesh, axis, centre);
        EXPECT_EQ(static_cast<int>(nodes.size()), strictly_inside + on_edge)
            << "level " << level << ", axis " << a << ", shift " << shift;
      }
      SurfaceMesh turned = mesh;  // 90 degrees about the long axis
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      turned.nodes.row(b) = -mesh.nodes.row(c);
      turned.nodes.row(c) = mesh.nodes.row(b);
      EXPECT_EQ(static_cast<int>(attached(turned, axis, Vec3::Zero()).size()),
                strictly_inside + on_edge)
          << "turned mesh, level " << level << ", axis " << a;
      std::vector<double> xi;
      for (int i : attached(mesh, axis, Vec3::Zero())) xi.push_back(mesh.nodes(a, i));
      std::sort(xi.begin(), xi.end());
      for (std::size_t k = 0; k < xi.size(); ++k)
        EXPECT_NEAR(xi[k], -xi[xi.size() - 1 - k], 1e-14) << "level " << level << ", axis " << a;
    }
  }
}

// capsule.spring_band_edge = "clipped": every node whose hat function reaches into the band is
// attached with ks times its part of the band (membrane/band_weights.hpp), nodes just outside
// included, and the total stiffness is ks times the band's area.
TEST(TetherSprings, ClippedBandWeighsEachNodeByItsPartOfTheBand) {
  const TetheredCapsule s;
  const TetherSprings clipped{s.ref, s.centre, s.radius, Axis::z, s.axes.major, {100.0, 0.5, true}};
  const Eigen::VectorXd weights = band_nodal_weights(s.ref, s.centre, Axis::z, 0.5 * s.axes.major);
  int outside = 0;
  for (std::size_t j = 0; j < clipped.attached_nodes().size(); ++j) {
    const int i = clipped.attached_nodes()[j];
    EXPECT_NEAR(clipped.stiffness_times_area()[static_cast<Eigen::Index>(j)], 100.0 * weights[i],
                1e-12);
    outside += std::abs(s.ref.nodes(2, i) - s.centre.z()) > 0.5 * s.axes.major;
  }
  EXPECT_GT(outside, 0);
  EXPECT_GT(clipped.attached_nodes().size(), s.springs.attached_nodes().size());
  EXPECT_NEAR(clipped.stiffness_times_area().sum(), 100.0 * weights.sum(), 1e-10);
  EXPECT_NEAR(clipped.energy(s.ref.nodes, s.centre, Eigen::Quaterniond::Identity()), 0.0, 1e-28);
}

// capsule.spring_band_taper: ks A_i s(|xi|), s the cosine ramp across the edge; nodes past the
// ramp carry nothing, nodes inside its start carry their whole area, and a taper wider than twice
// the band or combined with the clipped edge is refused.
TEST(TetherSprings, TaperedBandRampsTheStiffnessAcrossTheEdge) {
  const TetheredCapsule s;
  const double a1 = s.axes.major;
  const TetherSprings tapered{s.ref, s.centre, s.radius, Axis::z, a1, {100.0, 0.5, false, 0.4}};
  const Eigen::VectorXd area = nodal_areas(s.ref);
  int ramp = 0;
  for (std::size_t j = 0; j < tapered.attached_nodes().size(); ++j) {
    const int i = tapered.attached_nodes()[j];
    const double xi = std::abs(s.ref.nodes(2, i) - s.centre.z()) / a1;
    const double expected =
        xi <= 0.3 ? 1.0 : 0.5 * (1.0 + std::cos(std::numbers::pi * (xi - 0.3) / 0.4));
    EXPECT_LT(xi, 0.7);
    EXPECT_NEAR(tapered.stiffness_times_area()[static_cast<Eigen::Index>(j)],
                100.0 * expected * area[i], 1e-12);
    ramp += xi > 0.3;
  }
  EXPECT_GT(ramp, 10);
  EXPECT_THROW((TetherSprings{s.ref, s.centre, s.radius, Axis::z, a1, {100.0, 0.5, false, 1.1}}),
               std::invalid_argument);
  EXPECT_THROW((TetherSprings{s.ref, s.centre, s.radius, Axis::z, a1, {100.0, 0.5, true, 0.2}}),
               std::invalid_argument);
}

// Node forces against -dE/dx, sphere force against -dE/dc and sphere torque against minus the
// derivative with respect to a small rotation exp(theta x) of the sphere (all central differences,
// fourth order, h = 1e-4): relative 1e-6 (the torque relative to |F_sphere| a_r where the centre
// anchor makes it vanish).
void expect_minus_energy_gradient(const TetherSprings& springs, const TetheredCapsule& s,
                                  const std::string& label) {
  const Eigen::Matrix3Xd x = testing::perturbed(s.ref.nodes, 0.03);
  const Vec3 c = s.centre + Vec3(0.02, 0.01, -0.03);
  const Eigen::Quaterniond q = some_rotation(0.1);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  Vec3 sphere_force, sphere_torque;
  springs.add_forces(x, c, q, f, sphere_force, sphere_torque);
  const Eigen::Matrix3Xd numeric = testing::numerical_forces(
      [&](const Eigen::Matrix3Xd& y) { return springs.energy(y, c, q); }, x);
  const double err = testing::relative_max_error(f, numeric);
  std::cout << "[table] fd_springs " << label << " " << err << "\n";
  EXPECT_LT(err, 1e-6) << label;
  const double h = 1e-4;
  Vec3 numeric_force, numeric_torque;
  for (int d = 0; d < 3; ++d) {
    auto at_shift = [&](double e) { return springs.energy(x, c + e * Vec3::Unit(d), q); };
    auto at_turn = [&](double e) {
      return springs.energy(x, c, Eigen::Quaterniond(Eigen::AngleAxisd(e, Vec3::Unit(d))) * q);
    };
    numeric_force[d] =
        -(at_shift(-2 * h) - 8 * at_shift(-h) + 8 * at_shift(h) - at_shift(2 * h)) / (12 * h);
    numeric_torque[d] =
        -(at_turn(-2 * h) - 8 * at_turn(-h) + 8 * at_turn(h) - at_turn(2 * h)) / (12 * h);
  }
  EXPECT_LT((sphere_force - numeric_force).norm(), 1e-6 * sphere_force.norm()) << label;
  EXPECT_LT((sphere_torque - numeric_torque).norm(),
            1e-6 * std::max(sphere_torque.norm(), s.radius * sphere_force.norm()))
      << label;
}

TEST(TetherSprings, ForcesAndSphereLoadAreMinusTheEnergyGradient) {
  const TetheredCapsule s;
  expect_minus_energy_gradient(s.springs, s, "radial/surface/area");
}

// Every spring law, anchor and weight (membrane/tether_parameters.hpp), on the band and below a
// plane: the same finite-difference check, a force-free reference and an energy that a rigid motion
// of membrane and sphere together leaves unchanged (relative 1e-12).
TEST(TetherSprings, EveryLawAnchorAndWeightIsConsistent) {
  const TetheredCapsule s;
  const Eigen::Quaterniond q = some_rotation(0.9);
  const Mat3 r = q.toRotationMatrix();
  const Vec3 shift(2.0, -1.0, 4.0);
  for (TetherLaw law : {TetherLaw::radial, TetherLaw::displacement})
    for (TetherAnchor anchor : {TetherAnchor::surface, TetherAnchor::centre})
      for (TetherWeight weight : {TetherWeight::area, TetherWeight::node})
        for (TetherRegion region : {TetherRegion::band, TetherRegion::below_plane}) {
          TetherParameters p{100.0, 0.5};
          p.law = law, p.anchor = anchor, p.weight = weight, p.region = region;
          p.cut_height = -0.3;
          const TetherSprings springs{s.ref, s.centre, s.radius, Axis::z, s.axes.major, p};
          const std::string label =
              std::string(law == TetherLaw::radial ? "radial/" : "displacement/") +
              (anchor == TetherAnchor::surface ? "surface/" : "centre/") +
              (weight == TetherWeight::area ? "area/" : "node/") +
              (region == TetherRegion::band ? "band" : "below_plane");
          expect_minus_energy_gradient(springs, s, label);
          const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
          Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, s.ref.node_count());
          Vec3 sf, st;
          springs.add_forces(s.ref.nodes, s.centre, identity, f, sf, st);
          EXPECT_NEAR(springs.energy(s.ref.nodes, s.centre, identity), 0.0, 1e-26) << label;
          EXPECT_LT(f.cwiseAbs().maxCoeff() + sf.norm() + st.norm(), 1e-12) << label;
          const Eigen::Matrix3Xd x = testing::perturbed(s.ref.nodes, 0.03);
          const Vec3 c = s.centre + Vec3(0.02, 0.01, -0.03);
          const Eigen::Quaterniond q0 = some_rotation(0.1);
          const double e0 = springs.energy(x, c, q0);
          const double e1 = springs.energy((r * x).colwise() + shift, r * c + shift, q * q0);
          EXPECT_GT(e0, 0.0) << label;
          EXPECT_NEAR(e1, e0, 1e-12 * e0) << label;
        }
}

// The displacement law ties node i to c + R (X_i - C) whatever the anchor: "centre" and
// "surface" give the same energy and forces to round-off (relative 1e-13).
TEST(TetherSprings, TheAnchorCancelsInTheDisplacementLaw) {
  const TetheredCapsule s;
  TetherParameters p{100.0, 0.5};
  p.law = TetherLaw::displacement;
  const TetherSprings surface{s.ref, s.centre, s.radius, Axis::z, s.axes.major, p};
  p.anchor = TetherAnchor::centre;
  const TetherSprings centre{s.ref, s.centre, s.radius, Axis::z, s.axes.major, p};
  const Eigen::Matrix3Xd x = testing::perturbed(s.ref.nodes, 0.03);
  const Vec3 c = s.centre + Vec3(0.02, 0.01, -0.03);
  const Eigen::Quaterniond q = some_rotation(0.4);
  const double e = surface.energy(x, c, q);
  EXPECT_NEAR(centre.energy(x, c, q), e, 1e-13 * e);
  Eigen::Matrix3Xd f0 = Eigen::Matrix3Xd::Zero(3, x.cols()), f1 = f0;
  Vec3 sf0, st0, sf1, st1;
  surface.add_forces(x, c, q, f0, sf0, st0);
  centre.add_forces(x, c, q, f1, sf1, st1);
  EXPECT_LT((f1 - f0).cwiseAbs().maxCoeff(), 1e-13 * f0.cwiseAbs().maxCoeff());
  EXPECT_LT((sf1 - sf0).norm() + (st1 - st0).norm(), 1e-13 * (sf0.norm() + st0.norm()));
}

// The point of the displacement law: a sphere slid by eps along the long axis past a ring of
// springs (spring_band = 0: the nodes at xi = 0, whose springs are normal to the axis) meets a
// restoring force linear in eps, ratio 2 between eps and eps / 2 (within 1e-9), where the radial
// springs stretch by eps^2 / (2 l0): node forces of second order (ratio 4) and, the ring being
// symmetric, an axial resultant on the sphere of third order (ratio 8; both within 1 %). On the
// default band (|xi| <= 0.5 a1) the radial springs lean along the axis and resist sliding at first
// order too, with the stiffness ks sum A_i (e . e_i)^2 printed as a fraction of ks sum A_i.
TEST(TetherSprings, OnlyTheDisplacementLawResistsSlidingPastARingAtFirstOrder) {
  const SurfaceMesh ref = prolate_spheroid(3, 3.0, Axis::x);
  const double a1 = spheroid_axes(3.0).major, radius = 0.25;
  struct Response {
    double axial, node;
  };
  const auto slide = [&](const TetherSprings& springs, double eps) {
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, ref.node_count());
    Vec3 sf, st;
    springs.add_forces(ref.nodes, eps * Vec3::UnitX(), Eigen::Quaterniond::Identity(), f, sf, st);
    return Response{-sf.x(), f.colwise().norm().maxCoeff()};
  };
  const double eps = 1e-3;
  for (TetherAnchor anchor : {TetherAnchor::surface, TetherAnchor::centre}) {
    for (TetherLaw law : {TetherLaw::radial, TetherLaw::displacement}) {
      if (law == TetherLaw::displacement && anchor == TetherAnchor::centre) continue;
      TetherParameters p{100.0, 0.0};
      p.law = law, p.anchor = anchor;
      const TetherSprings ring{ref, Vec3::Zero(), radius, Axis::x, a1, p};
      const Response full = slide(ring, eps), half = slide(ring, 0.5 * eps);
      const double axial_ratio = full.axial / half.axial, node_ratio = full.node / half.node;
      std::cout << "[table] slide_ring " << (law == TetherLaw::radial ? "radial" : "displacement")
                << "/" << (anchor == TetherAnchor::surface ? "surface" : "centre")
                << " axial_ratio " << axial_ratio << " node_ratio " << node_ratio << "\n";
      EXPECT_GT(full.axial, 0.0);
      if (law == TetherLaw::displacement) {
        EXPECT_NEAR(axial_ratio, 2.0, 2e-9);
        EXPECT_NEAR(node_ratio, 2.0, 2e-9);
        EXPECT_NEAR(full.axial, eps * ring.stiffness_times_area().sum(), 1e-12 * full.axial);
      } else {
        EXPECT_NEAR(axial_ratio, 8.0, 0.08);
        EXPECT_NEAR(node_ratio, 4.0, 0.04);
      }
    }
  }
  const TetherSprings band{ref, Vec3::Zero(), radius, Axis::x, a1, {100.0, 0.5}};
  const Response full = slide(band, eps), half = slide(band, 0.5 * eps);
  const double fraction = full.axial / (eps * band.stiffness_times_area().sum());
  std::cout << "[table] slide_band radial axial_ratio " << full.axial / half.axial
            << " stiffness_fraction " << fraction << "\n";
  EXPECT_NEAR(full.axial / half.axial, 2.0, 0.01);
  EXPECT_GT(fraction, 0.05);
  EXPECT_LT(fraction, 1.0);
}

// Action and reaction: node forces plus the sphere force vanish, and so do their torques about
// the origin (relative 1e-12 of the summed magnitudes).
TEST(TetherSprings, NodesAndSphereBalanceForceAndTorque) {
  const TetheredCapsule s;
  const Eigen::Matrix3Xd x = testing::perturbed(s.ref.nodes, 0.05);
  const Vec3 c = s.centre + Vec3(0.05, -0.02, 0.01);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  Vec3 sphere_force, sphere_torque;
  s.springs.add_forces(x, c, some_rotation(0.3), f, sphere_force, sphere_torque);
  Vec3 torque = c.cross(sphere_force) + sphere_torque;
  double scale = 0.0, torque_scale = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    torque += x.col(i).cross(f.col(i));
    scale += f.col(i).norm();
    torque_scale += x.col(i).norm() * f.col(i).norm();
  }
  EXPECT_LT((f.rowwise().sum() + sphere_force).norm(), 1e-12 * scale);
  EXPECT_LT(torque.norm(), 1e-12 * torque_scale);
}

// Moving sphere and membrane together rigidly (rotation Q about the origin, then a shift) gives
// no force from the reference and co-rotated forces from a deformed state.
TEST(TetherSprings, RigidMotionOfSphereAndMembraneGivesNoForce) {
  const TetheredCapsule s;
  const Eigen::Quaterniond q = some_rotation(0.9);
  const Mat3 r = q.toRotationMatrix();
  const Vec3 shift(2.0, -1.0, 4.0);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, s.ref.node_count());
  Vec3 sf, st;
  s.springs.add_forces((r * s.ref.nodes).colwise() + shift, r * s.centre + shift, q, f, sf, st);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(sf.norm() + st.norm(), 1e-12);
  const Eigen::Matrix3Xd x = testing::perturbed(s.ref.nodes, 0.02);
  Eigen::Matrix3Xd f0 = Eigen::Matrix3Xd::Zero(3, x.cols()), f1 = f0;
  Vec3 sf0, st0, sf1, st1;
  s.springs.add_forces(x, s.centre, Eigen::Quaterniond::Identity(), f0, sf0, st0);
  s.springs.add_forces((r * x).colwise() + shift, r * s.centre + shift, q, f1, sf1, st1);
  EXPECT_LT((f1 - r * f0).cwiseAbs().maxCoeff(), 1e-12 * f0.cwiseAbs().maxCoeff());
  EXPECT_LT((sf1 - r * sf0).norm(), 1e-12 * sf0.norm());
  EXPECT_LT((st1 - r * st0).norm(), 1e-12 * st0.norm());
}

TEST(TetherSprings, InvalidInputThrows) {
  const SurfaceMesh ref = icosphere(2);
  EXPECT_THROW(TetherSprings(ref, Vec3::Zero(), 0.25, Axis::z, 1.0, {-1.0}), std::invalid_argument);
  EXPECT_THROW(TetherSprings(ref, Vec3::Zero(), 0.0, Axis::z, 1.0, {1.0}), std::invalid_argument);
  EXPECT_THROW(TetherSprings(ref, Vec3::Zero(), 2.0, Axis::z, 1.0, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace capsflow
