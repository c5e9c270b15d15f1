#include "run/rest_state_cache.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "base/code_version.hpp"
#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "model/mesh_continuation.hpp"
#include "model/mesh_transfer.hpp"
#include "model/rest_state.hpp"
#include "run/capsule_from_config.hpp"
#include "run/initial_state.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

// The settled start's solver settings, part of the cache key.
constexpr RestStateOptions kSettledOptions{};
// From this membrane level on, a generated membrane's rest state starts from the next coarser
// level's (cached) one carried to this mesh (model/mesh_continuation.hpp for the nested icosphere
// levels, model/mesh_transfer.hpp for the isotropic ones), not from the twisted reference shape: at
// level 5 L-BFGS from the reference stalls on either mesh, from level 4's state it converges.
constexpr int kContinuationLevel = 5;

bool by_continuation(const SimulationConfig& config) {
  return config.mesh.membrane_file.empty() && config.mesh.membrane_level >= kContinuationLevel;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t h) {
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(h));
  return digits;
}

// The [name] section of to_toml's text, its header included.
std::string toml_section(const std::string& toml, const std::string& name) {
  std::istringstream in(toml);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.front() == '[') inside = line == "[" + name + "]";
    if (inside && !line.empty()) out += line + '\n';
  }
  return out;
}

Eigen::Vector3d gravity_load(const SimulationConfig& config) {
  return {0.0, 0.0, config.forcing.gravity ? -1.0 : 0.0};  // forcing/body_acceleration.hpp
}

// One computation per cache file in this process: ensemble jobs and Python threads that ask for
// the same state at once wait for the first.
std::mutex& file_mutex(const fs::path& file) {
  static std::mutex guard;
  static std::map<fs::path, std::mutex> mutexes;
  std::lock_guard lock(guard);
  return mutexes[file];
}

std::optional<Eigen::VectorXd> read_cached(const SimulationConfig& config, const fs::path& file,
                                           Eigen::Index state_size) {
  if (!fs::is_regular_file(file)) return std::nullopt;
  SimulationConfig reading = config;
  reading.run.initial_state = file.string();
  try {
    return saved_initial_state(reading, state_size);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "capsflow: warning: ignoring the rest-state cache file %s (%s)\n",
                 file.c_str(), e.what());
    return std::nullopt;
  }
}

}  // namespace

fs::path rest_state_cache_directory() {
  if (const char* dir = std::getenv("CAPSFLOW_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "capsflow";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "capsflow";
  throw ConfigError(
      "run.start = \"settled\": no folder for the rest-state cache (set CAPSFLOW_CACHE_DIR, "
      "XDG_CACHE_HOME or HOME), or use run.start = \"reference\"");
}

std::string rest_state_inputs(const SimulationConfig& config) {
  std::ostringstream key;
  key << "# capsflow rest state, cache format " << kRestStateCacheVersion << "\n"
      << "code_version = '" << code_version() << "'\n"
      << "mode = 'held'\ntwist_degrees = " << kSettledOptions.twist_degrees
      << "\ntolerance = " << kSettledOptions.tolerance
      << "\ngravity = " << (config.forcing.gravity ? "true" : "false") << "\n";
  if (by_continuation(config))
    key << "start = 'level " << config.mesh.membrane_level - 1 << " rest state, "
        << (config.mesh.membrane_mesh == MembraneMesh::icosphere ? "prolonged" : "transferred")
        << "'\n";
  const std::string toml = to_toml(config);
  key << toml_section(toml, "mesh") << toml_section(toml, "capsule");
  if (!config.mesh.membrane_file.empty()) {
    std::ifstream in(config.mesh.membrane_file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    key << "membrane_file_fnv1a = '" << hex(fnv1a(bytes)) << "'\n";
  }
  return key.str();
}

fs::path rest_state_file(const SimulationConfig& config) {
  return rest_state_cache_directory() /
         ("rest-state-" + hex(fnv1a(rest_state_inputs(config))) + ".h5");
}

std::optional<Eigen::VectorXd> cached_settled_state(const SimulationConfig& config,
                                                    Eigen::Index state_size) {
  return read_cached(config, rest_state_file(config), state_size);
}

SettledState settled_state(const SimulationConfig& config, const CapsuleModel& model,
                           bool progress) {
  if (!config.forcing.gravity) return {model.initial_state(), {}, false};
  if (!config.capsule.sphere)
    throw ConfigError(
        "run.start = \"settled\": capsule.sphere = false has no rest state under gravity (the "
        "light inner fluid makes the capsule rise); set run.start = \"reference\"");
  const fs::path file = rest_state_file(config);
  std::lock_guard lock(file_mutex(file));
  if (auto y = read_cached(config, file, model.layout().size())) return {*y, file, false};
  if (progress)
    std::fprintf(stderr, "computing the capsule's rest state (run.start = \"settled\") for %s\n",
                 file.c_str());
  RestState rest;
  try {
    if (by_continuation(config)) {
      SimulationConfig coarse_config = config;
      --coarse_config.mesh.membrane_level;
      const CapsuleModel coarse(make_capsule_setup(coarse_config));
      const SettledState start = settled_state(coarse_config, coarse, progress);
      RestStateOptions options = kSettledOptions;
      options.twist_degrees = 0.0;  // the coarse state carries its twist
      const Eigen::VectorXd carried = config.mesh.membrane_mesh == MembraneMesh::icosphere
                                          ? prolong_state(coarse, start.y, model)
                                          : transfer_state(coarse, start.y, model);
      rest = held_rest_state(model, gravity_load(config), options, carried);
    } else {
      rest = held_rest_state(model, gravity_load(config), kSettledOptions);
    }
  } catch (const ConfigError&) {
    throw;  // the coarse level's, already named
  } catch (const std::exception& e) {
    throw ConfigError("run.start = \"settled\": " + std::string(e.what()));
  }
  try {
    fs::create_directories(file.parent_path());
    Checkpoint c;
    c.state = rest.y;
    c.config_toml = to_toml(config);
    c.code_version = code_version();
    write_checkpoint(file, c);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capsflow: warning: could not store the rest state in %s: %s\n",
                 file.c_str(), e.what());
  }
  return {rest.y, file, true};
}

void prepare_settled_states(const std::vector<SimulationConfig>& configs, bool progress) {
  std::set<fs::path> done;
  for (const SimulationConfig& config : configs) {
    if (config.run.start != RunStart::settled || !config.run.initial_state.empty() ||
        !config.forcing.gravity)
      continue;
    if (!done.insert(rest_state_file(config)).second) continue;
    const CapsuleModel model(make_capsule_setup(config));
    settled_state(config, model, progress);
  }
}

}  // namespace capsflow
