#pragma once
// Nodal surface integrals of the piecewise-linear hat functions phi_j, taken with the single
// layer's own surface quadrature (SingleLayerOperator::surface_points: Radon's 7 points, exact for
// these degree-2 integrands on flat elements, on the sphere itself for curved ones):
//   A_j = int phi_j dS,   m_j = int phi_j (x - x_ref) dS,   c_j = int phi_j n dS,
// so that a nodal traction f has force sum_j A_j f_j and torque sum_j m_j x f_j about x_ref
// (RigidBody and the matrix-free mobility share them).
#include "stokes/single_layer.hpp"

namespace capsflow {

struct SurfaceMoments {
  Eigen::VectorXd nodal_area;     // A_j
  Eigen::Matrix3Xd first_moment;  // m_j
  Eigen::Matrix3Xd area_vector;   // c_j
  double total_area = 0.0;

  // a_eff = sqrt(area / 4 pi), the radius of the sphere of the same area.
  double equivalent_radius() const;
  // alpha = 1 / (6 pi a_eff) of the null-space deflation K = S + alpha n c^T (rigid_body.hpp): the
  // added eigenvalue then has the scale of S's own.
  double deflation_coefficient() const;
};

SurfaceMoments surface_moments(const SingleLayerOperator& single_layer,
                               const Eigen::Matrix3Xd& nodes, const Vec3& reference_point);

}  // namespace capsflow
