#pragma once
// The configuration of one capsule simulation, dimensionless as in docs/model.md §1. The defaults
// are here (the paper's Fig. 1 baseline, docs/model.md §7, except the mesh levels and run length,
// which are chosen to run on a workstation); each key's type, allowed range and meaning are in the
// schema (io/config_schema.cpp), from which the reader, to_toml, config_differences and
// docs/reference/configuration.md come. A TOML file sets any subset; unknown keys and out-of-range
// values raise ConfigError naming the key and the range.
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/config_choices.hpp"

namespace capsflow {

struct MeshConfig {
  int membrane_level = 3;
  int sphere_level = 2;
  MembraneMesh membrane_mesh = MembraneMesh::icosphere;  // mesh/isotropic_spheroid.hpp
  std::string membrane_file;                             // "": the prolate spheroid
  bool operator==(const MeshConfig&) const = default;
};

struct CapsuleConfig {
  double aspect_ratio = 3.0;
  Axis axis = Axis::x;  // horizontal, the paper's (docs/notes/capsule-axis.md)
  double bond_number = 1.0;
  double bending_ratio = 0.1;
  double spring_ratio = 100.0;
  MembraneLaw law = MembraneLaw::skalak;
  double skalak_c = 1.0;
  SpontaneousCurvatureMode spontaneous_curvature = SpontaneousCurvatureMode::reference;
  double spring_band = 0.5;
  SpringBandEdge spring_band_edge = SpringBandEdge::nodes;  // membrane/band_weights.hpp
  double spring_band_taper = 0.0;
  TetherLaw spring_law = TetherLaw::radial;  // membrane/tether_springs.hpp
  TetherAnchor spring_anchor = TetherAnchor::surface;
  TetherRegion spring_region = TetherRegion::band;  // membrane/tether_layout.hpp
  double spring_cut_height = 0.0;
  TetherWeight spring_weight = TetherWeight::area;
  bool sphere = true;
  double density_ratio = 20.0;
  double volume_ratio = 64.0;
  bool operator==(const CapsuleConfig&) const = default;
};

struct ForcingConfig {
  ForcingType type = ForcingType::random;
  // Realizations k with A_z and -A_z are antithetic pairs (scripts/antithetic_pairs.py).
  std::array<double, 3> amplitude{10.0, 10.0, 10.0};
  double tau = 3.15e-3;
  double period = 1.0;
  bool gravity = true;
  WithinStep within_step = WithinStep::interpolated;
  bool operator==(const ForcingConfig&) const = default;
};

struct FlowConfig {
  BackgroundFlowType type = BackgroundFlowType::none;
  double rate = 0.0;
  bool operator==(const FlowConfig&) const = default;
};

struct TimeConfig {
  // A configuration that gives no time.dt takes its membrane level's measured step
  // (io/level_resolution.hpp); this is that of the default level 3.
  double dt = 5e-4;
  double t_end = 50.0;
  IntegratorType integrator = IntegratorType::rk2;
  bool stability_check = true;  // run/time_step_stability.hpp
  bool operator==(const TimeConfig&) const = default;
};

// Steps from t = 0 to t_end: what a run takes and what `sweep --dry-run` reports.
inline std::int64_t total_steps(const TimeConfig& time) {
  return std::llround(time.t_end / time.dt);
}

struct OutputConfig {
  int trajectory_every = 20;
  int snapshot_every = 20000;
  int checkpoint_every = 0;
  double checkpoint_seconds = 600;
  std::array<double, 2> fit_window{15.0, 50.0};
  int rigid_velocity_every = 0;  // Fig. 2c
  bool operator==(const OutputConfig&) const = default;
};

struct SolverConfig {
  bool volume_correction = true;  // model/capsule_model.hpp, correct_volume
  double near_distance = 3.0;
  // stokes/element_integrals.hpp; docs/performance.md measures 0.75.
  double subdivision_ratio = 1.0;
  SolverPrecision precision = SolverPrecision::double_precision;
  SphereGeometry sphere_geometry = SphereGeometry::curved;
  bool remove_uniform_pressure = true;                // stokes/uniform_pressure.hpp
  ForceDensity force_density = ForceDensity::lumped;  // mesh/consistent_density.hpp
  bool operator==(const SolverConfig&) const = default;
};

struct RunConfig {
  std::uint64_t seed = 1;
  std::uint64_t realization = 0;
  // e.g. the settled unforced capsule, so the fit window holds no settling transient. Relative
  // paths are taken from the working directory, as mesh.membrane_file.
  std::string initial_state;
  // Without initial_state: the capsule at rest under gravity (run/rest_state_cache.hpp) or the
  // stress-free reference shape, whose settling transient reaches into a fit window.
  RunStart start = RunStart::settled;
  bool operator==(const RunConfig&) const = default;
};

struct SimulationConfig {
  MeshConfig mesh;
  CapsuleConfig capsule;
  ForcingConfig forcing;
  FlowConfig flow;
  TimeConfig time;
  OutputConfig output;
  SolverConfig solver;
  RunConfig run;
  bool operator==(const SimulationConfig&) const = default;
};

// The version of the configuration format that config.toml headers record.
inline constexpr int kConfigFormatVersion = 1;

// Parses TOML text (after applying `overrides`, each "section.key=value" with the rules of
// io/toml_reader.hpp, e.g. "forcing.amplitude=[10,0,0]"), validates everything and returns the
// configuration; ConfigError names source, line, key and allowed range.
SimulationConfig parse_simulation_config(const std::string& toml_text,
                                         const std::vector<std::string>& overrides = {},
                                         const std::string& source_name = "config");
SimulationConfig load_simulation_config(const std::filesystem::path& path,
                                        const std::vector<std::string>& overrides = {});

// The resolved configuration as TOML (every key, with its value), for config.toml in a run folder.
std::string to_toml(const SimulationConfig& config);

// One key whose value differs between two configurations, with both values as TOML text.
struct ConfigDifference {
  std::string key;  // "section.key"
  std::string first, second;
  bool operator==(const ConfigDifference&) const = default;
};
// The keys (of the given sections; all when empty) whose values differ, in schema order.
std::vector<ConfigDifference> config_differences(const SimulationConfig& first,
                                                 const SimulationConfig& second,
                                                 const std::vector<std::string>& sections = {});

}  // namespace capsflow
