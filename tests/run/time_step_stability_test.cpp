// time.stability_check: a run past the stability limit is refused before its folder is touched, a
// run whose deformation takes it past the limit stops at a checkpoint with the last good one kept,
// and the check leaves the run's results bitwise unchanged (that the limit is where the capsule
// goes unstable: tests/model/time_step_stability_test.cpp).
#include "run/time_step_stability.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "io/simulation_config.hpp"
#include "io/trajectory_writer.hpp"
#include "model/capsule_model.hpp"
#include "run/capsule_from_config.hpp"
#include "run/simulation.hpp"
#include "tests/support/run_folder_test.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

SimulationConfig capsule_config(int level, double dt, double t_end,
                                const std::vector<std::string>& extra = {}) {
  std::vector<std::string> settings{
      "mesh.membrane_level=" + std::to_string(level), "mesh.sphere_level=1",
      "forcing.type=\"none\"", "capsule.axis=\"x\"", "time.dt=" + std::to_string(dt),
      "time.t_end=" + std::to_string(t_end), "output.trajectory_every=1", "output.snapshot_every=0",
      "output.fit_window=[0.0,1.0]", "solver.sphere_geometry=\"flat\"",
      // The limits below are measured at the reference shape.
      "run.start=\"reference\""};
  settings.insert(settings.end(), extra.begin(), extra.end());
  return parse_simulation_config("", settings);
}

TimeStepStability stability_of(const SimulationConfig& config) {
  CapsuleModel model(make_capsule_setup(config));
  return assess_time_step(model, Eigen::Vector3d(0.0, 0.0, -1.0), model.initial_state(),
                          config.time);
}

// The message of the Error that body throws; a test failure (and "") if it throws none.
template <class Error, class Body>
std::string thrown_message(Body&& body) {
  try {
    body();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception was thrown";
  return "";
}

using TimeStepCheckTest = RunFolderTest;

TEST_F(TimeStepCheckTest, RefusesATimeStepPastTheLimitBeforeTouchingTheRunFolder) {
  const double limit = stability_of(capsule_config(2, 1e-3, 1.0)).largest_stable_dt;
  const SimulationConfig config = capsule_config(2, 1.5 * limit, 3.0 * limit);
  const std::string message =
      thrown_message<ConfigError>([&] { run_simulation(config, options("refused")); });
  EXPECT_NE(message.find("time.dt"), std::string::npos) << message;
  EXPECT_NE(message.find("time.stability_check"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir_ / "refused"));
  // Switched off, the same run goes ahead (and records no estimate): its two steps amplify the
  // unstable mode 2.5x each, from round-off, which nothing detects.
  SimulationConfig unchecked = config;
  unchecked.time.stability_check = false;
  const RunSummary s = run_simulation(unchecked, options("unchecked"));
  EXPECT_EQ(s.steps, 2);
  EXPECT_FALSE(s.stability);
}

// Settling under gravity raises a level-2 capsule's stiffest rate by a few per cent (3.6 % from the
// reference shape to the rest state, docs/validation.md), so a dt 1 % inside the start's limit
// ends up outside it: the recheck at step 100 stops the run and keeps step 50's checkpoint.
TEST_F(TimeStepCheckTest, ARunThatDeformsPastTheLimitStopsAndKeepsTheLastGoodCheckpoint) {
  const double start_limit = stability_of(capsule_config(2, 1e-3, 1.0)).largest_stable_dt;
  const double dt = 0.99 * start_limit;
  const SimulationConfig config = capsule_config(2, dt, 300 * dt, {"output.checkpoint_every=50"});
  const std::string message =
      thrown_message<SimulationDiverged>([&] { run_simulation(config, options("deformed")); });
  EXPECT_NE(message.find("stability limit at t = "), std::string::npos) << message;
  EXPECT_NE(message.find("time.dt"), std::string::npos) << message;
  EXPECT_EQ(read_checkpoint(dir_ / "deformed" / "checkpoint.h5").step, 50);
}

// A run whose resume the check would refuse can be continued with the check off: the switch is
// one of the keys a resume may change.
TEST_F(TimeStepCheckTest, ResumeMayTurnTheCheckOff) {
  const double limit = stability_of(capsule_config(2, 1e-3, 1.0)).largest_stable_dt;
  SimulationConfig first = capsule_config(2, 0.5 * limit, 10 * limit);
  run_simulation(first, options("run"));
  SimulationConfig longer = first;
  longer.time.t_end = 20 * limit;
  longer.time.stability_check = false;
  RunOptions resume = options("run");
  resume.resume = true;
  const RunSummary s = run_simulation(longer, resume);
  EXPECT_TRUE(s.resumed);
  EXPECT_EQ(s.steps, 40);
  SimulationConfig other = longer;
  other.time.dt *= 0.5;
  EXPECT_THROW(run_simulation(other, resume), ConfigError);
}

// With random forcing (the check samples the noise at its step) and rechecks at steps 100 and 200.
TEST_F(TimeStepCheckTest, LeavesTheTrajectoryBitwiseUnchangedAndIsRecorded) {
  const SimulationConfig checked = capsule_config(
      1, 5e-4, 0.125,
      {"forcing.type=\"random\"", "output.checkpoint_every=50", "output.trajectory_every=10"});
  SimulationConfig unchecked = checked;
  unchecked.time.stability_check = false;
  const RunSummary s = run_simulation(checked, options("checked"));
  run_simulation(unchecked, options("unchecked"));
  ASSERT_TRUE(s.stability);
  EXPECT_NEAR(s.stability->stability_number, 5e-4 * s.stability->stiffest_rate, 1e-15);
  EXPECT_EQ(s.stability->interval, 2.0);
  const TrajectoryTable a = read_trajectory(dir_ / "checked" / "trajectory.csv");
  const TrajectoryTable b = read_trajectory(dir_ / "unchecked" / "trajectory.csv");
  for (const char* name : {"xc", "yc", "zc", "xr", "yr", "zr", "volume", "max_tension"}) {
    const auto x = a.column(name), y = b.column(name);
    ASSERT_EQ(x.size(), 26u);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i], y[i]) << name << " row " << i;
  }
}

// rkc chooses its stages on the first state and raises them as the rate grows: settling raises the
// level-2 rate by a few per cent, so a dt 1 % inside four stages' margin needs five by step 200,
// the first re-choice. The checkpoint carries the count: a run stopped at step 150 (where the rate
// already calls for five) and resumed keeps four until step 200, bitwise as the run that did not
// stop.
TEST_F(TimeStepCheckTest, RkcRaisesItsStageCountAsTheRateGrowsAndCheckpointsIt) {
  const std::vector<std::string> rkc{"time.integrator=\"rkc\"", "output.checkpoint_every=50"};
  const double rate = stability_of(capsule_config(2, 1e-3, 1.0)).stiffest_rate;
  const double dt = 0.99 * kStabilityMargin * rkc_stability_boundary(4) / rate;
  const SimulationConfig config = capsule_config(2, dt, 250 * dt, rkc);
  const RunSummary s = run_simulation(config, options("raised"));
  ASSERT_TRUE(s.stability);
  EXPECT_EQ(s.stability->stages, 4);
  EXPECT_EQ(read_checkpoint(dir_ / "raised" / "checkpoint.h5").integrator_stages, 5);
  const SimulationConfig stopped = capsule_config(2, dt, 150 * dt, rkc);
  run_simulation(stopped, options("resumed"));
  const Checkpoint at_150 = read_checkpoint(dir_ / "resumed" / "checkpoint.h5");
  EXPECT_EQ(at_150.integrator_stages, 4);
  CapsuleModel model(make_capsule_setup(config));  // what the rate at step 150 calls for
  EXPECT_EQ(
      assess_time_step(model, Eigen::Vector3d(0.0, 0.0, -1.0), at_150.state, config.time).stages,
      5);
  RunOptions resume = options("resumed");
  resume.resume = true;
  run_simulation(config, resume);
  const TrajectoryTable a = read_trajectory(dir_ / "raised" / "trajectory.csv");
  const TrajectoryTable b = read_trajectory(dir_ / "resumed" / "trajectory.csv");
  for (const char* name : {"xc", "zc", "volume", "max_tension"}) {
    const auto x = a.column(name), y = b.column(name);
    ASSERT_EQ(y.size(), 251u);
    for (std::size_t i = 0; i < y.size(); ++i) EXPECT_EQ(x[i], y[i]) << name << " row " << i;
  }
}

}  // namespace
}  // namespace capsflow
