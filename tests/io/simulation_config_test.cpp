#include "io/simulation_config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/config_error.hpp"
#include "io/config_schema.hpp"

namespace capsflow {
namespace {

// Expects parsing to fail with a ConfigError whose message contains every needle.
void expect_error(const std::string& text, std::initializer_list<const char*> needles,
                  const std::vector<std::string>& overrides = {}) {
  try {
    parse_simulation_config(text, overrides);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ConfigError& e) {
    for (const char* n : needles)
      EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

TEST(SimulationConfig, DefaultsAreThePaperBaseline) {
  const SimulationConfig c = parse_simulation_config("");
  EXPECT_EQ(c.capsule.aspect_ratio, 3.0);
  EXPECT_EQ(c.capsule.bond_number, 1.0);
  EXPECT_EQ(c.capsule.bending_ratio, 0.1);
  EXPECT_EQ(c.capsule.spring_ratio, 100.0);
  EXPECT_EQ(c.forcing.tau, 3.15e-3);
  EXPECT_EQ(c.time.dt, 5e-4);  // level 3's measured step (io/level_resolution.hpp)
  EXPECT_EQ(c.capsule.axis, Axis::x);
  EXPECT_TRUE(c.solver.volume_correction);
  EXPECT_EQ(c.run.start, RunStart::settled);
}

TEST(SimulationConfig, ResolvedTomlRoundTrips) {
  SimulationConfig c = parse_simulation_config(
      "[capsule]\naspect_ratio = 2.5\naxis = \"x\"\n[forcing]\ntype = \"sinusoidal\"\n"
      "amplitude = [10, 0, 0]\n[time]\nintegrator = \"rk4\"\n[run]\nseed = 42\n"
      "[solver]\nsubdivision_ratio = 0.75\nremove_uniform_pressure = true\nforce_density = "
      "\"consistent\"\n");
  const SimulationConfig back = parse_simulation_config(to_toml(c));
  EXPECT_EQ(back.solver.subdivision_ratio, 0.75);
  EXPECT_EQ(back.solver.force_density, ForceDensity::consistent);
  EXPECT_EQ(parse_simulation_config(
                to_toml(parse_simulation_config("[capsule]\nspring_band_edge = \"clipped\"\n")))
                .capsule.spring_band_edge,
            SpringBandEdge::clipped);
  EXPECT_TRUE(back.solver.remove_uniform_pressure);
  EXPECT_EQ(to_toml(back), to_toml(c));
  EXPECT_EQ(back.capsule.axis, Axis::x);
  EXPECT_EQ(back.forcing.type, ForcingType::sinusoidal);
  EXPECT_EQ(back, c);
  EXPECT_EQ(back.time.integrator, IntegratorType::rk4);
  EXPECT_EQ(back.run.seed, 42u);
}

TEST(SimulationConfig, OverridesApplyBeforeValidation) {
  const SimulationConfig c = parse_simulation_config(
      "[forcing]\ntau = 0.01\n",
      {"forcing.amplitude=[10,0,0]", "forcing.type=none", "mesh.membrane_level=2"});
  EXPECT_EQ(c.forcing.amplitude[1], 0.0);
  EXPECT_EQ(c.forcing.type, ForcingType::none);
  EXPECT_EQ(c.mesh.membrane_level, 2);
  EXPECT_EQ(c.forcing.tau, 0.01);
  expect_error("", {"--set", "unknown section [bond_number]"}, {"bond_number=2"});
  expect_error("", {"--set", "key=value"}, {"capsule.bond_number"});
}

TEST(SimulationConfig, UnknownKeysAndSectionsAreErrors) {
  expect_error("[capsule]\nbond = 1\n", {"capsule.bond", "not a known key"});
  expect_error("[solvers]\nx = 1\n", {"unknown section [solvers]"});
  expect_error("[solver]\ntolerance = 1\n", {"solver.tolerance", "not a known key"});
}

TEST(SimulationConfig, OutOfRangeValuesNameKeyAndRange) {
  expect_error("[capsule]\nbond_number = -1\n", {"capsule.bond_number", "(0, 1000]", "-1"});
  expect_error("[mesh]\nmembrane_level = 9\n", {"mesh.membrane_level", "[0, 6]"});
  expect_error("[capsule]\naxis = \"w\"\n", {"capsule.axis", "\"x\", \"y\", \"z\""});
  expect_error("[forcing]\ntype = \"gusty\"\n", {"forcing.type", "\"random\""});
  expect_error("[solver]\nprecision = \"quad\"\n", {"solver.precision", "\"double\", \"mixed\""});
  expect_error("[solver]\nsphere_geometry = \"round\"\n",
               {"solver.sphere_geometry", "\"curved\", \"flat\""});
  expect_error("[solver]\nsubdivision_ratio = 0.25\n", {"solver.subdivision_ratio", "[0.5, 20]"});
  expect_error("[solver]\nremove_uniform_pressure = 1\n", {"solver.remove_uniform_pressure"});
  expect_error("[capsule]\nspring_band = 0.2\nspring_band_taper = 0.5\n",
               {"capsule.spring_band_taper", "<= 2 capsule.spring_band"});
  expect_error("[capsule]\nspring_band_taper = 0.5\nspring_band_edge = \"clipped\"\n",
               {"capsule.spring_band_taper", "spring_band_edge"});
  expect_error("[capsule]\nspring_band_edge = \"soft\"\n",
               {"capsule.spring_band_edge", "\"nodes\", \"clipped\""});
  expect_error("[solver]\nforce_density = \"exact\"\n",
               {"solver.force_density", "\"lumped\", \"consistent\""});
  expect_error("[time]\ndt = 0.01\n", {"time.dt", "forcing.tau"});
  expect_error("[output]\nfit_window = [50, 15]\n", {"output.fit_window", "start < end"});
  expect_error("[time]\ndt = \"small\"\n", {"time.dt", "must be a number"});
  expect_error("[capsule]\naspect_ratio = nan\n", {"capsule.aspect_ratio"});
  expect_error("[forcing]\namplitude = [1, 2]\n", {"forcing.amplitude", "3 numbers"});
}

TEST(SimulationConfig, SyntaxErrorsGiveTheLine) {
  expect_error("[mesh]\nmembrane_level = = 3\n", {"config:2"});
}

TEST(SimulationConfig, ValidationErrorsGiveFileLineKeyAndRange) {
  expect_error("[mesh]\n\n[capsule]\n\naspect_ratio = 11\n",
               {"config:5: capsule.aspect_ratio must be in [1, 10], got 11"});
  expect_error("[capsule]\nbending = 1\n", {"config:2: capsule.bending is not a known key"});
  expect_error("[time]\ndt = 0.01\n", {"config:2: time.dt must not exceed forcing.tau"});
  expect_error("", {"--set: capsule.aspect_ratio must be in [1, 10], got 0.5"},
               {"capsule.aspect_ratio=0.5"});
}

// Every choice key refuses a value outside its table, listing the allowed ones.
TEST(SimulationConfig, EveryChoiceKeyListsItsChoices) {
  int choice_keys = 0;
  for (const ConfigField& f : config_schema()) {
    if (f.type != "choice") continue;
    ++choice_keys;
    expect_error("[" + std::string(f.section) + "]\n" + std::string(f.key) + " = \"bogus\"\n",
                 {f.name().c_str(), ("must be one of " + f.allowed).c_str(), "\"bogus\""});
  }
  EXPECT_EQ(choice_keys, 17);  // membrane_mesh, axis, law, spontaneous_curvature,
                               // spring_band_edge, spring_law, spring_anchor, spring_region,
                               // spring_weight, forcing.type, forcing.within_step, flow.type,
                               // integrator, precision, sphere_geometry, force_density, run.start
}

// A configuration with every key away from its default survives to_toml -> parse, so the schema
// reads and writes every member (operator== compares every member, schema or not).
TEST(SimulationConfig, EveryFieldRoundTrips) {
  SimulationConfig c;
  c.mesh = {2, 1, MembraneMesh::isotropic, "shape.off"};
  c.capsule.aspect_ratio = 2.5;
  c.capsule.axis = Axis::y;
  c.capsule.bond_number = 0.5;
  c.capsule.bending_ratio = 0.2;
  c.capsule.spring_ratio = 50.0;
  c.capsule.law = MembraneLaw::neo_hookean;
  c.capsule.skalak_c = 2.0;
  c.capsule.spontaneous_curvature = SpontaneousCurvatureMode::zero;
  c.capsule.spring_band = 0.4;
  c.capsule.spring_band_edge = SpringBandEdge::nodes;
  c.capsule.spring_band_taper = 0.1;
  c.capsule.spring_law = TetherLaw::displacement;
  c.capsule.spring_cut_height = 0.4;
  c.capsule.sphere = false;
  c.capsule.density_ratio = 10.0;
  c.capsule.volume_ratio = 32.0;
  c.forcing = {ForcingType::sinusoidal, {1.0, -2.0, 3.0}, 0.01, 2.0, false, WithinStep::step_mean};
  c.flow = {BackgroundFlowType::simple_shear, 0.5};
  c.time = {1e-4, 20.0, IntegratorType::rk4, false};
  c.output = {10, 100, 1000, 60.0, {5.0, 20.0}, 7};
  c.solver = {false,
              4.0,
              0.75,
              SolverPrecision::mixed,
              SphereGeometry::flat,
              false,
              ForceDensity::consistent};
  c.run = {42, 3, "settled.h5", RunStart::reference};
  // One name per member: a member added to a struct without a test (and schema) change fails here.
  [[maybe_unused]] const auto& [m1, m2, m3, m4] = c.mesh;
  [[maybe_unused]] const auto& [c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15,
                                c16, c17, c18, c19] = c.capsule;
  [[maybe_unused]] const auto& [f1, f2, f3, f4, f5, f6] = c.forcing;
  [[maybe_unused]] const auto& [l1, l2] = c.flow;
  [[maybe_unused]] const auto& [t1, t2, t3, t4] = c.time;
  [[maybe_unused]] const auto& [o1, o2, o3, o4, o5, o6] = c.output;
  [[maybe_unused]] const auto& [s1, s2, s3, s4, s5, s6, s7] = c.solver;
  [[maybe_unused]] const auto& [r1, r2, r3, r4] = c.run;
  EXPECT_EQ(config_schema().size(), 4u + 19 + 6 + 2 + 4 + 6 + 7 + 4);

  const SimulationConfig back = parse_simulation_config(to_toml(c));
  EXPECT_EQ(back, c);
  EXPECT_EQ(config_differences(back, c), std::vector<ConfigDifference>{});
  // spring_anchor, spring_region and spring_weight are refused away from their defaults with this
  // taper and law (SpringOptionsRoundTripAndRefuseMeaninglessCombinations has them)
  EXPECT_EQ(config_differences(SimulationConfig{}, c).size(), config_schema().size() - 4)
      << "every key but capsule.spring_band_edge, spring_anchor, spring_region and spring_weight "
         "differs from its default";
}

// The spring options (membrane/tether_parameters.hpp) read back, and the combinations without a
// meaning are refused naming both keys: a shaped band edge below a plane or with equal node
// weights, and the centre anchor under the displacement law (where it equals the surface anchor).
TEST(SimulationConfig, SpringOptionsRoundTripAndRefuseMeaninglessCombinations) {
  const SimulationConfig c = parse_simulation_config(
      "[capsule]\nspring_law = \"radial\"\nspring_anchor = \"centre\"\n"
      "spring_region = \"below_plane\"\nspring_cut_height = -0.25\nspring_weight = \"node\"\n");
  EXPECT_EQ(c.capsule.spring_anchor, TetherAnchor::centre);
  EXPECT_EQ(c.capsule.spring_region, TetherRegion::below_plane);
  EXPECT_EQ(c.capsule.spring_cut_height, -0.25);
  EXPECT_EQ(c.capsule.spring_weight, TetherWeight::node);
  EXPECT_EQ(parse_simulation_config(to_toml(c)), c);
  EXPECT_EQ(
      parse_simulation_config("[capsule]\nspring_law = \"displacement\"\n").capsule.spring_law,
      TetherLaw::displacement);
  const SimulationConfig defaults;
  EXPECT_EQ(defaults.capsule.spring_law, TetherLaw::radial);
  EXPECT_EQ(defaults.capsule.spring_anchor, TetherAnchor::surface);
  EXPECT_EQ(defaults.capsule.spring_region, TetherRegion::band);
  EXPECT_EQ(defaults.capsule.spring_weight, TetherWeight::area);
  expect_error("[capsule]\nspring_cut_height = 1.5\n", {"capsule.spring_cut_height", "[-1, 1]"});
  expect_error("[capsule]\nspring_region = \"below_plane\"\nspring_band_edge = \"clipped\"\n",
               {"capsule.spring_region", "capsule.spring_band_edge"});
  expect_error("[capsule]\nspring_region = \"below_plane\"\nspring_band_taper = 0.2\n",
               {"capsule.spring_region", "capsule.spring_band_taper"});
  expect_error("[capsule]\nspring_weight = \"node\"\nspring_band_edge = \"clipped\"\n",
               {"capsule.spring_weight", "capsule.spring_band_edge"});
  expect_error("[capsule]\nspring_weight = \"node\"\nspring_band_taper = 0.2\n",
               {"capsule.spring_weight", "capsule.spring_band_taper"});
  expect_error("[capsule]\nspring_anchor = \"centre\"\nspring_law = \"displacement\"\n",
               {"capsule.spring_anchor", "capsule.spring_law"});
  expect_error("[capsule]\nspring_region = \"plane\"\n",
               {"capsule.spring_region", "\"band\", \"below_plane\""});
}

TEST(SimulationConfig, DifferencesListTheKeysWithBothValues) {
  const SimulationConfig a;
  SimulationConfig b;
  EXPECT_TRUE(a == b);
  b.capsule.aspect_ratio = 2.0;
  b.solver.precision = SolverPrecision::mixed;
  b.time.t_end = 10.0;
  EXPECT_FALSE(a == b);
  const auto all = config_differences(a, b);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0], (ConfigDifference{"capsule.aspect_ratio", "3.0", "2.0"}));
  EXPECT_EQ(all[1], (ConfigDifference{"time.t_end", "50.0", "10.0"}));
  EXPECT_EQ(all[2], (ConfigDifference{"solver.precision", "\"double\"", "\"mixed\""}));
  const auto capsule = config_differences(a, b, {"mesh", "capsule"});
  ASSERT_EQ(capsule.size(), 1u);
  EXPECT_EQ(capsule[0].key, "capsule.aspect_ratio");
}

// config.toml of existing run folders: the text to_toml wrote before the schema, byte for byte.
TEST(SimulationConfig, DefaultTomlTextIsStable) {
  const std::string text = to_toml(SimulationConfig{});
  EXPECT_EQ(text.substr(0, text.find("[flow]")),
            "[capsule]\naspect_ratio = 3.0\naxis = 'x'\nbending_ratio = 0.10000000000000001\n"
            "bond_number = 1.0\ndensity_ratio = 20.0\nlaw = 'skalak'\nskalak_c = 1.0\n"
            "sphere = true\nspontaneous_curvature = 'reference'\nspring_anchor = 'surface'\n"
            "spring_band = 0.5\nspring_band_edge = 'nodes'\nspring_band_taper = 0.0\n"
            "spring_cut_height = 0.0\nspring_law = 'radial'\nspring_ratio = 100.0\n"
            "spring_region = 'band'\nspring_weight = 'area'\nvolume_ratio = 64.0\n\n");
}

TEST(SimulationConfig, ReferenceListsEveryKey) {
  const std::string md = configuration_reference();
  for (const ConfigField& f : config_schema())
    EXPECT_NE(md.find("| `" + std::string(f.key) + "` |"), std::string::npos) << f.name();
  EXPECT_NE(md.find("format version " + std::to_string(kConfigFormatVersion)), std::string::npos);
  EXPECT_NE(md.find("time.dt <= forcing.tau"), std::string::npos);
}

}  // namespace
// No time.dt: the membrane level's measured step (io/level_resolution.hpp), at most forcing.tau
// for random forcing; a given time.dt is kept; a level without a measured step asks for one.
TEST(SimulationConfig, TimeStepDefaultsToTheLevelsMeasuredStep) {
  EXPECT_EQ(parse_simulation_config("", {"mesh.membrane_level=2"}).time.dt, 5e-4);
  EXPECT_EQ(parse_simulation_config("", {"mesh.membrane_level=0"}).time.dt, 5e-4);
  EXPECT_EQ(parse_simulation_config("", {"mesh.membrane_level=5"}).time.dt, 1e-4);
  EXPECT_EQ(parse_simulation_config("", {"mesh.membrane_level=2", "forcing.tau=2e-4"}).time.dt,
            2e-4);
  EXPECT_EQ(parse_simulation_config(
                "", {"mesh.membrane_level=2", "forcing.tau=2e-4", "forcing.type=\"none\""})
                .time.dt,
            5e-4);
  EXPECT_EQ(parse_simulation_config("", {"mesh.membrane_level=5", "time.dt=3e-5"}).time.dt, 3e-5);
  // The resolved configuration records the step taken.
  const SimulationConfig level5 = parse_simulation_config("", {"mesh.membrane_level=5"});
  EXPECT_EQ(parse_simulation_config(to_toml(level5)), level5);
  try {
    parse_simulation_config("", {"mesh.membrane_level=6"});
    ADD_FAILURE() << "level 6 took a default time step";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("time.dt"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_simulation_config("", {"mesh.membrane_level=6", "time.dt=1e-5"}));
}

}  // namespace capsflow
