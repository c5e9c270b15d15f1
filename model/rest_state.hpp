#pragma once
// The capsule's held rest state under a steady body acceleration b, by minimising
// CapsuleModel::potential_energy with L-BFGS (LBFGSpp) at the reference volume V0, the sphere's
// orientation held: the state a long unforced run settles into, in seconds instead of the slowest
// mode's pace (docs/notes/rest-states-and-twist.md). The same problem as capsflow.rest_state's
// "held" mode (python/capsflow/rest_states.py):
//   variables z (the membrane nodes) and x_r (the sphere centre); the membrane is x = s z with
//   s = (V0 / V(z))^(1/3), so every iterate has volume V0 exactly, and by the chain rule
//   dU/dz = s G - (G.z) s / (3 V) dV/dz, G = dU/dx, dV/dz_i = N_i(z) (nodal normal integrals);
//   the start is the reference shape with the membrane turned by twist_degrees about the capsule's
//   axis through its volume centre, to leave the untwisted stationary point (a saddle with the
//   paper's parameters: the membrane settles turned about 14.6 degrees relative to the sphere).
// Residual: the largest nodal force imbalance |dU/dx_i - p N_i| (p the pressure of the volume
// constraint, the least-squares fit), relative to the largest nodal load |dU/dx_i| at the start.
#include <Eigen/Core>
#include <string>

#include "model/capsule_model.hpp"

namespace capsflow {

struct RestStateOptions {
  double twist_degrees = 2.0;
  // The relative residual at which the minimisation stops; the sphere's force imbalance
  // |dU/dx_r| must also be below it (relative to the same load). U's round-off bounds what the line
  // search resolves of the stiff bending modes: it ends near 3e-7 at levels 1-2 and 9e-5 at level 4
  // (13 s; the sag then agrees with scipy's to 1e-6), within the 10 x tolerance accepted.
  double tolerance = 1e-5;
  int max_iterations = 200000;
};

struct RestState {
  Eigen::VectorXd y;  // the state, volume V0, the sphere's orientation that of the start
  double energy = 0.0;
  double residual = 0.0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // x_r - r_c, the sphere's sag
  // The springs' torque on the sphere that holding its orientation takes (-dU/dphi).
  Eigen::Vector3d sphere_torque = Eigen::Vector3d::Zero();
  int evaluations = 0;  // of U and its gradient
};

// The held rest state from `start` (the model's initial_state() when empty). Throws
// std::invalid_argument for a capsule without a sphere (the light inner fluid makes it rise: no
// rest state), b = 0, a bad start or tolerance, and std::runtime_error naming the residual when
// L-BFGS ends above 10 x tolerance.
RestState held_rest_state(const CapsuleModel& model, const Eigen::Vector3d& b,
                          const RestStateOptions& options = {},
                          const Eigen::VectorXd& start = Eigen::VectorXd());

}  // namespace capsflow
