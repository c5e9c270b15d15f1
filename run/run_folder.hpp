#pragma once
// The run folder before the first step: a new run refuses a folder that holds results (unless
// --overwrite) and records its resolved configuration; --resume reads the folder's checkpoint and
// accepts it only for the configuration the run was started with or an extension of it (a later
// time.t_end, another output.fit_window or time.stability_check).
#include <cstdint>
#include <filesystem>
#include <string>

#include "io/checkpoint.hpp"
#include "io/simulation_config.hpp"

namespace capsflow {

struct RunOptions {
  std::filesystem::path out_dir = "capsflow-run";
  bool resume = false;
  bool overwrite = false;
  bool progress = true;  // progress lines on stderr
};

// A new run: empties options.out_dir if options.overwrite, else refuses one that is not empty
// (ConfigError), and creates it.
void prepare_run_folder(const RunOptions& options);

// config.toml: the resolved configuration under a line naming the code version ("extended" when
// a resume changed time.t_end, output.fit_window or time.stability_check) and, when given, a
// comment line saying which state the run started from (run/initial_state.hpp, start_line).
void write_resolved_config(const std::filesystem::path& dir, const std::string& resolved,
                           bool extended, const std::string& start_line = "");

// --resume: the checkpoint of options.out_dir, checked against config (ConfigError when missing,
// of another configuration, past time.t_end, or of another state size than `state_size`).
Checkpoint read_resume_checkpoint(const RunOptions& options, const SimulationConfig& config,
                                  Eigen::Index state_size);

// Whether config continues the run started with `then`: equal once time.t_end, output.fit_window
// and time.stability_check (which do not change results) are taken from config.
bool extends(SimulationConfig then, const SimulationConfig& config);

}  // namespace capsflow
