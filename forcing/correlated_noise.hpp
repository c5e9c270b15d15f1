#pragma once
// Time-correlated Gaussian noise of the paper, Eq. (1)-(2) (docs/model.md §5):
//   K_n = ((1 - lam) B_n + lam K_{n-1}) / sqrt((1 - lam)^2 + lam^2),  K_0 = B_0,  B_n ~ N(0, 1),
// the exact AR(1) sampling of a unit-variance Ornstein-Uhlenbeck process with correlation time
// tau = -dt / ln(phi), phi = lam / sqrt((1 - lam)^2 + lam^2). The user gives tau; lam follows.
// B_n of direction d is drawn from the counter-based generator at (seed, stream(realisation, d),
// n). The step mean of K over [t_n, t_n+1] (step_mean) is drawn exactly, given K_n and K_n+1, from
// the fourth stream of the realisation.
#include <array>
#include <cstdint>

namespace capsflow {

// lam such that phi(lam) = exp(-dt / tau): lam = (phi^2 - phi sqrt(1 - phi^2)) / (2 phi^2 - 1),
// and lam = 1/2 at phi = 1/sqrt(2). Throws std::invalid_argument unless dt > 0 and tau > 0.
double noise_lambda(double dt, double tau);

// phi(lam) of Eq. (2): the one-step autocorrelation.
double noise_phi(double lambda);

// The conditional variance of CorrelatedNoise::step_mean at x = dt / tau; below x = 1e-2 its
// series x / 6 - x^3 / 60 (next term O(x^5)), where the closed form loses digits to cancellation.
double noise_step_mean_variance(double x);

class CorrelatedNoise {
 public:
  CorrelatedNoise(std::uint64_t seed, std::uint64_t realization, double dt, double tau);

  // K at time (step + fraction) dt, 0 <= fraction <= 1, linear between K_step and K_{step+1}
  // (fraction 0 and 1 give the samples themselves, as Heun's two stages use them; RK4's midpoint
  // stages interpolate). Steps are visited in order: a later step is reached by stepping the
  // recurrence forward (O(steps skipped)); an earlier one is a std::logic_error.
  std::array<double, 3> sample(std::int64_t step, double fraction);

  // The mean of the OU process over [step dt, (step + 1) dt], an exact draw conditional on the
  // samples K_step and K_step+1: with x = dt / tau and a = 1 - exp(-x), its conditional mean is
  // (K_step + K_step+1) a / (x (2 - a)) and its conditional variance
  // (2 (x - a - a^2 / 2) - a^3 / (2 - a)) / x^2 (about x / 6: the variance the linear interpolant
  // misses). Steps are visited in order as for sample().
  std::array<double, 3> step_mean(std::int64_t step);

  double lambda() const { return lambda_; }

  // Checkpoint state: the step and K at that step.
  std::int64_t step() const { return step_; }
  const std::array<double, 3>& value() const { return current_; }
  void restore(std::int64_t step, const std::array<double, 3>& value);

 private:
  double gaussian(int direction, std::int64_t step) const;
  void advance();
  void compute_next();

  std::uint64_t seed_;
  std::uint64_t realization_;
  double lambda_;
  double norm_;
  double mean_coefficient_;  // a / (x (2 - a)) of step_mean
  double mean_deviation_;    // square root of step_mean's conditional variance
  std::int64_t step_ = 0;
  std::array<double, 3> current_{};
  std::array<double, 3> next_{};
};

}  // namespace capsflow
