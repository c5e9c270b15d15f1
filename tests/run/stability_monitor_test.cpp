// The stability monitor: off, it never assesses; on, the start check returns the estimate and
// refuses a dt past the limit (ConfigError), and rechecks assess at most once per kRecheckSteps.
#include "run/stability_monitor.hpp"

#include <gtest/gtest.h>

#include "io/config_error.hpp"
#include "run/capsule_from_config.hpp"
#include "tests/run/run_parts_support.hpp"

namespace capsflow {
namespace {

struct Capsule {
  explicit Capsule(const SimulationConfig& c)
      : config(c),
        model(make_capsule_setup(c)),
        forcing(make_body_acceleration(c)),
        stepper(model, c.time.integrator, c.time.dt,
                [this](const StageTime& when) { return forcing.stage(when.step, when.fraction); }),
        monitor(model, forcing, stepper, c.time, false),
        y(model.initial_state()) {}
  SimulationConfig config;
  CapsuleModel model;
  BodyAcceleration forcing;
  CapsuleStepper stepper;
  StabilityMonitor monitor;
  Eigen::VectorXd y;
};

TEST(StabilityMonitorTest, ChoosesRkcStagesForTheRateAndLeavesFixedSchemesAlone) {
  Capsule rk2(small_capsule());
  rk2.monitor.choose_stages(0, rk2.y);
  EXPECT_EQ(rk2.stepper.stages(), 2);
  // dt 0.2 at level 2 is several times rk2's limit: rkc needs more stages, and the choice makes the
  // start check pass with the stage count in force.
  Capsule rkc(small_capsule({"time.integrator=\"rkc\"", "time.dt=0.2", "forcing.type=\"none\""}));
  rkc.stepper.set_stages(2);
  rkc.monitor.choose_stages(0, rkc.y);
  const int chosen = rkc.stepper.stages();
  EXPECT_GT(chosen, 2);
  const auto start = rkc.monitor.check_start(0, rkc.y);
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(start->stages, chosen);
  EXPECT_FALSE(start->unstable());
  // Never lowered: a count above the need stays.
  rkc.stepper.set_stages(chosen + 3);
  rkc.monitor.choose_stages(0, rkc.y);
  EXPECT_EQ(rkc.stepper.stages(), chosen + 3);
}

TEST(StabilityMonitorTest, OffNeverAssesses) {
  Capsule c(small_capsule({"time.stability_check=false"}));
  EXPECT_FALSE(c.monitor.check_start(0, c.y).has_value());
  EXPECT_FALSE(c.monitor.recheck(10 * kRecheckSteps, c.y));
}

TEST(StabilityMonitorTest, StartCheckThenThrottledRechecks) {
  Capsule c(small_capsule());
  const auto start = c.monitor.check_start(0, c.y);
  ASSERT_TRUE(start.has_value());
  EXPECT_GT(start->stiffest_rate, 0.0);
  EXPECT_FALSE(start->unstable());
  EXPECT_FALSE(c.monitor.recheck(kRecheckSteps - 1, c.y));
  EXPECT_TRUE(c.monitor.recheck(kRecheckSteps, c.y));
  EXPECT_FALSE(c.monitor.recheck(kRecheckSteps + 1, c.y));
  EXPECT_TRUE(c.monitor.recheck(2 * kRecheckSteps, c.y));
}

TEST(StabilityMonitorTest, UnstableStartIsRefused) {
  Capsule c(small_capsule({"time.dt=0.5"}));
  EXPECT_THROW(c.monitor.check_start(0, c.y), ConfigError);
}

}  // namespace
}  // namespace capsflow
