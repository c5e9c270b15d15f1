#pragma once
// Linear springs from membrane nodes to anchors on the rigid sphere (docs/model.md §3). Node i of
// the attached set (membrane/tether_layout.hpp) is tied to its anchor
//   p_i = c + R(q) b_i   (b_i a body-frame point of the sphere, rotated by the orientation q),
// with stiffness k_i = ks W_i (ks force per area per length, 100/Bo in the paper's runs; W_i the
// node's reference nodal area A_i or its share of it, tether_layout.hpp). The body frame is the
// reference frame (orientation identity, centre C), and the anchor is the radial projection of
// the reference node onto the reference sphere, b_i = a_r (X_i - C) / |X_i - C| (anchor surface),
// or the centre, b_i = 0 (anchor centre).
//
// Law radial: E = sum_i (k_i / 2)(l_i - l0_i)^2, l_i = |x_i - p_i|, l0_i = |X_i - C - b_i|, so
//   F_i = -dE/dx_i = -k_i (l_i - l0_i) e_i,  e_i = (x_i - p_i) / l_i,
// and -F_i acts on the sphere at p_i:
//   F_sphere = -dE/dc = -sum F_i,   T_sphere = sum (p_i - c) x (-F_i)   (about the centre c),
// T_sphere being minus the derivative of E with respect to an infinitesimal rotation of the
// sphere. It resists stretching at first order; a displacement t_i of node i across e_i changes l_i
// only by |t_i|^2 / (2 l_i). With the anchor at the centre the springs exert no torque.
//
// Law displacement: a zero-length spring from the reference offset X_i - P_i (P_i = C + b_i, the
// reference anchor), carried with the sphere:
//   d_i = (x_i - p_i) - R (X_i - P_i) = x_i - c - R r_i,   r_i = X_i - C,
//   E = sum_i (k_i / 2) |d_i|^2.
// The anchor cancels (the node is tied to the body point c + R r_i, the reference node carried
// rigidly with the sphere), so the anchor option changes nothing under this law. Then
//   F_i = -dE/dx_i = -k_i d_i,   F_sphere = -dE/dc = sum k_i d_i = -sum F_i,
// and under an infinitesimal rotation R -> (I + [theta]x) R, d_i -> d_i - theta x R r_i, so
//   dE = -sum k_i d_i . (theta x R r_i) = -theta . sum k_i (R r_i) x d_i,
//   T_sphere = -dE/dtheta = sum (R r_i) x (-F_i):
// -F_i acts on the sphere at c + R r_i. The reference (x = X, c = C, R = I) has d_i = 0; a rigid
// motion Q, s of membrane and sphere together maps d_i to Q d_i and leaves E unchanged; and it
// resists every displacement, sliding included, at first order (stiffness k_i).
#include <vector>

#include "membrane/tether_parameters.hpp"
#include "mesh/axis.hpp"
#include "mesh/surface_mesh.hpp"

namespace capsflow {

class TetherSprings {
 public:
  // Throws std::invalid_argument for stiffness < 0, radius <= 0, major_semi_axis <= 0, the layout
  // errors of tether_weights (tether_layout.hpp), or a reference node inside the sphere or at its
  // centre.
  TetherSprings(const SurfaceMesh& reference, const Vec3& sphere_centre, double sphere_radius,
                Axis major_axis, double major_semi_axis, TetherParameters params);

  double energy(const Eigen::Matrix3Xd& nodes, const Vec3& sphere_centre,
                const Eigen::Quaterniond& sphere_orientation) const;
  // Accumulates the node forces -dE/dx into node_forces (3 x N) and OVERWRITES sphere_force and
  // sphere_torque (about sphere_centre) with the springs' force and torque on the sphere.
  void add_forces(const Eigen::Matrix3Xd& nodes, const Vec3& sphere_centre,
                  const Eigen::Quaterniond& orientation, Eigen::Matrix3Xd& node_forces,
                  Vec3& sphere_force, Vec3& sphere_torque) const;

  TetherLaw law() const { return law_; }
  const std::vector<int>& attached_nodes() const { return nodes_; }
  // The body-frame point each node is tied to: b_i (radial), r_i = X_i - C (displacement); 3 x
  // attached.
  const Eigen::Matrix3Xd& body_anchors() const { return anchors_; }
  const Eigen::VectorXd& rest_lengths() const { return rest_length_; }      // l0_i (radial), 0
  const Eigen::VectorXd& stiffness_times_area() const { return ks_area_; }  // k_i = ks W_i

 private:
  TetherLaw law_;
  std::vector<int> nodes_;
  Eigen::Matrix3Xd anchors_;
  Eigen::VectorXd rest_length_;
  Eigen::VectorXd ks_area_;
};

}  // namespace capsflow
