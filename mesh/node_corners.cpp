#include "mesh/node_corners.hpp"

#include <utility>

#include "mesh/compressed_rows.hpp"

namespace capsflow {

NodeCorners::NodeCorners(const Eigen::Matrix3Xi& triangles, Eigen::Index node_count) {
  // Pairs in ascending triangle order, so each node's corners come out ascending.
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(3 * static_cast<std::size_t>(triangles.cols()));
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c) pairs.emplace_back(triangles(c, t), static_cast<int>(3 * t + c));
  compress_rows(pairs, static_cast<int>(node_count), offset_, corner_);
}

}  // namespace capsflow
