#include "run/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/code_version.hpp"
#include "io/json_writer.hpp"
#include "io/trajectory_writer.hpp"
#include "run/capsule_from_config.hpp"

namespace capsflow {
namespace {

void write_migration(JsonWriter& json, const std::optional<MigrationVelocity>& migration) {
  if (!migration) {
    json.key("migration_velocity").begin_array().end_array();
    return;
  }
  const MigrationVelocity& m = *migration;
  json.field("migration_velocity", std::vector<double>(m.velocity.begin(), m.velocity.end()))
      .field("migration_velocity_stderr",
             std::vector<double>(m.standard_error.begin(), m.standard_error.end()))
      .field("fit_samples", static_cast<long long>(m.samples));
}

void write_derived(JsonWriter& json, const SimulationConfig& config) {
  const CapsuleConfig& c = config.capsule;
  const DerivedDensities rho = neutral_buoyancy_densities(c);
  json.key("derived")
      .begin_object()
      .field("sphere_radius", c.sphere ? sphere_radius(c) : 0.0)
      .field("inner_density_ratio", rho.inner_fluid)
      .field("sphere_density_ratio", rho.sphere);
  if (config.forcing.type == ForcingType::random)
    json.field("noise_lambda", noise_lambda(config.time.dt, config.forcing.tau));
  json.end_object();
}

}  // namespace

void summarise_trajectory(const std::filesystem::path& dir, const SimulationConfig& config,
                          RunSummary& s) {
  const TrajectoryTable table = read_trajectory(dir / "trajectory.csv");
  const auto t = table.column("t");
  const auto x = table.column("xc"), y = table.column("yc"), z = table.column("zc");
  s.migration = fit_migration_velocity(t, {x, y, z}, config.output.fit_window[0],
                                       config.output.fit_window[1]);
  const auto volume = table.column("volume");
  s.volume_drift = 0.0;
  for (double v : volume)
    s.volume_drift = std::max(s.volume_drift, std::abs(v / volume.front() - 1.0));
}

void write_summary(const std::filesystem::path& dir, const SimulationConfig& config,
                   const RunSummary& s, const std::string& status, const std::string& message) {
  JsonWriter json;
  json.begin_object()
      .field("format_version", kSummaryFormatVersion)
      .field("code_version", code_version())
      .field("status", status)
      .field("message", message)
      .field("steps", static_cast<long long>(s.steps))
      .field("t_end", config.time.t_end)
      .field("dt", config.time.dt);
  write_migration(json, s.migration);
  json.field("fit_window",
             std::vector<double>{config.output.fit_window[0], config.output.fit_window[1]})
      .field("volume_drift", s.volume_drift)
      .field("wall_seconds", s.wall_seconds)
      .field("steps_per_second", s.steps_per_second)
      .field("resumed", s.resumed)
      .field("start", s.start)
      .field("start_file", s.start_file);
  if (s.stability) {
    json.key("time_step_stability")
        .begin_object()
        .field("stiffest_rate", s.stability->stiffest_rate)
        .field("dt_times_rate", s.stability->stability_number)
        .field("integrator_limit", s.stability->interval)
        .field("largest_stable_dt", s.stability->largest_stable_dt);
    // rkc: integrator_limit is beta(s) of the stage count chosen at the first state.
    if (s.stability->stages > 0) json.field("stages", static_cast<long long>(s.stability->stages));
    json.end_object();
  }
  write_derived(json, config);
  json.end_object();
  write_file_atomically(dir / "summary.json",
                        [&](std::ostream& out) { out << json.str() << '\n'; });
}

}  // namespace capsflow
