#include "io/simulation_config.hpp"

#include <toml++/toml.h>

#include "io/config_error.hpp"
#include "io/config_schema.hpp"
#include "io/level_resolution.hpp"
#include "io/toml_reader.hpp"

namespace capsflow {
namespace {

std::string known_list(const std::vector<std::string_view>& names) {
  std::string list;
  for (const auto n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  return list;
}

// Validates root against the schema: unknown sections and keys, each value, then the rules.
SimulationConfig read(const toml::table& root) {
  for (const auto& [name, node] : root) {
    bool known = false;
    for (const auto s : config_sections()) known = known || s == name.str();
    if (!known)
      throw ConfigError(source_prefix(node) + "unknown section [" + std::string(name.str()) +
                        "]; allowed: " + known_list(config_sections()));
    if (!node.is_table())
      throw ConfigError(source_prefix(node) + std::string(name.str()) + " must be a table ([" +
                        std::string(name.str()) + "])");
    std::vector<std::string_view> keys;
    for (const ConfigField& f : config_schema())
      if (f.section == name.str()) keys.push_back(f.key);
    for (const auto& [key, value] : *node.as_table()) {
      bool found = false;
      for (const auto k : keys) found = found || k == key.str();
      if (!found)
        throw ConfigError(source_prefix(value) + std::string(name.str()) + "." +
                          std::string(key.str()) + " is not a known key of [" +
                          std::string(name.str()) + "]; allowed: " + known_list(keys) +
                          " (docs/reference/configuration.md)");
    }
  }
  SimulationConfig c;
  for (const ConfigField& f : config_schema()) {
    const toml::node* node = root.at_path(f.name()).node();
    if (!node) continue;
    try {
      f.read(*node, c);
    } catch (const ConfigError& e) {
      throw ConfigError(source_prefix(*node) + f.name() + " " + e.what());
    }
  }
  // No time.dt: the measured step of the membrane level (io/level_resolution.hpp).
  if (!root.at_path("time.dt").node()) c.time.dt = level_time_step(c);
  for (const ConfigRule& r : config_rules()) {
    const std::string what = r.violation(c);
    if (what.empty()) continue;
    const toml::node* node = root.at_path(r.key).node();
    throw ConfigError((node ? source_prefix(*node) : "") + std::string(r.key) + " " + what);
  }
  return c;
}

}  // namespace

SimulationConfig parse_simulation_config(const std::string& toml_text,
                                         const std::vector<std::string>& overrides,
                                         const std::string& source_name) {
  toml::table root = parse_toml_text(toml_text, source_name);
  apply_overrides(root, overrides);
  return read(root);
}

SimulationConfig load_simulation_config(const std::filesystem::path& path,
                                        const std::vector<std::string>& overrides) {
  toml::table root = read_toml_file(path);
  apply_overrides(root, overrides);
  return read(root);
}

}  // namespace capsflow
