#include "run/capsule_from_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "io/config_error.hpp"
#include "membrane/tether_layout.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/isotropic_spheroid.hpp"
#include "mesh/mesh_io.hpp"

namespace capsflow {

double sphere_radius(const CapsuleConfig& c) { return std::cbrt(1.0 / c.volume_ratio); }

DerivedDensities neutral_buoyancy_densities(const CapsuleConfig& c) {
  // rho_c (V - V_r) + rho_r V_r = rho_inf V with rho_r = d rho_c and V = n V_r.
  const double inner = c.volume_ratio / (c.volume_ratio - 1.0 + c.density_ratio);
  return {inner, c.density_ratio * inner};
}

ForcingParameters make_forcing(const ForcingConfig& f) {
  const Eigen::Vector3d a(f.amplitude[0], f.amplitude[1], f.amplitude[2]);
  switch (f.type) {
    case ForcingType::random:
      return RandomForcing{a, f.tau};
    case ForcingType::sinusoidal:
      return SinusoidalForcing{a, f.period};
    case ForcingType::constant:
      return ConstantForcing{a};
    case ForcingType::none:
      break;
  }
  return NoForcing{};
}

BodyAcceleration make_body_acceleration(const SimulationConfig& config) {
  return BodyAcceleration(make_forcing(config.forcing), config.forcing.gravity ? 1.0 : 0.0,
                          config.run.seed, config.run.realization, config.time.dt,
                          config.forcing.within_step);
}

namespace {

// A spring region that holds no node of this mesh (a narrow band on a coarse mesh, a plane below
// the membrane) leaves the sphere free: refused here, naming the key, before the model is built.
void require_attached_nodes(const SimulationConfig& config, const CapsuleSetup& setup,
                            const TetherParameters& tethers) {
  try {
    tether_weights(setup.reference_membrane, Vec3::Zero(), setup.major_axis, setup.major_semi_axis,
                   tethers);
  } catch (const std::invalid_argument& e) {
    const bool band = tethers.region == TetherRegion::band;
    const std::string mesh =
        config.mesh.membrane_file.empty()
            ? "mesh.membrane_level = " + std::to_string(config.mesh.membrane_level)
            : "mesh.membrane_file = \"" + config.mesh.membrane_file + "\"";
    throw ConfigError(std::string(band ? "capsule.spring_band" : "capsule.spring_cut_height") +
                      " with " + mesh + ": " + e.what());
  }
}

}  // namespace

CapsuleSetup make_capsule_setup(const SimulationConfig& config) {
  const CapsuleConfig& c = config.capsule;
  CapsuleSetup setup;
  if (config.mesh.membrane_file.empty()) {
    const int level = config.mesh.membrane_level;
    // The isotropic mesh puts the spring band's edge between two rings.
    const double band_edge =
        c.sphere && c.spring_region == TetherRegion::band ? c.spring_band : 0.0;
    setup.reference_membrane =
        config.mesh.membrane_mesh == MembraneMesh::isotropic
            ? isotropic_prolate_spheroid(level, c.aspect_ratio, c.axis, band_edge)
            : prolate_spheroid(level, c.aspect_ratio, c.axis);
    setup.major_semi_axis = spheroid_axes(c.aspect_ratio).major;
  } else {
    setup.reference_membrane = read_mesh(config.mesh.membrane_file);
    setup.reference_membrane.nodes.colwise() -= volume_centre(setup.reference_membrane);
    setup.major_semi_axis =
        setup.reference_membrane.nodes.row(static_cast<int>(c.axis)).cwiseAbs().maxCoeff();
  }
  setup.major_axis = c.axis;
  const double shear_modulus = 1.0 / c.bond_number;
  setup.membrane.law = make_constitutive_law(choice_name(c.law), shear_modulus, c.skalak_c);
  setup.membrane.bending.modulus = c.bending_ratio / c.bond_number;
  setup.membrane.bending.spontaneous = c.spontaneous_curvature == SpontaneousCurvatureMode::zero
                                           ? SpontaneousCurvature::zero
                                           : SpontaneousCurvature::reference;
  if (c.sphere) {
    SphereSetup sphere;
    sphere.level = config.mesh.sphere_level;
    sphere.radius = sphere_radius(c);
    sphere.tethers = TetherParameters{c.spring_ratio / c.bond_number,
                                      c.spring_band,
                                      c.spring_band_edge == SpringBandEdge::clipped,
                                      c.spring_band_taper,
                                      c.spring_law,
                                      c.spring_anchor,
                                      c.spring_region,
                                      c.spring_cut_height,
                                      c.spring_weight};
    require_attached_nodes(config, setup, sphere.tethers);
    sphere.geometry = config.solver.sphere_geometry == SphereGeometry::flat
                          ? SurfaceGeometry::flat
                          : SurfaceGeometry::sphere;
    const double clearance =
        setup.reference_membrane.nodes.colwise().norm().minCoeff() - sphere.radius;
    if (!(clearance > 0.0)) {
      throw ConfigError("capsule.volume_ratio " + std::to_string(c.volume_ratio) +
                        " gives a sphere that does not fit inside the membrane");
    }
    setup.sphere = sphere;
  }
  setup.volume_correction = config.solver.volume_correction;
  setup.remove_uniform_pressure = config.solver.remove_uniform_pressure;
  setup.consistent_density = config.solver.force_density == ForceDensity::consistent;
  setup.single_layer.near_distance = config.solver.near_distance;
  setup.single_layer.quadrature.subdivision_ratio = config.solver.subdivision_ratio;
  setup.single_layer.precision = config.solver.precision == SolverPrecision::mixed
                                     ? FarFieldPrecision::mixed
                                     : FarFieldPrecision::double_precision;
  setup.flow.type = config.flow.type;
  setup.flow.rate = config.flow.rate;
  return setup;
}

}  // namespace capsflow
