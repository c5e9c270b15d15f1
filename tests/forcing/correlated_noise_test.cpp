#include "forcing/correlated_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "forcing/body_acceleration.hpp"
#include "forcing/counter_rng.hpp"

namespace capsflow {
namespace {

TEST(NoiseLambda, MatchesThePapersValue) {
  // docs/model.md §5: tau = 3.15e-3 with dt = 5e-5 gives lam = 0.84775 (paper's parameters).
  const double lam = noise_lambda(5e-5, 3.15e-3);
  EXPECT_NEAR(lam, 0.84775, 5e-6);
  EXPECT_NEAR(-5e-5 / std::log(noise_phi(lam)), 3.15e-3, 1e-15);
}

TEST(NoiseLambda, InvertsPhiAcrossTheRange) {
  for (double ratio : {0.01, 0.3, std::log(2.0) / 2.0, 1.0, 5.0}) {  // dt / tau
    const double lam = noise_lambda(ratio, 1.0);
    EXPECT_NEAR(noise_phi(lam), std::exp(-ratio), 1e-12) << "dt/tau = " << ratio;
  }
  EXPECT_THROW(noise_lambda(1e-3, 0.0), std::invalid_argument);
}

TEST(BoxMuller, HasUnitVarianceAndZeroMean) {
  const int n = 400000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = box_muller_normal(7, 3, static_cast<std::uint64_t>(i));
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  // Standard errors: mean 1/sqrt(n) = 1.6e-3, variance sqrt(2/n) = 2.2e-3, kurtosis ~ 0.02: 5
  // sigma.
  EXPECT_NEAR(sum / n, 0.0, 8e-3);
  EXPECT_NEAR(sum2 / n, 1.0, 1.2e-2);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);
}

TEST(CorrelatedNoise, IsStationaryWithExponentialAutocorrelation) {
  const double dt = 5e-5, tau = 3.15e-3;
  CorrelatedNoise noise(11, 0, dt, tau);
  const int n = 1000000, lag = 63;  // lag * dt = tau
  std::vector<double> k(n);
  for (int i = 0; i < n; ++i) k[i] = noise.sample(i, 0.0)[0];
  double var = 0, cov = 0;
  for (int i = 0; i < n; ++i) var += k[i] * k[i];
  for (int i = 0; i + lag < n; ++i) cov += k[i] * k[i + lag];
  var /= n;
  cov /= (n - lag);
  // Effective sample size n / (2 tau / dt) ~ 8,000: standard error of both ~ 0.016; 4 sigma.
  EXPECT_NEAR(var, 1.0, 0.065);
  EXPECT_NEAR(cov, std::exp(-lag * dt / tau), 0.065);
}

TEST(CorrelatedNoise, IsReproducibleAndRestorable) {
  CorrelatedNoise a(5, 2, 1e-3, 1e-2), b(5, 2, 1e-3, 1e-2), other(5, 3, 1e-3, 1e-2);
  std::array<double, 3> at50{};
  for (int i = 0; i <= 100; ++i) {
    const auto x = a.sample(i, 0.0);
    EXPECT_EQ(x, b.sample(i, 0.0));
    if (i == 50) at50 = x;
  }
  EXPECT_NE(a.sample(100, 0.0), other.sample(0, 0.0));
  CorrelatedNoise resumed(5, 2, 1e-3, 1e-2);
  resumed.restore(50, at50);
  CorrelatedNoise fresh(5, 2, 1e-3, 1e-2);
  for (int i = 0; i <= 80; ++i) {
    const auto x = fresh.sample(i, 0.0);
    if (i >= 50) {
      EXPECT_EQ(x, resumed.sample(i, 0.0));
    }
  }
}

TEST(CorrelatedNoise, SecondStageSeesTheNextSample) {
  CorrelatedNoise a(1, 0, 1e-3, 1e-2), b(1, 0, 1e-3, 1e-2);
  const auto end_of_step = a.sample(0, 1.0);
  b.sample(0, 0.0);
  EXPECT_EQ(end_of_step, b.sample(1, 0.0));
  const auto mid = a.sample(0, 0.5);
  EXPECT_DOUBLE_EQ(mid[0], 0.5 * (a.sample(0, 0.0)[0] + end_of_step[0]));
  CorrelatedNoise c(1, 0, 1e-3, 1e-2);
  EXPECT_EQ(c.sample(5, 0.0), b.sample(5, 0.0));  // skipping ahead steps through the recurrence
  EXPECT_THROW(c.sample(2, 0.0), std::logic_error);
}

// The step means against the exact OU statistics at x = dt / tau = 0.317 (a = 1 - e^-x):
// Var(mean) = 2 (x - a) / x^2, Cov(mean_n, K_n) = Cov(mean_n, K_n+1) = a / x,
// Cov(mean_n, mean_n+1) = a^2 / x^2. The interpolant's mean (K_n + K_n+1) / 2 has variance
// (2 - a) / 2, 0.039 lower here: about 11 of the tolerances below.
TEST(CorrelatedNoise, StepMeansHaveTheProcesssMeanStatistics) {
  const double dt = 1e-3, tau = 3.15e-3, x = dt / tau, a = -std::expm1(-x);
  CorrelatedNoise noise(21, 4, dt, tau), samples(21, 4, dt, tau);
  const int n = 1000000;
  double var = 0, cov_start = 0, cov_end = 0, cov_next = 0, var_interpolant = 0, previous = 0;
  for (int i = 0; i < n; ++i) {
    const double m = noise.step_mean(i)[1];
    const double k0 = samples.sample(i, 0.0)[1], k1 = samples.sample(i, 1.0)[1];
    var += m * m, cov_start += m * k0, cov_end += m * k1;
    var_interpolant += 0.25 * (k0 + k1) * (k0 + k1);
    if (i > 0) cov_next += previous * m;
    previous = m;
  }
  // Effective sample size n x / 2 ~ 160,000: standard errors about 0.0035; 4 of them.
  const double tolerance = 0.014;
  EXPECT_NEAR(var / n, 2.0 * (x - a) / (x * x), tolerance);
  EXPECT_NEAR(cov_start / n, a / x, tolerance);
  EXPECT_NEAR(cov_end / n, a / x, tolerance);
  EXPECT_NEAR(cov_next / (n - 1), a * a / (x * x), tolerance);
  EXPECT_NEAR(var_interpolant / n, 1.0 - 0.5 * a, tolerance);
  EXPECT_GT(var / n - var_interpolant / n, 2.0 * tolerance);
}

// The conditional variance by the law of total variance, an independent route to the closed form:
// Var(mean) - Var(E[mean | K_n, K_n+1]) = 2 (x - a) / x^2 - c^2 Var(K_n + K_n+1), with
// c = a / (x (2 - a)) and Var(K_n + K_n+1) = 2 (1 + e^-x) = 2 (2 - a).
TEST(CorrelatedNoise, StepMeanVarianceIsTheTotalVarianceRemainder) {
  for (double x : {0.02, 0.317, 1.0, 3.0}) {
    const double a = -std::expm1(-x), c = a / (x * (2.0 - a));
    const double remainder = 2.0 * (x - a) / (x * x) - c * c * 2.0 * (2.0 - a);
    EXPECT_NEAR(noise_step_mean_variance(x) / remainder, 1.0, 1e-10) << "x = " << x;
  }
  // At x = 1e-2 the closed form's cancellation costs about eps / x^2 = 2e-12 relative, the
  // series' truncation x^4 / 2520 = 4e-12: both sides agree to 1e-10.
  const double below = noise_step_mean_variance(std::nextafter(1e-2, 0.0));
  const double at = noise_step_mean_variance(1e-2);
  EXPECT_NEAR(below / at, 1.0, 1e-10);
  EXPECT_NEAR(noise_step_mean_variance(1e-8) / (1e-8 / 6.0), 1.0, 1e-12);  // the series' x / 6
}

TEST(CorrelatedNoise, StepMeansAreReproducibleAndFollowTheSamples) {
  CorrelatedNoise a(5, 2, 1e-3, 1e-2), b(5, 2, 1e-3, 1e-2), samples(5, 2, 1e-3, 1e-2);
  for (int i = 0; i < 50; ++i) {
    const auto m = a.step_mean(i);
    EXPECT_EQ(m, b.step_mean(i));
    EXPECT_EQ(a.sample(i, 0.0), samples.sample(i, 0.0));  // the samples are unchanged
  }
  CorrelatedNoise resumed(5, 2, 1e-3, 1e-2);
  resumed.restore(a.step(), a.value());
  EXPECT_EQ(resumed.step_mean(a.step()), a.step_mean(a.step()));
  EXPECT_THROW(a.step_mean(10), std::logic_error);
}

TEST(BodyAcceleration, AddsGravityAndSinusoid) {
  BodyAcceleration sine(SinusoidalForcing{{10.0, 0.0, 0.0}, 1.0}, 1.0, 0, 0, 0.125);
  const Eigen::Vector3d b = sine.total(2, 0.0);  // t = 0.25: cos = 0
  EXPECT_NEAR(b.x(), 0.0, 1e-14);
  EXPECT_EQ(b.z(), -1.0);
  EXPECT_NEAR(sine.alpha(4, 0.0).x(), -10.0, 1e-12);  // t = 0.5
  BodyAcceleration none(NoForcing{}, 0.0, 0, 0, 1e-3);
  EXPECT_EQ(none.total(3, 0.5), Eigen::Vector3d::Zero());
}

TEST(BodyAcceleration, RandomAmplitudesScaleEachDirection) {
  BodyAcceleration random(RandomForcing{{2.0, 0.0, 5.0}, 1e-2}, 1.0, 3, 1, 1e-3);
  CorrelatedNoise noise(3, 1, 1e-3, 1e-2);
  for (int i = 0; i < 10; ++i) {
    const auto k = noise.sample(i, 0.0);
    const Eigen::Vector3d b = random.total(i, 0.0);
    EXPECT_EQ(b.x(), 2.0 * k[0]);
    EXPECT_EQ(b.y(), 0.0);
    // Equal to rounding: with -march=native the compiler may fuse one side into an FMA.
    EXPECT_DOUBLE_EQ(b.z(), -1.0 + 5.0 * k[2]);
  }
}

TEST(BodyAcceleration, StepMeanStagesSeeTheStepsMean) {
  const double dt = 0.05, period = 0.7;
  BodyAcceleration sine(SinusoidalForcing{{3.0, 0.0, 0.0}, period}, 1.0, 0, 0, dt,
                        WithinStep::step_mean);
  for (int step : {0, 3, 11}) {
    // the mean of cos over the step by Simpson's rule on 2000 intervals (error ~ 1e-14)
    const int m = 2000;
    double sum = 0.0;
    for (int i = 0; i <= m; ++i) {
      const double t = (step + static_cast<double>(i) / m) * dt;
      const double weight = i == 0 || i == m ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += weight * std::cos(2.0 * std::numbers::pi * t / period);
    }
    const double mean = 3.0 * sum / (3.0 * m);
    for (double fraction : {0.0, 0.5, 1.0}) {
      const Eigen::Vector3d b = sine.stage(step, fraction);
      EXPECT_NEAR(b.x(), mean, 1e-12);
      EXPECT_EQ(b.z(), -1.0);
    }
  }
  BodyAcceleration random(RandomForcing{{2.0, 0.0, 5.0}, 1e-2}, 1.0, 3, 1, 1e-3,
                          WithinStep::step_mean);
  CorrelatedNoise noise(3, 1, 1e-3, 1e-2);
  for (int i = 0; i < 10; ++i) {
    const auto k = noise.step_mean(i);
    EXPECT_EQ(random.stage(i, 0.0), random.stage(i, 1.0));
    EXPECT_EQ(random.stage(i, 0.3).x(), 2.0 * k[0]);
    EXPECT_EQ(random.alpha(i, 0.0).x(), 2.0 * noise.sample(i, 0.0)[0]);  // samples as before
  }
  BodyAcceleration interpolated(RandomForcing{{2.0, 0.0, 5.0}, 1e-2}, 1.0, 3, 1, 1e-3);
  BodyAcceleration reference(RandomForcing{{2.0, 0.0, 5.0}, 1e-2}, 1.0, 3, 1, 1e-3);
  for (int i = 0; i < 10; ++i)
    for (double fraction : {0.0, 0.5, 1.0})
      EXPECT_EQ(interpolated.stage(i, fraction), reference.total(i, fraction));
}

// A negative amplitude flips its series: the antithetic partner of the same realisation.
TEST(BodyAcceleration, NegativeRandomAmplitudeGivesTheAntitheticPartner) {
  BodyAcceleration plus(RandomForcing{{10.0, 10.0, 10.0}, 3.15e-3}, 1.0, 1, 2, 5e-4);
  BodyAcceleration minus(RandomForcing{{10.0, 10.0, -10.0}, 3.15e-3}, 1.0, 1, 2, 5e-4);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d a = plus.alpha(i, 1.0), b = minus.alpha(i, 1.0);
    EXPECT_EQ(a.x(), b.x());
    EXPECT_EQ(a.y(), b.y());
    EXPECT_EQ(a.z(), -b.z());
    EXPECT_NE(a.z(), 0.0);
  }
}

}  // namespace
}  // namespace capsflow
