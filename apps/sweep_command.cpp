// `capsflow sweep SWEEP.toml`: a parameter sweep times N realisations (run/sweep.hpp).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/mpi_context.hpp"
#include "base/stop_request.hpp"
#include "run/initial_state.hpp"
#include "run/rest_state_cache.hpp"
#include "run/simulation.hpp"
#include "run/sweep.hpp"

namespace capsflow::apps {
namespace {

// What a sweep would run: one line per point with its values, step count and start (its initial
// state, or the settled state and whether it is cached), so a week-long sweep's typos and missing
// settled states show before it starts. Each point's capsule
// and initial state are checked as its runs would check them (the time step's stability estimate,
// seconds a point, is left to the runs); an initial state that does not exist yet (an earlier
// sweep makes it) is only noted.
void print_sweep_plan(const SweepPlan& plan) {
  std::int64_t steps = 0;
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    const SimulationConfig config = sweep_point_config(plan, p);
    const bool state_missing =
        !config.run.initial_state.empty() && !std::filesystem::exists(config.run.initial_state);
    SimulationConfig checked = config;
    if (state_missing) checked.run.initial_state.clear();
    check_simulation_inputs(checked, /*time_step=*/false);
    const std::int64_t point_steps = total_steps(config.time);
    steps += point_steps * plan.realizations;
    std::printf("%s", sweep_point_name(p).c_str());
    for (std::size_t a = 0; a < plan.keys.size(); ++a)
      std::printf("  %s=%s", plan.keys[a].c_str(), plan.points[p][a].c_str());
    std::printf("  (%lld steps", static_cast<long long>(point_steps));
    if (state_missing)
      std::printf("; initial state %s not found yet", config.run.initial_state.c_str());
    else
      std::printf("; %s", dry_run_start(config).substr(2).c_str());  // without the "# "
    std::printf(")\n");
  }
  std::printf("sweep %s: %zu points x %d realisations, %lld RK steps in all; nothing was run\n",
              plan.out_dir.c_str(), plan.points.size(), plan.realizations,
              static_cast<long long>(steps));
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  struct Arguments {
    std::string plan;
    std::vector<std::string> overrides;
    bool quiet = false;
    bool dry_run = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a parameter sweep of ensembles (resumable)");
  cmd->add_option("sweep", args->plan, "Sweep TOML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", args->overrides,
                  "Override a key of the sweep file: key=value, e.g. realizations=4 (repeatable)");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->add_flag(
      "--dry-run", args->dry_run,
      "Check every point's configuration, mesh and initial state and list the points; run "
      "nothing, write nothing");
  cmd->callback([args] {
    const SweepPlan plan =
        load_sweep_plan(args->plan, args->overrides);  // validates every point's configuration
    if (args->dry_run) {
      print_sweep_plan(plan);
      return;
    }
    const MpiContext& mpi = MpiContext::instance();
    // Every point's settled start once, on rank 0, before any rank's workers start.
    if (mpi.rank() == 0) prepare_settled_states(sweep_point_configs(plan), !args->quiet);
    mpi.barrier();
    const int failed = run_sweep(plan, mpi.rank(), mpi.size(), !args->quiet);
    mpi.barrier();
    if (stop_requested()) {
      throw Interrupted(
          "sweep " + plan.out_dir.string() +
          " stopped on request (checkpoints kept); rerun the same command to continue");
    }
    if (mpi.rank() == 0)
      std::printf("sweep %s: %zu points; analyse with `capsflow analyze %s`\n",
                  plan.out_dir.c_str(), plan.points.size(), plan.out_dir.c_str());
    throw_if_sweep_failed(plan, failed);
  });
}

}  // namespace capsflow::apps
