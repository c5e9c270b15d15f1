#pragma once
// A mesh-convergence ladder: one configuration's ensemble at successive membrane levels, the same
// noise realisations (run.seed, run.realization k) at every level, each level started from its
// own settled capsule, so that the migration's discretisation error can be measured by paired
// differences and extrapolated (analysis/mesh_convergence.hpp).
//
// Layout of the ladder folder DIR, for each level l:
//   DIR/level_<l>/settle/realization_0000/  the unforced run (forcing.type = "none", volume
//                                           correction on, t = 0 .. settle_time) from the level's
//                                           start (run.start: by default its rest state, computed
//                                           before the settling runs) or from settle_from's state,
//                                           whose checkpoint.h5 is the level's settled state
//   DIR/level_<l>/realization_<k>/          the forced runs from that state (an ensemble folder
//                                           `capsflow analyze` reads)
//   DIR/convergence.csv, convergence.json   the table (write_convergence_table)
// The ladder sets mesh.membrane_level, mesh.sphere_level and time.dt per level (ladder_rung); every
// other key is the configuration's. Resumable as `capsflow ensemble`: rerunning continues,
// finished runs are skipped; a settled state is used only once its run completed.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analysis/mesh_convergence.hpp"
#include "io/simulation_config.hpp"
#include "run/ensemble.hpp"

namespace capsflow {

// The resolution of one membrane level.
struct LadderRung {
  int membrane_level;
  int sphere_level;
  double dt;  // accurate and stable at this level, before the forcing's limit (ladder_rung)
};

// The rung of membrane level 1..5 for this configuration: the measured table
// (io/level_resolution.hpp), with dt <= forcing.tau for random forcing (the noise must be
// resolved). ConfigError for other levels.
LadderRung ladder_rung(int membrane_level, const SimulationConfig& config);

struct ConvergenceLadderOptions {
  // The ladder folder (out_dir), the realisations, jobs and ranks: each level's ensemble's.
  EnsembleOptions runs{.out_dir = "capsflow-converge", .realizations = 4};
  std::vector<int> levels{2, 3, 4};  // consecutive, ascending
  double settle_time = 50.0;  // unforced run per level (the level-2 to 4 capsules settle by 50)
  // Where each settling run starts: empty for the configuration's run.start (by default the
  // level's rest state, which the unforced run then only has to confirm), else a state file path
  // in which "{level}" stands for the membrane level (e.g. from scripts/rest_state.py).
  std::string settle_from;
  // Under MPI: all ranks' outcomes on rank 0, and a barrier (identity / nothing without MPI).
  std::function<std::vector<RealizationOutcome>(std::vector<RealizationOutcome>)> gather;
  std::function<void()> barrier;
};

std::filesystem::path level_directory(const std::filesystem::path& ladder_dir, int level);
std::filesystem::path settled_state_path(const std::filesystem::path& ladder_dir, int level);

// The unforced settling run of a level and the forced runs from its settled state.
SimulationConfig settle_config(const SimulationConfig& config, int level, double settle_time,
                               const std::string& settle_from = "");
SimulationConfig forced_config(const SimulationConfig& config, int level,
                               const std::filesystem::path& settled_state);

struct LadderLevelOutcome {
  int level;
  std::vector<RealizationOutcome> forced;  // on rank 0: every rank's
};

// Settles every level (levels shared out over ranks and jobs), then runs each level's ensemble.
// Throws Interrupted on a stop request (rerun to continue) and std::runtime_error where a level
// could not be settled. Rank 0 writes each level's ensemble.json.
std::vector<LadderLevelOutcome> run_convergence_ladder(const SimulationConfig& config,
                                                       const ConvergenceLadderOptions& options);

struct LadderAnalysis {
  std::vector<LadderRung> rungs;
  std::vector<std::string> realizations;  // completed at every level, ascending
  std::vector<std::vector<double>> u_z;   // [level][realisation]
  std::array<double, 2> window{};
  MeshConvergence convergence;
};

// u_z of every realisation completed at all levels, fitted over the window, and its convergence.
LadderAnalysis analyze_convergence_ladder(const std::filesystem::path& ladder_dir,
                                          const SimulationConfig& config,
                                          const std::vector<int>& levels,
                                          std::array<double, 2> window);

// Writes DIR/convergence.csv (one row per level) and DIR/convergence.json; returns the JSON.
std::string write_convergence_table(const std::filesystem::path& ladder_dir,
                                    const LadderAnalysis& a);

}  // namespace capsflow
