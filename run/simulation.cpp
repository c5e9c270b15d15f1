#include "run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "base/stop_request.hpp"
#include "forcing/body_acceleration.hpp"
#include "model/capsule_model.hpp"
#include "run/capsule_from_config.hpp"
#include "run/capsule_stepper.hpp"
#include "run/checkpointer.hpp"
#include "run/initial_state.hpp"
#include "run/progress_reporter.hpp"
#include "run/rest_state_cache.hpp"
#include "run/run_outputs.hpp"
#include "run/stability_monitor.hpp"
#include "run/time_step_stability.hpp"

namespace capsflow {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  std::string status = "completed";  // summary.json's status
  std::string message;
};

// The state a run starts from (run/initial_state.hpp), made before the run folder is touched, so
// that a bad initial_state leaves nothing behind. A resume replaces it.
Eigen::VectorXd first_state(const SimulationConfig& config, const RunOptions& options,
                            const CapsuleModel& model) {
  if (options.resume) return model.initial_state();
  return starting_state(config, model, options.progress);
}

// One run: its parts, and the loop that drives them.
class SimulationRun {
 public:
  SimulationRun(const SimulationConfig& config, const RunOptions& options,
                const StepObserver& observer)
      : config_(config),
        options_(options),
        observer_(observer),
        started_(Clock::now()),
        resolved_(to_toml(config)),
        model_(make_capsule_setup(config)),
        forcing_(make_body_acceleration(config)),
        stepper_(
            model_, config.time.integrator, config.time.dt,
            [this](const StageTime& when) { return forcing_.stage(when.step, when.fraction); }),
        stability_(model_, forcing_, stepper_, config.time, options.progress),
        y_(first_state(config, options, model_)),
        start_(start_record(config)) {}

  RunSummary run();

 private:
  void start();
  // What the checkpoint records of the stage count: rkc's, so that a resume continues with it.
  int recorded_stages() const {
    return config_.time.integrator == IntegratorType::rkc ? stepper_.stages() : 0;
  }
  Outcome step_to_end(RunOutputs& outputs, Checkpointer& checkpointer);
  void write_outputs(RunOutputs& outputs);
  void finish(const Outcome& outcome, RunOutputs& outputs, std::int64_t first_step);

  const SimulationConfig& config_;
  const RunOptions& options_;
  const StepObserver& observer_;
  Clock::time_point started_;
  std::string resolved_;
  CapsuleModel model_;
  BodyAcceleration forcing_;
  CapsuleStepper stepper_;
  StabilityMonitor stability_;
  Eigen::VectorXd y_;
  StartRecord start_;
  std::int64_t step_ = 0;
  double previous_wall_ = 0.0;
  RunSummary summary_;
};

RunSummary SimulationRun::run() {
  summary_.start = start_.kind;
  summary_.start_file = start_.file;
  start();
  const fs::path& dir = options_.out_dir;
  RunOutputs outputs(dir, config_, model_, forcing_, options_.resume ? step_ : -1);
  Checkpointer checkpointer(dir / "checkpoint.h5", resolved_, config_.time.dt, config_.output,
                            previous_wall_, started_);
  const std::int64_t first_step = step_;
  Outcome outcome;
  try {
    outcome = step_to_end(outputs, checkpointer);
  } catch (const SimulationDiverged& e) {
    outcome = {"diverged", e.what()};
  } catch (const std::exception& e) {
    // Anything else (an observer's exception, a full disk): keep what was computed, then rethrow.
    outputs.flush();
    summary_.steps = step_;
    summary_.wall_seconds = checkpointer.wall_seconds();
    write_summary(
        dir, config_, summary_, "failed",
        e.what() + std::string(" (at t = ") + std::to_string(step_ * config_.time.dt) + ")");
    throw;
  }
  finish(outcome, outputs, first_step);
  return summary_;
}

// The run folder and the state: a new run checks its time step before it touches the folder.
void SimulationRun::start() {
  const fs::path& dir = options_.out_dir;
  if (!options_.resume) {
    stability_.choose_stages(0, y_);
    summary_.stability = stability_.check_start(0, y_);
    prepare_run_folder(options_);
    write_resolved_config(dir, resolved_, false, start_line(start_));
    return;
  }
  const Checkpoint c = read_resume_checkpoint(options_, config_, y_.size());
  y_ = c.state;
  step_ = c.step;
  previous_wall_ = c.wall_seconds;
  restore_noise(c, forcing_);
  if (c.integrator_stages > 0) {
    stepper_.set_stages(static_cast<int>(c.integrator_stages));
  } else {
    stability_.choose_stages(step_, y_);
  }
  summary_.stability = stability_.check_start(step_, y_);
  if (c.config_toml != resolved_) write_resolved_config(dir, resolved_, true, start_line(start_));
  summary_.resumed = true;
  if (options_.progress) {
    std::fprintf(stderr, "resuming %s from step %lld (t = %.6g)\n", dir.string().c_str(),
                 static_cast<long long>(step_), static_cast<double>(step_) * config_.time.dt);
  }
}

Outcome SimulationRun::step_to_end(RunOutputs& outputs, Checkpointer& checkpointer) {
  const std::int64_t total = total_steps(config_.time);
  const double dt = config_.time.dt;
  ProgressReporter progress(options_.progress, started_, step_, total, dt, config_.time.t_end);
  if (!options_.resume) {
    write_outputs(outputs);
    outputs.flush();
    checkpointer.write(0, y_, forcing_, Clock::now(), recorded_stages());
  }
  while (step_ < total) {
    stepper_.advance(step_, y_);
    if (step_ % kStageRecheckSteps == 0) stability_.choose_stages(step_, y_);
    write_outputs(outputs);
    const auto now = Clock::now();
    const bool stopping = stop_requested();
    if (checkpointer.due(step_, total, stopping, now)) {
      stability_.recheck(step_, y_);  // throws before this checkpoint replaces the last good one
      outputs.flush();
      checkpointer.write(step_, y_, forcing_, now, recorded_stages());
    }
    if (stopping && step_ < total) {
      return {"interrupted", "stopped by signal " + std::to_string(stop_signal()) +
                                 " at t = " + std::to_string(step_ * dt) +
                                 " (checkpoint written; continue with --resume)"};
    }
    // Rows past the last checkpoint are dropped again on resume, so flushing often is safe.
    if (progress.tick(step_, now)) outputs.flush();
  }
  return {};
}

// The trajectory row (checked by the divergence guard), snapshot and rigid velocity due now.
void SimulationRun::write_outputs(RunOutputs& outputs) {
  const std::int64_t n = step_;
  const OutputConfig& out = config_.output;
  if (n % out.trajectory_every == 0) {
    const SurfaceMesh membrane = model_.membrane_surface(y_);
    const ObservablesRow row = outputs.write_row(n, y_, membrane);
    const double t = static_cast<double>(n) * config_.time.dt;
    check_row(row, membrane, model_.reference_volume(), t);
    if (observer_) observer_(n, t);
  }
  if (out.snapshot_every > 0 && n % out.snapshot_every == 0) outputs.write_snapshot(n, y_);
  if (outputs.writes_rigid_velocity() && n % out.rigid_velocity_every == 0)
    outputs.write_rigid_velocity(n, y_);
}

void SimulationRun::finish(const Outcome& outcome, RunOutputs& outputs, std::int64_t first_step) {
  const fs::path& dir = options_.out_dir;
  outputs.flush();
  summary_.steps = step_;
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  summary_.wall_seconds = previous_wall_ + elapsed;
  summary_.steps_per_second = static_cast<double>(step_ - first_step) / std::max(elapsed, 1e-9);
  summarise_trajectory(dir, config_, summary_);
  write_summary(dir, config_, summary_, outcome.status, outcome.message);
  if (outcome.status == "interrupted") throw Interrupted(dir.string() + ": " + outcome.message);
  if (outcome.status != "completed") {
    throw SimulationDiverged(outcome.message + " (last good checkpoint kept in " + dir.string() +
                             ")");
  }
}

}  // namespace

RunSummary run_simulation(const SimulationConfig& config, const RunOptions& options,
                          const StepObserver& observer) {
  return SimulationRun(config, options, observer).run();
}

void check_simulation_inputs(const SimulationConfig& config, bool time_step) {
  CapsuleModel model(make_capsule_setup(config));
  Eigen::VectorXd y = model.initial_state();
  if (!config.run.initial_state.empty()) {
    y = saved_initial_state(config, y.size());
  } else if (start_record(config).kind == "settled") {
    // A dry run computes nothing: the stability check uses the cached state if there is one.
    if (auto cached = cached_settled_state(config, y.size())) y = *cached;
  }
  if (!time_step || !config.time.stability_check) return;
  BodyAcceleration forcing = make_body_acceleration(config);
  require_stable_time_step(assess_time_step(model, forcing.total(0, 0.0), y, config.time),
                           config.time);
}

}  // namespace capsflow
