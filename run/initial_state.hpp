#pragma once
// A new run's state at t = 0. run.initial_state: the state another run saved, e.g. a settled
// unforced capsule; only a state of the same capsule (equal [mesh] and [capsule] sections) is
// accepted; forcing, time, output and solver may differ. Without it, run.start: "settled" the
// capsule at rest under gravity (run/rest_state_cache.hpp), so that a fit window holds no settling
// transient, or "reference" the stress-free shape. A capsule without gravity or without a sphere
// has no settled state apart from the reference (no load; or no rest state, rising), so "settled"
// starts those from the reference, and says so in summary.json.
#include <Eigen/Core>
#include <string>

#include "io/simulation_config.hpp"
#include "model/capsule_model.hpp"

namespace capsflow {

// The saved state of config.run.initial_state; ConfigError naming the key when it cannot be read,
// holds another capsule or has a state of another size than `state_size`.
Eigen::VectorXd saved_initial_state(const SimulationConfig& config, Eigen::Index state_size);

// The [mesh] and [capsule] lines in which a and b differ ("" when they hold the same capsule).
std::string capsule_differences(const SimulationConfig& a, const SimulationConfig& b);

// Which start a run of config makes, without computing it (summary.json's "start" and
// "start_file", config.toml's start line).
struct StartRecord {
  std::string kind;  // "initial_state", "settled" or "reference"
  std::string file;  // run.initial_state or the rest-state cache file; "" for the reference
};
StartRecord start_record(const SimulationConfig& config);
std::string start_line(const StartRecord& start);  // "# start: ..." for config.toml
// --dry-run's line: the start and, when settled, whether the cache holds the state already.
std::string dry_run_start(const SimulationConfig& config);

// The state a new run of config starts from (the settled one computed if the cache lacks it).
Eigen::VectorXd starting_state(const SimulationConfig& config, const CapsuleModel& model,
                               bool progress);

}  // namespace capsflow
