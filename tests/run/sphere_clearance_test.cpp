// The sphere's clearance (trajectory.csv column "clearance", CapsuleModel::sphere_clearance):
// at rest in the reference spheroid it converges to a2 - a_r at second order (the inscribed
// polyhedron's chordal gap), and a sphere that sinks onto the membrane stops the run with an error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "io/simulation_config.hpp"
#include "io/trajectory_writer.hpp"
#include "mesh/icosphere.hpp"
#include "model/capsule_model.hpp"
#include "run/capsule_from_config.hpp"
#include "run/simulation.hpp"
#include "tests/support/convergence.hpp"
#include "tests/support/temp_dir.hpp"

namespace capsflow {
namespace {

using SphereClearanceTest = TempDirTest;

// Sphere at the centre of the 3:1 reference spheroid: the gap is a2 - a_r, a2 = 3^(-1/3),
// a_r = 1/4 (docs/model.md §1); the polyhedron lies inside the spheroid, so the gap is smaller.
TEST_F(SphereClearanceTest, AtTheSpheroidsCentreItConvergesToTheMinorSemiAxisLessTheRadius) {
  const double expected = std::cbrt(1.0 / 3.0) - 0.25;
  std::vector<double> errors;
  for (int level = 2; level <= 5; ++level) {
    const SimulationConfig config =
        parse_simulation_config("", {"mesh.membrane_level=" + std::to_string(level),
                                     "mesh.sphere_level=0", "capsule.axis=\"x\""});
    const CapsuleModel model(make_capsule_setup(config));
    const double clearance = model.sphere_clearance(model.initial_state());
    EXPECT_LT(clearance, expected) << "level " << level;
    errors.push_back(expected - clearance);
  }
  // Measured orders 1.97, 1.99, 2.00; errors 1.2e-2 at level 2 to 2.0e-4 at level 5.
  for (double order : testing::observed_orders(errors)) {
    EXPECT_GT(order, 1.9);
    EXPECT_LT(order, 2.1);
  }
  EXPECT_LT(errors.back(), 3e-4);
}

// Without springs the heavy sphere sinks onto the membrane's bottom (in about 4.5 time units at
// level 1): the run stops with SimulationDiverged naming the clearance, keeps its rows, and its
// summary says "diverged".
TEST_F(SphereClearanceTest, ASphereThatReachesTheMembraneStopsTheRun) {
  const SimulationConfig config = parse_simulation_config(
      "", {"mesh.membrane_level=1", "mesh.sphere_level=0", "forcing.type=\"none\"",
           "capsule.spring_ratio=0", "time.dt=1e-3", "time.t_end=8", "output.trajectory_every=10",
           "output.snapshot_every=0", "output.fit_window=[0.0,1.0]",
           "run.start=\"reference\""});  // without springs the sphere has no rest state
  RunOptions quiet;
  quiet.out_dir = dir_ / "sinking";
  quiet.progress = false;
  try {
    run_simulation(config, quiet);
    FAIL() << "the run did not stop";
  } catch (const SimulationDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("the sphere reached the membrane"), std::string::npos)
        << e.what();
  }
  const TrajectoryTable table = read_trajectory(dir_ / "sinking" / "trajectory.csv");
  const auto clearance = table.column("clearance");
  ASSERT_GT(clearance.size(), 100u);
  EXPECT_LE(clearance.back(), 0.0);
  EXPECT_GT(clearance[clearance.size() - 2], 0.0);
  // The first row is the model's clearance of the initial state (0.398 at level 1: a2 - a_r = 0.443
  // less the chordal gap).
  const CapsuleModel model(make_capsule_setup(config));
  EXPECT_EQ(clearance.front(), model.sphere_clearance(model.initial_state()));
  EXPECT_LT(table.column("t").back(), 8.0);
}

}  // namespace
}  // namespace capsflow
