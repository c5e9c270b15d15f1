// `capsflow run [CONFIG.toml] [--out DIR] [--set key=value ...] [--resume] [--overwrite]`:
// one simulation; without CONFIG the built-in small default (examples/small.toml).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "capsflow_default_config.hpp"
#include "io/simulation_config.hpp"
#include "run/initial_state.hpp"
#include "run/simulation.hpp"

namespace capsflow::apps {

void register_run_command(CLI::App& app) {
  struct Arguments {
    std::string config;
    std::string out = "capsflow-run";
    std::vector<std::string> overrides;
    bool resume = false;
    bool overwrite = false;
    bool quiet = false;
    bool dry_run = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run one capsule simulation (without CONFIG: the built-in small demo)");
  cmd->add_option("config", args->config, "TOML configuration file")->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Run folder")->capture_default_str();
  cmd->add_option("--set", args->overrides, "Override a key: section.key=value (repeatable)");
  cmd->add_flag("--resume", args->resume, "Continue a killed run from its checkpoint");
  cmd->add_flag("--overwrite", args->overwrite, "Replace existing results in the run folder");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->add_flag("--dry-run", args->dry_run,
                "Check everything the run would check before it starts (configuration, mesh, "
                "run.initial_state, time step) and print the configuration resolved (every key, as "
                "config.toml records it); run nothing, write nothing");
  cmd->callback([args] {
    const SimulationConfig config =
        args->config.empty()
            ? parse_simulation_config(kDefaultConfigToml, args->overrides, "built-in default")
            : load_simulation_config(args->config, args->overrides);
    if (args->dry_run) {
      check_simulation_inputs(config);
      std::printf("%s\n%s", dry_run_start(config).c_str(), to_toml(config).c_str());
      return;
    }
    RunOptions options;
    options.out_dir = args->out;
    options.resume = args->resume;
    options.overwrite = args->overwrite;
    options.progress = !args->quiet;
    const RunSummary s = run_simulation(config, options);
    std::printf("run folder: %s\n", args->out.c_str());
    if (s.migration) {
      const auto& u = s.migration->velocity;
      std::printf("migration velocity (fit over t in [%g, %g]): ux = %.6g  uy = %.6g  uz = %.6g\n",
                  config.output.fit_window[0], config.output.fit_window[1], u[0], u[1], u[2]);
    } else {
      std::printf(
          "migration velocity: not fitted (fewer than 3 trajectory rows in the fit window)\n");
    }
    std::printf("volume drift %.3g, %.1f steps/s, wall %.1f s\n", s.volume_drift,
                s.steps_per_second, s.wall_seconds);
  });
}

}  // namespace capsflow::apps
