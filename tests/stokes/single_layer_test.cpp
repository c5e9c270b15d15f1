// Consistency of the single-layer operator: the dense matrix reproduces apply_self, results are
// bitwise independent of the OpenMP thread count, apply_to_points agrees with apply_self on the
// nodes and with a plain point sum far away, bad shapes and options are rejected.
#include "stokes/single_layer.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <numbers>

#include "mesh/icosphere.hpp"
#include "mesh/isotropic_spheroid.hpp"
#include "stokes/triangle_quadrature.hpp"
#include "tests/stokes/smooth_density.hpp"

// Counts global operator new calls (std::vector growth and the like; Eigen allocates with malloc
// and is checked through sizes staying constant instead) for the allocation-free test below.
std::atomic<long> g_new_calls{0};

void* operator new(std::size_t size) {
  ++g_new_calls;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace capsflow {
namespace {

using testing::smooth_density;

TEST(SingleLayer, DenseMatrixReproducesApplySelf) {
  const SurfaceMesh mesh = prolate_spheroid(2, 2.0, Axis::x);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd u;
  op.apply_self(mesh.nodes, f, u);
  const Eigen::MatrixXd k = op.assemble_self(mesh.nodes);
  const Eigen::VectorXd ku = k * Eigen::Map<const Eigen::VectorXd>(f.data(), f.size());
  const Eigen::Map<const Eigen::VectorXd> uf(u.data(), u.size());
  EXPECT_LT((ku - uf).lpNorm<Eigen::Infinity>(), 1e-13 * uf.lpNorm<Eigen::Infinity>());
}

TEST(SingleLayer, ApplySelfIsBitwiseIndependentOfThreadCount) {
  const SurfaceMesh mesh = icosphere(3, 1.3);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  const int saved = omp_get_max_threads();
  Eigen::Matrix3Xd u1, u2, u3;
  omp_set_num_threads(1);
  op.apply_self(mesh.nodes, f, u1);
  omp_set_num_threads(2);
  op.apply_self(mesh.nodes, f, u2);
  omp_set_num_threads(3);
  op.apply_self(mesh.nodes, f, u3);
  omp_set_num_threads(saved);
  EXPECT_TRUE((u1.array() == u2.array()).all());
  EXPECT_TRUE((u1.array() == u3.array()).all());
}

TEST(SingleLayer, RepeatedCallsGiveIdenticalResultsAfterTheSurfaceMoves) {
  SurfaceMesh mesh = icosphere(2, 1.0);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd u_first, u_moved, u_again;
  op.apply_self(mesh.nodes, f, u_first);
  Eigen::Matrix3Xd moved = mesh.nodes;
  moved.row(0) *= 1.5;  // a deformed surface, same topology
  op.apply_self(moved, f, u_moved);
  op.apply_self(mesh.nodes, f, u_again);
  EXPECT_TRUE((u_first.array() == u_again.array()).all());
  EXPECT_GT((u_first - u_moved).norm(), 1e-3 * u_first.norm());
}

// The second apply with the same sources reuses the first's preparation (single_layer.hpp): it
// must give bitwise what a fresh operator gives, and a small change of one density component or
// one node must be seen.
TEST(SingleLayer, ReusedPreparationMatchesAFreshOperatorAndSeesEveryChange) {
  const SurfaceMesh mesh = prolate_spheroid(2, 3.0, Axis::z);
  const SingleLayerOperator op(mesh);
  Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  const Eigen::Matrix3Xd targets = 1.01 * mesh.nodes.leftCols(20);
  Eigen::Matrix3Xd u_self, u_points, fresh;
  op.apply_self(mesh.nodes, f, u_self);
  op.apply_to_points(mesh.nodes, f, targets, u_points);
  SingleLayerOperator(mesh).apply_to_points(mesh.nodes, f, targets, fresh);
  EXPECT_TRUE((u_points.array() == fresh.array()).all());

  const Eigen::Matrix3Xd before = u_points;
  f(1, 7) += 1e-6;
  op.apply_to_points(mesh.nodes, f, targets, u_points);
  SingleLayerOperator(mesh).apply_to_points(mesh.nodes, f, targets, fresh);
  EXPECT_FALSE((fresh.array() == before.array()).all());  // the change is visible at all
  EXPECT_TRUE((u_points.array() == fresh.array()).all());

  Eigen::Matrix3Xd moved = mesh.nodes;
  moved(2, 3) += 1e-3;
  op.apply_self(mesh.nodes, f, u_self);
  op.apply_to_points(moved, f, targets, u_points);
  SingleLayerOperator(mesh).apply_to_points(moved, f, targets, fresh);
  EXPECT_TRUE((u_points.array() == fresh.array()).all());

  // A geometry-only preparation in between (surface_points) must not leave a stale apply state.
  op.apply_self(moved, f, u_self);
  (void)op.surface_points(mesh.nodes);
  op.apply_to_points(moved, f, targets, u_points);
  EXPECT_TRUE((u_points.array() == fresh.array()).all());
}

TEST(SingleLayer, ApplyToPointsOnTheNodesMatchesApplySelf) {
  const SurfaceMesh mesh = icosphere(2, 1.0);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd u_self, u_points;
  op.apply_self(mesh.nodes, f, u_self);
  op.apply_to_points(mesh.nodes, f, mesh.nodes, u_points);
  EXPECT_LT((u_self - u_points).lpNorm<Eigen::Infinity>(),
            1e-12 * u_self.lpNorm<Eigen::Infinity>());
}

TEST(SingleLayer, TargetsInsideElementsMatchTheLimitFromOffTheSurface) {
  // Targets at element centroids lie in their element's plane (the polar in-plane branch), and on
  // Radon's centroid point up to rounding (kCoincidentPoint). The single layer is continuous across
  // the surface with a kink, so on each side the linear extrapolation 2 u(eps) - u(2 eps) from
  // eps = 1e-3 element sizes must reach the on-surface value to O(eps^2).
  const SurfaceMesh mesh = prolate_spheroid(2, 2.0, Axis::z);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  const Eigen::Index m = 12;
  Eigen::Matrix3Xd on(3, m), offset(3, m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index e = 7 * k;
    const Vec3 a = mesh.nodes.col(mesh.triangles(0, e)), b = mesh.nodes.col(mesh.triangles(1, e)),
               c = mesh.nodes.col(mesh.triangles(2, e));
    on.col(k) = (a + b + c) / 3.0;
    offset.col(k) = 1e-3 * (b - a).norm() * (b - a).cross(c - a).normalized();
  }
  Eigen::Matrix3Xd u_on, u1, u2;
  op.apply_to_points(mesh.nodes, f, on, u_on);
  const double scale = u_on.cwiseAbs().maxCoeff();
  for (double side : {1.0, -1.0}) {
    op.apply_to_points(mesh.nodes, f, on + side * offset, u1);
    op.apply_to_points(mesh.nodes, f, on + 2.0 * side * offset, u2);
    EXPECT_LT((2.0 * u1 - u2 - u_on).cwiseAbs().maxCoeff(), 1e-5 * scale) << "side " << side;
  }
}

TEST(SingleLayer, FarTargetsSeeThePointForceWithTheNodalAreaWeights) {
  // Far from the surface every element uses the vertex rule: u = 1/(8 pi) sum_j G(x - y_j) A_j f_j.
  const SurfaceMesh mesh = icosphere(1, 1.0);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd target(3, 1);
  target.col(0) = Vec3(30.0, -20.0, 10.0);
  Eigen::Matrix3Xd u;
  op.apply_to_points(mesh.nodes, f, target, u);
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.node_count());
  for (Eigen::Index e = 0; e < mesh.triangle_count(); ++e) {
    const Vec3 a = mesh.nodes.col(mesh.triangles(0, e)), b = mesh.nodes.col(mesh.triangles(1, e)),
               c = mesh.nodes.col(mesh.triangles(2, e));
    for (int k = 0; k < 3; ++k) area[mesh.triangles(k, e)] += (b - a).cross(c - a).norm() / 6.0;
  }
  Vec3 expected = Vec3::Zero();
  for (Eigen::Index j = 0; j < mesh.node_count(); ++j) {
    const Vec3 r = target.col(0) - mesh.nodes.col(j);
    const Vec3 w = area[j] * f.col(j);
    expected += (w / r.norm() + r * r.dot(w) / std::pow(r.norm(), 3)) / (8.0 * std::numbers::pi);
  }
  EXPECT_LT((u.col(0) - expected).norm(), 1e-14 * expected.norm());
}

TEST(SingleLayer, ApplySelfDoesNotDependOnWhenItsNeighbourListsWereBuilt) {
  // One operator reuses the lists built on the reference nodes for slightly moved ones; a fresh
  // operator builds them on the moved nodes. Same bits, in double and in mixed precision (which is
  // why a resumed run, whose lists are built at the resume, continues bit for bit).
  const SurfaceMesh mesh = isotropic_prolate_spheroid(3, 3.0, Axis::z);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd moved = mesh.nodes;
  for (Eigen::Index i = 0; i < moved.cols(); ++i)
    moved.col(i) += 1e-4 * Vec3(std::sin(3.0 * moved(2, i)), moved(0, i), moved(1, i));
  for (FarFieldPrecision precision :
       {FarFieldPrecision::double_precision, FarFieldPrecision::mixed}) {
    SingleLayerOptions options;
    options.precision = precision;
    const SingleLayerOperator reusing(mesh, options), fresh(mesh, options);
    Eigen::Matrix3Xd u_reference, u_reused, u_fresh;
    reusing.apply_self(mesh.nodes, f, u_reference);
    reusing.apply_self(moved, f, u_reused);
    fresh.apply_self(moved, f, u_fresh);
    EXPECT_EQ(reusing.neighbour_list_builds(), 1);
    EXPECT_EQ(fresh.neighbour_list_builds(), 1);
    EXPECT_GT((u_reused - u_reference).norm(), 0.0);
    EXPECT_TRUE(u_reused == u_fresh);
  }
}

TEST(SingleLayer, ApplyToPointsSearchesAgainForTargetsOutsideTheLastOnesBox) {
  // The searches of apply_to_points cover the box of its targets: a second call with the same
  // sources and targets elsewhere (beyond any blending radius of the first box) must search again
  // and give what a fresh operator gives.
  const SurfaceMesh mesh = isotropic_prolate_spheroid(3, 3.0, Axis::z);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  const auto near_tip = [&](double z) {
    Eigen::Matrix3Xd t(3, 3);
    t.col(0) = Vec3(0.0, 0.0, z * 1.02);
    t.col(1) = Vec3(0.1, 0.0, z * 0.97);
    t.col(2) = Vec3(0.0, 0.12, z * 0.95);
    return t;
  };
  const SingleLayerOperator shared(mesh), fresh(mesh);
  Eigen::Matrix3Xd u_first, u_second, u_fresh;
  shared.apply_to_points(mesh.nodes, f, near_tip(1.0), u_first);
  shared.apply_to_points(mesh.nodes, f, near_tip(-1.0), u_second);
  fresh.apply_to_points(mesh.nodes, f, near_tip(-1.0), u_fresh);
  EXPECT_TRUE(u_second == u_fresh);
  EXPECT_GT((u_first - u_second).norm(), 0.0);
}

TEST(SingleLayer, WarmedUpCallsDoNotAllocate) {
  const SurfaceMesh mesh = icosphere(2, 1.0);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd moved = mesh.nodes;
  moved.row(2) *= 1.2;
  // Warmed up on both surfaces: the near field's Verlet lists are rebuilt on each (the stretch is
  // beyond their skin), in buffers sized by the larger.
  Eigen::Matrix3Xd u;
  op.apply_self(mesh.nodes, f, u);
  op.apply_self(moved, f, u);
  op.apply_self(mesh.nodes, f, u);
  const long before = g_new_calls.load();
  op.apply_self(moved, f, u);
  op.apply_self(mesh.nodes, f, u);
  EXPECT_EQ(g_new_calls.load(), before);
}

TEST(SingleLayer, NearFieldWorkCountsWhatTheQuadratureEvaluates) {
  // apply_self on a spheroid: every target integrates its own elements by the polar rule (3 per
  // triangle in all) and the close ones adaptively, and removes their 7-point parts; its ball sum
  // scans at least the points (Radon's 7 per element and the nodes, near_field.hpp) strictly inside
  // its ball, radius near_distance x the longest edge at its node, and the cell scan should not
  // read more than 2x those. The counts are integers, the same on any number of threads.
  const SurfaceMesh mesh = prolate_spheroid(3, 3.0, Axis::x);
  const SingleLayerOperator op(mesh);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  Eigen::Matrix3Xd u;
  EXPECT_EQ(op.last_near_field_work().kernel_points(), 0);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  op.apply_self(mesh.nodes, f, u);
  const NearFieldWork one = op.last_near_field_work();
  omp_set_num_threads(2);
  op.apply_self(mesh.nodes, -f, u);
  const NearFieldWork two = op.last_near_field_work();
  omp_set_num_threads(saved);

  const Eigen::Index n = mesh.node_count(), m = mesh.triangle_count();
  EXPECT_EQ(one.targets, n);
  EXPECT_EQ(one.singular_elements, 3 * m);
  EXPECT_GT(one.piece_points, 0);
  EXPECT_EQ(one.piece_points % 8, 0);  // flat elements: whole pieces of 8 lanes

  Eigen::VectorXd node_size = Eigen::VectorXd::Zero(n);
  std::vector<Vec3> points;
  const TriangleRule7& rule = radon_rule7();
  for (Eigen::Index e = 0; e < m; ++e) {
    const Vec3 c[3] = {mesh.nodes.col(mesh.triangles(0, e)), mesh.nodes.col(mesh.triangles(1, e)),
                       mesh.nodes.col(mesh.triangles(2, e))};
    for (int k = 0; k < 3; ++k) {
      const double edge = (c[(k + 1) % 3] - c[k]).norm();
      for (int j : {k, (k + 1) % 3})
        node_size[mesh.triangles(j, e)] = std::max(node_size[mesh.triangles(j, e)], edge);
    }
    for (const auto& l : rule.barycentric)
      points.push_back(l[0] * c[0] + l[1] * c[1] + l[2] * c[2]);
  }
  for (Eigen::Index j = 0; j < n; ++j) points.push_back(mesh.nodes.col(j));
  std::int64_t inside = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double rho = op.options().near_distance * node_size[i];
    for (const Vec3& p : points) inside += (p - mesh.nodes.col(i)).norm() < rho;
  }
  // The accurately integrated elements (removed parts, 7 points each): the target's own, and those
  // whose centroid lies within one longest edge of it (subdivision_ratio 1).
  std::int64_t accurate = 3 * m;
  for (Eigen::Index e = 0; e < m; ++e) {
    const Vec3 a = mesh.nodes.col(mesh.triangles(0, e)), b = mesh.nodes.col(mesh.triangles(1, e)),
               c = mesh.nodes.col(mesh.triangles(2, e));
    const double edge2 =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const Vec3 centroid = (a + b + c) / 3.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool own = (mesh.triangles.col(e).array() == i).any();
      accurate += !own && (mesh.nodes.col(i) - centroid).squaredNorm() < edge2;
    }
  }
  EXPECT_EQ(one.removed_points, 7 * accurate);
  EXPECT_GE(one.ball_points, inside);
  EXPECT_LE(one.ball_points, 2 * inside);  // 1.63 measured; the bounding block: 3.6

  EXPECT_EQ(two.targets, one.targets);
  EXPECT_EQ(two.ball_points, one.ball_points);
  EXPECT_EQ(two.removed_points, one.removed_points);
  EXPECT_EQ(two.piece_points, one.piece_points);
  EXPECT_EQ(two.singular_elements, one.singular_elements);

  // Targets far away need no near field at all.
  Eigen::Matrix3Xd far(3, 4);
  far.setConstant(50.0);
  op.apply_to_points(mesh.nodes, f, far, u);
  EXPECT_EQ(op.last_near_field_work().targets, 4);
  EXPECT_EQ(op.last_near_field_work().kernel_points(), 0);
  EXPECT_EQ(op.last_near_field_work().singular_elements, 0);
}

TEST(SingleLayer, RejectsWrongShapesAndOptions) {
  const SurfaceMesh mesh = icosphere(1, 1.0);
  const SingleLayerOperator op(mesh);
  Eigen::Matrix3Xd u;
  EXPECT_THROW(op.apply_self(mesh.nodes, Eigen::Matrix3Xd::Zero(3, 5), u), std::invalid_argument);
  EXPECT_THROW(op.assemble_self(Eigen::Matrix3Xd::Zero(3, 5)), std::invalid_argument);
  SingleLayerOptions bad;
  bad.near_distance = 0.5;
  EXPECT_THROW(SingleLayerOperator(mesh, bad), std::invalid_argument);
  bad = SingleLayerOptions{};
  bad.quadrature.angular_points = 0;
  EXPECT_THROW(SingleLayerOperator(mesh, bad), std::invalid_argument);
}

}  // namespace
}  // namespace capsflow
