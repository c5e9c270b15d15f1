#include "model/capsule_model.hpp"

#include <cmath>
#include <stdexcept>

#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "stokes/uniform_pressure.hpp"

namespace capsflow {

CapsuleModel::CapsuleModel(CapsuleSetup setup)
    : setup_(std::move(setup)),
      layout_(setup_.reference_membrane.node_count()),
      mechanics_(setup_.reference_membrane, setup_.membrane),
      membrane_operator_(setup_.reference_membrane, setup_.single_layer),
      reference_volume_(enclosed_volume(setup_.reference_membrane)),
      membrane_(setup_.reference_membrane) {
  const Eigen::Index n = layout_.membrane_nodes();
  if (setup_.sphere) {
    const SphereSetup& s = *setup_.sphere;
    if (!(s.radius > 0.0)) throw std::invalid_argument("sphere radius must be > 0");
    sphere_reference_ = icosphere(s.level, s.radius);
    springs_.emplace(setup_.reference_membrane, Vec3::Zero(), s.radius, setup_.major_axis,
                     setup_.major_semi_axis, s.tethers);
    SingleLayerOptions sphere_options = setup_.single_layer;
    sphere_options.geometry = s.geometry;
    sphere_operator_.emplace(sphere_reference_, sphere_options);
    sphere_body_ = std::make_unique<RigidBody>(sphere_reference_, Vec3::Zero(), sphere_options);
    sphere_background_.resize(3, sphere_reference_.node_count());
  }
  load_.resize(3, n);
  density_.resize(3, n);
  velocity_.resize(3, n);
  scratch_.resize(3, n);
  normal_integrals_.resize(3, n);
  nodal_area_.resize(n);
}

Eigen::VectorXd CapsuleModel::initial_state() const {
  Eigen::VectorXd y(layout_.size());
  layout_.membrane(y) = setup_.reference_membrane.nodes;
  layout_.set_sphere_centre(y, Vec3::Zero());
  layout_.set_orientation(y, Eigen::Quaterniond::Identity());
  return y;
}

// Nodal integrals of the density load -(b.(x - r_c)) n over each flat triangle: with g = b.(x - r_c)
// linear, int_T phi_i g dS = A/12 (g_i + g_0 + g_1 + g_2), so node i of triangle T receives
// -n A (g_i + sum g) / 12 and the total is -int (b.(x - r_c)) n dS = -V_h b (divergence theorem).
void CapsuleModel::add_density_load(const Eigen::Vector3d& b) {
  const Eigen::Matrix3Xd& x = membrane_.nodes;
  const Vec3 rc = last_.volume_centre;
  for (Eigen::Index k = 0; k < membrane_.triangle_count(); ++k) {
    const int i0 = membrane_.triangles(0, k), i1 = membrane_.triangles(1, k), i2 = membrane_.triangles(2, k);
    const Vec3 area_vector = 0.5 * (x.col(i1) - x.col(i0)).cross(x.col(i2) - x.col(i0));  // A n
    const double g0 = b.dot(x.col(i0) - rc), g1 = b.dot(x.col(i1) - rc), g2 = b.dot(x.col(i2) - rc);
    const double sum = g0 + g1 + g2;
    load_.col(i0) -= area_vector * ((g0 + sum) / 12.0);
    load_.col(i1) -= area_vector * ((g1 + sum) / 12.0);
    load_.col(i2) -= area_vector * ((g2 + sum) / 12.0);
  }
}

void CapsuleModel::evaluate(const Eigen::VectorXd& y, const Eigen::Vector3d& b, Eigen::VectorXd& dydt) {
  membrane_.nodes = layout_.membrane(y);
  const Eigen::Matrix3Xd& x = membrane_.nodes;
  const Vec3 sphere_centre = layout_.sphere_centre(y);
  const Eigen::Quaterniond orientation = layout_.orientation(y);

  Vec3 spring_force = Vec3::Zero(), spring_torque = Vec3::Zero();
  if (springs_) {
    mechanics_.forces(x, *springs_, sphere_centre, orientation, load_, spring_force, spring_torque);
  } else {
    mechanics_.forces(x, load_);
  }
  last_.volume_centre = volume_centre(membrane_);
  last_.volume = enclosed_volume(membrane_);
  add_density_load(b);

  nodal_area_ = nodal_areas(membrane_);
  if (setup_.consistent_density) {
    consistent_density_.solve(membrane_, load_, nodal_area_, density_);
  } else {
    density_ = load_.array().rowwise() / nodal_area_.transpose().array();
  }
  if (setup_.remove_uniform_pressure) {
    nodal_normal_integrals(membrane_, normal_integrals_);
    remove_uniform_pressure(normal_integrals_, nodal_area_, density_);
  }
  membrane_operator_.apply_self(x, density_, velocity_);

  Vec3 sphere_velocity = Vec3::Zero(), sphere_omega = Vec3::Zero();
  Vec3 net_force = load_.rowwise().sum();
  if (sphere_body_) {
    sphere_body_->translate_to(sphere_centre);
    const Eigen::Matrix3Xd& sphere_nodes = sphere_body_->nodes();
    membrane_operator_.apply_to_points(x, density_, sphere_nodes, sphere_background_);
    setup_.flow.add_to(sphere_nodes, sphere_background_);
    const Vec3 sphere_load = reference_volume_ * b + spring_force;
    const RigidMotion motion = sphere_body_->mobility(sphere_background_, sphere_load, spring_torque);
    sphere_operator_->apply_to_points(sphere_nodes, motion.traction, x, scratch_);
    velocity_ += scratch_;
    sphere_velocity = motion.velocity;
    sphere_omega = motion.angular_velocity;
    net_force += sphere_load;
  }
  setup_.flow.add_to(x, velocity_);

  dydt.resize(layout_.size());
  layout_.membrane(dydt) = velocity_;
  dydt.segment<3>(3 * layout_.membrane_nodes()) = sphere_velocity;
  layout_.set_orientation_rate(y, sphere_omega, dydt);
  last_.sphere_velocity = sphere_velocity;
  last_.sphere_angular_velocity = sphere_omega;
  last_.net_force_on_fluid = net_force;
}

double CapsuleModel::potential_energy(const Eigen::VectorXd& y, const Eigen::Vector3d& b,
                                      PotentialGradient& gradient) const {
  const Eigen::Matrix3Xd x = layout_.membrane(y);
  const Vec3 sphere_centre = layout_.sphere_centre(y);
  Eigen::Matrix3Xd& g = gradient.nodes;
  double energy = mechanics_.energy(x);
  gradient.sphere_centre.setZero();
  gradient.sphere_rotation.setZero();
  if (springs_) {
    const Eigen::Quaterniond orientation = layout_.orientation(y);
    Vec3 spring_force, spring_torque;
    mechanics_.forces(x, *springs_, sphere_centre, orientation, g, spring_force, spring_torque);
    energy += springs_->energy(x, sphere_centre, orientation) - reference_volume_ * b.dot(sphere_centre);
    gradient.sphere_centre = -spring_force - reference_volume_ * b;
    gradient.sphere_rotation = -spring_torque;
  } else {
    mechanics_.forces(x, g);
  }
  g = -g;
  // b.int_V x dV = int_V (b.x) dV: per triangle the signed tetrahedron from the origin, volume
  // v = x0.(x1 x x2)/6 and centroid (x0+x1+x2)/4; its shape derivative at node i is
  // int (b.x) n phi_i dS (the density load of add_density_load, taken about the origin).
  for (Eigen::Index k = 0; k < membrane_.triangle_count(); ++k) {
    const int i0 = membrane_.triangles(0, k), i1 = membrane_.triangles(1, k), i2 = membrane_.triangles(2, k);
    const Vec3 x0 = x.col(i0), x1 = x.col(i1), x2 = x.col(i2);
    energy += x0.dot(x1.cross(x2)) / 6.0 * b.dot(x0 + x1 + x2) / 4.0;
    const Vec3 area_vector = 0.5 * (x1 - x0).cross(x2 - x0);
    const double g0 = b.dot(x0), g1 = b.dot(x1), g2 = b.dot(x2), sum = g0 + g1 + g2;
    g.col(i0) += area_vector * ((g0 + sum) / 12.0);
    g.col(i1) += area_vector * ((g1 + sum) / 12.0);
    g.col(i2) += area_vector * ((g2 + sum) / 12.0);
  }
  return energy;
}

void CapsuleModel::correct_volume(Eigen::VectorXd& y) {
  if (!setup_.volume_correction) return;
  membrane_.nodes = layout_.membrane(y);
  const double scale = std::cbrt(reference_volume_ / enclosed_volume(membrane_));
  const Vec3 centre = volume_centre(membrane_);
  auto x = layout_.membrane(y);
  x = ((x.colwise() - centre) * scale).colwise() + centre;
}

SurfaceMesh CapsuleModel::sphere_surface(const Eigen::VectorXd& y) const {
  SurfaceMesh sphere = sphere_reference_;
  if (sphere.node_count() > 0) sphere.nodes.colwise() += layout_.sphere_centre(y);
  return sphere;
}

SurfaceMesh CapsuleModel::membrane_surface(const Eigen::VectorXd& y) const {
  SurfaceMesh m = membrane_;
  m.nodes = layout_.membrane(y);
  return m;
}

}  // namespace capsflow
