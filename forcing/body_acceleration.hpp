#pragma once
// The body acceleration b(t) = g + alpha(t) acting on everything (docs/model.md §1, §5),
// scaled by |g|:
//   b = gravity * (0, 0, -1) + alpha,  alpha = (A_x K1, A_y K2, A_z K3)      random, paper Eq. (3)
//                                      alpha = A' cos(2 pi t / T)             sinusoidal (Fig. 2b)
//                                      alpha = constant, or 0.
// `gravity` is 1 for the paper's runs and 0 for validation runs without gravity.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <variant>

#include "forcing/correlated_noise.hpp"

namespace capsflow {

struct RandomForcing {
  Eigen::Vector3d amplitude{10.0, 10.0, 10.0};  // (A_x, A_y, A_z)
  double tau = 3.15e-3;                         // correlation time of K
};
struct SinusoidalForcing {
  Eigen::Vector3d amplitude{10.0, 0.0, 0.0};  // A' along each axis
  double period = 1.0;                        // T
};
struct ConstantForcing {
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};
struct NoForcing {};

using ForcingParameters =
    std::variant<RandomForcing, SinusoidalForcing, ConstantForcing, NoForcing>;

// What an integrator's stages see of alpha within a step [t_n, t_n+1]:
//   interpolated  alpha at the stage's time, the random forcing linear between its samples K_n
//                 and K_n+1 (the paper's per-step noise);
//   step_mean     alpha's mean over the step, the same at every stage: for the random forcing an
//                 exact draw of the OU process's mean given K_n and K_n+1
//                 (CorrelatedNoise::step_mean), which restores the variance the interpolant
//                 misses, about dt / (6 tau) of it; for a sine its exact mean.
enum class WithinStep { interpolated, step_mean };

class BodyAcceleration {
 public:
  BodyAcceleration(const ForcingParameters& forcing, double gravity, std::uint64_t seed,
                   std::uint64_t realization, double dt,
                   WithinStep within_step = WithinStep::interpolated);

  // alpha at t = (step + fraction) dt, 0 <= fraction <= 1 (see CorrelatedNoise::sample).
  Eigen::Vector3d alpha(std::int64_t step, double fraction);
  // b = gravity (0, 0, -1) + alpha.
  Eigen::Vector3d total(std::int64_t step, double fraction);
  // b as the integrator's stage at (step + fraction) dt sees it (WithinStep).
  Eigen::Vector3d stage(std::int64_t step, double fraction);

  // Checkpoint support (random forcing only carries state).
  CorrelatedNoise* noise() { return noise_ ? &*noise_ : nullptr; }

 private:
  ForcingParameters forcing_;
  double gravity_;
  double dt_;
  WithinStep within_step_;
  std::optional<CorrelatedNoise> noise_;
};

}  // namespace capsflow
