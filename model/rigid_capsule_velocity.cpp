#include "model/rigid_capsule_velocity.hpp"

#include "mesh/geometry.hpp"
#include "stokes/iterative_mobility.hpp"

namespace capsflow {

RigidCapsuleVelocity rigid_capsule_velocity(const SurfaceMesh& membrane, const Vec3& sphere_centre,
                                            double reference_volume, const Vec3& b,
                                            const SingleLayerOptions& options) {
  const Vec3 rc = volume_centre(membrane);
  const Vec3 torque = reference_volume * (sphere_centre - rc).cross(b);
  const RigidMotion motion = iterative_mobility(membrane, rc, Vec3::Zero(), torque, options).motion;
  return {motion.velocity, motion.angular_velocity, torque};
}

}  // namespace capsflow
