// Running simulations: the run-folder driver (run/simulation.hpp, the same function as
// `capsflow run`), ensembles and sweeps, and an in-memory stepper with state access for custom
// observables and custom (Python) body accelerations.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <optional>

#include "base/code_version.hpp"
#include "forcing/body_acceleration.hpp"
#include "io/checkpoint.hpp"
#include "python/bindings.hpp"
#include "python/model_objects.hpp"
#include "python/numpy_arrays.hpp"
#include "run/capsule_from_config.hpp"
#include "run/capsule_stepper.hpp"
#include "run/ensemble.hpp"
#include "run/initial_state.hpp"
#include "run/observables_row.hpp"
#include "run/simulation.hpp"
#include "run/stability_monitor.hpp"
#include "run/sweep.hpp"
#include "run/time_step_stability.hpp"
#include "time/runge_kutta.hpp"

namespace capsflow::python {

namespace {

py::dict stability_dict(const TimeStepStability& s) {
  py::dict d;
  d["stiffest_rate"] = s.stiffest_rate;
  d["dt_times_rate"] = s.stability_number;
  d["integrator_limit"] = s.interval;
  d["largest_stable_dt"] = s.largest_stable_dt;
  d["stages"] = s.stages;  // rkc's stage count behind integrator_limit; 0 for rk2 and rk4
  return d;
}

py::dict summary_dict(const RunSummary& s) {
  py::dict d;
  if (s.migration) {
    d["migration_velocity"] =
        to_numpy(std::vector<double>(s.migration->velocity.begin(), s.migration->velocity.end()));
    d["migration_velocity_stderr"] = to_numpy(std::vector<double>(
        s.migration->standard_error.begin(), s.migration->standard_error.end()));
    d["fit_samples"] = s.migration->samples;
  } else {
    d["migration_velocity"] = py::none();
    d["migration_velocity_stderr"] = py::none();
    d["fit_samples"] = 0;
  }
  d["volume_drift"] = s.volume_drift;
  d["wall_seconds"] = s.wall_seconds;
  d["steps_per_second"] = s.steps_per_second;
  d["steps"] = s.steps;
  d["resumed"] = s.resumed;
  d["time_step_stability"] =
      s.stability ? py::object(stability_dict(*s.stability)) : py::object(py::none());
  return d;
}

// The in-memory counterpart of run_simulation's loop: the same step (run/capsule_stepper.hpp)
// and the same row (run/observables_row.hpp), so its observables equal the trajectory.csv rows
// bitwise.
struct Simulation : Serialised {
  Simulation(const SimulationConfig& c, py::object acceleration)
      : config(c),
        model(c),
        forcing(make_body_acceleration(c)),
        stepper(model.model, c.time.integrator, c.time.dt,
                [this](const StageTime& when) { return this->acceleration(when); }),
        stability(model.model, forcing, stepper, c.time, false),
        y(starting_state(c, model.model, false)),
        python_acceleration(std::move(acceleration)) {
    stability.choose_stages(step, y);
  }

  Eigen::Vector3d acceleration(const StageTime& when) {
    if (python_acceleration.is_none()) return forcing.stage(when.step, when.fraction);
    py::gil_scoped_acquire acquire;
    return to_vec3(python_acceleration(when.time), "the value returned by acceleration(t)");
  }

  void advance(std::int64_t steps) {
    for (std::int64_t i = 0; i < steps; ++i) {
      stepper.advance(step, y);
      if (step % kStageRecheckSteps == 0) stability.choose_stages(step, y);
    }
  }

  // The trajectory.csv row of the current state, as a dict.
  py::dict observables() {
    const CapsuleModel& m = model.model;
    const SurfaceMesh membrane = m.membrane_surface(y);
    const bool own_forcing = python_acceleration.is_none();
    const ObservablesRow row = observables_row(
        m, y, membrane, own_forcing ? forcing.alpha(step, 0.0) : Eigen::Vector3d::Zero().eval(),
        config.capsule.axis);
    py::dict d;
    d["step"] = step;
    d["t"] = static_cast<double>(step) * config.time.dt;
    d["volume_centre"] = to_numpy(row.volume_centre);
    d["sphere_centre"] = to_numpy(row.sphere_centre);
    d["volume"] = row.volume;
    d["area"] = row.area;
    d["taylor"] = row.taylor;
    d["max_tension"] = row.max_tension;
    d["major_axis"] = to_numpy(row.major_axis);
    d["clearance"] = row.clearance;
    d["sphere_turn"] = to_numpy(row.sphere_turn);
    d["alpha"] = own_forcing ? py::object(to_numpy(row.alpha)) : py::object(py::none());
    return d;
  }

  SimulationConfig config;
  Model model;
  BodyAcceleration forcing;
  CapsuleStepper stepper;
  StabilityMonitor stability;  // rkc: the stage count, chosen as run_simulation chooses it
  Eigen::VectorXd y;
  std::int64_t step = 0;
  py::object python_acceleration;
};

}  // namespace

void bind_simulation(py::module_& m) {
  m.def(
      "write_initial_state",
      [](const std::filesystem::path& path, const SimulationConfig& config, const py::object& y) {
        const Eigen::Index nodes = make_capsule_setup(config).reference_membrane.node_count();
        Checkpoint c;
        c.state = to_vector(y, "state", 3 * nodes + 7);
        c.config_toml = to_toml(config);
        c.code_version = code_version();
        write_checkpoint(path, c);
      },
      py::arg("path"), py::arg("config"), py::arg("y"),
      R"doc(Write the state y of the capsule of config as a file for run.initial_state (a checkpoint at
step 0, written atomically). Runs accept it when their [mesh] and [capsule] sections equal config's.)doc");

  m.def(
      "read_state",
      [](const std::filesystem::path& path) {
        const Checkpoint c = read_checkpoint(path);
        return py::make_tuple(parse_simulation_config(c.config_toml, {}, path.string()),
                              to_numpy(Eigen::VectorXd(c.state)));
      },
      py::arg("path"),
      R"doc((config, y): the configuration and state stored in a checkpoint.h5 or a write_initial_state
file (io/checkpoint.hpp), as run.initial_state reads them.)doc");

  m.def(
      "_run",
      [](const SimulationConfig& config, const std::filesystem::path& out_dir,
         const py::object& callback, std::int64_t every, bool resume, bool overwrite,
         bool progress) {
        if (every <= 0 || every % config.output.trajectory_every != 0) {
          throw py::value_error("every must be a positive multiple of output.trajectory_every = " +
                                std::to_string(config.output.trajectory_every) + ", got " +
                                std::to_string(every));
        }
        RunOptions options;
        options.out_dir = out_dir;
        options.resume = resume;
        options.overwrite = overwrite;
        options.progress = progress;
        // Called with the GIL released; takes it only at the rows it reports, and lets Ctrl-C
        // through.
        const StepObserver observer = [&](std::int64_t step, double t) {
          if (step % every != 0) return;
          py::gil_scoped_acquire acquire;
          if (!callback.is_none()) callback(step, t);
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        };
        RunSummary summary;
        {
          py::gil_scoped_release release;
          summary = run_simulation(config, options, observer);
        }
        return summary_dict(summary);
      },
      py::arg("config"), py::arg("out_dir"), py::arg("callback"), py::arg("every"),
      py::arg("resume"), py::arg("overwrite"), py::arg("progress"));

  m.def(
      "_run_ensemble",
      [](const SimulationConfig& config, const std::filesystem::path& out_dir, int realizations,
         int jobs, bool progress) {
        EnsembleOptions options;
        options.out_dir = out_dir;
        options.realizations = realizations;
        options.jobs = jobs;
        options.progress = progress;
        std::vector<RealizationOutcome> outcomes;
        {
          py::gil_scoped_release release;
          outcomes = run_ensemble(config, options);
        }
        py::list result;
        for (const auto& o : outcomes) {
          py::dict d;
          d["realization"] = o.realization;
          d["status"] = o.status;
          d["message"] = o.message;
          result.append(d);
        }
        return result;
      },
      py::arg("config"), py::arg("out_dir"), py::arg("realizations"), py::arg("jobs"),
      py::arg("progress"));

  m.def(
      "run_sweep",
      [](const std::filesystem::path& path, bool progress) {
        const SweepPlan plan = load_sweep_plan(path);
        py::gil_scoped_release release;
        const int failed = run_sweep(plan, 0, 1, progress);
        throw_if_sweep_failed(plan, failed);
        return plan.out_dir;
      },
      py::arg("path"), py::arg("progress") = false,
      "Runs the sweep file (as `capsflow sweep FILE`, run/sweep.hpp) and returns its output "
      "folder;\n"
      "RuntimeError when a realisation failed or diverged (the others still ran).");

  py::class_<Simulation>(m, "Simulation", R"doc(
An in-memory simulation with full access to the state: the same model, forcing and integrator as
`capsflow run` / capsflow.run, stepped from Python, writing no files. observables() returns the
trajectory.csv row of the current state (bitwise equal to the row the run driver writes). It starts
where a run starts: run.initial_state, else run.start (the settled capsule by default, computed or
read from the rest-state cache, run/rest_state_cache.hpp).

  Simulation(config, acceleration=None)
      acceleration: None = the configuration's forcing (random, sinusoidal, ...); or a Python
      callable b(t) -> 3 numbers giving the TOTAL body acceleration scaled by |g| (gravity
      included, e.g. (A cos(2 pi t), 0, -1)), called at every Runge-Kutta stage time.
  advance(steps=1)    advances (releases the GIL; NaN/inf raises SimulationDiverged)
  run(until=None, callback=None, every=None)   see capsflow/__init__.py

Properties: step, time, dt, state (copy of y, 3N + 7), membrane_nodes (3, N), sphere_centre,
orientation (w, x, y, z), model (the CapsuleModel), config.)doc")
      .def(py::init([](const SimulationConfig& c, py::object acceleration) {
             if (!acceleration.is_none() && !PyCallable_Check(acceleration.ptr())) {
               throw py::type_error("acceleration must be None or a callable b(t) -> (bx, by, bz)");
             }
             return std::make_unique<Simulation>(c, std::move(acceleration));
           }),
           py::arg("config"), py::arg("acceleration") = py::none())
      .def(
          "advance",
          [](Simulation& s, std::int64_t steps) {
            if (steps < 0) throw py::value_error("steps must be >= 0");
            {
              py::gil_scoped_release release;
              std::lock_guard lock(s.mutex);
              s.advance(steps);
            }
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          },
          py::arg("steps") = 1)
      .def(
          "time_step_stability",
          [](Simulation& s) {
            TimeStepStability result;
            {
              py::gil_scoped_release release;
              std::lock_guard lock(s.mutex);
              const double t = static_cast<double>(s.step) * s.config.time.dt;
              const Eigen::Vector3d b = s.acceleration(StageTime{s.step, 0.0, t});
              result = assess_time_step(s.model.model, b, s.y, s.config.time);
            }
            return stability_dict(result);
          },
          "dict: stiffest_rate (estimate of max |eigenvalue| of the capsule's Jacobian at the "
          "current\n"
          "state, 40 model evaluations), dt_times_rate, integrator_limit (2 for rk2, 2.785 for "
          "rk4) and\n"
          "largest_stable_dt, as `capsflow run` checks before its first step "
          "(run/time_step_stability.hpp).\n"
          "Simulation does not check by itself.")
      .def(
          "observables",
          [](Simulation& s) {
            std::lock_guard lock(s.mutex);
            return s.observables();
          },
          "dict: step, t, volume_centre (3,), sphere_centre (3,), volume, area, taylor, "
          "max_tension,\n"
          "major_axis (3,; unit, signed along capsule.axis),\n"
          "clearance (sphere surface to membrane; NaN without a sphere), sphere_turn (3,; rotation "
          "vector\n"
          "of the sphere from its reference orientation, radians), alpha (3,; None with a Python\n"
          "acceleration), as in trajectory.csv.")
      .def(
          "body_acceleration",
          [](Simulation& s) {
            std::lock_guard lock(s.mutex);
            const double t = static_cast<double>(s.step) * s.config.time.dt;
            return to_numpy(s.acceleration(StageTime{s.step, 0.0, t}));
          },
          "b at the current step (the forcing the next step starts with), shape (3,).")
      .def_property_readonly("step", [](const Simulation& s) { return s.step; })
      .def_property_readonly(
          "time",
          [](const Simulation& s) { return static_cast<double>(s.step) * s.config.time.dt; })
      .def_property_readonly("dt", [](const Simulation& s) { return s.config.time.dt; })
      .def_property_readonly(
          "total_steps",
          [](const Simulation& s) { return std::llround(s.config.time.t_end / s.config.time.dt); })
      .def_property_readonly("config", [](const Simulation& s) { return s.config; })
      .def_property_readonly(
          "model",
          [](py::object self) {
            return py::cast(&self.cast<Simulation&>().model,
                            py::return_value_policy::reference_internal, self);
          },
          "The CapsuleModel being stepped (do not evaluate it from another thread meanwhile).")
      .def_property(
          "state", [](const Simulation& s) { return to_numpy(Eigen::VectorXd(s.y)); },
          [](Simulation& s, const py::object& y) {
            Eigen::VectorXd v = s.model.state_from(y);
            std::lock_guard lock(s.mutex);
            s.y = std::move(v);
          },
          "The state y (3N + 7,) (a copy; assign to replace it).")
      .def_property_readonly(
          "membrane_nodes",
          [](const Simulation& s) {
            return to_numpy(Eigen::Matrix3Xd(s.model.model.layout().membrane(s.y)));
          })
      .def_property_readonly(
          "sphere_centre",
          [](const Simulation& s) { return to_numpy(s.model.model.layout().sphere_centre(s.y)); })
      .def_property_readonly(
          "orientation",
          [](const Simulation& s) {
            const Eigen::Quaterniond q = s.model.model.layout().orientation(s.y);
            return to_numpy(Eigen::VectorXd(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())));
          })
      .def("membrane_surface",
           [](const Simulation& s) { return s.model.model.membrane_surface(s.y); })
      .def("sphere_surface", [](const Simulation& s) { return s.model.model.sphere_surface(s.y); });
}

}  // namespace capsflow::python
