#pragma once
// Turns a validated SimulationConfig into the model's setup and forcing, deriving everything that
// the configuration does not state twice (docs/model.md §1):
//   membrane moduli: Gs = 1/Bo, Eb = bending_ratio/Bo, ks = spring_ratio/Bo;
//   sphere radius a_r = (V / V_r)^(-1/3) (a_c = 1); neutral buoyancy fixes the fluid densities,
//   rho_c/rho_inf = volume_ratio / (volume_ratio - 1 + density_ratio), rho_r = density_ratio rho_c.
#include "forcing/body_acceleration.hpp"
#include "io/simulation_config.hpp"
#include "model/capsule_model.hpp"

namespace capsflow {

CapsuleSetup make_capsule_setup(const SimulationConfig& config);
ForcingParameters make_forcing(const ForcingConfig& config);
// The run's body acceleration: forcing, gravity, (seed, realization), time.dt and
// forcing.within_step.
BodyAcceleration make_body_acceleration(const SimulationConfig& config);

struct DerivedDensities {
  double inner_fluid;  // rho_c / rho_inf
  double sphere;       // rho_r / rho_inf
};
DerivedDensities neutral_buoyancy_densities(const CapsuleConfig& config);
double sphere_radius(const CapsuleConfig& config);

}  // namespace capsflow
