// `capsflow converge CONFIG.toml --levels 2,3,4 --realizations N [--out DIR] [--set ...]`: the
// configuration's ensemble at successive membrane levels with the same noise, each level from its
// own settled state, and the migration's mesh convergence (run/convergence_ladder.hpp); resumable,
// and under mpirun the ranks share the runs out.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "apps/commands.hpp"
#include "apps/mpi_context.hpp"
#include "base/stop_request.hpp"
#include "io/simulation_config.hpp"
#include "run/convergence_ladder.hpp"

namespace capsflow::apps {
namespace {

void print_convergence(const std::string& dir, const LadderAnalysis& a) {
  const MeshConvergence& m = a.convergence;
  std::printf("ladder %s: u_z over t in [%g, %g], %zu realisations completed at every level\n",
              dir.c_str(), a.window[0], a.window[1], a.realizations.size());
  for (std::size_t i = 0; i < m.levels.size(); ++i) {
    std::printf("  level %d (dt %g): u_z = %.4e  statistical error %.2e  discretisation error %.2e",
                m.levels[i], a.rungs[i].dt, m.per_level[i].mean, m.per_level[i].standard_error,
                m.discretisation[i]);
    if (i > 0)
      std::printf("  paired difference %+.3e +- %.2e", m.steps[i - 1].difference.mean,
                  m.steps[i - 1].difference.standard_error);
    std::printf("\n");
  }
  const RichardsonEstimate& r = m.richardson;
  if (r.observed_order)
    std::printf("  observed order %.3g +- %.2g", *r.observed_order,
                r.observed_order_error ? *r.observed_order_error : NAN);
  else
    std::printf("  no observed order (needs 3 levels with differences of one sign)");
  std::printf("; orders %.3g .. %.3g: Richardson limit %.4e in [%.4e, %.4e]\n", r.order_lower,
              r.order_upper, r.limit, r.lower, r.upper);
  std::printf(
      "table: %s/convergence.csv, %s/convergence.json; plot: PYTHONPATH=build/python:python "
      "/usr/bin/python3 -m capsflow_plots convergence %s\n",
      dir.c_str(), dir.c_str(), dir.c_str());
}

}  // namespace

void register_converge_command(CLI::App& app) {
  struct Arguments {
    std::string config;
    std::string out = "capsflow-converge";
    std::vector<std::string> overrides;
    std::vector<int> levels{2, 3, 4};
    int realizations = 4;
    long long first = 0;
    int jobs = 1;
    double settle_time = 50.0;
    std::string settle_from;
    bool quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* cmd = app.add_subcommand(
      "converge",
      "Mesh convergence: the same realisations at successive membrane levels (resumable)");
  cmd->add_option("config", args->config, "TOML configuration file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--levels", args->levels, "Consecutive membrane levels, coarse to fine")
      ->delimiter(',')
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_option("--realizations,-n", args->realizations, "Number of realisations per level")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--first", args->first, "Index of the first realisation")
      ->check(CLI::Range(0LL, 100000LL))
      ->capture_default_str();
  cmd->add_option("--jobs,-j", args->jobs, "Runs at once on this machine")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--settle-time", args->settle_time,
                  "Length of each level's unforced settling run (forcing.type = \"none\")")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--settle-from", args->settle_from,
                  "State each settling run starts from, {level} standing for the level "
                  "(default: run.start, by default the level's rest state)");
  cmd->add_option("--out", args->out, "Ladder folder")->capture_default_str();
  cmd->add_option("--set", args->overrides, "Override a key: section.key=value (repeatable)");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->callback([args] {
    const SimulationConfig config = load_simulation_config(args->config, args->overrides);
    const MpiContext& mpi = MpiContext::instance();
    const ConvergenceLadderOptions options{
        .runs = {.out_dir = args->out,
                 .first = static_cast<std::uint64_t>(args->first),
                 .realizations = args->realizations,
                 .jobs = args->jobs,
                 .rank = mpi.rank(),
                 .ranks = mpi.size(),
                 .progress = !args->quiet},
        .levels = args->levels,
        .settle_time = args->settle_time,
        .settle_from = args->settle_from,
        .gather =
            [&mpi](std::vector<RealizationOutcome> mine) {
              return mpi.gather_outcomes(std::move(mine));
            },
        .barrier = [&mpi] { mpi.barrier(); }};
    const auto levels = run_convergence_ladder(config, options);
    if (stop_requested())
      throw Interrupted(
          "ladder " + args->out +
          " stopped on request (checkpoints kept); rerun the same command to continue");
    if (mpi.rank() != 0) return;
    int failed = 0;
    for (const auto& level : levels)
      for (const auto& o : level.forced) failed += (o.status == "diverged" || o.status == "failed");
    const LadderAnalysis a =
        analyze_convergence_ladder(args->out, config, args->levels, config.output.fit_window);
    write_convergence_table(args->out, a);
    print_convergence(args->out, a);
    if (failed > 0)
      throw std::runtime_error(std::to_string(failed) +
                               " run(s) failed, see the levels' ensemble.json in " + args->out);
  });
}

}  // namespace capsflow::apps
