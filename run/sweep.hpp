#pragma once
// `capsflow sweep SWEEP.toml`: a parameter sweep times N realisations, resumable like an ensemble.
// SWEEP.toml:
//   base = "fig1.toml"               # simulation config, relative to the sweep file ("" =
//   defaults) realizations = 12 jobs = 2                         # concurrent realisations out =
//   "sweep-amplitude"          # relative to the current directory set = ["mesh.membrane_level=3"]
//   # overrides applied to every point [parameters]                     # one or more keys; the
//   sweep is their Cartesian product "forcing.amplitude" = [2, 5, 10] # a list; for
//   forcing.amplitude a number means A_x = A_y = A_z "forcing.tau" = { from = 1e-3, to = 1e-2,
//   count = 4, scale = "log" }   # or a range [together]                       # optional: keys
//   varied in lockstep (lists of one length), "capsule.bond_number" = [0.5, 1] # one more axis of
//   the product, e.g. a Bond number with the "time.dt" = [2.5e-4, 5e-4]       # time step its
//   stiffness needs; [parameters] may then be empty
// Each point is an ensemble in OUT/point_<i>/; OUT/sweep.csv indexes them (directory, then one
// column per swept key with the value as given).
#include <filesystem>
#include <string>
#include <vector>

#include "io/simulation_config.hpp"

namespace capsflow {

struct SweepPlan {
  std::filesystem::path base_config;  // empty: built-in defaults
  std::vector<std::string> overrides;
  int realizations = 12;
  int jobs = 1;
  std::filesystem::path out_dir;
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> points;  // per point, one TOML value text per key
};

// Reads SWEEP.toml, with `overrides` (its own keys, e.g. "realizations=4", by the --set rules of
// io/toml_reader.hpp) applied; ConfigError naming file, line and key.
SweepPlan load_sweep_plan(const std::filesystem::path& path,
                          const std::vector<std::string>& overrides = {});

// Point p's configuration: the base, the plan's overrides, then the point's key = value pairs.
SimulationConfig sweep_point_config(const SweepPlan& plan, std::size_t point);
// Every point's configuration, in point order.
std::vector<SimulationConfig> sweep_point_configs(const SweepPlan& plan);
// Its folder under plan.out_dir: "point_000", "point_001", ...
std::string sweep_point_name(std::size_t point);

// Runs every point (skipping finished realisations); rank/ranks split realisations as ensembles do.
// A failed or diverged realisation does not stop the others; returns how many this rank had.
int run_sweep(const SweepPlan& plan, int rank = 0, int ranks = 1, bool progress = true);

// Throws std::runtime_error naming the count and where to look when failed > 0 (run_sweep's
// result; callers under MPI throw only after every rank has finished).
void throw_if_sweep_failed(const SweepPlan& plan, int failed);

}  // namespace capsflow
