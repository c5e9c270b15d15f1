#include "run/sweep.hpp"

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "base/stop_request.hpp"
#include "io/config_error.hpp"
#include "io/csv.hpp"
#include "io/simulation_config.hpp"
#include "io/toml_reader.hpp"
#include "run/ensemble.hpp"
#include "run/rest_state_cache.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

// A swept value as TOML text, as short as reads back to the same value: "0.1", not toml++'s
// "0.10000000000000001" (the text goes into overrides, progress lines and sweep.csv).
std::string value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) {
    std::string out = "\"";
    for (const char c : s->get()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + '"';
  }
  if (const auto* f = node.as_floating_point()) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, f->get()).ptr;
    std::string out(buffer, end);
    if (out.find_first_of(".eni") == std::string::npos) out += ".0";  // stays a TOML float
    return out;
  }
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + value_text(*a->get(i));
    return out + "]";
  }
  std::ostringstream out;
  node.visit([&](const auto& v) { out << v; });
  return out.str();
}

// The values of one swept key; table ("parameters" or "together") names it in errors.
std::vector<std::string> parameter_values(const std::string& table, const std::string& key,
                                          const toml::node& node) {
  std::vector<std::string> values;
  const bool amplitude = key == "forcing.amplitude";
  if (const toml::array* list = node.as_array()) {
    for (const toml::node& item : *list) {
      if (amplitude && item.is_number()) {
        const std::string v = value_text(item);
        values.push_back("[" + v + ", " + v + ", " + v + "]");
      } else {
        values.push_back(value_text(item));
      }
    }
  } else if (const toml::table* range = node.as_table()) {
    const auto from = (*range)["from"].value<double>();
    const auto to = (*range)["to"].value<double>();
    const auto count = (*range)["count"].value<std::int64_t>();
    const std::string scale = (*range)["scale"].value_or(std::string("linear"));
    if (!from || !to || !count || *count < 1 || (scale != "linear" && scale != "log") ||
        (scale == "log" && (*from <= 0 || *to <= 0))) {
      throw ConfigError(
          source_prefix(node) + table + "." + key +
          " range needs from, to (> 0 for log), count >= 1 and scale \"linear\" or \"log\"");
    }
    for (std::int64_t i = 0; i < *count; ++i) {
      const double s = *count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(*count - 1);
      const double v =
          scale == "log" ? *from * std::pow(*to / *from, s) : *from + s * (*to - *from);
      char buffer[40];
      std::snprintf(buffer, sizeof buffer, "%.17g", v);
      values.push_back(amplitude ? "[" + std::string(buffer) + ", " + buffer + ", " + buffer + "]"
                                 : buffer);
    }
  } else {
    throw ConfigError(source_prefix(node) + table + "." + key +
                      " must be a list of values or a range table {from, to, count, scale}");
  }
  if (values.empty()) throw ConfigError(source_prefix(node) + table + "." + key + " has no values");
  return values;
}

// An integer key of the sweep file in [lo, hi] (`fallback` when absent).
int sweep_integer(const toml::table& root, const std::string& key, int fallback, int lo, int hi) {
  const toml::node* node = root.get(key);
  if (!node) return fallback;
  const auto v = node->value_exact<std::int64_t>();
  if (!v || *v < lo || *v > hi)
    throw ConfigError(source_prefix(*node) + key + " must be an integer in [" + std::to_string(lo) +
                      ", " + std::to_string(hi) + "]");
  return static_cast<int>(*v);
}

// A string key of the sweep file (`fallback` when absent).
std::string sweep_text(const toml::table& root, const std::string& key, std::string fallback) {
  const toml::node* node = root.get(key);
  if (!node) return fallback;
  const auto v = node->value_exact<std::string>();
  if (!v) throw ConfigError(source_prefix(*node) + key + " must be a string");
  return *v;
}

// Each axis of the product is a list of fragments; a fragment gives values to one or more keys.
using SweepAxes = std::vector<std::vector<std::vector<std::string>>>;

// The top-level keys: base, realizations, jobs, out, set.
void read_sweep_settings(const fs::path& path, const toml::table& root, SweepPlan& plan) {
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key != "base" && key != "realizations" && key != "jobs" && key != "out" && key != "set" &&
        key != "parameters" && key != "together") {
      throw ConfigError(source_prefix(v) + "unknown key \"" + key +
                        "\"; allowed: base, realizations, jobs, out, set, parameters, together");
    }
  }
  if (const std::string base = sweep_text(root, "base", ""); !base.empty())
    plan.base_config = path.parent_path() / base;
  plan.realizations = sweep_integer(root, "realizations", plan.realizations, 1, 100000);
  plan.jobs = sweep_integer(root, "jobs", plan.jobs, 1, 1024);
  plan.out_dir = sweep_text(root, "out", "capsflow-sweep");
  if (const toml::node* set = root.get("set")) {
    const toml::array* list = set->as_array();
    if (!list)
      throw ConfigError(source_prefix(*set) +
                        "set must be a list of \"section.key=value\" strings");
    for (const auto& item : *list) {
      const auto s = item.value<std::string>();
      if (!s)
        throw ConfigError(source_prefix(item) +
                          "set must be a list of \"section.key=value\" strings");
      plan.overrides.push_back(*s);
    }
  }
}

// [together]: keys varied in lockstep, e.g. the Bond number with the time step its stiffness
// needs; one axis.
std::vector<std::vector<std::string>> together_axis(const fs::path& path,
                                                    const toml::table& together,
                                                    const toml::table* parameters,
                                                    SweepPlan& plan) {
  std::vector<std::vector<std::string>> axis;
  std::string first_key;
  for (const auto& [k, v] : together) {
    const std::string key(k.str());
    if (parameters && parameters->contains(key)) {
      throw ConfigError(path.string() + ": \"" + key + "\" is in both [parameters] and [together]");
    }
    const std::vector<std::string> values = parameter_values("together", key, v);
    if (axis.empty()) {
      axis.resize(values.size());
      first_key = key;
    } else if (values.size() != axis.size()) {
      throw ConfigError(path.string() + ": together." + key + " has " +
                        std::to_string(values.size()) + " values but together." + first_key +
                        " has " + std::to_string(axis.size()) +
                        "; keys in [together] need the same number");
    }
    for (std::size_t i = 0; i < values.size(); ++i) axis[i].push_back(values[i]);
    plan.keys.push_back(key);
  }
  return axis;
}

// One axis per [parameters] key, then one for [together]; plan.keys in the same order.
SweepAxes sweep_axes(const fs::path& path, const toml::table& root, SweepPlan& plan) {
  SweepAxes axes;
  const toml::table* parameters = root["parameters"].as_table();
  const toml::table* together = root["together"].as_table();
  if (root.contains("parameters") && !parameters)
    throw ConfigError(path.string() + ": parameters must be a table");
  if (root.contains("together") && !together)
    throw ConfigError(path.string() + ": together must be a table");
  if ((!parameters || parameters->empty()) && (!together || together->empty())) {
    throw ConfigError(path.string() + ": [parameters] or [together] must list at least one key");
  }
  if (parameters) {
    for (const auto& [k, v] : *parameters) {
      plan.keys.emplace_back(k.str());
      std::vector<std::vector<std::string>> axis;
      for (std::string& value : parameter_values("parameters", plan.keys.back(), v))
        axis.push_back({std::move(value)});
      axes.push_back(std::move(axis));
    }
  }
  if (together && !together->empty())
    axes.push_back(together_axis(path, *together, parameters, plan));
  return axes;
}

// Cartesian product of the axes, last axis fastest.
std::vector<std::vector<std::string>> sweep_points(const SweepAxes& axes) {
  std::vector<std::vector<std::string>> points;
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    std::vector<std::string> point;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const auto& fragment = axes[a][index[a]];
      point.insert(point.end(), fragment.begin(), fragment.end());
    }
    points.push_back(point);
    std::size_t a = axes.size();
    while (a > 0 && ++index[a - 1] == axes[a - 1].size()) index[--a] = 0;
    if (a == 0) break;
  }
  return points;
}

}  // namespace

SweepPlan load_sweep_plan(const fs::path& path, const std::vector<std::string>& overrides) {
  toml::table root = read_toml_file(path);
  apply_overrides(root, overrides);
  SweepPlan plan;
  read_sweep_settings(path, root, plan);
  plan.points = sweep_points(sweep_axes(path, root, plan));
  // Validate every point's configuration before anything runs.
  for (std::size_t p = 0; p < plan.points.size(); ++p) sweep_point_config(plan, p);
  return plan;
}

SimulationConfig sweep_point_config(const SweepPlan& plan, std::size_t point) {
  std::vector<std::string> overrides = plan.overrides;
  for (std::size_t a = 0; a < plan.keys.size(); ++a)
    overrides.push_back(plan.keys[a] + "=" + plan.points[point][a]);
  return plan.base_config.empty() ? parse_simulation_config("", overrides)
                                  : load_simulation_config(plan.base_config, overrides);
}

std::string sweep_point_name(std::size_t point) {
  char name[32];
  std::snprintf(name, sizeof name, "point_%03zu", point);
  return name;
}

std::vector<SimulationConfig> sweep_point_configs(const SweepPlan& plan) {
  std::vector<SimulationConfig> configs;
  for (std::size_t p = 0; p < plan.points.size(); ++p)
    configs.push_back(sweep_point_config(plan, p));
  return configs;
}

int run_sweep(const SweepPlan& plan, int rank, int ranks, bool progress) {
  int failed = 0;
  fs::create_directories(plan.out_dir);
  std::string index = "directory";
  for (const auto& k : plan.keys) index += "," + k;
  index += '\n';
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    index += sweep_point_name(p);
    for (const auto& v : plan.points[p]) index += "," + csv_quoted_cell(v);
    index += '\n';
  }
  if (rank == 0)
    write_file_atomically(plan.out_dir / "sweep.csv", [&](std::ostream& out) { out << index; });
  // Every point's settled start before the first point's workers (once per distinct capsule).
  prepare_settled_states(sweep_point_configs(plan), progress && rank == 0);
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    const SimulationConfig config = sweep_point_config(plan, p);
    const std::string name = sweep_point_name(p);
    EnsembleOptions options;
    options.out_dir = plan.out_dir / name;
    options.realizations = plan.realizations;
    options.jobs = plan.jobs;
    options.rank = rank;
    options.ranks = ranks;
    options.progress = progress;
    if (progress && rank == 0)
      std::fprintf(stderr, "sweep point %zu of %zu (%s)\n", p + 1, plan.points.size(),
                   name.c_str());
    const auto outcomes = run_ensemble(config, options);
    if (ranks == 1) write_ensemble_status(options.out_dir, config, outcomes);
    for (const auto& o : outcomes) {
      if (o.status != "diverged" && o.status != "failed") continue;
      ++failed;
      std::fprintf(stderr, "%s realization %llu: %s: %s\n", name.c_str(),
                   static_cast<unsigned long long>(o.realization), o.status.c_str(),
                   o.message.c_str());
    }
    if (stop_requested()) break;  // the points after this one start when the sweep is rerun
  }
  return failed;
}

void throw_if_sweep_failed(const SweepPlan& plan, int failed) {
  if (failed > 0) {
    throw std::runtime_error(std::to_string(failed) + " realisation(s) failed, see " +
                             plan.out_dir.string() + "/point_*/ensemble.json");
  }
}

}  // namespace capsflow
