// The checkpointer: when a checkpoint is due (steps, wall clock, a stop, the last step), and that
// a written checkpoint holds the state, the configuration and the noise state that restore_noise
// puts back so the forcing continues bitwise.
#include "run/checkpointer.hpp"

#include <gtest/gtest.h>

#include "run/capsule_from_config.hpp"
#include "tests/run/run_parts_support.hpp"
#include "tests/support/temp_dir.hpp"

namespace capsflow {
namespace {

using CheckpointerTest = TempDirTest;

TEST_F(CheckpointerTest, DueBySteppingClockStopAndEnd) {
  OutputConfig output;
  output.checkpoint_every = 100;
  output.checkpoint_seconds = 3600;
  const auto start = Clock::now();
  const Checkpointer c(dir_ / "checkpoint.h5", "", 1e-3, output, 0.0, start);
  EXPECT_TRUE(c.due(200, 1000, false, start));
  EXPECT_FALSE(c.due(201, 1000, false, start));
  EXPECT_TRUE(c.due(201, 1000, true, start));
  EXPECT_TRUE(c.due(1000, 1000, false, start));
  EXPECT_TRUE(c.due(201, 1000, false, start + std::chrono::hours(2)));
  output.checkpoint_every = 0;  // by the clock only
  const Checkpointer by_clock(dir_ / "checkpoint.h5", "", 1e-3, output, 0.0, start);
  EXPECT_FALSE(by_clock.due(200, 1000, false, start));
}

TEST_F(CheckpointerTest, WrittenStateAndNoiseRestoreTheForcing) {
  const SimulationConfig config = small_capsule({"forcing.type=\"random\""});
  const auto forcing_of = [&] { return make_body_acceleration(config); };
  BodyAcceleration forcing = forcing_of();
  for (int n = 0; n <= 7; ++n) forcing.total(n, 0.5);
  Checkpointer checkpointer(dir_ / "checkpoint.h5", to_toml(config), config.time.dt, config.output,
                            12.5, Clock::now());
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
  checkpointer.write(7, y, forcing, Clock::now());
  const Checkpoint c = read_checkpoint(dir_ / "checkpoint.h5");
  EXPECT_EQ(c.step, 7);
  EXPECT_EQ(c.time, 7 * config.time.dt);
  EXPECT_TRUE(c.state == y);
  EXPECT_EQ(c.config_toml, to_toml(config));
  EXPECT_GE(c.wall_seconds, 12.5);
  ASSERT_TRUE(c.has_noise);

  BodyAcceleration restored = forcing_of();
  restore_noise(c, restored);
  for (int n = 7; n <= 12; ++n) EXPECT_EQ(restored.total(n, 0.5), forcing.total(n, 0.5)) << n;
}

}  // namespace
}  // namespace capsflow
