// `capsflow ensemble CONFIG.toml --realizations N [--first K] [--jobs J] [--out DIR] [--set ...]`:
// N independent noise realisations K .. K + N - 1 on J threads (under mpirun, the ranks share them
// out).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "apps/commands.hpp"
#include "apps/mpi_context.hpp"
#include "base/stop_request.hpp"
#include "io/simulation_config.hpp"
#include "run/ensemble.hpp"
#include "run/rest_state_cache.hpp"

namespace capsflow::apps {

void register_ensemble_command(CLI::App& app) {
  struct Arguments {
    std::string config;
    std::string out = "capsflow-ensemble";
    std::vector<std::string> overrides;
    int realizations = 16;
    long long first = 0;
    int jobs = 1;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* cmd = app.add_subcommand(
      "ensemble", "Run N independent realisations of one configuration (resumable)");
  cmd->add_option("config", args->config, "TOML configuration file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--realizations,-n", args->realizations, "Number of realisations")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--first", args->first,
                  "Index of the first realisation (runs first .. first + N - 1)")
      ->check(CLI::Range(0LL, 100000LL))
      ->capture_default_str();
  cmd->add_option("--jobs,-j", args->jobs, "Realisations run at once on this machine")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Ensemble folder")->capture_default_str();
  cmd->add_option("--set", args->overrides, "Override a key: section.key=value (repeatable)");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->callback([args] {
    const SimulationConfig config = load_simulation_config(args->config, args->overrides);
    const MpiContext& mpi = MpiContext::instance();
    EnsembleOptions options;
    options.out_dir = args->out;
    options.realizations = args->realizations;
    options.first = static_cast<std::uint64_t>(args->first);
    options.jobs = args->jobs;
    options.rank = mpi.rank();
    options.ranks = mpi.size();
    options.progress = !args->quiet;
    // The settled start once, on rank 0, before any rank's workers start.
    if (mpi.rank() == 0) prepare_settled_states({config}, options.progress);
    mpi.barrier();
    const auto outcomes = mpi.gather_outcomes(run_ensemble(config, options));
    if (mpi.rank() != 0) {
      if (stop_requested())
        throw Interrupted("rank " + std::to_string(mpi.rank()) + " stopped on request");
      return;
    }
    write_ensemble_status(options.out_dir, config, outcomes);
    int failed = 0, unfinished = 0;
    for (const auto& o : outcomes) {
      failed += (o.status == "diverged" || o.status == "failed");
      unfinished += (o.status == "interrupted" || o.status == "not started");
    }
    std::printf("ensemble %s: %zu realisations, %d failed; analyse with `capsflow analyze %s`\n",
                args->out.c_str(), outcomes.size(), failed, args->out.c_str());
    if (unfinished > 0) {
      throw Interrupted(
          "ensemble " + args->out + " stopped on request with " + std::to_string(unfinished) +
          " realisation(s) unfinished (checkpoints kept); rerun the same command to continue");
    }
    if (failed > 0)
      throw std::runtime_error(std::to_string(failed) + " realisation(s) failed, see " + args->out +
                               "/ensemble.json");
  });
}

}  // namespace capsflow::apps
