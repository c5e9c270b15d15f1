#pragma once
// A smooth, non-symmetric nodal density for the single layer's consistency tests (any smooth field
// would do; this one has no symmetry an icosphere could hide an error behind).
#include <Eigen/Core>
#include <cmath>

namespace capsflow::testing {

inline Eigen::Matrix3Xd smooth_density(const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd f(3, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    f.col(i) = Eigen::Vector3d(std::sin(x(1, i)) + 0.3, x(0, i) * x(2, i), std::cos(2.0 * x(0, i)));
  return f;
}

}  // namespace capsflow::testing
