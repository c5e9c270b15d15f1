#include "membrane/in_plane_elasticity.hpp"

#include <cmath>
#include <string>

#include "mesh/mesh_error.hpp"

namespace capsflow {
namespace {

// Principal stretches: l^2 are the eigenvalues of the mixed tensor C = G^-1 g. The half-gap
// from ((C11 - C22)/2)^2 + C12 C21 (rather than trace^2/4 - det) keeps l1 - l2 accurate to
// round-off near isotropy.
Eigen::Vector2d principal_stretches_of(const Eigen::Ref<const Eigen::Vector4d>& gi, double g11,
                                       double g12, double g22) {
  const double c11 = gi[0] * g11 + gi[1] * g12, c12 = gi[0] * g12 + gi[1] * g22;
  const double c21 = gi[1] * g11 + gi[2] * g12, c22 = gi[1] * g12 + gi[2] * g22;
  const double half_diff = 0.5 * (c11 - c22);
  const double gap = std::sqrt(std::max(0.0, half_diff * half_diff + c12 * c21));
  const double s1 = 0.5 * (c11 + c22) + gap;
  const double s2 = (c11 * c22 - c12 * c21) / s1;  // the smaller root without cancellation
  return {std::sqrt(s1), std::sqrt(s2)};
}

}  // namespace

InPlaneElasticity::InPlaneElasticity(const SurfaceMesh& reference, ConstitutiveLaw law)
    : law_(law), triangles_(reference.triangles) {
  validate(law_);
  const Eigen::Index m = triangles_.cols();
  inverse_metric_.resize(4, m);
  reference_area_.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    for (int j = 0; j < 3; ++j) {
      if (triangles_(j, k) < 0 || triangles_(j, k) >= reference.node_count())
        throw MeshError("triangle " + std::to_string(k) + " has a node index out of range");
    }
    const Vec3 x0 = reference.nodes.col(triangles_(0, k));
    const Vec3 e1 = reference.nodes.col(triangles_(1, k)) - x0;
    const Vec3 e2 = reference.nodes.col(triangles_(2, k)) - x0;
    const double g11 = e1.squaredNorm(), g12 = e1.dot(e2), g22 = e2.squaredNorm();
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 1e-28 * g11 * g22))
      throw MeshError("degenerate reference triangle " + std::to_string(k));
    inverse_metric_.col(k) << g22 / det, -g12 / det, g11 / det, 1.0 / det;
    reference_area_[k] = 0.5 * std::sqrt(det);
  }
  corners_ = NodeCorners(triangles_, reference.node_count());  // indices checked above
}

InPlaneElasticity::Metric InPlaneElasticity::metric(const Eigen::Matrix3Xd& nodes,
                                                    Eigen::Index k) const {
  const auto x0 = nodes.col(triangles_(0, k));
  const Vec3 e1 = nodes.col(triangles_(1, k)) - x0;
  const Vec3 e2 = nodes.col(triangles_(2, k)) - x0;
  const auto gi = inverse_metric_.col(k);
  Metric m;
  m.g11 = e1.squaredNorm();
  m.g12 = e1.dot(e2);
  m.g22 = e2.squaredNorm();
  m.trace = gi[0] * m.g11 + 2.0 * gi[1] * m.g12 + gi[2] * m.g22;
  m.det = (m.g11 * m.g22 - m.g12 * m.g12) * gi[3];
  return m;
}

double InPlaneElasticity::energy(const Eigen::Matrix3Xd& nodes) const {
  return std::visit(
      [&](const auto& p) {
        double e = 0.0;
        for (Eigen::Index k = 0; k < triangles_.cols(); ++k) {
          const Metric m = metric(nodes, k);
          e += reference_area_[k] * strain_energy(p, m.trace, m.det).w;
        }
        return e;
      },
      law_);
}

void InPlaneElasticity::add_forces(const Eigen::Matrix3Xd& nodes, Eigen::Matrix3Xd& forces) const {
  corner_forces_.resize(3, 3 * triangles_.cols());
  std::visit(
      [&](const auto& p) {
#pragma omp parallel for schedule(static)
        for (Eigen::Index k = 0; k < triangles_.cols(); ++k) {
          const auto x0 = nodes.col(triangles_(0, k));
          const Vec3 e1 = nodes.col(triangles_(1, k)) - x0;
          const Vec3 e2 = nodes.col(triangles_(2, k)) - x0;
          const auto gi = inverse_metric_.col(k);
          const double g11 = e1.squaredNorm(), g12 = e1.dot(e2), g22 = e2.squaredNorm();
          const double trace = gi[0] * g11 + 2.0 * gi[1] * g12 + gi[2] * g22;
          const double det = (g11 * g22 - g12 * g12) * gi[3];
          const StrainEnergy w = strain_energy(p, trace, det);
          // S = W_trace G^-1 + W_det (det g / det G) g^-1, and (det g) g^-1 = adj(g).
          const double wd = w.d_det * gi[3];
          const double s11 = w.d_trace * gi[0] + wd * g22;
          const double s12 = w.d_trace * gi[1] - wd * g12;
          const double s22 = w.d_trace * gi[2] + wd * g11;
          const double c = -2.0 * reference_area_[k];
          const Vec3 f1 = c * (s11 * e1 + s12 * e2);
          const Vec3 f2 = c * (s12 * e1 + s22 * e2);
          corner_forces_.col(3 * k) = -(f1 + f2);
          corner_forces_.col(3 * k + 1) = f1;
          corner_forces_.col(3 * k + 2) = f2;
        }
      },
      law_);
  corners_.gather_add(corner_forces_, forces);
}

void InPlaneElasticity::principal_stretches(const Eigen::Matrix3Xd& nodes,
                                            Eigen::Matrix2Xd& stretches) const {
  stretches.resize(2, triangles_.cols());
  for (Eigen::Index k = 0; k < triangles_.cols(); ++k) {
    const Metric m = metric(nodes, k);
    stretches.col(k) = principal_stretches_of(inverse_metric_.col(k), m.g11, m.g12, m.g22);
  }
}

void InPlaneElasticity::principal_tensions(const Eigen::Matrix3Xd& nodes,
                                           Eigen::Matrix2Xd& tensions) const {
  tensions.resize(2, triangles_.cols());
  std::visit(
      [&](const auto& p) {
        for (Eigen::Index k = 0; k < triangles_.cols(); ++k) {
          const Metric m = metric(nodes, k);
          const Eigen::Vector2d l =
              principal_stretches_of(inverse_metric_.col(k), m.g11, m.g12, m.g22);
          const StrainEnergy w = strain_energy(p, m.trace, m.det);
          tensions(0, k) = 2.0 * l[0] / l[1] * (w.d_trace + l[1] * l[1] * w.d_det);
          tensions(1, k) = 2.0 * l[1] / l[0] * (w.d_trace + l[0] * l[0] * w.d_det);
        }
      },
      law_);
}

}  // namespace capsflow
