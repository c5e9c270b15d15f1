#include "membrane/tether_springs.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "membrane/tether_layout.hpp"

namespace capsflow {

TetherSprings::TetherSprings(const SurfaceMesh& reference, const Vec3& sphere_centre,
                             double sphere_radius, Axis major_axis, double major_semi_axis,
                             TetherParameters params)
    : law_(params.law) {
  if (!(std::isfinite(params.stiffness) && params.stiffness >= 0.0))
    throw std::invalid_argument("spring stiffness must be finite and >= 0, got " +
                                std::to_string(params.stiffness));
  if (!(sphere_radius > 0.0)) throw std::invalid_argument("sphere radius must be > 0");
  if (!(major_semi_axis > 0.0)) throw std::invalid_argument("major semi-axis must be > 0");
  const Eigen::VectorXd weights =
      tether_weights(reference, sphere_centre, major_axis, major_semi_axis, params);
  std::vector<Vec3> anchors;
  std::vector<double> rest, ks_area;
  for (Eigen::Index i = 0; i < reference.node_count(); ++i) {
    if (!(weights[i] > 0.0)) continue;
    const Vec3 r = reference.nodes.col(i) - sphere_centre;
    const double dist = r.norm();
    if (!(dist > sphere_radius))
      throw std::invalid_argument("reference node " + std::to_string(i) +
                                  " of the tethered set lies inside the sphere");
    nodes_.push_back(static_cast<int>(i));
    if (params.law == TetherLaw::displacement) {
      anchors.push_back(r);
      rest.push_back(0.0);
    } else if (params.anchor == TetherAnchor::centre) {
      anchors.push_back(Vec3::Zero());
      rest.push_back(dist);
    } else {
      anchors.push_back(sphere_radius / dist * r);
      rest.push_back(dist - sphere_radius);
    }
    ks_area.push_back(params.stiffness * weights[i]);
  }
  const auto count = static_cast<Eigen::Index>(nodes_.size());
  anchors_.resize(3, count);
  rest_length_.resize(count);
  ks_area_.resize(count);
  for (Eigen::Index j = 0; j < count; ++j) {
    anchors_.col(j) = anchors[j];
    rest_length_[j] = rest[j];
    ks_area_[j] = ks_area[j];
  }
}

double TetherSprings::energy(const Eigen::Matrix3Xd& nodes, const Vec3& sphere_centre,
                             const Eigen::Quaterniond& sphere_orientation) const {
  const Mat3 rotation = sphere_orientation.normalized().toRotationMatrix();
  double e = 0.0;
  for (std::size_t j = 0; j < nodes_.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const Vec3 d = nodes.col(nodes_[j]) - (sphere_centre + rotation * anchors_.col(jj));
    if (law_ == TetherLaw::displacement) {
      e += 0.5 * ks_area_[jj] * d.squaredNorm();
    } else {
      const double stretch = d.norm() - rest_length_[jj];
      e += 0.5 * ks_area_[jj] * stretch * stretch;
    }
  }
  return e;
}

void TetherSprings::add_forces(const Eigen::Matrix3Xd& nodes, const Vec3& sphere_centre,
                               const Eigen::Quaterniond& orientation, Eigen::Matrix3Xd& node_forces,
                               Vec3& sphere_force, Vec3& sphere_torque) const {
  const Mat3 rotation = orientation.normalized().toRotationMatrix();
  sphere_force.setZero();
  sphere_torque.setZero();
  for (std::size_t j = 0; j < nodes_.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const Vec3 arm = rotation * anchors_.col(jj);
    const Vec3 d = nodes.col(nodes_[j]) - (sphere_centre + arm);
    Vec3 f;
    if (law_ == TetherLaw::displacement) {
      f = -ks_area_[jj] * d;
    } else {
      const double l = d.norm();
      if (!(l > 0.0)) continue;  // node exactly on its anchor: no defined direction
      f = (-ks_area_[jj] * (l - rest_length_[jj]) / l) * d;
    }
    node_forces.col(nodes_[j]) += f;
    sphere_force -= f;
    sphere_torque -= arm.cross(f);
  }
}

}  // namespace capsflow
