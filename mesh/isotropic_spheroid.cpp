#include "mesh/isotropic_spheroid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/delaunay_flips.hpp"
#include "mesh/icosphere.hpp"

namespace capsflow {
namespace {

constexpr double kPi = std::numbers::pi;
// Intervals of the meridian's arc-length table (trapezoid rule, error ~1e-8 of its length).
constexpr int kArcTableIntervals = 8192;

struct Profile {
  double major, minor;
  // Polar angle t in [0, pi]: axial coordinate major cos t, radius minor sin t.
  double speed(double t) const { return std::hypot(major * std::sin(t), minor * std::cos(t)); }
};

// Arc length from the pole t = 0 at the polar angles i pi / kArcTableIntervals.
std::vector<double> arc_table(const Profile& p) {
  std::vector<double> arc(kArcTableIntervals + 1, 0.0);
  const double dt = kPi / kArcTableIntervals;
  for (int i = 1; i <= kArcTableIntervals; ++i)
    arc[i] = arc[i - 1] + 0.5 * dt * (p.speed((i - 1) * dt) + p.speed(i * dt));
  return arc;
}

// The polar angle at arc length s from the pole t = 0 (linear in the table).
double polar_angle_at(const std::vector<double>& arc, double s) {
  const auto it = std::lower_bound(arc.begin(), arc.end(), s);
  const int i = std::clamp(static_cast<int>(it - arc.begin()), 1, kArcTableIntervals);
  const double w = std::clamp((s - arc[i - 1]) / (arc[i] - arc[i - 1]), 0.0, 1.0);
  return (i - 1 + w) * kPi / kArcTableIntervals;
}

// Arc lengths of the rings between the poles, about `spacing` apart. With 0 < gap < 1 the circles
// at axial coordinate +-gap a1 (arc length s_gap from either pole) lie midway between two rings.
std::vector<double> ring_arcs(const std::vector<double>& arc, double spacing, double gap) {
  const double total = arc.back();
  std::vector<double> s;
  if (!(gap > 0.0 && gap < 1.0)) {
    const int intervals = std::max(2, static_cast<int>(std::lround(total / spacing)));
    for (int k = 1; k < intervals; ++k) s.push_back(total * k / intervals);
    return s;
  }
  const double x = std::acos(gap) / kPi * kArcTableIntervals;  // table position of the gap
  const int i = std::min(static_cast<int>(x), kArcTableIntervals - 1);
  const double s_gap = arc[i] + (x - i) * (arc[i + 1] - arc[i]);
  const int cap = std::max(1, static_cast<int>(std::lround(s_gap / spacing - 0.5)));
  const double cap_spacing = s_gap / (cap + 0.5);
  const double middle = total - 2.0 * s_gap;
  const int inner = std::max(1, static_cast<int>(std::lround(middle / spacing)));
  for (int j = 1; j <= cap; ++j) s.push_back(j * cap_spacing);
  for (int j = 0; j < inner; ++j) s.push_back(s_gap + (j + 0.5) * middle / inner);
  for (int j = cap; j >= 1; --j) s.push_back(total - j * cap_spacing);
  return s;
}

double spheroid_area(const Profile& p) {
  if (p.major == p.minor) return 4.0 * kPi * p.minor * p.minor;
  const double e = std::sqrt(1.0 - p.minor * p.minor / (p.major * p.major));
  return 2.0 * kPi * p.minor * p.minor * (1.0 + p.major / (p.minor * e) * std::asin(e));
}

struct Ring {
  int first, count;
  double turn;  // azimuth of node i: 2 pi (i + turn) / count
};

// Joins ring a to ring b by walking both in azimuth: each step advances the ring whose next node
// comes first, emitting one triangle.
void join_rings(const Ring& a, const Ring& b, std::vector<Eigen::Vector3i>& triangles) {
  const auto angle = [](const Ring& r, int i) { return (i + r.turn) / r.count; };
  // A pole (count 1) stays put while the other ring fans around it.
  const int steps_a = a.count > 1 ? a.count : 0, steps_b = b.count > 1 ? b.count : 0;
  int i = 0, j = 0;
  while (i < steps_a || j < steps_b) {
    const int ai = a.first + i % a.count, bj = b.first + j % b.count;
    const bool advance_a = j == steps_b || (i < steps_a && angle(a, i + 1) < angle(b, j + 1));
    if (advance_a) {
      triangles.emplace_back(ai, a.first + (i + 1) % a.count, bj);
      ++i;
    } else {
      triangles.emplace_back(ai, bj, b.first + (j + 1) % b.count);
      ++j;
    }
  }
}

}  // namespace

SurfaceMesh isotropic_prolate_spheroid(int level, double aspect, Axis axis, double ring_gap) {
  if (level < 0 || level > 8)
    throw std::invalid_argument("isotropic_prolate_spheroid: level must be in [0, 8], got " +
                                std::to_string(level));
  if (!(aspect >= 1.0 && std::isfinite(aspect)))
    throw std::invalid_argument("isotropic_prolate_spheroid: aspect must be >= 1");
  const SpheroidAxes axes = spheroid_axes(aspect);
  const Profile profile{axes.major, axes.minor};
  // An equilateral mesh of spacing h holds sqrt(3) / 2 h^2 of area per node.
  const double target_nodes = 10.0 * std::pow(4.0, level) + 2.0;
  const double h = std::sqrt(2.0 * spheroid_area(profile) / (std::sqrt(3.0) * target_nodes));
  const std::vector<double> arc = arc_table(profile);
  const std::vector<double> rings = ring_arcs(arc, h * std::sqrt(3.0) / 2.0, ring_gap);

  std::vector<Vec3> points;  // (axial, r cos phi, r sin phi)
  std::vector<Ring> layout;
  points.emplace_back(profile.major, 0.0, 0.0);
  layout.push_back({0, 1, 0.0});
  for (std::size_t k = 1; k <= rings.size(); ++k) {
    const double t = polar_angle_at(arc, rings[k - 1]);
    const double r = profile.minor * std::sin(t);
    const double axial = profile.major * std::cos(t);
    const int count = std::max(3, static_cast<int>(std::lround(2.0 * kPi * r / h)));
    const Ring ring{static_cast<int>(points.size()), count, k % 2 == 1 ? 0.5 : 0.0};
    for (int i = 0; i < count; ++i) {
      const double phi = 2.0 * kPi * (i + ring.turn) / count;
      points.emplace_back(axial, r * std::cos(phi), r * std::sin(phi));
    }
    layout.push_back(ring);
  }
  layout.push_back({static_cast<int>(points.size()), 1, 0.0});
  points.emplace_back(-profile.major, 0.0, 0.0);

  std::vector<Eigen::Vector3i> triangles;
  for (std::size_t k = 0; k + 1 < layout.size(); ++k)
    join_rings(layout[k], layout[k + 1], triangles);

  SurfaceMesh mesh;
  const int a = static_cast<int>(axis);
  mesh.nodes.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    mesh.nodes(a, i) = points[i].x();
    mesh.nodes((a + 1) % 3, i) = points[i].y();
    mesh.nodes((a + 2) % 3, i) = points[i].z();
  }
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t j = 0; j < triangles.size(); ++j) {
    Eigen::Vector3i t = triangles[j];
    const Vec3 x0 = mesh.nodes.col(t[0]), x1 = mesh.nodes.col(t[1]), x2 = mesh.nodes.col(t[2]);
    // The spheroid is convex about the origin: the outward normal points away from it.
    if ((x1 - x0).cross(x2 - x0).dot(x0 + x1 + x2) < 0.0) std::swap(t[1], t[2]);
    mesh.triangles.col(j) = t;
  }
  make_delaunay_by_flips(mesh);
  return mesh;
}

}  // namespace capsflow
