#pragma once
// The measured resolution of each membrane level, in one place: the sphere level the mesh ladder
// pairs with it (run/convergence_ladder.hpp) and the time step that a run takes when it gives no
// time.dt (io/simulation_config.cpp) and the ladder sets per level.
// dt is where accuracy, not stability, sets it: the largest stable rk2 dt at the settled capsule
// falls 8x per level (4.46e-2, 1.02e-2, 1.10e-3, 1.25e-4 at levels 2-5; docs/validation.md
// "Time-step stability", run/time_step_stability.hpp), and dt = 5e-4 at level 4 agrees with
// dt = 1e-4 to 1e-4 of the per-period sinking and with 5e-5 to 6e-6 of the excursions
// (docs/performance.md "The time step each level allows"), so 5e-4 serves levels 1-4 at <= 46 % of
// their limit; level 5 needs 1e-4 (0.8 x its limit). The sphere: level 1 (80 triangles) up to
// membrane level 2, level 2 (320, the paper's) above; at membrane level 2 the sphere's level moves
// the migration by 1.05x, within 1.3 standard errors (docs/notes/reproduction-history.md, the
// level-4 ladder).
#include <optional>

#include "io/simulation_config.hpp"

namespace capsflow {

struct LevelResolution {
  int membrane_level;
  int sphere_level;
  double dt;  // accurate and stable at this level, before the forcing's limit
};

inline constexpr LevelResolution kLevelResolutions[] = {
    {1, 1, 5e-4}, {2, 1, 5e-4}, {3, 2, 5e-4}, {4, 2, 5e-4}, {5, 2, 1e-4}};

// The measured row of a membrane level, none for levels outside 1..5.
std::optional<LevelResolution> level_resolution(int membrane_level);

// The time step of the membrane level's row (level 0, coarser and less stiff than level 1, takes
// level 1's), at most forcing.tau for random forcing (the noise must be resolved); ConfigError
// naming time.dt for a level without one.
double level_time_step(const SimulationConfig& config);

}  // namespace capsflow
