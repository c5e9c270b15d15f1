#pragma once
// The corners of a triangle list grouped by node: node i's corners 3 t + c (triangles(c, t) == i)
// in ascending t. A loop over triangles that scatters into nodes (f_i += g_t,c) can instead
// compute g_t,c in parallel and then gather per node in this order: every node then receives
// its terms in the order of the serial scatter, so the result is the same bit for bit, for any
// thread count.
#include <Eigen/Dense>
#include <vector>

namespace capsflow {

class NodeCorners {
 public:
  NodeCorners() = default;
  // triangles: 3 x M node indices in [0, node_count) (not checked beyond that).
  NodeCorners(const Eigen::Matrix3Xi& triangles, Eigen::Index node_count);

  Eigen::Index node_count() const { return static_cast<Eigen::Index>(offset_.size()) - 1; }
  // Node i's corners are corner(k) for k in [begin(i), end(i)).
  int begin(Eigen::Index i) const { return offset_[i]; }
  int end(Eigen::Index i) const { return offset_[i + 1]; }
  int corner(int k) const { return corner_[k]; }

  // sum[:, i] += terms[:, corner] over node i's corners in ascending triangle order, in
  // parallel over nodes; terms is R x 3M (column 3 t + c), sum R x N (matrices or maps).
  template <class Terms, class Sum>
  void gather_add(const Terms& terms, Sum& sum) const {
    const Eigen::Index n = node_count();
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < n; ++i)
      for (int k = offset_[i]; k < offset_[i + 1]; ++k) sum.col(i) += terms.col(corner_[k]);
  }

 private:
  std::vector<int> offset_ = {0};  // N + 1
  std::vector<int> corner_;        // 3 M
};

}  // namespace capsflow
