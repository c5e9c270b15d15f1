// `capsflow sweep SWEEP.toml`: a parameter sweep times N realisations (run/sweep.hpp).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "apps/commands.hpp"
#include "apps/mpi_context.hpp"
#include "run/sweep.hpp"

namespace capsflow::apps {

void register_sweep_command(CLI::App& app) {
  struct Arguments {
    std::string plan;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a parameter sweep of ensembles (resumable)");
  cmd->add_option("sweep", args->plan, "Sweep TOML file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->callback([args] {
    const SweepPlan plan = load_sweep_plan(args->plan);
    const MpiContext& mpi = MpiContext::instance();
    const int failed = run_sweep(plan, mpi.rank(), mpi.size(), !args->quiet);
    mpi.barrier();
    if (mpi.rank() == 0)
      std::printf("sweep %s: %zu points; analyse with `capsflow analyze %s`\n", plan.out_dir.c_str(),
                  plan.points.size(), plan.out_dir.c_str());
    throw_if_sweep_failed(plan, failed);
  });
}

}  // namespace capsflow::apps
