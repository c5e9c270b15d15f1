#pragma once
// Helfrich bending on flat triangles (Helfrich 1973; docs/model.md §2):
//   W_b = (Eb/2) int (2H - c0)^2 dS,   H = (k1 + k2)/2 > 0 on a sphere with outward normals.
//
// Discretisation (a cotangent / "mean-curvature-vector" scheme, Meyer et al. 2003, with the
// barycentric nodal area; the energy form of Guckenberger et al. 2016, CPC 207, method A family):
//   k_i = dA/dx_i = sum_{t ∋ i} (1/2) n_t x e_t,i   (the cotangent formula, = 2 H_i n_i A_i)
//   N_i = sum_{t ∋ i} area vector of t,  n_i = N_i / |N_i|,   A_i = sum_{t ∋ i} A_t / 3,
//   2H_i = (k_i . n_i) / A_i,
//   E_b = sum_i (Eb/2) A_i (2H_i - c0_i)^2.
// The nodal forces are the exact gradient F = -dE_b/dx, derived by hand (helfrich_bending.cpp):
// no adjacency beyond the triangle list is needed, every triangle contributes to its 3 nodes.
// Because E_b is a sum of squares of (2H_i - c0_i), the reference shape with c0_i = its own
// discrete 2H_i (SpontaneousCurvature::reference) is force-free to round-off.
// In the continuum, with c0 = 0, the force density on the fluid is
//   f = -delta W_b / delta x = 2 Eb (Delta_s H + 2 H (H^2 - K)) n   (n outward),
// and the discrete F_i / A_i converges to it (docs/membrane.md gives the observed order).
#include "mesh/node_corners.hpp"
#include "mesh/surface_mesh.hpp"

namespace capsflow {

enum class SpontaneousCurvature { zero, constant, reference };

struct BendingParameters {
  double modulus;  // Eb (dimensionless: 0.1 / Bo in the paper's runs, docs/model.md §1)
  SpontaneousCurvature spontaneous = SpontaneousCurvature::reference;
  double constant_value = 0.0;  // c0 (= 2 H0) for SpontaneousCurvature::constant
};

class HelfrichBending {
 public:
  // reference: a closed, consistently oriented surface (MeshError otherwise); it fixes c0_i for
  // SpontaneousCurvature::reference. Throws std::invalid_argument for modulus < 0 or NaN.
  HelfrichBending(const SurfaceMesh& reference, BendingParameters params);

  // Not thread-safe on one object: both use the mutable scratch buffers below, so a call
  // allocates nothing. Use one HelfrichBending per thread to evaluate concurrently. Each runs in
  // parallel over triangles and nodes (OpenMP), bitwise the same for any thread count.
  double energy(const Eigen::Matrix3Xd& nodes) const;
  void add_forces(const Eigen::Matrix3Xd& nodes, Eigen::Matrix3Xd& forces) const;  // accumulates

  // Discrete 2H_i = (k_i . n_i) / A_i at every node.
  void mean_curvature_2h(const Eigen::Matrix3Xd& nodes, Eigen::VectorXd& two_h) const;
  const Eigen::VectorXd& spontaneous_curvature() const { return c0_; }  // c0_i per node
  const BendingParameters& parameters() const { return params_; }

 private:
  // Fills nodal_ with k_i, N_i (unnormalised) and A_i for the given positions.
  void accumulate(const Eigen::Matrix3Xd& nodes) const;
  auto k(Eigen::Index i) const { return nodal_.col(i).head<3>(); }
  auto n(Eigen::Index i) const { return nodal_.col(i).segment<3>(3); }
  double area(Eigen::Index i) const { return nodal_(6, i); }

  BendingParameters params_;
  Eigen::Matrix3Xi triangles_;
  NodeCorners corners_;
  Eigen::VectorXd c0_;
  // Per node: rows 0-2 k_i, 3-5 N_i, 6 A_i (add_forces overwrites them with the energy's
  // derivatives); per corner 3 t + c: the terms gathered into them and the corner forces.
  mutable Eigen::Matrix<double, 7, Eigen::Dynamic> nodal_, corner_terms_;
  mutable Eigen::Matrix3Xd corner_forces_;
};

}  // namespace capsflow
