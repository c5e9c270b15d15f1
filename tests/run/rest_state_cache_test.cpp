// The settled start (run.start = "settled", run/rest_state_cache.hpp): the rest state is computed
// once per capsule and then read from the cache, keyed by exactly the inputs of the energy; a run
// starts from it at rest and records where its start came from.
#include "run/rest_state_cache.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "base/code_version.hpp"
#include "io/trajectory_writer.hpp"
#include "run/capsule_from_config.hpp"
#include "run/initial_state.hpp"
#include "tests/support/run_folder_test.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SettledStartTest : public RunFolderTest {
 protected:
  void SetUp() override {
    RunFolderTest::SetUp();
    if (const char* old = std::getenv("CAPSFLOW_CACHE_DIR")) saved_ = old;
    setenv("CAPSFLOW_CACHE_DIR", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    setenv("CAPSFLOW_CACHE_DIR", saved_.c_str(), 1);
    RunFolderTest::TearDown();
  }
  static SimulationConfig unforced(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> settings{"mesh.membrane_level=1",   "mesh.sphere_level=0",
                                      "forcing.type=\"none\"",   "time.dt=5e-4",
                                      "time.t_end=0.05",         "output.trajectory_every=10",
                                      "output.snapshot_every=0", "output.fit_window=[0.0,0.05]"};
    settings.insert(settings.end(), extra.begin(), extra.end());
    return parse_simulation_config("", settings);
  }
  std::string saved_;
};

TEST_F(SettledStartTest, CacheFolderFollowsTheEnvironment) {
  EXPECT_EQ(rest_state_cache_directory(), dir_ / "cache");
  unsetenv("CAPSFLOW_CACHE_DIR");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved_xdg = xdg ? xdg : "";
  setenv("XDG_CACHE_HOME", "/somewhere", 1);
  EXPECT_EQ(rest_state_cache_directory(), fs::path("/somewhere/capsflow"));
  unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(rest_state_cache_directory(), fs::path(std::getenv("HOME")) / ".cache" / "capsflow");
  if (xdg) setenv("XDG_CACHE_HOME", saved_xdg.c_str(), 1);
}

TEST_F(SettledStartTest, KeyHoldsExactlyTheEnergysInputs) {
  const SimulationConfig base = unforced();
  const std::string key = rest_state_inputs(base);
  // Inputs of the energy: the mesh, the capsule, gravity.
  for (const char* change :
       {"mesh.membrane_level=2", "mesh.sphere_level=1", "capsule.bond_number=2.0",
        "capsule.density_ratio=10.0", "capsule.axis=\"y\"", "forcing.gravity=false"})
    EXPECT_NE(rest_state_inputs(unforced({change})), key) << change;
  // Not inputs: forcing, time, output, solver, run.
  for (const char* change : {"forcing.type=\"random\"", "forcing.amplitude=[1,2,3]", "time.dt=1e-4",
                             "output.trajectory_every=5", "solver.volume_correction=false",
                             "solver.sphere_geometry=\"flat\"", "run.realization=3"})
    EXPECT_EQ(rest_state_inputs(unforced({change})), key) << change;
  // The code that evaluates the energy: a new version settles afresh.
  EXPECT_NE(key.find("code_version = '" + code_version() + "'"), std::string::npos) << key;
  EXPECT_EQ(rest_state_file(base).parent_path(), dir_ / "cache");
  EXPECT_NE(rest_state_file(base), rest_state_file(unforced({"capsule.bond_number=2.0"})));
}

TEST_F(SettledStartTest, ComputedOnceThenReadFromTheCache) {
  const SimulationConfig config = unforced();
  const CapsuleModel model(make_capsule_setup(config));
  const SettledState first = settled_state(config, model, false);
  EXPECT_TRUE(first.computed);
  EXPECT_EQ(first.file, rest_state_file(config));
  ASSERT_TRUE(fs::is_regular_file(first.file));
  const SettledState second = settled_state(config, model, false);
  EXPECT_FALSE(second.computed);
  EXPECT_EQ(second.y, first.y);
  EXPECT_EQ(*cached_settled_state(config, model.layout().size()), first.y);
  // Only the state file: no temporary left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_ / "cache")) ++files;
  EXPECT_EQ(files, 1);
  // A damaged file is ignored (with a warning) and replaced.
  std::ofstream(first.file, std::ios::trunc) << "not HDF5";
  const SettledState again = settled_state(config, model, false);
  EXPECT_TRUE(again.computed);
  EXPECT_EQ(again.y, first.y);
}

TEST_F(SettledStartTest, RunStartsAtRestAndRecordsItsStart) {
  const RunSummary settled = run_simulation(unforced(), options("settled"));
  const RunSummary reference =
      run_simulation(unforced({"run.start=\"reference\""}), options("reference"));
  EXPECT_EQ(settled.start, "settled");
  EXPECT_EQ(settled.start_file, rest_state_file(unforced()).string());
  EXPECT_EQ(reference.start, "reference");
  const std::string summary = text_of(dir_ / "settled" / "summary.json");
  EXPECT_NE(summary.find("\"start\": \"settled\""), std::string::npos) << summary;
  EXPECT_NE(text_of(dir_ / "settled" / "config.toml")
                .find("# start: settled, the held rest state in " + settled.start_file),
            std::string::npos);
  // From the reference the capsule sinks at O(1e-1) into its rest state; from the rest state the
  // volume centre moves only by the discrete operator's slow drift.
  const auto moved = [&](const std::string& name) {
    const TrajectoryTable t = read_trajectory(dir_ / name / "trajectory.csv");
    const auto zc = t.column("zc");
    return std::abs(zc.back() - zc.front());
  };
  EXPECT_GT(moved("reference"), 1e-3);
  EXPECT_LT(moved("settled"), 1e-2 * moved("reference"));
}

TEST_F(SettledStartTest, InitialStateWinsAndUnloadedCapsulesStartFromTheReference) {
  EXPECT_EQ(start_record(unforced({"run.initial_state=\"s.h5\""})).kind, "initial_state");
  EXPECT_EQ(start_record(unforced({"forcing.gravity=false"})).kind, "reference");
  EXPECT_EQ(start_record(unforced({"capsule.sphere=false"})).kind, "reference");
  const SimulationConfig no_gravity = unforced({"forcing.gravity=false"});
  const CapsuleModel model(make_capsule_setup(no_gravity));
  EXPECT_EQ(starting_state(no_gravity, model, false), model.initial_state());
  EXPECT_FALSE(fs::exists(dir_ / "cache"));
}

}  // namespace
}  // namespace capsflow
