#include "stokes/single_layer.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/mesh_error.hpp"
#include "stokes/close_candidates.hpp"
#include "stokes/element_grid.hpp"
#include "stokes/far_field.hpp"
#include "stokes/near_field.hpp"
#include "stokes/near_neighbour_lists.hpp"
#include "stokes/triangle_quadrature.hpp"

namespace capsflow {
namespace {

constexpr double kInv8Pi = 1.0 / (8.0 * std::numbers::pi);
// Cells of the blended point set per largest blending radius: finer cells fit the scanned cells
// closer to a target's ball, at more (shorter) runs per target. A ball (rho <= the largest
// radius) spans at most 2 kPointCellsPerRadius + 2 cells per axis, so at most that squared runs
// (ElementGrid::for_each_run_in_ball).
constexpr int kPointCellsPerRadius = 4;
constexpr int kMaxPointRuns = (2 * kPointCellsPerRadius + 2) * (2 * kPointCellsPerRadius + 2);
// The close-element search scans the cells within kCloseHalo of a target's cell (5 x 5 x 5 cells
// of max(1, subdivision_ratio) h_max / 2), in at most (2 kCloseHalo + 1)^2 runs.
constexpr int kCloseHalo = 2;
constexpr int kCloseRuns = (2 * kCloseHalo + 1) * (2 * kCloseHalo + 1);

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// The first `count` entries of six arrays rounded to float, then kMixedPointPad zeros (finite, so
// the masked lanes past a range's end stay finite).
void round_to_float(const std::array<const std::vector<double>*, 6>& from, Eigen::Index count,
                    std::array<std::vector<float>, 6>& to) {
  for (int c = 0; c < 6; ++c) {
    to[c].assign(static_cast<std::size_t>(count + kMixedPointPad), 0.0f);
    const double* in = from[c]->data();
    float* out = to[c].data();
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < count; ++i) out[i] = static_cast<float>(in[i]);
  }
}

BlendedPointsMixed mixed_view(const std::array<std::vector<float>, 6>& a) {
  return {a[0].data(), a[1].data(), a[2].data(), a[3].data(), a[4].data(), a[5].data()};
}

// Bitwise equality (not ==: -0.0 == 0.0, NaN != NaN), so that a reused preparation gives exactly
// the results a fresh one would.
bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

void SingleLayerOptions::validate() const {
  require(std::isfinite(near_distance) && near_distance >= 1.0 && near_distance <= 100.0,
          "SingleLayerOptions.near_distance = " + std::to_string(near_distance) +
              " outside [1, 100] (element sizes)");
  require(quadrature.angular_points >= 1 && quadrature.angular_points <= 32,
          "SingleLayerOptions.quadrature.angular_points = " +
              std::to_string(quadrature.angular_points) + " outside [1, 32]");
  require(std::isfinite(quadrature.subdivision_ratio) && quadrature.subdivision_ratio >= 0.5 &&
              quadrature.subdivision_ratio <= 20.0,
          "SingleLayerOptions.quadrature.subdivision_ratio = " +
              std::to_string(quadrature.subdivision_ratio) + " outside [0.5, 20]");
  require(quadrature.max_subdivision_depth >= 0 && quadrature.max_subdivision_depth <= 30,
          "SingleLayerOptions.quadrature.max_subdivision_depth = " +
              std::to_string(quadrature.max_subdivision_depth) + " outside [0, 30]");
}

// Geometry-dependent scratch, rebuilt whenever the sources change (prepare); buffers only grow.
// Its loops run in parallel (each writes its own entries; the per-node sums over elements gather
// in element order, NodeCorners), so results do not depend on the thread count.
struct SingleLayerOperator::Workspace {
  std::vector<double> sx, sy, sz, wx, wy, wz;  // sources (nodes) and weights A_j f_j
  std::vector<double> tx, ty, tz, ux, uy, uz;  // targets and far-field sums
  Eigen::Matrix3Xd centroids;
  Eigen::VectorXd areas, nodal_area;
  // int_e lambda_k dS for vertex k of element e (A_e / 3 on flat elements): the vertex rule's
  // weights.
  Eigen::Matrix3Xd corner_weight;
  std::optional<SphereSurface> sphere;  // geometry sphere: the sphere through the nodes
  const SphereSurface* curved() const { return sphere ? &*sphere : nullptr; }
  double h_max = 0.0;  // longest edge of the mesh
  // Blending radius for a target whose nearest node is j: near_distance * node_size[j] (the
  // longest edge around node j), so graded meshes keep small balls where their elements are
  // small; near_distance * h_max for targets with no node within that distance (j = -1).
  Eigen::VectorXd node_size;
  double far_blend_radius = 0.0;
  // Curved elements' far field: quadrature points within kCoincidentPoint of the smallest
  // blending ball count as the target itself, as in the near-field sums (near_field.hpp).
  double coincident_radius2 = 0.0;

  double blend_radius(Eigen::Index self_node) const {
    return self_node >= 0 ? far_blend_radius * node_size[self_node] / h_max : far_blend_radius;
  }
  Eigen::VectorXd node_rho;   // blend_radius(j) of every node j
  Eigen::VectorXd diameter2;  // longest edge squared
  Eigen::VectorXd longest_edge;
  ElementGrid grid;  // element centroids, cell size rho + longest edge (assemble_self)
  // The searches of apply_to_points (and of apply_self on curved elements), built on the first
  // call that needs them after the sources changed (build_search): apply_self on flat elements
  // reads its Verlet lists instead.
  bool search_ready = false;
  // The targets' bounding box the searches cover, and the nodes, elements and blended points
  // (indices) within reach of it, which the grids below hold in their cells.
  Vec3 search_low = Vec3::Zero(), search_high = Vec3::Zero();
  std::vector<int> search_nodes, search_elements, search_points;
  std::vector<char> search_flags;  // scratch of the selection
  Eigen::Matrix3Xd search_positions;
  ElementGrid node_grid;  // nodes, cell size rho
  // apply calls: element centroids with cell size max(1, subdivision_ratio) h_max / 2 (a target
  // scans 5 x 5 x 5 cells), to find the elements that need an accurate integral (the target's own
  // and the close ones), with the centroids and squared diameters copied in cell order (the search
  // rejects almost every candidate, so it reads them sequentially);
  ElementGrid close_grid;
  std::vector<double> cx, cy, cz, cdiam2;
  // and the blended point set of near_field.hpp (7 M quadrature points, then N nodes with
  // negated weights) with cell size rho_max / kPointCellsPerRadius, its SoA copy sorted by cell,
  // padded by one vector. A target scans the cells its own ball r < rho reaches
  // (for_each_run_in_ball), so targets with small elements (the spheroid's poles) do not scan the
  // largest elements' ball, and none scans the corners of its bounding block.
  ElementGrid point_grid;
  std::vector<double> px, py, pz, pfx, pfy, pfz;
  // apply_self on flat elements: the blended point set in its fixed order (blended_point), padded
  // with zero weights to whole blocks, summed over each node's Verlet list
  // (near_neighbour_lists.hpp), which is rebuilt only when the nodes have moved beyond its skin;
  // in double (bx ..) or, for solver.precision = "mixed", rounded to float (mixed_blocks, whose
  // first 7 M points are also the removed 7-point parts: a point's part removed again is the very
  // float term the ball sum added). near_points: the positions, filled for a list build.
  std::vector<double> bx, by, bz, bfx, bfy, bfz;
  std::array<std::vector<float>, 6> mixed_blocks;
  Eigen::Matrix3Xd near_points;
  NearNeighbourLists self_lists;
  std::array<std::vector<float>, 6> mixed_points;  // px .. rounded to float
  std::vector<float> mixed_scratch;                // float sources of the mixed-precision far field
  // per OpenMP thread: the adaptive quadrature of one target's close elements (near_field.hpp)
  std::vector<PointBuffer> close_points;  // curved elements' points
  std::vector<PieceBuffer> close_pieces;  // flat elements' pieces
  // per OpenMP thread: the close elements' 7-point runs [7 e, 7 e + 7) of one target, merged where
  // consecutive, whose part of the blended sum the accurate integrals replace
  struct alignas(64) RunList {  // one cache line per thread's list: no false sharing
    std::vector<PointRange> runs;
  };
  std::vector<RunList> removed_runs;
  // per OpenMP thread: the close-element candidates that pass the first filter, room for every
  // element (close_candidates.hpp)
  struct alignas(64) CandidateList {
    std::vector<double> positions, d2;
  };
  std::vector<CandidateList> close_candidates;
  // per OpenMP thread: the near-field work of the current call (integers, so their sum does not
  // depend on how targets were shared out), and the last call's total
  struct alignas(64) ThreadWork {
    NearFieldWork work;
  };
  std::vector<ThreadWork> thread_work;
  NearFieldWork last_work;
  // Radon's 7 points of every element (index 7 e + q): positions, weights w_q A_e and, for
  // apply calls, the weighted density w_q A_e f(y_q) (the close elements' removed parts are
  // summed from it in place). Used for the near elements that need no subdivision, which are most
  // of them. All but qw carry one vector of padding (blended_point_sum reads past a range's end).
  std::vector<double> qx, qy, qz, qw, qfx, qfy, qfz;
  // The nodes and density the apply-call state above was prepared for: the capsule applies the
  // membrane's operator twice per evaluation with the same sources (to its own nodes, then to the
  // sphere's), and the second call reuses the first's preparation.
  Eigen::Matrix3Xd prepared_nodes, prepared_density;
  bool prepared_for_apply = false;

  // Point i of the blended point set (near_field.hpp's fixed order): Radon's 7 points of element e
  // at 7 e + q with w_q A_e f(y_q), then node j at 7 M + j with -A_j f_j; past its end (block
  // padding) point 0 with zero weight. out: x, y, z, fx, fy, fz.
  void blended_point(Eigen::Index i, double out[6]) const {
    const Eigen::Index seven = static_cast<Eigen::Index>(qw.size());
    const Eigen::Index count = seven + static_cast<Eigen::Index>(sx.size());
    if (i < seven) {
      out[0] = qx[i], out[1] = qy[i], out[2] = qz[i];
      out[3] = qfx[i], out[4] = qfy[i], out[5] = qfz[i];
    } else if (i < count) {
      const Eigen::Index j = i - seven;
      out[0] = sx[j], out[1] = sy[j], out[2] = sz[j];
      out[3] = -wx[j], out[4] = -wy[j], out[5] = -wz[j];
    } else {
      out[0] = qx[0], out[1] = qy[0], out[2] = qz[0];
      out[3] = out[4] = out[5] = 0.0;
    }
  }

  // The far field's point sources: the nodes with A_j f_j (vertex rule) on flat elements; on
  // curved ones the elements' 7 points with w_q dS f(y_q), because the vertex rule on a curved
  // patch is only O(h^1.6) at these levels and not monotone (docs/stokes.md).
  PointStokesletSources sources() const {
    if (sphere)
      return {qx.data(),
              qy.data(),
              qz.data(),
              qfx.data(),
              qfy.data(),
              qfz.data(),
              static_cast<std::ptrdiff_t>(qw.size()),
              coincident_radius2};
    return {sx.data(),
            sy.data(),
            sz.data(),
            wx.data(),
            wy.data(),
            wz.data(),
            static_cast<std::ptrdiff_t>(sx.size())};
  }
};

SingleLayerOperator::SingleLayerOperator(const SurfaceMesh& source, SingleLayerOptions options)
    : node_count_(source.node_count()),
      triangles_(source.triangles),
      options_(options),
      work_(std::make_unique<Workspace>()) {
  options_.validate();
  if (node_count_ < 3 || triangles_.cols() < 1)
    throw MeshError("SingleLayerOperator: surface needs at least 3 nodes and 1 triangle");
  if (triangles_.minCoeff() < 0 || triangles_.maxCoeff() >= node_count_)
    throw MeshError("SingleLayerOperator: triangle node index outside [0, " +
                    std::to_string(node_count_ - 1) + "]");
  corners_ = NodeCorners(triangles_, node_count_);
}

SingleLayerOperator::~SingleLayerOperator() = default;
SingleLayerOperator::SingleLayerOperator(SingleLayerOperator&&) noexcept = default;
SingleLayerOperator& SingleLayerOperator::operator=(SingleLayerOperator&&) noexcept = default;

void SingleLayerOperator::check_nodes(const Eigen::Matrix3Xd& source_nodes) const {
  if (source_nodes.cols() != node_count_)
    throw std::invalid_argument("SingleLayerOperator: source_nodes has " +
                                std::to_string(source_nodes.cols()) + " columns, expected " +
                                std::to_string(node_count_));
}

void SingleLayerOperator::prepare(const Eigen::Matrix3Xd& nodes,
                                  const Eigen::Matrix3Xd* density) const {
  Workspace& w = *work_;
  if (density && w.prepared_for_apply && same_bits(w.prepared_nodes, nodes) &&
      same_bits(w.prepared_density, *density))
    return;
  w.prepared_for_apply = false;  // until build_workspace has completed (it throws on bad surfaces)
  build_workspace(nodes, density);
  if (density) {
    w.prepared_nodes = nodes;
    w.prepared_density = *density;
    w.prepared_for_apply = true;
  }
}

void SingleLayerOperator::build_workspace(const Eigen::Matrix3Xd& nodes,
                                          const Eigen::Matrix3Xd* density) const {
  Workspace& w = *work_;
  const Eigen::Index n = node_count_, m = triangles_.cols();
  w.centroids.resize(3, m);
  w.areas.resize(m);
  w.nodal_area.setZero(n);
  w.corner_weight.resize(3, m);
  if (options_.geometry == SurfaceGeometry::sphere)
    w.sphere = fit_sphere(nodes, triangles_);
  else
    w.sphere.reset();
  const TriangleRule7& rule = radon_rule7();
  Eigen::VectorXd& longest_edge = w.longest_edge;
  longest_edge.resize(m);
#pragma omp parallel for schedule(static)
  for (Eigen::Index e = 0; e < m; ++e) {
    const Vec3 a = nodes.col(triangles_(0, e)), b = nodes.col(triangles_(1, e)),
               c = nodes.col(triangles_(2, e));
    w.centroids.col(e) = (a + b + c) / 3.0;
    w.areas[e] = 0.5 * (b - a).cross(c - a).norm();
    longest_edge[e] =
        std::sqrt(std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}));
    w.corner_weight.col(e).setConstant(w.areas[e] / 3.0);
  }
  w.h_max = longest_edge.maxCoeff();
  if (!(w.h_max > 0.0) || !std::isfinite(w.h_max))
    throw MeshError("SingleLayerOperator: degenerate or non-finite surface (longest edge " +
                    std::to_string(w.h_max) + ")");
  w.far_blend_radius = options_.near_distance * w.h_max;
  w.node_size.resize(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < n; ++j) {
    double size = 0.0;
    for (int k = corners_.begin(j); k < corners_.end(j); ++k)
      size = std::max(size, longest_edge[corners_.corner(k) / 3]);
    w.node_size[j] = size;
  }
  w.diameter2 = longest_edge.array().square().matrix();
  const double smallest_ball = options_.near_distance * w.node_size.minCoeff();
  w.coincident_radius2 = kCoincidentPoint * smallest_ball * smallest_ball;
  w.node_rho.resize(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < n; ++j) w.node_rho[j] = w.blend_radius(j);
  w.search_ready = false;
  // Every element with a point inside a blending ball (|x - centroid| < rho + longest edge) lies in
  // the 27 cells around x.
  if (!density) w.grid.build(w.centroids, w.far_blend_radius + w.h_max);
  constexpr int kPad = PointBuffer::kPad;
  w.qw.resize(7 * m);
  for (auto* v : {&w.qx, &w.qy, &w.qz, &w.qfx, &w.qfy, &w.qfz})
    v->resize(7 * m + kPad, 0.0);  // pad stays 0
  const SphereSurface* sphere = w.curved();
  if (sphere) w.corner_weight.setZero();
#pragma omp parallel for schedule(static)
  for (Eigen::Index e = 0; e < m; ++e) {
    const double plane_distance =
        sphere ? sphere->plane_distance(nodes.col(triangles_(0, e)), nodes.col(triangles_(1, e)),
                                        nodes.col(triangles_(2, e)))
               : 0.0;
    for (int q = 0; q < 7; ++q) {
      const auto& l = rule.barycentric[q];
      const Eigen::Index i = 7 * e + q;
      Vec3 y = Vec3::Zero(), f = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        y += l[k] * nodes.col(triangles_(k, e));
        if (density) f += l[k] * density->col(triangles_(k, e));
      }
      w.qw[i] = rule.weights[q] * w.areas[e];
      if (sphere) {
        w.qw[i] *= sphere->area_ratio(y, plane_distance);
        for (int k = 0; k < 3; ++k) w.corner_weight(k, e) += l[k] * w.qw[i];
        y = sphere->project(y);
      }
      w.qx[i] = y.x();
      w.qy[i] = y.y();
      w.qz[i] = y.z();
      w.qfx[i] = w.qw[i] * f.x();
      w.qfy[i] = w.qw[i] * f.y();
      w.qfz[i] = w.qw[i] * f.z();
    }
  }
  // corner_weight (k, e) is corner 3 e + k; gathered in ascending e, as a serial scatter would.
  Eigen::Map<Eigen::RowVectorXd> nodal_area(w.nodal_area.data(), n);
  corners_.gather_add(Eigen::Map<const Eigen::RowVectorXd>(w.corner_weight.data(), 3 * m),
                      nodal_area);
  w.sx.resize(n);
  w.sy.resize(n);
  w.sz.resize(n);
  w.wx.resize(n);
  w.wy.resize(n);
  w.wz.resize(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < n; ++j) {
    w.sx[j] = nodes(0, j);
    w.sy[j] = nodes(1, j);
    w.sz[j] = nodes(2, j);
    if (density) {
      w.wx[j] = w.nodal_area[j] * (*density)(0, j);
      w.wy[j] = w.nodal_area[j] * (*density)(1, j);
      w.wz[j] = w.nodal_area[j] * (*density)(2, j);
    }
  }
  if (!density) return;
  // Curved elements: the far field already is the 7-point rule, so its local part needs no
  // correction beyond the close elements' (evaluate).
  if (sphere) return;
  // The blended point set of the apply calls, in blocks for apply_self's lists, in the precision of
  // its sums (the double values rounded: the same floats as rounding the double blocks).
  const Eigen::Index padded = (7 * m + n + NearNeighbourLists::kBlock - 1) /
                              NearNeighbourLists::kBlock * NearNeighbourLists::kBlock;
  const bool mixed = options_.precision == FarFieldPrecision::mixed;
  std::array<double*, 6> to_double{};
  std::array<float*, 6> to_float{};
  for (int c = 0; c < 6; ++c) {
    if (mixed) {
      w.mixed_blocks[c].resize(static_cast<std::size_t>(padded + kMixedPointPad));
      std::fill(w.mixed_blocks[c].begin() + padded, w.mixed_blocks[c].end(), 0.0f);
      to_float[c] = w.mixed_blocks[c].data();
    } else {
      std::vector<double>& v = *std::array{&w.bx, &w.by, &w.bz, &w.bfx, &w.bfy, &w.bfz}[c];
      v.resize(padded);
      to_double[c] = v.data();
    }
  }
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < padded; ++i) {
    double point[6];
    w.blended_point(i, point);
    for (int c = 0; c < 6; ++c) {
      if (mixed)
        to_float[c][i] = static_cast<float>(point[c]);
      else
        to_double[c][i] = point[c];
    }
  }
}

void SingleLayerOperator::build_search(const Eigen::Matrix3Xd& nodes,
                                       const Eigen::Matrix3Xd& targets) const {
  Workspace& w = *work_;
  // Only what a target in the targets' bounding box can reach: nodes and blended points within
  // the largest blending radius of the box, centroids within the close elements' reach.
  const bool none = targets.cols() == 0;
  w.search_low = none ? Vec3::Constant(INFINITY) : Vec3(targets.rowwise().minCoeff());
  w.search_high = none ? Vec3::Constant(-INFINITY) : Vec3(targets.rowwise().maxCoeff());
  const double ratio = std::max(1.0, options_.quadrature.subdivision_ratio);
  const auto within = [&](const Vec3& y, double margin) {
    return ((y - w.search_low).array() >= -margin).all() &&
           ((y - w.search_high).array() <= margin).all();
  };
  const double reach = w.far_blend_radius * (1.0 + 1e-12);
  // subset: the indices i < count whose position(i) lies within margin of the box, ascending;
  // selected: their positions. The test runs in parallel, the compaction in order.
  const auto select = [&](Eigen::Index count, const auto& position, double margin,
                          std::vector<int>& subset, Eigen::Matrix3Xd& selected) {
    w.search_flags.resize(static_cast<std::size_t>(count));
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < count; ++i) w.search_flags[i] = within(position(i), margin);
    subset.clear();
    for (Eigen::Index i = 0; i < count; ++i)
      if (w.search_flags[i]) subset.push_back(static_cast<int>(i));
    selected.resize(3, static_cast<Eigen::Index>(subset.size()));
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < subset.size(); ++k) selected.col(k) = position(subset[k]);
  };
  const auto column = [](const Eigen::Matrix3Xd& positions) {
    return [&positions](Eigen::Index i) -> Vec3 { return positions.col(i); };
  };
  select(nodes.cols(), column(nodes), reach, w.search_nodes, w.search_positions);
  w.node_grid.build(w.search_positions, w.far_blend_radius);
  select(w.centroids.cols(), column(w.centroids), ratio * w.h_max * (1.0 + 1e-12),
         w.search_elements, w.search_positions);
  w.close_grid.build(w.search_positions, 0.5 * ratio * w.h_max);
  const Eigen::Index m_near = static_cast<Eigen::Index>(w.search_elements.size());
  for (auto* v : {&w.cx, &w.cy, &w.cz, &w.cdiam2}) v->resize(m_near + kCloseCandidatePad, 0.0);
  for (Eigen::Index k = 0; k < m_near; ++k) {
    const int e = w.search_elements[w.close_grid.items()[k]];
    w.cx[k] = w.centroids(0, e), w.cy[k] = w.centroids(1, e), w.cz[k] = w.centroids(2, e);
    w.cdiam2[k] = w.diameter2[e];
  }
  w.search_ready = true;
  if (w.sphere) return;
  // The blended point set near the box, sorted by cells of size rho_max / kPointCellsPerRadius.
  const auto blended_position = [&w](Eigen::Index i) {
    double point[6];
    w.blended_point(i, point);
    return Vec3(point[0], point[1], point[2]);
  };
  select(static_cast<Eigen::Index>(w.qw.size() + w.sx.size()), blended_position, reach,
         w.search_points, w.search_positions);
  const Eigen::Index p_count = static_cast<Eigen::Index>(w.search_points.size());
  std::vector<double>* to[6] = {&w.px, &w.py, &w.pz, &w.pfx, &w.pfy, &w.pfz};
  for (auto* v : to) v->resize(p_count + PointBuffer::kPad);
  constexpr int kPad = PointBuffer::kPad;
  w.point_grid.build(w.search_positions, w.far_blend_radius / kPointCellsPerRadius);
  const std::vector<int>& order = w.point_grid.items();
#pragma omp parallel for schedule(static)
  for (Eigen::Index k = 0; k < p_count; ++k) {
    double point[6];
    w.blended_point(w.search_points[order[k]], point);
    for (int c = 0; c < 6; ++c) (*to[c])[k] = point[c];
  }
  for (Eigen::Index k = p_count; k < p_count + kPad; ++k) {
    w.px[k] = p_count > 0 ? w.px[0] : 0.0, w.py[k] = p_count > 0 ? w.py[0] : 0.0,
    w.pz[k] = p_count > 0 ? w.pz[0] : 0.0;
    w.pfx[k] = w.pfy[k] = w.pfz[k] = 0.0;
  }
  if (options_.precision != FarFieldPrecision::mixed) return;
  round_to_float({&w.px, &w.py, &w.pz, &w.pfx, &w.pfy, &w.pfz}, p_count, w.mixed_points);
}

namespace {

// The dynamic schedule hands a target to whichever thread is free, so each thread's scratch must
// hold what the neediest target of the last call needed, not only what that thread saw: otherwise
// a later call with the same surface still allocates when scheduled differently (seen on CI).
template <class Workspace>
void share_largest_capacity(Workspace& w) {
  int points = 0, pieces = 0;
  std::size_t runs = 0;
  for (const PointBuffer& b : w.close_points) points = std::max(points, b.capacity());
  for (const PieceBuffer& b : w.close_pieces) pieces = std::max(pieces, b.capacity());
  for (const auto& list : w.removed_runs) runs = std::max(runs, list.runs.capacity());
  for (PointBuffer& b : w.close_points) b.reserve(points);
  for (PieceBuffer& b : w.close_pieces) b.reserve(pieces);
  for (auto& list : w.removed_runs) list.runs.reserve(runs);
}

// Calls sink(e, blocks) for every element reaching into the blending ball around x, where
// blocks[k] = (accurate integral of lambda_k psi G over e) - (its vertex-rule part,
// A_e/3 psi(x - y_k) G(x - y_k), unless y_k == x exactly, which the far-field sum skips too).
// Summed over the elements around node j the subtracted parts are exactly A_j psi_j G_j: the local
// part of node j's far-field term. self_node: the node x sits on (apply_self), or -1.
template <class Workspace, class Sink>
void for_each_near_correction(const Workspace& w, const Eigen::Matrix3Xi& tri,
                              const Eigen::Matrix3Xd& nodes, const Vec3& x, Eigen::Index self_node,
                              const ElementQuadratureOptions& quad, Sink&& sink) {
  const double rho = w.blend_radius(self_node);
  const double inv_rho2 = 1.0 / (rho * rho);
  w.grid.for_each_candidate(x, [&](int e) {
    const double reach = rho + std::sqrt(w.diameter2[e]);
    if ((x - w.centroids.col(e)).squaredNorm() >= reach * reach) return;
    const Vec3 a = nodes.col(tri(0, e)), b = nodes.col(tri(1, e)), c = nodes.col(tri(2, e));
    const int k_self = tri(0, e) == self_node   ? 0
                       : tri(1, e) == self_node ? 1
                       : tri(2, e) == self_node ? 2
                                                : -1;
    ElementBlocks blocks = k_self >= 0
                               ? stokeslet_element_singular(k_self, a, b, c, quad, rho, w.curved())
                               : stokeslet_element(x, a, b, c, quad, rho, w.curved());
    if (w.sphere) {  // the far rule is the 7-point rule (Workspace::sources)
      const TriangleRule7& rule = radon_rule7();
      for (int q = 0; q < 7; ++q) {
        const Eigen::Index i = 7 * e + q;
        const Vec3 r = x - Vec3(w.qx[i], w.qy[i], w.qz[i]);
        const double psi = blend_weight(r.squaredNorm(), inv_rho2);
        if (r.squaredNorm() <= w.coincident_radius2 || psi == 0.0) continue;
        const Sym3<double> g = stokeslet(r.x(), r.y(), r.z());
        for (int k = 0; k < 3; ++k)
          for (int m = 0; m < 6; ++m) blocks[k][m] -= rule.barycentric[q][k] * w.qw[i] * psi * g[m];
      }
    } else {
      for (int k = 0; k < 3; ++k) {
        const double third = w.corner_weight(k, e);
        const Vec3 r = x - nodes.col(tri(k, e));
        const double psi = blend_weight(r.squaredNorm(), inv_rho2);
        if (r.squaredNorm() > 0.0 && psi > 0.0) {
          const Sym3<double> g = stokeslet(r.x(), r.y(), r.z());
          for (int q = 0; q < 6; ++q) blocks[k][q] -= third * psi * g[q];
        }
      }
    }
    sink(e, blocks);
  });
}

}  // namespace

void SingleLayerOperator::evaluate(const Eigen::Matrix3Xd& source_nodes,
                                   const Eigen::Matrix3Xd& density, const Eigen::Matrix3Xd& targets,
                                   bool self, Eigen::Matrix3Xd& velocity) const {
  check_nodes(source_nodes);
  check_nodes(density);
  prepare(source_nodes, &density);
  Workspace& w = *work_;
  const double ratio2 =
      options_.quadrature.subdivision_ratio * options_.quadrature.subdivision_ratio;
  const double close2 = std::max(1.0, ratio2);
  // apply_self on flat elements reads its Verlet lists (rebuilt when they no longer cover the
  // nodes); the other calls search the cell grids.
  const bool listed = self && !w.sphere;
  if (listed) {
    if (!w.self_lists.covers(source_nodes, w.node_rho)) {
      const Eigen::Index p_count = static_cast<Eigen::Index>(w.qw.size() + w.sx.size());
      w.near_points.resize(3, p_count);
#pragma omp parallel for schedule(static)
      for (Eigen::Index i = 0; i < p_count; ++i) {
        double point[6];
        w.blended_point(i, point);
        w.near_points.col(i) = Vec3(point[0], point[1], point[2]);
      }
      w.self_lists.build(
          {source_nodes, w.node_rho, w.near_points, w.centroids, w.diameter2, close2});
    }
  } else if (!w.search_ready || !search_covers(targets)) {
    build_search(source_nodes, targets);
  }
  const Eigen::Index t_count = targets.cols();
  if (!self) {
    w.tx.resize(t_count);
    w.ty.resize(t_count);
    w.tz.resize(t_count);
    for (Eigen::Index t = 0; t < t_count; ++t) {
      w.tx[t] = targets(0, t);
      w.ty[t] = targets(1, t);
      w.tz[t] = targets(2, t);
    }
  }
  const std::vector<double>& tx = self ? w.sx : w.tx;
  const std::vector<double>& ty = self ? w.sy : w.ty;
  const std::vector<double>& tz = self ? w.sz : w.tz;
  w.ux.resize(t_count);
  w.uy.resize(t_count);
  w.uz.resize(t_count);
  if (options_.precision == FarFieldPrecision::mixed) {
    stokeslet_point_sum_mixed(w.sources(), tx.data(), ty.data(), tz.data(), t_count, w.ux.data(),
                              w.uy.data(), w.uz.data(), w.mixed_scratch);
  } else {
    stokeslet_point_sum(w.sources(), tx.data(), ty.data(), tz.data(), t_count, w.ux.data(),
                        w.uy.data(), w.uz.data());
  }
  velocity.resize(3, t_count);
  if (w.close_points.size() < static_cast<std::size_t>(omp_get_max_threads())) {
    w.close_points.resize(omp_get_max_threads());
    for (PointBuffer& b : w.close_points) b.reserve(4096);
    w.close_pieces.resize(omp_get_max_threads());
    w.removed_runs.resize(omp_get_max_threads());
    for (auto& list : w.removed_runs) list.runs.reserve(256);
    w.thread_work.resize(omp_get_max_threads());
    w.close_candidates.resize(omp_get_max_threads());
  }
  for (auto& list : w.close_candidates)
    for (auto* v : {&list.positions, &list.d2})
      if (v->size() < w.cx.size()) v->resize(w.cx.size());
  for (auto& t : w.thread_work) t.work = NearFieldWork{};
  const BlendedPoints points{w.px.data(),  w.py.data(),  w.pz.data(),
                             w.pfx.data(), w.pfy.data(), w.pfz.data()};
  const BlendedPoints seven_points{w.qx.data(),  w.qy.data(),  w.qz.data(),
                                   w.qfx.data(), w.qfy.data(), w.qfz.data()};
  // Mixed precision: the flat elements' blended sum and the parts removed from it in float
  // (near_field.hpp); the accurate integrals stay double.
  const bool mixed = options_.precision == FarFieldPrecision::mixed && !w.sphere;
  const BlendedPointsMixed mixed_points = mixed_view(w.mixed_points),
                           mixed_blocks = mixed_view(w.mixed_blocks);
  const BlendedPoints blocks{w.bx.data(),  w.by.data(),  w.bz.data(),
                             w.bfx.data(), w.bfy.data(), w.bfz.data()};
#pragma omp parallel for schedule(dynamic, 16)
  for (Eigen::Index t = 0; t < t_count; ++t) {
    const Vec3 x = targets.col(t);
    // The blending scale follows the node nearest to the target (the target's own node for
    // apply_self; none within reach: the mesh's longest edge), so that a target on a node gets
    // apply_self's result (up to rounding: the sums run in another order).
    Eigen::Index self_node = self ? t : -1;
    Eigen::Index scale_node = self_node;
    if (!self) {
      double best = w.far_blend_radius * w.far_blend_radius;
      w.node_grid.for_each_candidate(x, [&](int k) {
        const int j = w.search_nodes[k];
        const double d2 = (x - Vec3(w.sx[j], w.sy[j], w.sz[j])).squaredNorm();
        if (d2 < best) best = d2, scale_node = j;
        if (d2 == 0.0) self_node = j;
      });
    }
    const double rho = w.blend_radius(scale_node);
    const double inv_rho2 = 1.0 / (rho * rho);
    // Local part psi G with every element's 7 points, minus the nodes' vertex-rule part, in one
    // vectorised sum over the points within rho (near_field.hpp).
    Vec3 acc(w.ux[t], w.uy[t], w.uz[t]);
    NearFieldWork& work = w.thread_work[omp_get_thread_num()].work;
    ++work.targets;
    if (listed) {
      const PointRange* ball = w.self_lists.ball(static_cast<int>(t));
      const int ball_count = w.self_lists.ball_count(static_cast<int>(t));
      for (int r = 0; r < ball_count; ++r) work.ball_points += ball[r].end - ball[r].begin;
      const std::array<double, 3> local =
          mixed ? blended_block_sum_mixed(mixed_blocks, ball, ball_count, x.x(), x.y(), x.z(),
                                          inv_rho2)
                : blended_point_sum(blocks, ball, ball_count, x.x(), x.y(), x.z(), inv_rho2);
      acc += Vec3(local[0], local[1], local[2]);
    } else if (!w.sphere) {
      std::array<PointRange, kMaxPointRuns> ranges;
      int range_count = 0;
      w.point_grid.for_each_run_in_ball(x, rho, [&](int begin, int end) {
        ranges[range_count++] = {begin, end};
        work.ball_points += end - begin;
      });
      const std::array<double, 3> local =
          mixed ? blended_point_sum_mixed(mixed_points, ranges.data(), range_count, x.x(), x.y(),
                                          x.z(), inv_rho2)
                : blended_point_sum(points, ranges.data(), range_count, x.x(), x.y(), x.z(),
                                    inv_rho2);
      acc += Vec3(local[0], local[1], local[2]);
    }
    // Elements containing the target (polar) or close to it (adaptive): their 7-point part is
    // replaced by the accurate integral. The adaptive pieces' points are summed in one vectorised
    // pass; the removed 7-point parts are summed in place in another and subtracted.
    PointBuffer& close = w.close_points[omp_get_thread_num()];
    close.clear();
    PieceBuffer& pieces = w.close_pieces[omp_get_thread_num()];
    pieces.clear();
    std::vector<PointRange>& removed = w.removed_runs[omp_get_thread_num()].runs;
    removed.clear();
    const auto close_element = [&](int e, double d2) {
      const double reach = rho + w.longest_edge[e];
      if (d2 >= reach * reach) return;
      const int k_self = triangles_(0, e) == self_node   ? 0
                         : triangles_(1, e) == self_node ? 1
                         : triangles_(2, e) == self_node ? 2
                                                         : -1;
      if (k_self < 0 && d2 >= ratio2 * w.diameter2[e]) return;
      work.singular_elements += k_self >= 0;
      work.removed_points += 7;
      const Vec3 a = source_nodes.col(triangles_(0, e)), b = source_nodes.col(triangles_(1, e)),
                 c = source_nodes.col(triangles_(2, e));
      const Vec3 fa = density.col(triangles_(0, e)), fb = density.col(triangles_(1, e)),
                 fc = density.col(triangles_(2, e));
      acc += k_self >= 0
                 ? stokeslet_element_apply_singular(k_self, a, b, c, fa, fb, fc,
                                                    options_.quadrature, rho, w.curved())
                 : stokeslet_element_apply_deferred(x, a, b, c, fa, fb, fc, options_.quadrature,
                                                    rho, close, pieces, w.curved());
      if (!removed.empty() && removed.back().end == 7 * e) {
        removed.back().end += 7;
      } else {
        removed.push_back({7 * e, 7 * e + 7});
      }
    };
    // Neither close nor containing the target (its vertices lie within one diameter of the
    // centroid) is the common case: the Verlet list holds the few candidates; the cell search
    // decides it over whole vectors first (close_candidates.hpp).
    if (listed) {
      const int* candidates = w.self_lists.candidates(static_cast<int>(t));
      const int candidate_count = w.self_lists.candidate_count(static_cast<int>(t));
      for (int q = 0; q < candidate_count; ++q) {
        const int e = candidates[q];
        const double d2 = (x - w.centroids.col(e)).squaredNorm();
        if (d2 < close2 * w.diameter2[e]) close_element(e, d2);
      }
    } else {
      std::array<PointRange, kCloseRuns> runs;
      int run_count = 0;
      w.close_grid.for_each_run(x, kCloseHalo, [&](int begin, int end) {
        runs[run_count++] = {begin, end};
      });
      Workspace::CandidateList& passed = w.close_candidates[omp_get_thread_num()];
      const int passed_count =
          close_candidates({w.cx.data(), w.cy.data(), w.cz.data(), w.cdiam2.data()}, runs.data(),
                           run_count, x, close2, passed.positions.data(), passed.d2.data());
      for (int q = 0; q < passed_count; ++q)
        close_element(
            w.search_elements[w.close_grid.items()[static_cast<int>(passed.positions[q])]],
            passed.d2[q]);
    }
    if (!removed.empty()) {
      const int count = static_cast<int>(removed.size());
      const std::array<double, 3> part =
          mixed ? blended_point_sum_mixed(mixed_blocks, removed.data(), count, x.x(), x.y(), x.z(),
                                          inv_rho2)
                : blended_point_sum(seven_points, removed.data(), count, x.x(), x.y(), x.z(),
                                    inv_rho2);
      acc -= Vec3(part[0], part[1], part[2]);
    }
    if (close.size() > 0) {
      const PointRange all{0, close.size()};
      const std::array<double, 3> extra =
          blended_point_sum(close.view(), &all, 1, x.x(), x.y(), x.z(), inv_rho2);
      acc += Vec3(extra[0], extra[1], extra[2]);
    }
    if (pieces.size() > 0) {
      const std::array<double, 3> extra =
          flat_piece_sum(pieces.data(), pieces.size(), x.x(), x.y(), x.z(), inv_rho2);
      acc += Vec3(extra[0], extra[1], extra[2]);
    }
    work.piece_points += close.size() + 8 * static_cast<std::int64_t>(pieces.size());
    velocity.col(t) = kInv8Pi * acc;
  }
  w.last_work = NearFieldWork{};
  for (const auto& t : w.thread_work) w.last_work += t.work;
  share_largest_capacity(w);
}

NearFieldWork& NearFieldWork::operator+=(const NearFieldWork& o) {
  targets += o.targets;
  ball_points += o.ball_points;
  removed_points += o.removed_points;
  piece_points += o.piece_points;
  singular_elements += o.singular_elements;
  return *this;
}

NearFieldWork SingleLayerOperator::last_near_field_work() const {
  return work_ ? work_->last_work : NearFieldWork{};
}

bool SingleLayerOperator::search_covers(const Eigen::Matrix3Xd& targets) const {
  const Workspace& w = *work_;
  if (targets.cols() == 0) return true;
  return (targets.rowwise().minCoeff() - w.search_low).minCoeff() >= 0.0 &&
         (w.search_high - targets.rowwise().maxCoeff()).minCoeff() >= 0.0;
}

long SingleLayerOperator::neighbour_list_builds() const {
  return work_ ? work_->self_lists.builds() : 0;
}

void SingleLayerOperator::apply_self(const Eigen::Matrix3Xd& source_nodes,
                                     const Eigen::Matrix3Xd& density,
                                     Eigen::Matrix3Xd& velocity) const {
  evaluate(source_nodes, density, source_nodes, true, velocity);
}

void SingleLayerOperator::apply_to_points(const Eigen::Matrix3Xd& source_nodes,
                                          const Eigen::Matrix3Xd& density,
                                          const Eigen::Matrix3Xd& targets,
                                          Eigen::Matrix3Xd& velocity) const {
  evaluate(source_nodes, density, targets, false, velocity);
}

SingleLayerOperator::SurfacePoints SingleLayerOperator::surface_points(
    const Eigen::Matrix3Xd& source_nodes) const {
  check_nodes(source_nodes);
  prepare(source_nodes, nullptr);
  const Workspace& w = *work_;
  const Eigen::Index m = triangles_.cols();
  SurfacePoints out;
  out.points.resize(3, 7 * m);
  out.normals.resize(3, 7 * m);
  out.weights.resize(7 * m);
  for (Eigen::Index e = 0; e < m; ++e) {
    const Vec3 a = source_nodes.col(triangles_(0, e)), b = source_nodes.col(triangles_(1, e)),
               c = source_nodes.col(triangles_(2, e));
    const Vec3 flat_normal = (b - a).cross(c - a).normalized();
    for (Eigen::Index i = 7 * e; i < 7 * e + 7; ++i) {
      out.points.col(i) = Vec3(w.qx[i], w.qy[i], w.qz[i]);
      out.weights[i] = w.qw[i];
      out.normals.col(i) =
          w.sphere ? Vec3((out.points.col(i) - w.sphere->centre) / w.sphere->radius) : flat_normal;
    }
  }
  return out;
}

// The vertex-rule far field of flat elements as a matrix, column block by column block
// (contiguous writes): block (i, j) = A_j G(x_i - y_j) / (8 pi), zero for coincident points.
void SingleLayerOperator::assemble_vertex_far_field(const Eigen::Matrix3Xd& source_nodes,
                                                    Eigen::MatrixXd& k_mat) const {
  const Workspace& w = *work_;
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < node_count_; ++j) {
    const Vec3 y = source_nodes.col(j);
    const double s = kInv8Pi * w.nodal_area[j];
    for (Eigen::Index i = 0; i < node_count_; ++i) {
      const Vec3 r = source_nodes.col(i) - y;
      if (i == j || r.squaredNorm() == 0.0) {
        k_mat.block<3, 3>(3 * i, 3 * j).setZero();
        continue;
      }
      const Sym3<double> g = stokeslet(r.x(), r.y(), r.z());
      k_mat.block<3, 3>(3 * i, 3 * j) << s * g[0], s * g[1], s * g[2], s * g[1], s * g[3], s * g[4],
          s * g[2], s * g[4], s * g[5];
    }
  }
}

// The 7-point far rule of curved elements as a matrix: row block i, column block of node
// (k, e) += lambda_k(y_q) w_q dS G(x_i - y_q) / (8 pi), row blocks split over threads.
void SingleLayerOperator::assemble_curved_far_field(const Eigen::Matrix3Xd& source_nodes,
                                                    Eigen::MatrixXd& k_mat) const {
  const Workspace& w = *work_;
  const TriangleRule7& rule = radon_rule7();
  k_mat.setZero();
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < node_count_; ++i) {
    const Vec3 x = source_nodes.col(i);
    for (Eigen::Index e = 0; e < triangles_.cols(); ++e) {
      for (int q = 0; q < 7; ++q) {
        const Eigen::Index p = 7 * e + q;
        const Vec3 r = x - Vec3(w.qx[p], w.qy[p], w.qz[p]);
        if (r.squaredNorm() <= w.coincident_radius2) continue;  // as the apply far field
        const Sym3<double> g = stokeslet(r.x(), r.y(), r.z());
        Mat3 m;
        m << g[0], g[1], g[2], g[1], g[3], g[4], g[2], g[4], g[5];
        for (int k = 0; k < 3; ++k)
          k_mat.block<3, 3>(3 * i, 3 * triangles_(k, e)) +=
              (kInv8Pi * rule.barycentric[q][k] * w.qw[p]) * m;
      }
    }
  }
}

Eigen::MatrixXd SingleLayerOperator::assemble_self(const Eigen::Matrix3Xd& source_nodes) const {
  check_nodes(source_nodes);
  prepare(source_nodes, nullptr);
  const Workspace& w = *work_;
  const Eigen::Index n = node_count_;
  Eigen::MatrixXd k_mat(3 * n, 3 * n);
  if (w.sphere)
    assemble_curved_far_field(source_nodes, k_mat);
  else
    assemble_vertex_far_field(source_nodes, k_mat);
    // Near corrections: row block by row block (each thread owns its rows).
#pragma omp parallel for schedule(dynamic, 16)
  for (Eigen::Index i = 0; i < n; ++i) {
    for_each_near_correction(w, triangles_, source_nodes, source_nodes.col(i), i,
                             options_.quadrature, [&](int e, const ElementBlocks& blocks) {
                               for (int k = 0; k < 3; ++k) {
                                 const Sym3<double>& b = blocks[k];
                                 Mat3 m;
                                 m << b[0], b[1], b[2], b[1], b[3], b[4], b[2], b[4], b[5];
                                 k_mat.block<3, 3>(3 * i, 3 * triangles_(k, e)) += kInv8Pi * m;
                               }
                             });
  }
  return k_mat;
}

}  // namespace capsflow
