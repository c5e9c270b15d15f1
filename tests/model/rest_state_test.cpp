// The held rest state (model/rest_state.hpp): the same state as capsflow.rest_state(mode="held")
// (python/capsflow/rest_states.py), at rest in the dynamics, of volume V0; bad input refused.
#include "model/rest_state.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/simulation_config.hpp"
#include "mesh/geometry.hpp"
#include "run/capsule_from_config.hpp"

namespace capsflow {
namespace {

SimulationConfig horizontal(int level, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> settings{"capsule.axis=\"x\"", "forcing.type=\"none\"",
                                    "mesh.membrane_level=" + std::to_string(level),
                                    "mesh.sphere_level=1"};
  settings.insert(settings.end(), extra.begin(), extra.end());
  return parse_simulation_config("", settings);
}

const Eigen::Vector3d kGravity(0.0, 0.0, -1.0);

struct PythonRestState {
  int level;
  double energy;
  Eigen::Vector3d offset;
  double max_membrane_speed;  // what scripts/rest_state.py --check prints
};

// capsflow.rest_state(config, mode="held", tolerance=1e-7) for horizontal(level) (scipy L-BFGS-B):
// U, x_r - r_c and the largest membrane speed at the state (sphere speed 2.8e-8 and 9.3e-9).
const PythonRestState kPython[] = {
    {1, -0.260897015898525, {-1.07e-9, -0.006305845178041636, -0.14350637523714543}, 1.98e-3},
    {2, -0.36599619131595257, {1.82e-8, -0.0024020476824896586, -0.18399272419860624}, 8.78e-4},
};

class HeldRestState : public ::testing::TestWithParam<PythonRestState> {};

TEST_P(HeldRestState, AgreesWithPythonAndIsAtRest) {
  const PythonRestState& python = GetParam();
  CapsuleModel model(make_capsule_setup(horizontal(python.level)));
  const RestState s = held_rest_state(model, kGravity, {.tolerance = 1e-7});
  EXPECT_LT(s.residual, 1e-6);
  // Both stop near a relative residual of 1e-7: the sag agrees to 1e-7, U to its round-off.
  EXPECT_NEAR(s.energy, python.energy, 1e-10);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.offset[k], python.offset[k], 1e-6) << k;
  EXPECT_NEAR(enclosed_volume(model.membrane_surface(s.y)), model.reference_volume(), 1e-13);
  // Held: the sphere keeps the start's orientation.
  EXPECT_EQ(s.y.tail<4>(), model.initial_state().tail<4>());
  // At rest in the dynamics: the reference capsule moves at 1e-1; what is left is the discrete
  // operator's drift of the settled capsule (as at Python's state), the sphere at the residual's
  // order.
  Eigen::VectorXd rate(s.y.size());
  model.evaluate(model.initial_state(), kGravity, rate);
  const double reference_speed =
      rate.head(3 * model.layout().membrane_nodes()).cwiseAbs().maxCoeff();
  model.evaluate(s.y, kGravity, rate);
  const double membrane_speed =
      rate.head(3 * model.layout().membrane_nodes()).cwiseAbs().maxCoeff();
  EXPECT_GT(reference_speed, 1e-2);
  EXPECT_NEAR(membrane_speed, python.max_membrane_speed, 0.02 * python.max_membrane_speed);
  EXPECT_LT(model.last_evaluation().sphere_velocity.norm(), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(Levels, HeldRestState, ::testing::ValuesIn(kPython), [](const auto& info) {
  return "Level" + std::to_string(info.param.level);
});

TEST(HeldRestState, DefaultToleranceIsMet) {
  CapsuleModel model(make_capsule_setup(horizontal(1)));
  const RestState s = held_rest_state(model, kGravity);
  EXPECT_LT(s.residual, 1e-5);
  EXPECT_NEAR(s.offset.z(), kPython[0].offset.z(), 1e-6);
}

TEST(HeldRestState, RefusesWhatHasNoRestStateAndReportsAFailure) {
  CapsuleModel plain(make_capsule_setup(horizontal(1, {"capsule.sphere=false"})));
  EXPECT_THROW(held_rest_state(plain, kGravity), std::invalid_argument);
  CapsuleModel model(make_capsule_setup(horizontal(1)));
  EXPECT_THROW(held_rest_state(model, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(held_rest_state(model, kGravity, {.tolerance = 0.0}), std::invalid_argument);
  EXPECT_THROW(held_rest_state(model, kGravity, {}, Eigen::VectorXd::Zero(5)),
               std::invalid_argument);
  try {
    held_rest_state(model, kGravity, {.max_iterations = 2});
    ADD_FAILURE() << "two iterations reached the tolerance";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("relative residual"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace capsflow
