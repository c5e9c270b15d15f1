#include "mesh/node_corners.hpp"

namespace capsflow {

NodeCorners::NodeCorners(const Eigen::Matrix3Xi& triangles, Eigen::Index node_count)
    : offset_(static_cast<std::size_t>(node_count) + 1, 0),
      corner_(3 * static_cast<std::size_t>(triangles.cols())) {
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c) ++offset_[triangles(c, t) + 1];
  for (Eigen::Index i = 0; i < node_count; ++i) offset_[i + 1] += offset_[i];
  std::vector<int> next(offset_.begin(), offset_.end() - 1);
  // Triangles in ascending order, so each node's corners come out ascending.
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c) corner_[next[triangles(c, t)]++] = static_cast<int>(3 * t + c);
}

}  // namespace capsflow
