#pragma once
// In-plane hyperelasticity of the membrane on flat linear triangles (docs/model.md §2).
//
// Element k with reference edges E_a = X_a - X_0 and current edges e_a = x_a - x_0 (a = 1, 2) has
// reference metric G_ab = E_a . E_b and current metric g_ab = e_a . e_b. The surface right
// Cauchy-Green tensor C = G^-1 g has invariants trace = G^ab g_ab = l1^2 + l2^2 and
// det = det g / det G = l1^2 l2^2. The discrete energy is
//   E = sum_k A0_k W(trace_k, det_k),        A0_k the reference area,
// and the nodal forces are its exact gradient, F = -dE/dx (the force the membrane exerts on the
// fluid at each node; Charrier, Shrivastava & Wu 1989 and Ramanujan & Pozrikidis 1998 use the
// same virtual-work form). With S = dW/dg = W_trace G^-1 + W_det det(g)/det(G) g^-1,
//   dE/de_a = 2 A0 S_ab e_b,   F_1 = -dE/de_1,  F_2 = -dE/de_2,  F_0 = -(F_1 + F_2),
// so the element forces sum to zero and, being functions of dot products only, carry no torque.
//
// The reference may be any triangulated surface (open patches included): closedness is not
// needed here. Shapes: nodes 3 x N, per-element outputs 2 x M.
#include <vector>

#include "membrane/constitutive_law.hpp"
#include "mesh/node_corners.hpp"
#include "mesh/surface_mesh.hpp"

namespace capsflow {

class InPlaneElasticity {
 public:
  // Throws std::invalid_argument for invalid law parameters, MeshError for a degenerate
  // reference triangle or an index out of range.
  InPlaneElasticity(const SurfaceMesh& reference, ConstitutiveLaw law);

  double energy(const Eigen::Matrix3Xd& nodes) const;
  // Accumulates -dE/dx into forces (3 x N, not cleared), in parallel over elements and then nodes;
  // bitwise the same for any thread count. Not thread-safe on one object (scratch below).
  void add_forces(const Eigen::Matrix3Xd& nodes, Eigen::Matrix3Xd& forces) const;

  // Principal stretches (l1 >= l2) of every element, 2 x M.
  void principal_stretches(const Eigen::Matrix3Xd& nodes, Eigen::Matrix2Xd& stretches) const;
  // Principal Cauchy tensions (force per current length) along the stretch directions, 2 x M:
  //   T1 = (1 / l2) dW/dl1 = 2 (l1 / l2) (W_trace + l2^2 W_det), and T2 likewise.
  void principal_tensions(const Eigen::Matrix3Xd& nodes, Eigen::Matrix2Xd& tensions) const;

  const ConstitutiveLaw& law() const { return law_; }
  const Eigen::VectorXd& reference_areas() const { return reference_area_; }

 private:
  struct Metric {
    double trace, det;     // invariants of C
    double g11, g12, g22;  // current metric
  };
  Metric metric(const Eigen::Matrix3Xd& nodes, Eigen::Index k) const;

  ConstitutiveLaw law_;
  Eigen::Matrix3Xi triangles_;
  // Per element: G^11, G^12, G^22 (inverse reference metric) and 1 / det G.
  Eigen::Matrix4Xd inverse_metric_;
  Eigen::VectorXd reference_area_;
  NodeCorners corners_;
  mutable Eigen::Matrix3Xd corner_forces_;  // per corner 3 t + c, scratch of add_forces
};

}  // namespace capsflow
