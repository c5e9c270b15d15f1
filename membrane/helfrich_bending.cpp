#include "membrane/helfrich_bending.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/topology.hpp"

namespace capsflow {
namespace {

// Corner indices, positions, area vector, area and unit normal of triangle t.
struct TriangleFrame {
  TriangleFrame(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xi& triangles, Eigen::Index t)
      : i{triangles(0, t), triangles(1, t), triangles(2, t)},
        x{nodes.col(i[0]), nodes.col(i[1]), nodes.col(i[2])},
        area_vector(0.5 * (x[1] - x[0]).cross(x[2] - x[0])),
        area(area_vector.norm()),
        normal(area_vector / area) {}
  int i[3];
  Vec3 x[3];
  Vec3 area_vector;
  double area;
  Vec3 normal;
};

}  // namespace

HelfrichBending::HelfrichBending(const SurfaceMesh& reference, BendingParameters params)
    : params_(params), triangles_(reference.triangles) {
  if (!(std::isfinite(params.modulus) && params.modulus >= 0.0))
    throw std::invalid_argument("bending modulus must be finite and >= 0, got " +
                                std::to_string(params.modulus));
  if (!std::isfinite(params.constant_value))
    throw std::invalid_argument("bending constant_value (spontaneous curvature) must be finite");
  build_topology(reference);  // closed, manifold, consistently oriented
  const Eigen::Index n = reference.node_count();
  corners_ = NodeCorners(triangles_, n);
  nodal_.resize(7, n);
  switch (params.spontaneous) {
    case SpontaneousCurvature::zero:
      c0_ = Eigen::VectorXd::Zero(n);
      break;
    case SpontaneousCurvature::constant:
      c0_ = Eigen::VectorXd::Constant(n, params.constant_value);
      break;
    case SpontaneousCurvature::reference:
      mean_curvature_2h(reference.nodes, c0_);
      break;
  }
}

void HelfrichBending::accumulate(const Eigen::Matrix3Xd& nodes) const {
  corner_terms_.resize(7, 3 * triangles_.cols());
#pragma omp parallel for schedule(static)
  for (Eigen::Index t = 0; t < triangles_.cols(); ++t) {
    const TriangleFrame tf(nodes, triangles_, t);
    for (int c = 0; c < 3; ++c) {
      const Vec3 opposite = tf.x[(c + 2) % 3] - tf.x[(c + 1) % 3];  // e_c, counter-clockwise
      auto term = corner_terms_.col(3 * t + c);
      term.head<3>() = 0.5 * tf.normal.cross(opposite);
      term.segment<3>(3) = tf.area_vector;
      term[6] = tf.area / 3.0;
    }
  }
  nodal_.setZero();
  corners_.gather_add(corner_terms_, nodal_);
}

void HelfrichBending::mean_curvature_2h(const Eigen::Matrix3Xd& nodes,
                                        Eigen::VectorXd& two_h) const {
  accumulate(nodes);
  two_h.resize(nodes.cols());
  for (Eigen::Index i = 0; i < nodes.cols(); ++i) two_h[i] = k(i).dot(n(i).normalized()) / area(i);
}

double HelfrichBending::energy(const Eigen::Matrix3Xd& nodes) const {
  accumulate(nodes);
  double e = 0.0;
  for (Eigen::Index i = 0; i < nodes.cols(); ++i) {
    const double r = k(i).dot(n(i).normalized()) / area(i) - c0_[i];
    e += area(i) * r * r;
  }
  return 0.5 * params_.modulus * e;
}

// Reverse-mode chain rule. With s_i = k_i . n_i and e_i = (Eb/2)(s_i^2 / A_i - 2 c0 s_i + c0^2
// A_i):
//   de/dk = Eb (2H - c0) n,   de/dN = Eb (2H - c0) (I - n n^T) k / |N|,
//   de/dA = (Eb/2)(c0^2 - 4H^2).
// Each triangle then needs the gradient of phi = sum_c a_c . dA/dx_c + b . N_t + g A_t with
// a_c = de/dk at its corner c, b = sum_c de/dN, g = sum_c de/dA / 3. With dA/dx_c = n x e_c / 2,
// e_c the edge opposite c (counter-clockwise), w = (1/2) sum_c e_c x a_c, q_c = (1/2) a_c x n:
//   dphi/dx_c = (1/2) v x e_c + q_{c+1} - q_{c+2},   v = (I - n n^T) w / A + b + g n.
// The nodal sums and the corner forces are gathered per node in ascending triangle order
// (NodeCorners), so the result does not depend on the thread count.
void HelfrichBending::add_forces(const Eigen::Matrix3Xd& nodes, Eigen::Matrix3Xd& forces) const {
  accumulate(nodes);
  const double eb = params_.modulus;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < nodes.cols(); ++i) {
    const double len = n(i).norm();
    const Vec3 normal = n(i) / len;
    const Vec3 k_i = k(i);
    const double two_h = k_i.dot(normal) / area(i);
    const double r = eb * (two_h - c0_[i]);
    nodal_.col(i).head<3>() = r * normal;                                        // de/dk
    nodal_.col(i).segment<3>(3) = (r / len) * (k_i - k_i.dot(normal) * normal);  // de/dN
    nodal_(6, i) = 0.5 * eb * (c0_[i] * c0_[i] - two_h * two_h) / 3.0;           // de/dA / 3
  }
  corner_forces_.resize(3, 3 * triangles_.cols());
#pragma omp parallel for schedule(static)
  for (Eigen::Index t = 0; t < triangles_.cols(); ++t) {
    const TriangleFrame tf(nodes, triangles_, t);
    const auto& i = tf.i;
    const auto& x = tf.x;
    const Vec3& normal = tf.normal;
    Vec3 e[3], q[3];
    Vec3 w = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    double g = 0.0;
    for (int c = 0; c < 3; ++c) {
      e[c] = x[(c + 2) % 3] - x[(c + 1) % 3];
      const Vec3 ac = k(i[c]);
      w += e[c].cross(ac);
      q[c] = 0.5 * ac.cross(normal);
      b += n(i[c]);
      g += area(i[c]);
    }
    w *= 0.5;
    const Vec3 v = (w - w.dot(normal) * normal) / tf.area + b + g * normal;
    for (int c = 0; c < 3; ++c)
      corner_forces_.col(3 * t + c) = -(0.5 * v.cross(e[c]) + q[(c + 1) % 3] - q[(c + 2) % 3]);
  }
  corners_.gather_add(corner_forces_, forces);
}

}  // namespace capsflow
