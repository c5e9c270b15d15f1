#include "forcing/body_acceleration.hpp"

#include <cmath>
#include <numbers>

namespace capsflow {

BodyAcceleration::BodyAcceleration(const ForcingParameters& forcing, double gravity,
                                   std::uint64_t seed, std::uint64_t realization, double dt,
                                   WithinStep within_step)
    : forcing_(forcing), gravity_(gravity), dt_(dt), within_step_(within_step) {
  if (const auto* random = std::get_if<RandomForcing>(&forcing_)) {
    noise_.emplace(seed, realization, dt, random->tau);
  }
}

Eigen::Vector3d BodyAcceleration::alpha(std::int64_t step, double fraction) {
  const double t = (static_cast<double>(step) + fraction) * dt_;
  struct Visitor {
    BodyAcceleration& self;
    std::int64_t step;
    double fraction;
    double t;
    Eigen::Vector3d operator()(const RandomForcing& p) {
      const auto k = self.noise_->sample(step, fraction);
      return p.amplitude.cwiseProduct(Eigen::Vector3d(k[0], k[1], k[2]));
    }
    Eigen::Vector3d operator()(const SinusoidalForcing& p) {
      return p.amplitude * std::cos(2.0 * std::numbers::pi * t / p.period);
    }
    Eigen::Vector3d operator()(const ConstantForcing& p) { return p.acceleration; }
    Eigen::Vector3d operator()(const NoForcing&) { return Eigen::Vector3d::Zero(); }
  };
  return std::visit(Visitor{*this, step, fraction, t}, forcing_);
}

Eigen::Vector3d BodyAcceleration::total(std::int64_t step, double fraction) {
  return Eigen::Vector3d(0.0, 0.0, -gravity_) + alpha(step, fraction);
}

Eigen::Vector3d BodyAcceleration::stage(std::int64_t step, double fraction) {
  if (within_step_ == WithinStep::interpolated) return total(step, fraction);
  const Eigen::Vector3d gravity(0.0, 0.0, -gravity_);
  if (const auto* random = std::get_if<RandomForcing>(&forcing_)) {
    const auto k = noise_->step_mean(step);
    return gravity + random->amplitude.cwiseProduct(Eigen::Vector3d(k[0], k[1], k[2]));
  }
  if (const auto* sine = std::get_if<SinusoidalForcing>(&forcing_)) {
    // (1 / dt) integral of cos(w t) over [t_n, t_n+1] = cos(w t_mid) sin(w dt / 2) / (w dt / 2),
    // which has no cancellation at small w dt (the difference of two sines has)
    const double w = 2.0 * std::numbers::pi / sine->period, half = 0.5 * w * dt_;
    const double t_mid = (static_cast<double>(step) + 0.5) * dt_;
    return gravity + sine->amplitude * (std::cos(w * t_mid) * std::sin(half) / half);
  }
  return total(step, 0.0);  // constant in time
}

}  // namespace capsflow
