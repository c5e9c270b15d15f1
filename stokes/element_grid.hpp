#pragma once
// Uniform cell grid over points (element centroids, nodes, quadrature points), rebuilt every call
// from the current geometry in O(M) without reallocating once its buffers have grown: finds every
// item within a radius of a query point by scanning the cells around the point (27 cells when the
// cell size is the radius, 125 with halo 2 when it is half the radius).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace capsflow {

class ElementGrid {
 public:
  // centroids: 3 x M; cell_size > 0.
  void build(const Eigen::Matrix3Xd& centroids, double cell_size);

  // Calls visit(e) for every item in the 3x3x3 block of cells around x, in a fixed order (cells
  // lexicographically, items by index), so callers' sums are reproducible.
  template <class Visitor>
  void for_each_candidate(const Vec3& x, Visitor&& visit) const {
    std::array<long, 3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      const long c = static_cast<long>(std::floor((x[d] - origin_[d]) / cell_size_));
      lo[d] = std::max(0L, c - 1);
      hi[d] = std::min(dims_[d] - 1, c + 1);
      if (lo[d] > hi[d]) return;
    }
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) {
          const long cell = (i * dims_[1] + j) * dims_[2] + k;
          for (int p = cell_start_[cell]; p < cell_start_[cell + 1]; ++p) visit(items_[p]);
        }
  }

  // Calls visit(begin, end) for the ranges of positions in items() that hold the items of the
  // (2 halo + 1)^3 cells around x: cells adjacent in the last index are contiguous in items(), so
  // there are at most (2 halo + 1)^2 ranges, visited in a fixed order.
  template <class Visitor>
  void for_each_run(const Vec3& x, int halo, Visitor&& visit) const {
    std::array<long, 3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      const long c = static_cast<long>(std::floor((x[d] - origin_[d]) / cell_size_));
      lo[d] = std::max(0L, c - halo);
      hi[d] = std::min(dims_[d] - 1, c + halo);
      if (lo[d] > hi[d]) return;
    }
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j) {
        const long row = (i * dims_[1] + j) * dims_[2];
        const int begin = cell_start_[row + lo[2]], end = cell_start_[row + hi[2] + 1];
        if (end > begin) visit(begin, end);
      }
  }

  // Like for_each_run, for the cells that can hold an item within `radius` of x: only the columns
  // of cells (fixed first two indices) the ball reaches, and in each only the cells its chord
  // spans, so a ball scans about half the cells of its bounding block. Conservative by 1e-9 cells
  // against rounding. At most (2 radius / cell size + 2)^2 ranges.
  template <class Visitor>
  void for_each_run_in_ball(const Vec3& x, double radius, Visitor&& visit) const {
    const double margin = 1e-9 * cell_size_;
    const double r = radius + margin;
    std::array<long, 3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max(0L, static_cast<long>(std::floor((x[d] - r - origin_[d]) / cell_size_)));
      hi[d] = std::min(dims_[d] - 1,
                       static_cast<long>(std::floor((x[d] + r - origin_[d]) / cell_size_)));
      if (lo[d] > hi[d]) return;
    }
    // floor(v) for the chord's cell indices, inline: std::floor is a library call on the
    // baseline x86-64 target, and this loop runs (2 radius / cell size + 2)^2 times per target.
    const auto floor_index = [](double v) {
      const long i = static_cast<long>(v);
      return i - static_cast<long>(v < static_cast<double>(i));
    };
    const double per_cell = 1.0 / cell_size_;
    // Distance from x to the slab of cells with index c along d (0 inside it), less the margin.
    const auto gap = [&](int d, long c) {
      const double low = origin_[d] + static_cast<double>(c) * cell_size_;
      return std::max(0.0, std::max(low - x[d], x[d] - (low + cell_size_)) - margin);
    };
    for (long i = lo[0]; i <= hi[0]; ++i) {
      const double gx = gap(0, i);
      for (long j = lo[1]; j <= hi[1]; ++j) {
        const double gy = gap(1, j);
        const double chord2 = r * r - gx * gx - gy * gy;
        if (chord2 < 0.0) continue;
        const double h = std::sqrt(chord2);
        const long k0 = std::max(lo[2], floor_index((x[2] - h - origin_[2]) * per_cell));
        const long k1 = std::min(hi[2], floor_index((x[2] + h - origin_[2]) * per_cell));
        if (k0 > k1) continue;
        const long row = (i * dims_[1] + j) * dims_[2];
        const int begin = cell_start_[row + k0], end = cell_start_[row + k1 + 1];
        if (end > begin) visit(begin, end);
      }
    }
  }

  // Item indices sorted by cell (stable in the index within a cell).
  const std::vector<int>& items() const { return items_; }

 private:
  Vec3 origin_ = Vec3::Zero();
  double cell_size_ = 1.0;
  std::array<long, 3> dims_{1, 1, 1};
  std::vector<int> cell_start_;
  std::vector<int> items_;
  std::vector<long> item_cell_;
};

}  // namespace capsflow
