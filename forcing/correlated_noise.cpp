#include "forcing/correlated_noise.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "forcing/counter_rng.hpp"

namespace capsflow {

double noise_phi(double lambda) {
  return lambda / std::sqrt((1.0 - lambda) * (1.0 - lambda) + lambda * lambda);
}

double noise_lambda(double dt, double tau) {
  if (!(dt > 0.0)) throw std::invalid_argument("noise: dt must be > 0");
  if (!(tau > 0.0)) {
    throw std::invalid_argument("forcing.tau must be > 0, got " + std::to_string(tau));
  }
  const double phi = std::exp(-dt / tau);
  const double denominator = 2.0 * phi * phi - 1.0;
  if (std::abs(denominator) < 1e-12) return 0.5;
  return (phi * phi - phi * std::sqrt(1.0 - phi * phi)) / denominator;
}

double noise_step_mean_variance(double x) {
  if (x < 1e-2) return x / 6.0 - x * x * x / 60.0;
  const double a = -std::expm1(-x);
  return (2.0 * (x - a - 0.5 * a * a) - a * a * a / (2.0 - a)) / (x * x);
}

namespace {

// The fourth stream of a realisation (directions use 0-2) carries the step means' draws.
constexpr std::uint64_t kStepMeanStream = 3;

}  // namespace

CorrelatedNoise::CorrelatedNoise(std::uint64_t seed, std::uint64_t realization, double dt,
                                 double tau)
    : seed_(seed), realization_(realization), lambda_(noise_lambda(dt, tau)) {
  norm_ = std::sqrt((1.0 - lambda_) * (1.0 - lambda_) + lambda_ * lambda_);
  const double x = dt / tau, a = -std::expm1(-x);
  mean_coefficient_ = a / (x * (2.0 - a));
  mean_deviation_ = std::sqrt(noise_step_mean_variance(x));
  for (int d = 0; d < 3; ++d) current_[d] = gaussian(d, 0);
  restore(0, current_);
}

double CorrelatedNoise::gaussian(int direction, std::int64_t step) const {
  const std::uint64_t stream = (realization_ << 2) | static_cast<std::uint64_t>(direction);
  return box_muller_normal(seed_, stream, static_cast<std::uint64_t>(step));
}

void CorrelatedNoise::compute_next() {
  for (int d = 0; d < 3; ++d)
    next_[d] = ((1.0 - lambda_) * gaussian(d, step_ + 1) + lambda_ * current_[d]) / norm_;
}

void CorrelatedNoise::advance() {
  ++step_;
  current_ = next_;
  compute_next();
}

void CorrelatedNoise::restore(std::int64_t step, const std::array<double, 3>& value) {
  step_ = step;
  current_ = value;
  compute_next();
}

std::array<double, 3> CorrelatedNoise::sample(std::int64_t step, double fraction) {
  while (step > step_) advance();  // K is a recurrence: skipping ahead means stepping through
  if (step != step_ || !(fraction >= 0.0 && fraction <= 1.0)) {
    throw std::logic_error("CorrelatedNoise: sample at step " + std::to_string(step) +
                           " requested while at step " + std::to_string(step_));
  }
  std::array<double, 3> k{};
  for (int d = 0; d < 3; ++d) k[d] = (1.0 - fraction) * current_[d] + fraction * next_[d];
  return k;
}

std::array<double, 3> CorrelatedNoise::step_mean(std::int64_t step) {
  sample(step, 0.0);  // steps forward to `step`, or throws
  const std::uint64_t stream = (realization_ << 2) | kStepMeanStream;
  std::array<double, 3> mean{};
  for (int d = 0; d < 3; ++d) {
    const double z = box_muller_normal(seed_, stream, 3 * static_cast<std::uint64_t>(step) + d);
    mean[d] = mean_coefficient_ * (current_[d] + next_[d]) + mean_deviation_ * z;
  }
  return mean;
}

}  // namespace capsflow
