#pragma once
// Verlet lists of the single layer's near field on its own nodes (single_layer.cpp apply_self):
// for every target node t, the blocks of kBlock consecutive points of the blended point set
// (near_field.hpp, in its fixed order: Radon's 7 points of element e at 7 e .. 7 e + 6, then the
// nodes) that hold a point within rho_t + skin of x_t, and the elements whose centroid lies
// within sqrt(close2) (longest edge + skin) + skin. Built on one geometry, they cover a later one
// when
//   2 D + max_t (rho_t - rho_t,built) <= skin,   D = max_i |(x_i - x_i,built) - (mean shift)|:
// a common translation moves no point relative to a target; every point of the set is a convex
// combination of its element's nodes, so relative to the mean it moved by at most D and its
// distance from a target by at most 2 D; an element's longest edge changed by at most 2 D, so a
// centroid now within sqrt(close2) longest edges was within sqrt(close2) (longest edge + 2 D) + 2
// D. The lists are supersets of what a target needs; the caller sums the ball in whole aligned
// blocks (points outside the ball add exact zeros) and applies its exact tests to the
// candidates, in ascending order, so its results do not depend on when the lists were built.
// That keeps a run bitwise the same across a resume, which rebuilds them at another time.
#include <vector>

#include "mesh/surface_mesh.hpp"
#include "stokes/element_grid.hpp"
#include "stokes/near_field.hpp"

namespace capsflow {

class NearNeighbourLists {
 public:
  // Points per block: a multiple of every instruction set's lanes (16 floats on AVX-512), so a
  // block's points always fall into the same lanes.
  static constexpr int kBlock = 16;
  // The skin as a fraction of the smallest blending radius: lists reach 20 % beyond the ball
  // (about 1.4x its points) and stay valid until nodes have moved relative to each other by a
  // third of an edge. Under the default random forcing at level 4 that is about every 20 steps;
  // 0.2 ran the realisation faster than 0.1 and 0.3.
  static constexpr double kSkinFraction = 0.2;

  struct Geometry {
    const Eigen::Matrix3Xd& nodes;      // 3 x N, the targets
    const Eigen::VectorXd& rho;         // N blending radii
    const Eigen::Matrix3Xd& points;     // 3 x (7 M + N), the blended point set in its fixed order
    const Eigen::Matrix3Xd& centroids;  // 3 x M
    const Eigen::VectorXd& diameter2;   // M longest edges squared
    double close2;                      // the candidates' squared distance in longest edges
  };

  // Whether the lists were built and still cover nodes with blending radii rho (the criterion
  // above; the lists' other geometry follows from the nodes). O(N).
  bool covers(const Eigen::Matrix3Xd& nodes, const Eigen::VectorXd& rho) const;
  // Rebuilds the lists on g, in parallel over targets; keeps the buffers' capacity.
  void build(const Geometry& g);

  // Target t's blocks as point ranges [16 b0, 16 b1), ascending and disjoint; their end can pass
  // the point count by up to kBlock - 1 (the caller pads the arrays with zero weights).
  const PointRange* ball(int t) const { return ball_[t].data(); }
  int ball_count(int t) const { return static_cast<int>(ball_[t].size()); }
  // Target t's candidate elements, ascending.
  const int* candidates(int t) const { return candidates_[t].data(); }
  int candidate_count(int t) const { return static_cast<int>(candidates_[t].size()); }

  // Times build() ran (diagnostics and tests).
  long builds() const { return builds_; }

 private:
  bool built_ = false;
  long builds_ = 0;
  double skin_ = 0.0;
  Eigen::Matrix3Xd built_nodes_;
  Eigen::VectorXd built_rho_;
  // per target (clear() keeps their capacity, so rebuilds on geometries seen before do not
  // allocate)
  std::vector<std::vector<PointRange>> ball_;
  std::vector<std::vector<int>> candidates_;
  // Scratch of build(), kept so that rebuilds on geometries seen before do not allocate: the
  // searches' grids and per thread the blocks found so far.
  ElementGrid element_grid_, node_grid_, centroid_grid_;
  Eigen::VectorXd diameter_;      // longest edges
  Eigen::VectorXd point_spread_;  // largest distance of an element's 7 points from its centroid
  struct alignas(64) ThreadScratch {
    std::vector<char> marked;
    std::vector<int> blocks;
  };
  std::vector<ThreadScratch> scratch_;
};

}  // namespace capsflow
