#pragma once
// A capsule state carried to the next finer membrane mesh (mesh continuation): a rest state found
// at level L becomes the start of the level-(L+1) search, so the fine level does not have to find
// its slow variables (sag, twist) from the reference shape; at level 5 L-BFGS from the reference
// shape stalls (relative residual 7e-4 after 9e4 evaluations), from the carried level-4 state it
// converges in about a minute (docs/notes/level-5-ladder.md).
//
// The generated membrane meshes are nested (mesh/icosphere.cpp): level L+1 keeps level L's nodes,
// in order, and adds the midpoint of every edge; triangle k of level L becomes triangles
// 4k .. 4k+3 of level L+1, (t0, ab, ca), (t1, bc, ab), (t2, ca, bc), (ab, bc, ca). The coarse
// nodes keep their positions, each new node goes to the midpoint of its deformed parent edge, and
// the membrane is scaled about its volume centre to the fine reference volume V0 (the volume
// correction's rule, so r_c stays put); the sphere's centre and orientation are carried as they
// are. The same map as capsflow.prolong_state (python/capsflow/prolongation.py).
#include <Eigen/Core>

#include "model/capsule_model.hpp"

namespace capsflow {

// The state y of `coarse` on `fine`'s membrane mesh. std::invalid_argument when y is not a state
// of `coarse` or the fine mesh is not the coarse one refined as above.
Eigen::VectorXd prolong_state(const CapsuleModel& coarse, const Eigen::VectorXd& y,
                              const CapsuleModel& fine);

// The state of `fine` whose membrane is `surface` (fine's triangles) scaled about its volume centre
// to fine's reference volume, with the sphere's centre and orientation of the coarse state y: the
// last step of prolong_state and transfer_state (model/mesh_transfer.hpp).
Eigen::VectorXd carried_state(const SurfaceMesh& surface, const Eigen::VectorXd& y,
                              const CapsuleModel& fine);

}  // namespace capsflow
