#pragma once
// summary.json of a run folder (format_version 1): status ("completed", "interrupted",
// "diverged", "failed") and message, the migration velocity fitted over output.fit_window, the
// volume drift, timing, the time-step stability estimate and derived quantities.
// docs/reference/output-formats.md lists its keys.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "analysis/migration_velocity.hpp"
#include "io/simulation_config.hpp"
#include "run/time_step_stability.hpp"

namespace capsflow {

inline constexpr long long kSummaryFormatVersion = 1;

struct RunSummary {
  std::optional<MigrationVelocity> migration;
  double volume_drift = 0.0;  // max |V(t)/V(0) - 1| over the run (rows written)
  double wall_seconds = 0.0;
  double steps_per_second = 0.0;
  std::int64_t steps = 0;
  bool resumed = false;
  std::string start = "reference";  // run/initial_state.hpp, StartRecord
  std::string start_file;
  std::optional<TimeStepStability> stability;  // time.stability_check: at the run's first state
};

// The fit and the volume drift from dir/trajectory.csv, so a resumed run's summary covers the
// whole run.
void summarise_trajectory(const std::filesystem::path& dir, const SimulationConfig& config,
                          RunSummary& summary);

// dir/summary.json, written atomically.
void write_summary(const std::filesystem::path& dir, const SimulationConfig& config,
                   const RunSummary& summary, const std::string& status,
                   const std::string& message);

}  // namespace capsflow
