#include "io/config_schema.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <type_traits>

#include "io/config_error.hpp"

namespace capsflow {
namespace {

std::string format_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// A closed interval, or half-open at lo when lo_open.
struct Interval {
  double lo, hi;
  bool lo_open = false;
  std::string text() const {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]";
  }
  void check(double x) const {
    if (!(std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi))
      throw ConfigError("must be in " + text() + ", got " + format_number(x));
  }
};
constexpr Interval open_at_lo(double lo, double hi) { return {lo, hi, true}; }

constexpr int kManySteps = 1 << 30;

template <class Get>
using MemberOf =
    std::remove_cvref_t<decltype(std::declval<Get>()(std::declval<SimulationConfig&>()))>;

std::unique_ptr<toml::node> node_of(int v) {
  return std::make_unique<toml::value<std::int64_t>>(v);
}
std::unique_ptr<toml::node> node_of(std::uint64_t v) {
  return std::make_unique<toml::value<std::int64_t>>(static_cast<std::int64_t>(v));
}
std::unique_ptr<toml::node> node_of(double v) { return std::make_unique<toml::value<double>>(v); }
std::unique_ptr<toml::node> node_of(bool v) { return std::make_unique<toml::value<bool>>(v); }
std::unique_ptr<toml::node> node_of(const std::string& v) {
  return std::make_unique<toml::value<std::string>>(v);
}
template <std::size_t N>
std::unique_ptr<toml::node> node_of(const std::array<double, N>& v) {
  auto array = std::make_unique<toml::array>();
  for (double x : v) array->push_back(x);
  return array;
}
template <class E>
requires std::is_enum_v<E> std::unique_ptr<toml::node> node_of(E v) {
  return std::make_unique<toml::value<std::string>>(std::string(choice_name(v)));
}

template <class Get>
ConfigField field(std::string_view section, std::string_view key, std::string type,
                  std::string allowed, std::string_view meaning, Get get,
                  std::function<void(const toml::node&, SimulationConfig&)> read) {
  ConfigField f{section, key, std::move(type), std::move(allowed), meaning, std::move(read),
                {},      {}};
  f.value = [get](const SimulationConfig& c) { return node_of(get(c)); };
  f.equal = [get](const SimulationConfig& a, const SimulationConfig& b) {
    return get(a) == get(b);
  };
  return f;
}

template <class Get>
ConfigField real(std::string_view section, std::string_view key, Get get, Interval range,
                 std::string_view meaning) {
  return field(section, key, "number", range.text(), meaning, get,
               [get, range](const toml::node& n, SimulationConfig& c) {
                 const auto v = n.value<double>();
                 if (!v) throw ConfigError("must be a number");
                 range.check(*v);
                 get(c) = *v;
               });
}

template <class Get>
ConfigField integer(std::string_view section, std::string_view key, Get get, int lo, int hi,
                    std::string_view meaning) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return field(section, key, "integer", range, meaning, get,
               [get, lo, hi, range](const toml::node& n, SimulationConfig& c) {
                 const auto v = n.value<std::int64_t>();
                 if (!v || !n.is_integer()) throw ConfigError("must be an integer");
                 if (*v < lo || *v > hi)
                   throw ConfigError("must be in " + range + ", got " + std::to_string(*v));
                 get(c) = static_cast<int>(*v);
               });
}

template <class Get>
ConfigField count(std::string_view section, std::string_view key, Get get,
                  std::string_view meaning) {
  return field(section, key, "integer", ">= 0", meaning, get,
               [get](const toml::node& n, SimulationConfig& c) {
                 const auto v = n.value<std::int64_t>();
                 if (!v || !n.is_integer() || *v < 0) throw ConfigError("must be an integer >= 0");
                 get(c) = static_cast<std::uint64_t>(*v);
               });
}

template <class Get>
ConfigField flag(std::string_view section, std::string_view key, Get get,
                 std::string_view meaning) {
  return field(section, key, "boolean", "true, false", meaning, get,
               [get](const toml::node& n, SimulationConfig& c) {
                 const auto v = n.value<bool>();
                 if (!v || !n.is_boolean()) throw ConfigError("must be true or false");
                 get(c) = *v;
               });
}

template <class Get>
ConfigField text(std::string_view section, std::string_view key, Get get,
                 std::string_view meaning) {
  return field(section, key, "string", "any", meaning, get,
               [get](const toml::node& n, SimulationConfig& c) {
                 const auto v = n.value<std::string>();
                 if (!v) throw ConfigError("must be a string");
                 get(c) = *v;
               });
}

template <class Get>
ConfigField reals(std::string_view section, std::string_view key, Get get, Interval range,
                  std::string_view meaning) {
  constexpr std::size_t n = std::tuple_size_v<MemberOf<Get>>;
  const std::string shape = "array of " + std::to_string(n) + " numbers";
  return field(section, key, shape, "each in " + range.text(), meaning, get,
               [get, range, shape](const toml::node& node, SimulationConfig& c) {
                 const toml::array* array = node.as_array();
                 if (!array || array->size() != n) throw ConfigError("must be an " + shape);
                 MemberOf<Get> value{};
                 for (std::size_t i = 0; i < n; ++i) {
                   const auto v = (*array)[i].value<double>();
                   if (!v) throw ConfigError("must be an " + shape);
                   range.check(*v);
                   value[i] = *v;
                 }
                 get(c) = value;
               });
}

template <class Get>
ConfigField choice(std::string_view section, std::string_view key, Get get,
                   std::string_view meaning) {
  using E = MemberOf<Get>;
  return field(section, key, "choice", choice_list<E>(), meaning, get,
               [get](const toml::node& n, SimulationConfig& c) {
                 const auto v = n.value<std::string>();
                 if (!v) throw ConfigError("must be a string, one of " + choice_list<E>());
                 if (!find_choice(*v, get(c)))
                   throw ConfigError("must be one of " + choice_list<E>() + ", got \"" + *v + "\"");
               });
}

std::vector<ConfigField> make_schema() {
  // clang-format off
  return {
    integer("mesh", "membrane_level", [](auto& c) -> auto& { return c.mesh.membrane_level; }, 0, 6,
            "icosphere subdivision level of the membrane mesh (paper: 4); with mesh.membrane_mesh = \"isotropic\" the mesh of about that level's node count"),
    integer("mesh", "sphere_level", [](auto& c) -> auto& { return c.mesh.sphere_level; }, 0, 4,
            "icosphere subdivision level of the rigid sphere (paper: 2)"),
    choice("mesh", "membrane_mesh", [](auto& c) -> auto& { return c.mesh.membrane_mesh; },
           "node placement of the generated spheroid: \"icosphere\" the icosphere of mesh.membrane_level stretched along the axes (on a 3:1 spheroid its equatorial elements are 3:1), \"isotropic\" near-equilateral triangles of one size with about as many nodes (fewer near-field points and a larger stable dt; docs/notes/isotropic-mesh.md)"),
    text("mesh", "membrane_file", [](auto& c) -> auto& { return c.mesh.membrane_file; },
         "closed OFF/OBJ reference shape instead of the spheroid (\"\": the spheroid); relative to the working directory"),

    real("capsule", "aspect_ratio", [](auto& c) -> auto& { return c.capsule.aspect_ratio; }, {1.0, 10.0},
         "a1/a2 of the reference prolate spheroid"),
    choice("capsule", "axis", [](auto& c) -> auto& { return c.capsule.axis; },
           "direction of the major axis"),
    real("capsule", "bond_number", [](auto& c) -> auto& { return c.capsule.bond_number; }, open_at_lo(0.0, 1e3),
         "Bo = |rho_c - rho_inf| g a_c^2 / Gs"),
    real("capsule", "bending_ratio", [](auto& c) -> auto& { return c.capsule.bending_ratio; }, {0.0, 1e2},
         "Eb / (Gs a_c^2)"),
    real("capsule", "spring_ratio", [](auto& c) -> auto& { return c.capsule.spring_ratio; }, {0.0, 1e5},
         "ks a_c^2 / Gs, stiffness of the springs tethering the sphere"),
    choice("capsule", "law", [](auto& c) -> auto& { return c.capsule.law; },
           "in-plane constitutive law of the membrane"),
    real("capsule", "skalak_c", [](auto& c) -> auto& { return c.capsule.skalak_c; }, open_at_lo(0.0, 1e3),
         "Skalak area-dilation parameter C"),
    choice("capsule", "spontaneous_curvature", [](auto& c) -> auto& { return c.capsule.spontaneous_curvature; },
           "bending rest curvature: the reference shape's or zero"),
    real("capsule", "spring_band", [](auto& c) -> auto& { return c.capsule.spring_band; }, {0.0, 1.0},
         "springs on the nodes with |xi| <= spring_band a1"),
    choice("capsule", "spring_band_edge", [](auto& c) -> auto& { return c.capsule.spring_band_edge; },
           "\"nodes\": a node inside the band carries its whole nodal area; \"clipped\": the part of its hat function inside the band"),
    real("capsule", "spring_band_taper", [](auto& c) -> auto& { return c.capsule.spring_band_taper; }, {0.0, 2.0},
         "width of a cosine ramp across the band's edge, in a1"),
    choice("capsule", "spring_law", [](auto& c) -> auto& { return c.capsule.spring_law; },
           "\"radial\": a spring of rest length l0 along node - anchor; \"displacement\": a zero-length spring from the reference offset, turning with the sphere"),
    choice("capsule", "spring_anchor", [](auto& c) -> auto& { return c.capsule.spring_anchor; },
           "anchors on the sphere's surface (radial projection of the reference node) or at its centre"),
    choice("capsule", "spring_region", [](auto& c) -> auto& { return c.capsule.spring_region; },
           "attached nodes: the band |xi| <= spring_band a1, or every node below the plane z = spring_cut_height a_z"),
    real("capsule", "spring_cut_height", [](auto& c) -> auto& { return c.capsule.spring_cut_height; }, {-1.0, 1.0},
         "height of the cut plane above the sphere's centre, in a_z (the membrane's reference extent along z)"),
    choice("capsule", "spring_weight", [](auto& c) -> auto& { return c.capsule.spring_weight; },
           "stiffness per node: ks times its nodal area, or the same ks (attached area) / (attached nodes) on every node"),
    flag("capsule", "sphere", [](auto& c) -> auto& { return c.capsule.sphere; },
         "include the rigid sphere (false: a plain capsule)"),
    real("capsule", "density_ratio", [](auto& c) -> auto& { return c.capsule.density_ratio; }, open_at_lo(1.0, 1e4),
         "rho_r / rho_c"),
    real("capsule", "volume_ratio", [](auto& c) -> auto& { return c.capsule.volume_ratio; }, open_at_lo(1.0, 1e6),
         "V / V_r, capsule volume over sphere volume"),

    choice("forcing", "type", [](auto& c) -> auto& { return c.forcing.type; },
           "body acceleration in time: Ornstein-Uhlenbeck noise, a sine, a constant or none"),
    reals("forcing", "amplitude", [](auto& c) -> auto& { return c.forcing.amplitude; }, {-1e4, 1e4},
          "A_i (random, sinusoidal) or alpha (constant); a negative random A_i flips the sign of noise series i"),
    real("forcing", "tau", [](auto& c) -> auto& { return c.forcing.tau; }, open_at_lo(0.0, 1e4),
         "correlation time of the random forcing"),
    real("forcing", "period", [](auto& c) -> auto& { return c.forcing.period; }, open_at_lo(0.0, 1e6),
         "period T of the sinusoidal forcing"),
    flag("forcing", "gravity", [](auto& c) -> auto& { return c.forcing.gravity; },
         "the body acceleration includes gravity, -e_z"),
    choice("forcing", "within_step", [](auto& c) -> auto& { return c.forcing.within_step; },
           "what the integrator's stages see within a step: \"interpolated\", alpha at the stage's time (random: linear between the step's samples, the paper's noise); \"step_mean\", alpha's mean over the step (random: an exact draw given the two samples), the same at every stage"),

    choice("flow", "type", [](auto& c) -> auto& { return c.flow.type; },
           "imposed background flow"),
    real("flow", "rate", [](auto& c) -> auto& { return c.flow.rate; }, {-1e3, 1e3},
         "shear or extension rate"),

    real("time", "dt", [](auto& c) -> auto& { return c.time.dt; }, open_at_lo(0.0, 1.0),
         "time step; not given: the measured step of mesh.membrane_level, 5e-4 at levels 0-4 and 1e-4 at level 5, at most forcing.tau for random forcing (io/level_resolution.hpp; the default shown is level 3's)"),
    real("time", "t_end", [](auto& c) -> auto& { return c.time.t_end; }, open_at_lo(0.0, 1e6),
         "end time of the run"),
    choice("time", "integrator", [](auto& c) -> auto& { return c.time.integrator; },
           "explicit Runge-Kutta scheme"),
    flag("time", "stability_check", [](auto& c) -> auto& { return c.time.stability_check; },
         "refuse a dt past the integrator's stability limit for the capsule's stiffest rate"),

    integer("output", "trajectory_every", [](auto& c) -> auto& { return c.output.trajectory_every; }, 1, kManySteps,
            "steps between trajectory rows"),
    integer("output", "snapshot_every", [](auto& c) -> auto& { return c.output.snapshot_every; }, 0, kManySteps,
            "steps between surface snapshots (0: none)"),
    integer("output", "checkpoint_every", [](auto& c) -> auto& { return c.output.checkpoint_every; }, 0, kManySteps,
            "steps between checkpoints (0: only by wall clock)"),
    real("output", "checkpoint_seconds", [](auto& c) -> auto& { return c.output.checkpoint_seconds; }, open_at_lo(0.0, 1e7),
         "wall-clock seconds between checkpoints"),
    reals("output", "fit_window", [](auto& c) -> auto& { return c.output.fit_window; }, {0.0, 1e6},
          "[start, end] of the least-squares window for the migration velocity"),
    integer("output", "rigid_velocity_every", [](auto& c) -> auto& { return c.output.rigid_velocity_every; }, 0, kManySteps,
            "steps between rigid-body velocity samples (0: none)"),

    flag("solver", "volume_correction", [](auto& c) -> auto& { return c.solver.volume_correction; },
         "restore the initial volume after each step (scaling about the volume centre)"),
    real("solver", "near_distance", [](auto& c) -> auto& { return c.solver.near_distance; }, {1.0, 20.0},
         "single-layer near-field radius, in longest mesh edges"),
    real("solver", "subdivision_ratio", [](auto& c) -> auto& { return c.solver.subdivision_ratio; }, {0.5, 20.0},
         "adaptive near-singular quadrature accepts a piece once |x - centroid| >= ratio x its diameter"),
    choice("solver", "precision", [](auto& c) -> auto& { return c.solver.precision; },
           "arithmetic of the far-field pairs and the blended near sum (\"mixed\": float pairs)"),
    choice("solver", "sphere_geometry", [](auto& c) -> auto& { return c.solver.sphere_geometry; },
           "the rigid sphere's elements: curved (on the sphere) or flat"),
    flag("solver", "remove_uniform_pressure", [](auto& c) -> auto& { return c.solver.remove_uniform_pressure; },
         "drop the single-layer density's uniform-pressure part"),
    choice("solver", "force_density", [](auto& c) -> auto& { return c.solver.force_density; },
           "membrane force density: lumped (F_i / A_i) or consistent (mass-matrix solve)"),

    count("run", "seed", [](auto& c) -> auto& { return c.run.seed; },
          "seed of the random forcing"),
    count("run", "realization", [](auto& c) -> auto& { return c.run.realization; },
          "index of the realization (independent noise series per index)"),
    text("run", "initial_state", [](auto& c) -> auto& { return c.run.initial_state; },
         "checkpoint.h5 of an earlier run of the same capsule ([mesh] and [capsule] equal) to start from (\"\": run.start)"),
    choice("run", "start", [](auto& c) -> auto& { return c.run.start; },
           "state at t = 0 when run.initial_state is \"\" (ignored otherwise): \"settled\" the capsule at rest under gravity (the held rest state, computed once and cached), \"reference\" the stress-free shape"),
  };
  // clang-format on
}

// The rule that a spring option, where `applies`, takes the band's plain edge (the node rule, no
// taper): the clipped edge and the taper shape a band edge the option does not have or undoes.
ConfigRule needs_plain_band_edge(std::string_view key, std::string_view statement,
                                 bool (*applies)(const CapsuleConfig&), std::string_view why) {
  return {
      key, statement, [applies, why](const SimulationConfig& c) -> std::string {
        const auto& p = c.capsule;
        if (applies(p) &&
            (p.spring_band_edge == SpringBandEdge::clipped || p.spring_band_taper > 0.0))
          return std::string(why) +
                 ": needs capsule.spring_band_edge = \"nodes\" and capsule.spring_band_taper = 0";
        return "";
      }};
}

std::vector<ConfigRule> make_rules() {
  return {
      {"capsule.spring_band_taper", "capsule.spring_band_taper <= 2 capsule.spring_band",
       [](const SimulationConfig& c) -> std::string {
         const auto& p = c.capsule;
         if (p.spring_band_taper > 2.0 * p.spring_band)
           return "must be <= 2 capsule.spring_band = " + std::to_string(2.0 * p.spring_band);
         return "";
       }},
      {"capsule.spring_band_taper",
       "capsule.spring_band_taper > 0 needs capsule.spring_band_edge = \"nodes\"",
       [](const SimulationConfig& c) -> std::string {
         if (c.capsule.spring_band_taper > 0.0 &&
             c.capsule.spring_band_edge == SpringBandEdge::clipped)
           return "> 0 needs capsule.spring_band_edge = \"nodes\"";
         return "";
       }},
      needs_plain_band_edge(
          "capsule.spring_region",
          "capsule.spring_region = \"below_plane\" needs capsule.spring_band_edge = \"nodes\" and "
          "capsule.spring_band_taper = 0",
          [](const CapsuleConfig& p) { return p.spring_region == TetherRegion::below_plane; },
          "= \"below_plane\" has no band edge to shape"),
      needs_plain_band_edge(
          "capsule.spring_weight",
          "capsule.spring_weight = \"node\" needs capsule.spring_band_edge = \"nodes\" and "
          "capsule.spring_band_taper = 0",
          [](const CapsuleConfig& p) { return p.spring_weight == TetherWeight::node; },
          "= \"node\" gives every attached node the same share, which undoes a clipped or tapered "
          "edge"),
      {"capsule.spring_anchor",
       "capsule.spring_anchor = \"centre\" needs capsule.spring_law = \"radial\"",
       [](const SimulationConfig& c) -> std::string {
         const auto& p = c.capsule;
         if (p.spring_anchor == TetherAnchor::centre && p.spring_law == TetherLaw::displacement)
           return "= \"centre\" is the same model as \"surface\" with capsule.spring_law = "
                  "\"displacement\" (the anchor cancels in the reference offset): needs "
                  "capsule.spring_law = \"radial\"";
         return "";
       }},
      {"time.dt", "time.t_end / time.dt <= 1e10",
       [](const SimulationConfig& c) -> std::string {
         return c.time.t_end / c.time.dt > 1e10 ? "gives more than 1e10 steps for time.t_end" : "";
       }},
      {"time.dt", "time.dt <= forcing.tau when forcing.type = \"random\"",
       [](const SimulationConfig& c) -> std::string {
         if (c.forcing.type == ForcingType::random && c.time.dt > c.forcing.tau)
           return "must not exceed forcing.tau (" + format_number(c.forcing.tau) +
                  ") for random forcing";
         return "";
       }},
      {"output.fit_window", "output.fit_window[0] < output.fit_window[1]",
       [](const SimulationConfig& c) -> std::string {
         return c.output.fit_window[0] < c.output.fit_window[1]
                    ? ""
                    : "must be [start, end] with start < end";
       }},
  };
}

// A value as TOML text for people: numbers as short as read back the same ("0.1", where to_toml
// writes toml++'s "0.10000000000000001"), strings in double quotes.
std::string value_text(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) {
    char buffer[32];
    std::string out(buffer, std::to_chars(buffer, buffer + sizeof buffer, f->get()).ptr);
    if (out.find_first_of(".eni") == std::string::npos) out += ".0";
    return out;
  }
  if (const auto* text = node.as_string()) return "\"" + text->get() + "\"";
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i)
      out += (i ? ", " : "") + value_text(*array->get(i));
    return out + "]";
  }
  std::ostringstream out;
  node.visit([&](const auto& v) { out << v; });
  return out.str();
}

// A Markdown table cell: "|" would end the cell.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

const std::vector<std::string_view>& config_sections() {
  static const std::vector<std::string_view> sections{"mesh", "capsule", "forcing", "flow",
                                                      "time", "output",  "solver",  "run"};
  return sections;
}

const std::vector<ConfigField>& config_schema() {
  static const std::vector<ConfigField> schema = make_schema();
  return schema;
}

const std::vector<ConfigRule>& config_rules() {
  static const std::vector<ConfigRule> rules = make_rules();
  return rules;
}

std::string to_toml(const SimulationConfig& config) {
  toml::table root;
  for (const auto section : config_sections()) root.insert(section, toml::table{});
  for (const ConfigField& f : config_schema())
    root.get_as<toml::table>(f.section)->insert(f.key, *f.value(config));
  std::ostringstream out;
  out << root << '\n';
  return out.str();
}

std::vector<ConfigDifference> config_differences(const SimulationConfig& first,
                                                 const SimulationConfig& second,
                                                 const std::vector<std::string>& sections) {
  std::vector<ConfigDifference> out;
  for (const ConfigField& f : config_schema()) {
    bool wanted = sections.empty();
    for (const auto& s : sections) wanted = wanted || s == f.section;
    if (wanted && !f.equal(first, second))
      out.push_back({f.name(), value_text(*f.value(first)), value_text(*f.value(second))});
  }
  return out;
}

std::string configuration_reference() {
  const SimulationConfig defaults;
  std::ostringstream out;
  out << "# Configuration reference\n\n"
      << "Every key of a `capsflow run` configuration file (TOML), by section. Generated by\n"
      << "`capsflow reference config` from the schema in `io/config_schema.cpp`; regenerate with\n"
      << "`scripts/generate-reference.sh`. Configuration format version " << kConfigFormatVersion
      << ".\n\n"
      << "All keys are optional; a key not given takes its default. Unknown sections and keys\n"
      << "are errors. `--set section.key=value` overrides a key (a bare word is taken as a\n"
      << "string).\n";
  for (const auto section : config_sections()) {
    out << "\n## [" << section << "]\n\n"
        << "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
    for (const ConfigField& f : config_schema()) {
      if (f.section != section) continue;
      out << "| `" << f.key << "` | " << f.type << " | `" << value_text(*f.value(defaults))
          << "` | " << cell(f.allowed) << " | " << cell(f.meaning) << " |\n";
    }
  }
  out << "\n## Rules on several keys\n\n";
  for (const ConfigRule& r : config_rules()) out << "- " << r.statement << "\n";
  return out.str();
}

}  // namespace capsflow
