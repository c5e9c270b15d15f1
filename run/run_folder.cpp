#include "run/run_folder.hpp"

#include "base/atomic_file.hpp"
#include "base/code_version.hpp"
#include "io/config_error.hpp"

namespace capsflow {

namespace fs = std::filesystem;

void prepare_run_folder(const RunOptions& options) {
  const fs::path& dir = options.out_dir;
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    if (!options.overwrite) {
      throw ConfigError(
          dir.string() +
          " already holds results; use --overwrite to replace them or --resume to continue");
    }
    fs::remove_all(dir);
  }
  fs::create_directories(dir);
}

void write_resolved_config(const fs::path& dir, const std::string& resolved, bool extended,
                           const std::string& start_line) {
  write_file_atomically(dir / "config.toml", [&](std::ostream& out) {
    out << "# capsflow " << code_version() << ", resolved configuration (format 1)"
        << (extended ? ", extended" : "") << '\n';
    if (!start_line.empty()) out << start_line << '\n';
    out << resolved;
  });
}

Checkpoint read_resume_checkpoint(const RunOptions& options, const SimulationConfig& config,
                                  Eigen::Index state_size) {
  const fs::path& dir = options.out_dir;
  if (!fs::exists(dir / "checkpoint.h5")) {
    throw ConfigError("--resume: no checkpoint.h5 in " + dir.string());
  }
  const Checkpoint c = read_checkpoint(dir / "checkpoint.h5");
  const SimulationConfig started_with = parse_simulation_config(c.config_toml, {}, dir.string());
  if (!(started_with == config)) {
    if (!extends(started_with, config)) {
      std::string differing;
      for (const ConfigDifference& d : config_differences(config, started_with))
        differing += "\n  " + d.key + ": now " + d.first + ", started with " + d.second;
      throw ConfigError("--resume: the configuration differs from the one " + dir.string() +
                        " was started with (see its config.toml); only time.t_end, "
                        "output.fit_window and time.stability_check may change:" +
                        differing);
    }
    if (c.step > total_steps(config.time)) {
      throw ConfigError(
          "--resume: time.t_end = " + std::to_string(config.time.t_end) +
          " is before the checkpoint's t = " + std::to_string(c.step * config.time.dt));
    }
  }
  if (c.state.size() != state_size)
    throw ConfigError("--resume: checkpoint state has the wrong size");
  return c;
}

bool extends(SimulationConfig then, const SimulationConfig& config) {
  then.time.t_end = config.time.t_end;
  then.output.fit_window = config.output.fit_window;
  then.time.stability_check = config.time.stability_check;
  return then == config;
}

}  // namespace capsflow
