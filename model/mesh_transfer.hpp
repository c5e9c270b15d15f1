#pragma once
// A capsule state carried to another membrane mesh of the same reference shape that is not a
// refinement of it (the isotropic spheroids of successive levels, mesh/isotropic_spheroid.hpp), as
// the start of the finer mesh's rest-state search where L-BFGS from the reference shape stalls (at
// level 5; model/mesh_continuation.hpp does the same for the nested icosphere levels).
//
// Each fine reference node X is projected on the nearest point of the coarse reference surface,
// in triangle T with barycentric weights w; it moves by the coarse displacement interpolated
// there, x = X + sum_i w_i (x_i - X_i) over T's corners. The membrane is then scaled about its
// volume centre to the fine reference volume V0, and the sphere's centre and orientation are
// carried as they are, as in prolong_state.
#include <Eigen/Core>

#include "model/capsule_model.hpp"

namespace capsflow {

// The state y of `coarse` on `fine`'s membrane mesh. std::invalid_argument when y is not a finite
// state of `coarse`.
Eigen::VectorXd transfer_state(const CapsuleModel& coarse, const Eigen::VectorXd& y,
                               const CapsuleModel& fine);

}  // namespace capsflow
