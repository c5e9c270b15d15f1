#include "stokes/near_neighbour_lists.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace capsflow {
namespace {

// Searched radii are widened by this relative margin, so that rounding in a distance cannot
// leave out a point that the criterion counts in.
constexpr double kRoundingMargin = 1e-12;

// Ascending block indices -> runs of consecutive blocks as point ranges.
void append_runs(const std::vector<int>& blocks, std::vector<PointRange>& runs) {
  runs.clear();
  for (int b : blocks) {
    const int begin = b * NearNeighbourLists::kBlock;
    if (!runs.empty() && runs.back().end == begin) {
      runs.back().end += NearNeighbourLists::kBlock;
    } else {
      runs.push_back({begin, begin + NearNeighbourLists::kBlock});
    }
  }
}

}  // namespace

bool NearNeighbourLists::covers(const Eigen::Matrix3Xd& nodes, const Eigen::VectorXd& rho) const {
  const Eigen::Index n = nodes.cols();
  if (!built_ || n != built_nodes_.cols()) return false;
  Vec3 mean = Vec3::Zero();
  for (Eigen::Index i = 0; i < n; ++i) mean += nodes.col(i) - built_nodes_.col(i);
  mean /= static_cast<double>(n);
  double d2 = 0.0, growth = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    d2 = std::max(d2, (nodes.col(i) - built_nodes_.col(i) - mean).squaredNorm());
    growth = std::max(growth, rho[i] - built_rho_[i]);
  }
  return 2.0 * std::sqrt(d2) + growth <= skin_;
}

void NearNeighbourLists::build(const Geometry& g) {
  const Eigen::Index n = g.nodes.cols(), m = g.centroids.cols(), p = g.points.cols();
  const double close = std::sqrt(g.close2);
  skin_ = kSkinFraction * g.rho.minCoeff();
  // Candidates reach sqrt(close2) (longest edge + skin) + skin (the header's criterion).
  const double candidate_skin = (1.0 + close) * skin_;
  const double widen = 1.0 + kRoundingMargin;
  // The ball's points are searched element by element (an element's 7 points lie within its
  // longest edge of its centroid), then node by node, in the 27 cells of the largest searched
  // radius around the target (fewer cells to enumerate, more items to test: cheaper here).
  diameter_ = g.diameter2.array().sqrt().matrix();
  const double diameter_max = diameter_.maxCoeff();
  // How far an element's 7 points lie from its centroid: elements that far inside the searched
  // radius are listed without testing their points.
  point_spread_.resize(m);
  for (Eigen::Index e = 0; e < m; ++e) {
    double spread2 = 0.0;
    for (int q = 0; q < 7; ++q)
      spread2 = std::max(spread2, (g.points.col(7 * e + q) - g.centroids.col(e)).squaredNorm());
    point_spread_[e] = std::sqrt(spread2) * (1.0 + kRoundingMargin);
  }
  const double ball_max = (g.rho.maxCoeff() + skin_) * widen;
  element_grid_.build(g.centroids, ball_max + diameter_max);
  node_grid_.build(g.nodes, ball_max);
  centroid_grid_.build(g.centroids, (close * diameter_max + candidate_skin) * widen);
  ball_.resize(n);
  candidates_.resize(n);
  const std::size_t block_count = static_cast<std::size_t>((p + kBlock - 1) / kBlock);
  if (scratch_.size() < static_cast<std::size_t>(omp_get_max_threads()))
    scratch_.resize(omp_get_max_threads());
  for (ThreadScratch& s : scratch_) {
    if (s.marked.size() < block_count) s.marked.resize(block_count, 0);
    s.blocks.reserve(block_count);  // any target may come to any thread
  }
#pragma omp parallel
  {
    std::vector<char>& marked = scratch_[omp_get_thread_num()].marked;
    std::vector<int>& blocks = scratch_[omp_get_thread_num()].blocks;
#pragma omp for schedule(dynamic, 16)
    for (Eigen::Index t = 0; t < n; ++t) {
      const Vec3 x = g.nodes.col(t);
      const double reach = (g.rho[t] + skin_) * widen;
      blocks.clear();
      const auto mark_block = [&](Eigen::Index i) {
        const int b = static_cast<int>(i / kBlock);
        if (!marked[b]) marked[b] = 1, blocks.push_back(b);
      };
      const auto mark = [&](Eigen::Index i) {
        if ((g.points.col(i) - x).squaredNorm() < reach * reach) mark_block(i);
      };
      element_grid_.for_each_candidate(x, [&](int e) {
        const double d2 = (g.centroids.col(e) - x).squaredNorm();
        const double outer = reach + point_spread_[e], inner = reach - point_spread_[e];
        if (d2 >= outer * outer) return;
        const Eigen::Index first = 7 * static_cast<Eigen::Index>(e);
        if (inner > 0.0 && d2 < inner * inner) {  // all 7 points inside: at most two blocks
          mark_block(first);
          mark_block(first + 6);
          return;
        }
        for (int q = 0; q < 7; ++q) mark(first + q);
      });
      node_grid_.for_each_candidate(x, [&](int j) { mark(7 * m + j); });
      std::sort(blocks.begin(), blocks.end());
      for (int b : blocks) marked[b] = 0;
      append_runs(blocks, ball_[t]);
      std::vector<int>& candidates = candidates_[t];
      candidates.clear();
      centroid_grid_.for_each_candidate(x, [&](int e) {
        const double limit = (close * diameter_[e] + candidate_skin) * widen;
        if ((g.centroids.col(e) - x).squaredNorm() < limit * limit) candidates.push_back(e);
      });
      std::sort(candidates.begin(), candidates.end());
    }
  }
  built_nodes_ = g.nodes;
  built_rho_ = g.rho;
  built_ = true;
  ++builds_;
}

}  // namespace capsflow
