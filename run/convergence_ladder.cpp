#include "run/convergence_ladder.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "analysis/run_analysis.hpp"
#include "base/atomic_file.hpp"
#include "base/stop_request.hpp"
#include "io/config_error.hpp"
#include "io/json_writer.hpp"
#include "io/level_resolution.hpp"
#include "run/rest_state_cache.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

bool run_completed(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str().find("\"status\": \"completed\"") != std::string::npos;
}

fs::path settle_directory(const fs::path& ladder_dir, int level) {
  return level_directory(ladder_dir, level) / "settle";
}

EnsembleOptions single_run(const fs::path& dir) {
  EnsembleOptions o;
  o.out_dir = dir;
  o.realizations = 1;
  o.progress = false;
  return o;
}

// This rank's levels, settled on `jobs` threads; each writes its settle/ensemble.json.
void settle_levels(const SimulationConfig& config, const ConvergenceLadderOptions& options) {
  std::vector<int> mine;
  for (std::size_t i = 0; i < options.levels.size(); ++i)
    if (static_cast<int>(i) % options.runs.ranks == options.runs.rank)
      mine.push_back(options.levels[i]);
  const int jobs = std::min<int>(options.runs.jobs, static_cast<int>(mine.size()));
  const int threads_per_job = std::max(1, omp_get_max_threads() / std::max(jobs, 1));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    omp_set_num_threads(threads_per_job);
    for (std::size_t i = next++; i < mine.size(); i = next++) {
      const SimulationConfig settle =
          settle_config(config, mine[i], options.settle_time, options.settle_from);
      const fs::path dir = settle_directory(options.runs.out_dir, mine[i]);
      const auto outcomes = run_ensemble(settle, single_run(dir));
      write_ensemble_status(dir, settle, outcomes);
      if (options.runs.progress)
        std::fprintf(stderr, "level %d settled state: %s%s%s\n", mine[i],
                     outcomes.front().status.c_str(), outcomes.front().message.empty() ? "" : ": ",
                     outcomes.front().message.c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace

LadderRung ladder_rung(int membrane_level, const SimulationConfig& config) {
  if (const auto r = level_resolution(membrane_level)) {
    SimulationConfig at_level = config;
    at_level.mesh.membrane_level = membrane_level;
    return {r->membrane_level, r->sphere_level, level_time_step(at_level)};
  }
  throw ConfigError("--levels: membrane level " + std::to_string(membrane_level) +
                    " has no measured time step; allowed levels are 1 to 5");
}

fs::path level_directory(const fs::path& ladder_dir, int level) {
  return ladder_dir / ("level_" + std::to_string(level));
}

fs::path settled_state_path(const fs::path& ladder_dir, int level) {
  return realization_directory(settle_directory(ladder_dir, level), 0) / "checkpoint.h5";
}

// settle_from with "{level}" replaced by the level; empty stays empty.
std::string settle_start(const std::string& settle_from, int level) {
  if (settle_from.empty()) return "";
  const std::string key = "{level}";
  const std::size_t at = settle_from.find(key);
  if (at == std::string::npos)
    throw ConfigError("--settle-from: must contain {level} (one state per level), got \"" +
                      settle_from + "\"");
  std::string path = settle_from;
  path.replace(at, key.size(), std::to_string(level));
  if (!fs::is_regular_file(path))
    throw ConfigError("--settle-from: no state file " + path + " for level " +
                      std::to_string(level));
  return fs::absolute(path).string();
}

SimulationConfig settle_config(const SimulationConfig& config, int level, double settle_time,
                               const std::string& settle_from) {
  if (!config.run.initial_state.empty())
    throw ConfigError(
        "run.initial_state: must be empty for a ladder, which settles each level itself "
        "(start the settling runs from given states with --settle-from; got \"" +
        config.run.initial_state + "\")");
  if (!config.mesh.membrane_file.empty())
    throw ConfigError("mesh.membrane_file: must be empty for a ladder of icosphere levels");
  if (!(settle_time > 0.0)) throw ConfigError("--settle-time must be > 0");
  const LadderRung rung = ladder_rung(level, config);
  SimulationConfig c = config;
  c.mesh.membrane_level = rung.membrane_level;
  c.mesh.sphere_level = rung.sphere_level;
  c.time.dt = rung.dt;
  c.time.t_end = settle_time;
  c.forcing.type = ForcingType::none;
  c.solver.volume_correction = true;
  c.output.fit_window = {0.5 * settle_time, settle_time};
  c.run.realization = 0;
  c.run.initial_state = settle_start(settle_from, level);
  return c;
}

SimulationConfig forced_config(const SimulationConfig& config, int level,
                               const fs::path& settled_state) {
  const LadderRung rung = ladder_rung(level, config);
  SimulationConfig c = config;
  c.mesh.membrane_level = rung.membrane_level;
  c.mesh.sphere_level = rung.sphere_level;
  c.time.dt = rung.dt;
  c.run.initial_state = fs::absolute(settled_state).string();
  return c;
}

std::vector<LadderLevelOutcome> run_convergence_ladder(const SimulationConfig& config,
                                                       const ConvergenceLadderOptions& options) {
  if (options.levels.size() < 2) throw ConfigError("--levels: a ladder needs at least 2 levels");
  for (std::size_t i = 1; i < options.levels.size(); ++i)
    if (options.levels[i] != options.levels[i - 1] + 1)
      throw ConfigError("--levels: must be consecutive and ascending, e.g. 2,3,4");
  for (int level : options.levels) {
    settle_config(config, level, options.settle_time,
                  options.settle_from);  // validates before anything runs
    fs::create_directories(level_directory(options.runs.out_dir, level));
  }
  // Each level's settled start (run.start), computed on rank 0 before any settling run starts.
  if (options.runs.rank == 0) {
    std::vector<SimulationConfig> settles;
    for (int level : options.levels)
      settles.push_back(settle_config(config, level, options.settle_time, options.settle_from));
    prepare_settled_states(settles, options.runs.progress);
  }
  if (options.barrier) options.barrier();
  settle_levels(config, options);
  if (options.barrier) options.barrier();
  if (stop_requested())
    throw Interrupted("ladder " + options.runs.out_dir.string() +
                      " stopped while settling; rerun to continue");
  for (int level : options.levels)
    if (!run_completed(settled_state_path(options.runs.out_dir, level).parent_path()))
      throw std::runtime_error("level " + std::to_string(level) + ": the settling run " +
                               settle_directory(options.runs.out_dir, level).string() +
                               " did not complete (see its ensemble.json)");

  std::vector<LadderLevelOutcome> out;
  for (int level : options.levels) {
    const SimulationConfig forced =
        forced_config(config, level, settled_state_path(options.runs.out_dir, level));
    EnsembleOptions e = options.runs;
    e.out_dir = level_directory(options.runs.out_dir, level);
    if (options.runs.progress && options.runs.rank == 0)
      std::fprintf(stderr, "level %d: membrane level %d, sphere level %d, dt %g\n", level,
                   forced.mesh.membrane_level, forced.mesh.sphere_level, forced.time.dt);
    auto outcomes = run_ensemble(forced, e);
    if (options.gather) outcomes = options.gather(std::move(outcomes));
    if (options.runs.rank == 0) write_ensemble_status(e.out_dir, forced, outcomes);
    // No early exit on a stop request: every rank takes part in every level's gather, and the
    // levels after it return at once with their runs "not started".
    out.push_back({level, std::move(outcomes)});
  }
  return out;
}

LadderAnalysis analyze_convergence_ladder(const fs::path& ladder_dir,
                                          const SimulationConfig& config,
                                          const std::vector<int>& levels,
                                          std::array<double, 2> window) {
  LadderAnalysis a;
  a.window = window;
  std::vector<std::map<std::string, double>> per_level;
  for (int level : levels) {
    a.rungs.push_back(ladder_rung(level, config));
    const EnsembleAnalysis e =
        analyze_ensemble(level_directory(ladder_dir, level), window[0], window[1]);
    std::map<std::string, double> u;
    for (const auto& r : e.realizations)
      if (r.status == "completed" && r.velocity) u[r.directory] = (*r.velocity)[2];
    per_level.push_back(std::move(u));
  }
  for (const auto& [name, value] : per_level.front()) {
    (void)value;
    if (std::all_of(per_level.begin(), per_level.end(),
                    [&](const auto& u) { return u.count(name) > 0; }))
      a.realizations.push_back(name);
  }
  if (a.realizations.empty())
    throw std::runtime_error(ladder_dir.string() +
                             ": no realisation completed at every level of the ladder");
  for (const auto& u : per_level) {
    std::vector<double> row;
    for (const auto& name : a.realizations) row.push_back(u.at(name));
    a.u_z.push_back(std::move(row));
  }
  a.convergence = analyze_mesh_convergence(levels, a.u_z);
  return a;
}

std::string write_convergence_table(const fs::path& ladder_dir, const LadderAnalysis& a) {
  const MeshConvergence& m = a.convergence;
  const RichardsonEstimate& r = m.richardson;
  JsonWriter json;
  json.begin_object().field("format_version", 1LL).field("quantity", "u_z");
  json.field("window", std::vector<double>(a.window.begin(), a.window.end()));
  json.begin_array("realizations");
  for (const auto& name : a.realizations) json.value(name);
  json.end_array().begin_array("levels");
  for (std::size_t i = 0; i < m.levels.size(); ++i) {
    json.begin_object()
        .field("level", static_cast<long long>(m.levels[i]))
        .field("directory", level_directory("", m.levels[i]).string())
        .field("sphere_level", static_cast<long long>(a.rungs[i].sphere_level))
        .field("dt", a.rungs[i].dt)
        .field("n", static_cast<long long>(m.per_level[i].n))
        .field("u_z", m.per_level[i].mean)
        .field("statistical_error", m.per_level[i].standard_error)
        .field("discretisation_error", m.discretisation[i])
        .field("values", a.u_z[i])
        .end_object();
  }
  json.end_array().begin_array("paired_differences");
  for (const auto& s : m.steps)
    json.begin_object()
        .field("coarse_level", static_cast<long long>(s.coarse_level))
        .field("fine_level", static_cast<long long>(s.fine_level))
        .field("mean", s.difference.mean)
        .field("standard_error", s.difference.standard_error)
        .end_object();
  json.end_array().begin_array("local_orders");
  for (const auto& p : m.local_orders)  // null where the differences change sign
    json.value(p.value_or(std::numeric_limits<double>::quiet_NaN()));
  json.end_array().key("richardson").begin_object();
  if (r.observed_order) json.field("observed_order", *r.observed_order);
  if (r.observed_order_error) json.field("observed_order_error", *r.observed_order_error);
  json.field("order_range", std::vector<double>{r.order_lower, r.order_upper})
      .field("limit", r.limit)
      .field("lower", r.lower)
      .field("upper", r.upper)
      .field("uncertainty", 0.5 * (r.upper - r.lower))
      .end_object()
      .end_object();
  write_file_atomically(ladder_dir / "convergence.json",
                        [&](std::ostream& out) { out << json.str() << '\n'; });
  write_file_atomically(ladder_dir / "convergence.csv", [&](std::ostream& out) {
    out << "level,sphere_level,dt,n,u_z,statistical_error,paired_difference,"
           "paired_difference_error,discretisation_error\n";
    char buffer[256];
    for (std::size_t i = 0; i < m.levels.size(); ++i) {
      std::snprintf(buffer, sizeof buffer, "%d,%d,%.10g,%zu,%.10g,%.10g,", m.levels[i],
                    a.rungs[i].sphere_level, a.rungs[i].dt, m.per_level[i].n, m.per_level[i].mean,
                    m.per_level[i].standard_error);
      out << buffer;
      if (i > 0) {
        std::snprintf(buffer, sizeof buffer, "%.10g,%.10g", m.steps[i - 1].difference.mean,
                      m.steps[i - 1].difference.standard_error);
        out << buffer;
      } else {
        out << ',';
      }
      std::snprintf(buffer, sizeof buffer, ",%.10g\n", m.discretisation[i]);
      out << buffer;
    }
  });
  return json.str();
}

}  // namespace capsflow
