#include "run/initial_state.hpp"

#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "run/rest_state_cache.hpp"

namespace capsflow {

std::string capsule_differences(const SimulationConfig& a, const SimulationConfig& b) {
  std::string differing;
  for (const ConfigDifference& d : config_differences(a, b, {"mesh", "capsule"}))
    differing += "\n  " + d.key + ": this run " + d.first + ", saved " + d.second;
  return differing;
}

Eigen::VectorXd saved_initial_state(const SimulationConfig& config, Eigen::Index state_size) {
  const std::string& path = config.run.initial_state;
  Checkpoint saved;
  SimulationConfig saved_config;
  try {
    saved = read_checkpoint(path);
    saved_config = parse_simulation_config(saved.config_toml, {}, path);
  } catch (const std::exception& e) {
    throw ConfigError("run.initial_state: " + std::string(e.what()));
  }
  if (const std::string differing = capsule_differences(config, saved_config); !differing.empty()) {
    throw ConfigError("run.initial_state: " + path +
                      " holds a different capsule ([mesh] or [capsule] differ):" + differing);
  }
  if (saved.state.size() != state_size) {
    throw ConfigError("run.initial_state: " + path + " has a state of the wrong size");
  }
  return saved.state;
}

namespace {

bool settles(const SimulationConfig& config) {
  return config.run.initial_state.empty() && config.run.start == RunStart::settled &&
         config.forcing.gravity && config.capsule.sphere;
}

}  // namespace

StartRecord start_record(const SimulationConfig& config) {
  if (!config.run.initial_state.empty()) return {"initial_state", config.run.initial_state};
  if (settles(config)) return {"settled", rest_state_file(config).string()};
  return {"reference", ""};
}

std::string start_line(const StartRecord& start) {
  if (start.kind == "initial_state") return "# start: run.initial_state " + start.file;
  if (start.kind == "settled") return "# start: settled, the held rest state in " + start.file;
  return "# start: the reference shape";
}

std::string dry_run_start(const SimulationConfig& config) {
  const StartRecord start = start_record(config);
  if (start.kind != "settled") return start_line(start);
  return start_line(start) +
         (std::filesystem::exists(start.file)
              ? " (cached)"
              : " (not cached yet: the run computes it before its first step and stores it)");
}

Eigen::VectorXd starting_state(const SimulationConfig& config, const CapsuleModel& model,
                               bool progress) {
  if (!config.run.initial_state.empty()) return saved_initial_state(config, model.layout().size());
  if (settles(config)) return settled_state(config, model, progress).y;
  return model.initial_state();
}

}  // namespace capsflow
