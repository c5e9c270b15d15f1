// rkc (time/runge_kutta_chebyshev.hpp) is second order on the capsule itself, with a
// time-dependent forcing seen at its stage times: the error against an rk4 reference falls 4x per
// halving of dt, for a stage count (5) above the two that make it a plain two-stage method.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "io/simulation_config.hpp"
#include "model/capsule_model.hpp"
#include "run/capsule_from_config.hpp"
#include "tests/support/convergence.hpp"
#include "time/runge_kutta.hpp"

namespace capsflow {
namespace {

constexpr double kEnd = 0.12;    // 0.4 periods of the forcing
constexpr double kPeriod = 0.3;  // the sinusoidal forcing of docs/notes/rkc-integrator.md
constexpr double kAmplitude = 10;

// Membrane nodes after kEnd from the reference shape under gravity and a sinusoidal acceleration
// along y evaluated at each stage's time.
Eigen::VectorXd integrate(IntegratorType type, int steps, int stages = 0) {
  const SimulationConfig config =
      parse_simulation_config("", {"mesh.membrane_level=1", "mesh.sphere_level=1",
                                   "capsule.axis=\"x\"", "solver.sphere_geometry=\"flat\""});
  CapsuleModel model(make_capsule_setup(config));
  const Derivative f = [&](const Eigen::VectorXd& y, const StageTime& when, Eigen::VectorXd& dydt) {
    const double a = kAmplitude * std::cos(2.0 * M_PI * when.time / kPeriod);
    model.evaluate(y, Eigen::Vector3d(0.0, a, -1.0), dydt);
  };
  Eigen::VectorXd y = model.initial_state();
  RungeKutta rk(type, y.size());
  if (stages > 0) rk.set_stages(stages);
  const double dt = kEnd / steps;
  for (int n = 0; n < steps; ++n) rk.advance(f, n, dt, y);
  return y.head(3 * model.layout().membrane_nodes());
}

TEST(RkcOnTheCapsule, IsSecondOrderWithTimeDependentForcing) {
  const Eigen::VectorXd reference = integrate(IntegratorType::rk4, 480);
  std::vector<double> errors;
  for (int steps : {12, 24, 48}) {
    errors.push_back((integrate(IntegratorType::rkc, steps, 5) - reference).cwiseAbs().maxCoeff());
    // The rk4 reference's own error is about 2e-9 (it moves 3e-8 from 240 to 480 steps).
  }
  // Measured: errors 1.0e-4, 2.4e-5, 5.8e-6, orders 2.07 and 2.03.
  for (double order : testing::observed_orders(errors))
    EXPECT_NEAR(order, 2.0, 0.25) << "errors " << errors[0] << ", " << errors[1] << ", "
                                  << errors[2];
  EXPECT_LT(errors.back(), 1e-5);  // the level of errors that makes the orders meaningful
}

}  // namespace
}  // namespace capsflow
