#include "io/level_resolution.hpp"

#include <algorithm>
#include <string>

#include "io/config_error.hpp"

namespace capsflow {

std::optional<LevelResolution> level_resolution(int membrane_level) {
  for (const LevelResolution& r : kLevelResolutions)
    if (r.membrane_level == membrane_level) return r;
  return std::nullopt;
}

double level_time_step(const SimulationConfig& config) {
  const auto row = level_resolution(std::max(config.mesh.membrane_level, 1));
  if (!row)
    throw ConfigError("time.dt: no measured time step for mesh.membrane_level = " +
                      std::to_string(config.mesh.membrane_level) +
                      " (levels 0 to 5 have one); set time.dt");
  return config.forcing.type == ForcingType::random ? std::min(row->dt, config.forcing.tau)
                                                    : row->dt;
}

}  // namespace capsflow
