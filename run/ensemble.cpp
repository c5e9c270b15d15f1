#include "run/ensemble.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "base/atomic_file.hpp"
#include "base/stop_request.hpp"
#include "io/config_error.hpp"
#include "io/json_writer.hpp"
#include "run/rest_state_cache.hpp"
#include "run/simulation.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

bool completed(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  return text.str().find("\"status\": \"completed\"") != std::string::npos;
}

RealizationOutcome run_one(const SimulationConfig& base, const EnsembleOptions& options,
                           std::uint64_t k) {
  SimulationConfig config = base;
  config.run.realization = k;
  RunOptions run;
  run.out_dir = realization_directory(options.out_dir, k);
  run.progress = false;
  if (completed(run.out_dir)) return {k, "skipped", "already completed"};
  if (stop_requested()) return {k, "not started", "stop requested before it started"};
  run.resume = fs::exists(run.out_dir / "checkpoint.h5") && fs::exists(run.out_dir / "config.toml");
  run.overwrite = !run.resume;
  try {
    run_simulation(config, run);
    return {k, "completed", ""};
  } catch (const Interrupted& e) {
    return {k, "interrupted", e.what()};
  } catch (const SimulationDiverged& e) {
    return {k, "diverged", e.what()};
  } catch (const std::exception& e) {
    return {k, "failed", e.what()};
  }
}

}  // namespace

fs::path realization_directory(const fs::path& ensemble_dir, std::uint64_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "realization_%04llu", static_cast<unsigned long long>(k));
  return ensemble_dir / name;
}

std::vector<RealizationOutcome> run_ensemble(const SimulationConfig& config,
                                             const EnsembleOptions& options) {
  if (options.realizations < 1) throw ConfigError("--realizations must be >= 1");
  if (options.jobs < 1) throw ConfigError("--jobs must be >= 1");
  fs::create_directories(options.out_dir);
  std::vector<std::uint64_t> mine;
  for (int i = 0; i < options.realizations; ++i)
    if (i % options.ranks == options.rank)
      mine.push_back(options.first + static_cast<std::uint64_t>(i));

  // The settled start is computed here once, not by each worker.
  if (!mine.empty()) prepare_settled_states({config}, options.progress);
  std::vector<RealizationOutcome> outcomes(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex report;
  const int threads_per_job = std::max(1, omp_get_max_threads() / options.jobs);
  auto worker = [&] {
    omp_set_num_threads(threads_per_job);
    for (std::size_t i = next++; i < mine.size(); i = next++) {
      outcomes[i] = run_one(config, options, mine[i]);
      if (options.progress) {
        std::lock_guard<std::mutex> lock(report);
        std::fprintf(stderr, "realization %llu: %s%s%s\n", static_cast<unsigned long long>(mine[i]),
                     outcomes[i].status.c_str(), outcomes[i].message.empty() ? "" : ": ",
                     outcomes[i].message.c_str());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(options.jobs, static_cast<int>(mine.size())); ++j)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return outcomes;
}

void write_ensemble_status(const fs::path& dir, const SimulationConfig& config,
                           const std::vector<RealizationOutcome>& outcomes) {
  JsonWriter json;
  json.begin_object().field("format_version", 1LL).field("config", to_toml(config));
  json.begin_array("realizations");
  for (const auto& o : outcomes) {
    json.begin_object()
        .field("realization", static_cast<long long>(o.realization))
        .field("directory", realization_directory("", o.realization).string())
        .field("status", o.status)
        .field("message", o.message)
        .end_object();
  }
  json.end_array().end_object();
  write_file_atomically(dir / "ensemble.json",
                        [&](std::ostream& out) { out << json.str() << '\n'; });
}

}  // namespace capsflow
