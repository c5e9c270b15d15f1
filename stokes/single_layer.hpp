#pragma once
// Stokes single-layer operator on a closed flat-triangle surface with piecewise-linear density
// (docs/model.md §4; Pozrikidis 1992, Eq. 4.2.7 with the double layer absent for equal
// viscosities):
//   u(x) = 1/(8 pi) sum_T int_T G(x - y) f(y) dS_y,   f(y) = sum_k lambda_k(y) f_k,
// viscosity 1, G the Stokeslet (stokeslet.hpp), f the force per area exerted on the fluid, given at
// the nodes. Shapes: nodes, density and velocity are 3 x N (column i = node i), targets 3 x T.
//
// Method (docs/stokes.md):
// - Far field: the vertex rule on every element, int_T lambda_k G f ~ (A_T / 3) G(x - y_k) f_k,
//   which sums to a point-Stokeslet sum over nodes with weights w_j = A_j f_j (A_j the nodal area).
//   This is the O(N T) hot loop (far_field.hpp): SoA, vectorised over targets, OpenMP over target
//   tiles, per-target sums in a fixed order, so results are bitwise independent of the thread
//   count.
// - Near field, by a smooth partition of the kernel: G = psi G + (1 - psi) G with
//   psi = (1 - s)^3 (1 + 3 s), s = r^2 / rho^2 < 1 (0 beyond; element_integrals.hpp),
//   rho = near_distance * (longest edge around the node nearest to the target; the mesh's longest
//   edge when no node is that close). The smooth far part (1 - psi) G is left to the vertex rule
//   everywhere; the local part psi G replaces the vertex rule on the elements reaching into the
//   ball r < rho: their vertex-rule part A_e/3 psi G(x - y_k) f_k is subtracted and the accurate
//   integral of lambda_k psi G added (element_integrals.hpp: polar/Duffy for the elements
//   containing the target node, adaptive subdivision with Radon's 7-point rule otherwise). The near
//   elements are found with a cell grid (element_grid.hpp), O(N): apply_to_points builds it from
//   the current geometry whenever a call brings new nodes or density (a call with bitwise the same
//   ones as the last reuses the work); apply_self keeps per-node Verlet lists built with it
//   (near_neighbour_lists.hpp) as long as they cover the nodes, with results independent of when
//   they were built. Why blend instead of a sharp near/far cut: the vertex rule's O(h^2)
//   error per element integrates, over the far zone, to a boundary term ~ h^2 / rho = O(h /
//   near_distance) at a sharp cut-off (first order); with psi smooth that term vanishes and the
//   error is O(h^2).
// Cost per call ~ N T point interactions + (number of near elements per target) x (quadrature
// points) per target. Not re-entrant: one operator object must not be applied from two threads at
// once (it owns the scratch buffers that make calls allocation-free once warmed up).
#include <cstdint>
#include <memory>

#include "mesh/node_corners.hpp"
#include "mesh/surface_mesh.hpp"
#include "stokes/element_integrals.hpp"
#include "stokes/far_field.hpp"

namespace capsflow {

// The surface the flat triangles stand for: themselves, or the sphere through their nodes (curved
// elements by central projection, sphere_surface.hpp; the nodes must lie on one sphere).
enum class SurfaceGeometry { flat, sphere };

struct SingleLayerOptions {
  // Blending radius rho in units of the local longest edge (see above); larger is more accurate
  // and costs ~near_distance^2 more near-field work.
  double near_distance = 3.0;
  ElementQuadratureOptions quadrature{};
  FarFieldPrecision precision = FarFieldPrecision::double_precision;
  SurfaceGeometry geometry = SurfaceGeometry::flat;

  // Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;
};

// What the near field of one apply call evaluated (docs/performance.md: the floor of the near
// field is these points times the kernel's operations per point, bench/fma_probe.hpp). Points are
// kernel evaluations psi G f; a flat piece counts its 7 points and the weightless eighth lane.
struct NearFieldWork {
  std::int64_t targets = 0;
  std::int64_t ball_points = 0;     // blended sum: the points of the cells each ball reaches
  std::int64_t removed_points = 0;  // the accurately integrated elements' 7-point parts
  std::int64_t piece_points = 0;    // the close elements' adaptive pieces (8 per flat piece)
  std::int64_t singular_elements =
      0;  // elements containing the target (polar rule, not counted above)
  std::int64_t kernel_points() const { return ball_points + removed_points + piece_points; }
  NearFieldWork& operator+=(const NearFieldWork& o);
};

class SingleLayerOperator {
 public:
  // Keeps the triangles (topology); throws MeshError for indices out of range, invalid_argument
  // for invalid options.
  explicit SingleLayerOperator(const SurfaceMesh& source, SingleLayerOptions options = {});
  ~SingleLayerOperator();
  SingleLayerOperator(SingleLayerOperator&&) noexcept;
  SingleLayerOperator& operator=(SingleLayerOperator&&) noexcept;
  SingleLayerOperator(const SingleLayerOperator&) = delete;
  SingleLayerOperator& operator=(const SingleLayerOperator&) = delete;

  // Velocity at the source's own nodes. source_nodes, density: 3 x N; velocity is overwritten
  // (resized to 3 x N if needed) and must not alias an input.
  void apply_self(const Eigen::Matrix3Xd& source_nodes, const Eigen::Matrix3Xd& density,
                  Eigen::Matrix3Xd& velocity) const;

  // Velocity at arbitrary points (3 x T), on or off the surface: near-singular elements are
  // subdivided, points lying on an element are integrated as singular.
  void apply_to_points(const Eigen::Matrix3Xd& source_nodes, const Eigen::Matrix3Xd& density,
                       const Eigen::Matrix3Xd& targets, Eigen::Matrix3Xd& velocity) const;

  // Dense 3N x 3N matrix of apply_self: row 3i + a = component a at node i, column 3j + b =
  // density component b at node j.
  Eigen::MatrixXd assemble_self(const Eigen::Matrix3Xd& source_nodes) const;

  // Radon's 7 points of every element (column 7 e + q) where the operator places them, with their
  // weights w_q dS and the unit normals there: surface integrals consistent with the operator
  // (RigidBody's force and torque). Throws like the apply calls for an invalid surface.
  struct SurfacePoints {
    Eigen::Matrix3Xd points, normals;
    Eigen::VectorXd weights;
  };
  SurfacePoints surface_points(const Eigen::Matrix3Xd& source_nodes) const;

  // The near-field work of the last apply call (zero before the first).
  NearFieldWork last_near_field_work() const;
  // How often apply_self has built its near field's Verlet lists (near_neighbour_lists.hpp): once,
  // then again only when the nodes have moved relative to each other beyond the lists' skin.
  long neighbour_list_builds() const;

  Eigen::Index node_count() const { return node_count_; }
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }
  const SingleLayerOptions& options() const { return options_; }

 private:
  struct Workspace;
  // Builds the workspace for these sources (density: apply calls; nullptr: geometry only), or
  // keeps it when an apply call comes with bitwise the same nodes and density as the last one.
  void prepare(const Eigen::Matrix3Xd& source_nodes, const Eigen::Matrix3Xd* density) const;
  void build_workspace(const Eigen::Matrix3Xd& source_nodes, const Eigen::Matrix3Xd* density) const;
  // The cell grids of the apply calls' searches for targets in the box of these (once per
  // preparation and box: Workspace::search_ready), and whether the box covers other targets.
  void build_search(const Eigen::Matrix3Xd& source_nodes, const Eigen::Matrix3Xd& targets) const;
  bool search_covers(const Eigen::Matrix3Xd& targets) const;
  void check_nodes(const Eigen::Matrix3Xd& source_nodes) const;
  void assemble_vertex_far_field(const Eigen::Matrix3Xd& source_nodes,
                                 Eigen::MatrixXd& k_mat) const;
  void assemble_curved_far_field(const Eigen::Matrix3Xd& source_nodes,
                                 Eigen::MatrixXd& k_mat) const;
  // Shared driver of apply_self (self: targets are the source nodes) and apply_to_points.
  void evaluate(const Eigen::Matrix3Xd& source_nodes, const Eigen::Matrix3Xd& density,
                const Eigen::Matrix3Xd& targets, bool self, Eigen::Matrix3Xd& velocity) const;

  Eigen::Index node_count_ = 0;
  Eigen::Matrix3Xi triangles_;
  NodeCorners corners_;  // per-node sums over elements in a fixed order (build_workspace)
  SingleLayerOptions options_;
  std::unique_ptr<Workspace> work_;
};

}  // namespace capsflow
