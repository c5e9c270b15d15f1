#pragma once
// The settled start's state (run.start = "settled"): the held rest state of a run's capsule under
// gravity (model/rest_state.hpp), computed once and then read from a cache that runs, ensembles,
// sweeps, ladders, MPI ranks and concurrent jobs share.
//   folder  $CAPSFLOW_CACHE_DIR, else $XDG_CACHE_HOME/capsflow, else $HOME/.cache/capsflow
//   file    rest-state-<16 hex digits>.h5, a checkpoint (io/checkpoint.hpp) that run.initial_state
//           also reads; the digits are a 64-bit FNV-1a hash of rest_state_inputs(config)
//   writes  to a temporary file renamed into place, so a reader sees a whole file or none; two
//           jobs that compute the same state at once write the same content
// From membrane level 5 on (generated meshes) the search starts from the level below's settled
// state (itself cached) carried to the finer mesh (model/mesh_continuation.hpp).
// A file is used only if it holds this capsule (the [mesh] and [capsule] keys equal, as
// run.initial_state requires), so a hash collision cannot start a run from another capsule.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/simulation_config.hpp"
#include "model/capsule_model.hpp"

namespace capsflow {

// Raised with the cache's inputs' meaning changes (the solver's settings, the file's layout).
inline constexpr int kRestStateCacheVersion = 1;

std::filesystem::path rest_state_cache_directory();

// What the rest state depends on, as canonical text: the format version, the solver's settings
// (mode held, the twist seed, the tolerance), forcing.gravity (the load), the resolved [mesh] and
// [capsule] sections (to_toml) and, with mesh.membrane_file, a hash of that file's bytes. Nothing
// else enters CapsuleModel::potential_energy, except the code that evaluates it: the code version
// is part of the key, so a new version never starts from a state an older energy settled.
std::string rest_state_inputs(const SimulationConfig& config);

std::filesystem::path rest_state_file(const SimulationConfig& config);

struct SettledState {
  Eigen::VectorXd y;
  std::filesystem::path file;  // the cache file ("" without gravity: the reference is at rest)
  bool computed = false;       // false: read from the cache
};

// config's settled state: from the cache, else computed and stored (a cache that cannot be
// written costs a warning on stderr, not the run). Without gravity it is the reference state (no
// load: already at rest). ConfigError naming run.start for a capsule without a sphere (under
// gravity it rises: no rest state) or when the minimisation fails.
SettledState settled_state(const SimulationConfig& config, const CapsuleModel& model,
                           bool progress);

// The cached settled state, if the cache holds it (for --dry-run, which computes nothing).
std::optional<Eigen::VectorXd> cached_settled_state(const SimulationConfig& config,
                                                    Eigen::Index state_size);

// Fills the cache for every configuration whose run starts settled (run.start = "settled",
// run.initial_state empty), once per distinct capsule, before an ensemble's or sweep's workers
// start.
void prepare_settled_states(const std::vector<SimulationConfig>& configs, bool progress);

}  // namespace capsflow
