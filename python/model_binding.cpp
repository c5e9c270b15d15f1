// Configuration, forcing, the capsule system (model/) and the Runge-Kutta integrators (time/).
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <memory>
#include <optional>

#include "capsflow_default_config.hpp"
#include "forcing/body_acceleration.hpp"
#include "forcing/correlated_noise.hpp"
#include "io/simulation_config.hpp"
#include "model/capsule_model.hpp"
#include "model/mesh_continuation.hpp"
#include "model/rest_state.hpp"
#include "python/bindings.hpp"
#include "python/model_objects.hpp"
#include "python/numpy_arrays.hpp"
#include "run/capsule_from_config.hpp"
#include "time/runge_kutta.hpp"

namespace capsflow::python {

namespace {

py::dict evaluation_dict(const CapsuleEvaluation& e) {
  py::dict d;
  d["volume_centre"] = to_numpy(e.volume_centre);
  d["volume"] = e.volume;
  d["sphere_velocity"] = to_numpy(e.sphere_velocity);
  d["sphere_angular_velocity"] = to_numpy(e.sphere_angular_velocity);
  d["net_force_on_fluid"] = to_numpy(e.net_force_on_fluid);
  return d;
}

struct Integrator {
  std::optional<RungeKutta> rk;
  Eigen::Index size = 0;
};

}  // namespace

Model::Model(const SimulationConfig& config) : model(make_capsule_setup(config)) {}

Eigen::VectorXd Model::state_from(const py::handle& y) const {
  return to_vector(y, "state", model.layout().size());
}

void bind_model(py::module_& m) {
  py::class_<SimulationConfig>(m, "Config", R"doc(
A validated simulation configuration (io/simulation_config.hpp; docs/model.md for the physics).
Every key, its default (the paper's Fig. 1 baseline, except mesh levels and run length) and its
range is defined once in the C++ core; unknown keys and out-of-range values raise ConfigError
naming the key. Sections: [mesh] [capsule] [forcing] [flow] [time] [output] [run].

  Config(toml_text="", overrides=[])   from TOML text; overrides are "section.key=value" strings
                                       with TOML values, e.g. "forcing.amplitude=[10,0,0]"
  Config.load(path, overrides=[])      from a TOML file (as `capsflow run FILE`)
  Config.builtin_default(overrides=[]) the CLI's built-in small demo (`capsflow run` without FILE)
  Config.from_dict({...})              nested dict {section: {key: value}} (capsflow/__init__.py)
  config.to_toml()                     the resolved configuration, every key
  config.to_dict()                     the same as a nested dict)doc")
      .def(py::init([](const std::string& text, const std::vector<std::string>& overrides,
                       const std::string& source) {
             return parse_simulation_config(text, overrides, source);
           }),
           py::arg("toml_text") = "", py::arg("overrides") = std::vector<std::string>{},
           py::arg("source_name") = "config")
      .def_static("load", &load_simulation_config, py::arg("path"),
                  py::arg("overrides") = std::vector<std::string>{})
      .def_static(
          "builtin_default",
          [](const std::vector<std::string>& overrides) {
            return parse_simulation_config(kDefaultConfigToml, overrides, "built-in default");
          },
          py::arg("overrides") = std::vector<std::string>{})
      .def("to_toml", [](const SimulationConfig& c) { return to_toml(c); })
      .def(
          "with_overrides",
          [](const SimulationConfig& c, const std::vector<std::string>& overrides) {
            return parse_simulation_config(to_toml(c), overrides, "config");
          },
          py::arg("overrides"), "A copy with \"section.key=value\" overrides applied (validated).")
      .def_property_readonly("dt", [](const SimulationConfig& c) { return c.time.dt; })
      .def_property_readonly("t_end", [](const SimulationConfig& c) { return c.time.t_end; })
      .def_property_readonly(
          "steps", [](const SimulationConfig& c) { return std::llround(c.time.t_end / c.time.dt); },
          "Number of time steps, round(t_end / dt), as the driver computes it.")
      .def_property_readonly("trajectory_every",
                             [](const SimulationConfig& c) { return c.output.trajectory_every; })
      .def_property_readonly(
          "sphere_radius", [](const SimulationConfig& c) { return sphere_radius(c.capsule); },
          "a_r = (V/V_r)^(-1/3) (a_c = 1).")
      .def_property_readonly(
          "densities",
          [](const SimulationConfig& c) {
            const DerivedDensities d = neutral_buoyancy_densities(c.capsule);
            return py::make_tuple(d.inner_fluid, d.sphere);
          },
          "(rho_c/rho_inf, rho_r/rho_inf) from neutral buoyancy (docs/model.md §1).")
      .def("__repr__", [](const SimulationConfig& c) {
        return "<capsflow.Config dt=" + std::to_string(c.time.dt) +
               " t_end=" + std::to_string(c.time.t_end) +
               " membrane_level=" + std::to_string(c.mesh.membrane_level) + ">";
      });

  m.def("noise_lambda", &noise_lambda, py::arg("dt"), py::arg("tau"),
        "lam of the paper's Eq. (2) such that the AR(1) one-step correlation is exp(-dt/tau) "
        "(docs/model.md §5).");

  py::class_<BodyAcceleration>(m, "BodyAcceleration", R"doc(
The body acceleration of a configuration, b(t) = gravity (0, 0, -1) + alpha(t), scaled by |g|
(forcing/body_acceleration.hpp, docs/model.md §5): random (paper Eq. 1-3, reproducible from (seed,
realization)), sinusoidal A' cos(2 pi t/T), constant or none. Stateful for random forcing: steps
must be visited in order (the current step or the next).)doc")
      .def(py::init([](const SimulationConfig& c) { return make_body_acceleration(c); }),
           py::arg("config"))
      .def(
          "alpha",
          [](BodyAcceleration& b, std::int64_t step, double f) {
            return to_numpy(b.alpha(step, f));
          },
          py::arg("step"), py::arg("fraction") = 0.0,
          "alpha at t = (step + fraction) dt, shape (3,).")
      .def(
          "total",
          [](BodyAcceleration& b, std::int64_t step, double f) {
            return to_numpy(b.total(step, f));
          },
          py::arg("step"), py::arg("fraction") = 0.0, "b = gravity (0, 0, -1) + alpha, shape (3,).")
      .def(
          "stage",
          [](BodyAcceleration& b, std::int64_t step, double f) {
            return to_numpy(b.stage(step, f));
          },
          py::arg("step"), py::arg("fraction") = 0.0,
          "b as the integrator's stage at (step + fraction) dt sees it (forcing.within_step), "
          "shape (3,).");

  py::class_<Model>(m, "CapsuleModel", R"doc(
The capsule system, state -> velocities (model/capsule_model.hpp, docs/model.md §2-4). For a state y
and the body acceleration b (scaled by |g|), evaluate(y, b) assembles the membrane loads
(hyperelastic + bending + springs + the density load -(b.(x - r_c)) n), solves the rigid sphere's
mobility problem in the membrane's flow and returns dy/dt.

State layout (flat float64 vector of size 3N + 7):
  y = [membrane nodes (3N, node-major x0 y0 z0 x1 ...) | sphere centre (3) | orientation q (w x y z)]
so y[:3N].reshape(N, 3).T is the (3, N) node array; membrane_nodes(y) does this for you.
Built from a Config (capsflow.CapsuleModel(config)); evaluate releases the GIL.)doc")
      .def(py::init([](const SimulationConfig& c) {
             py::gil_scoped_release release;
             return std::make_unique<Model>(c);
           }),
           py::arg("config"))
      .def_property_readonly("state_size", [](const Model& w) { return w.model.layout().size(); })
      .def_property_readonly("node_count",
                             [](const Model& w) { return w.model.layout().membrane_nodes(); })
      .def_property_readonly(
          "reference_volume", [](const Model& w) { return w.model.reference_volume(); },
          "V0, the membrane's discrete reference volume (the sphere's excess weight is V0 b).")
      .def_property_readonly("has_sphere",
                             [](const Model& w) { return w.model.setup().sphere.has_value(); })
      .def_property_readonly(
          "reference_membrane", [](const Model& w) { return w.model.setup().reference_membrane; },
          "The stress-free membrane (a copy), centred at the origin.")
      .def_property_readonly(
          "attached_nodes",
          [](const Model& w) {
            return w.model.springs() ? w.model.springs()->attached_nodes() : std::vector<int>{};
          },
          "Membrane nodes tethered to the sphere.")
      .def("initial_state", [](const Model& w) { return to_numpy(w.model.initial_state()); })
      .def(
          "evaluate",
          [](Model& w, const py::object& y, const py::object& b) {
            const Eigen::VectorXd state = w.state_from(y);
            const Eigen::Vector3d acc = to_vec3(b, "b");
            Eigen::VectorXd dydt(
                w.model.layout().size());  // evaluate writes into it without resizing
            {
              py::gil_scoped_release release;
              std::lock_guard lock(w.mutex);
              w.model.evaluate(state, acc, dydt);
            }
            return to_numpy(std::move(dydt));
          },
          py::arg("y"), py::arg("b"),
          "dy/dt (3N + 7,) for the state y under the body acceleration b (3,).")
      .def_property_readonly(
          "last_evaluation",
          [](const Model& w) {
            std::lock_guard lock(w.mutex);
            return evaluation_dict(w.model.last_evaluation());
          },
          "Diagnostics of the last evaluate: volume_centre, volume, sphere_velocity,\n"
          "sphere_angular_velocity, net_force_on_fluid.")
      .def(
          "membrane_nodes",
          [](const Model& w, const py::object& y) {
            const Eigen::VectorXd state = w.state_from(y);
            return to_numpy(Eigen::Matrix3Xd(w.model.layout().membrane(state)));
          },
          py::arg("y"), "Membrane nodes of the state, (3, N).")
      .def(
          "sphere_centre",
          [](const Model& w, const py::object& y) {
            return to_numpy(w.model.layout().sphere_centre(w.state_from(y)));
          },
          py::arg("y"))
      .def(
          "orientation",
          [](const Model& w, const py::object& y) {
            const Eigen::Quaterniond q = w.model.layout().orientation(w.state_from(y));
            return to_numpy(Eigen::VectorXd(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())));
          },
          py::arg("y"), "The sphere's orientation (w, x, y, z), normalised.")
      .def(
          "pack_state",
          [](const Model& w, const py::object& nodes, const py::object& centre,
             const py::object& orientation) {
            const CapsuleStateLayout& layout = w.model.layout();
            Eigen::VectorXd y(layout.size());
            layout.membrane(y) = to_points(nodes, "membrane_nodes", layout.membrane_nodes());
            layout.set_sphere_centre(y, to_vec3(centre, "sphere_centre"));
            const Eigen::VectorXd q = to_vector(orientation, "orientation", 4);
            y.tail<4>() = q;
            return to_numpy(std::move(y));
          },
          py::arg("membrane_nodes"), py::arg("sphere_centre") = py::make_tuple(0.0, 0.0, 0.0),
          py::arg("orientation") = py::make_tuple(1.0, 0.0, 0.0, 0.0),
          "The flat state vector of its parts.")
      .def(
          "membrane_surface",
          [](const Model& w, const py::object& y) {
            return w.model.membrane_surface(w.state_from(y));
          },
          py::arg("y"), "The membrane of the state as a SurfaceMesh.")
      .def(
          "sphere_surface",
          [](const Model& w, const py::object& y) {
            return w.model.sphere_surface(w.state_from(y));
          },
          py::arg("y"), "The sphere surface at the state's centre (empty without a sphere).")
      .def(
          "sphere_clearance",
          [](const Model& w, const py::object& y) {
            return w.model.sphere_clearance(w.state_from(y));
          },
          py::arg("y"),
          "Distance from the sphere's surface to the membrane polyhedron (trajectory.csv's "
          "clearance):\n"
          "negative once it touches or its centre is outside, NaN without a sphere.")
      .def(
          "potential_energy",
          [](Model& w, const py::object& y, const py::object& b) {
            const Eigen::VectorXd state = w.state_from(y);
            const Eigen::Vector3d acc = to_vec3(b, "b");
            PotentialGradient g;
            double energy = 0.0;
            {
              py::gil_scoped_release release;
              std::lock_guard lock(w.mutex);
              energy = w.model.potential_energy(state, acc, g);
            }
            py::dict gradient;
            gradient["nodes"] = to_numpy(std::move(g.nodes));
            gradient["sphere_centre"] = to_numpy(g.sphere_centre);
            gradient["sphere_rotation"] = to_numpy(g.sphere_rotation);
            return py::make_tuple(energy, gradient);
          },
          py::arg("y"), py::arg("b") = py::make_tuple(0.0, 0.0, -1.0),
          R"doc((U, gradient) for the state y under a steady body acceleration b (default: gravity alone):
U = membrane (in-plane + bending) + springs - V0 b.x_r + b.int_V x dV, whose minima over states of
volume V0 are the capsule's rest states (model/capsule_model.hpp). gradient: dict with "nodes"
(3, N) = dU/dx, "sphere_centre" (3,) = dU/dx_r and "sphere_rotation" (3,) = dU/dphi for a rotation
phi of the sphere about its centre, q -> exp(phi) q (minus the springs' torque).)doc")
      .def(
          "prolonged_state",
          [](const Model& w, const py::object& y, const Model& fine) {
            return to_numpy(prolong_state(w.model, w.state_from(y), fine.model));
          },
          py::arg("y"), py::arg("fine"),
          R"doc(The state y of this capsule carried to `fine`, the same capsule one membrane level finer
(model/mesh_continuation.hpp: coarse nodes kept, new nodes on their parent edges' midpoints, the
membrane scaled about its volume centre to fine's V0, the sphere carried). ValueError when fine's
mesh is not this one refined once.)doc")
      .def(
          "held_rest_state",
          [](Model& w, const py::object& b, double tolerance, double twist_degrees) {
            const Eigen::Vector3d acc = to_vec3(b, "b");
            RestState s;
            {
              py::gil_scoped_release release;
              std::lock_guard lock(w.mutex);
              s = held_rest_state(w.model, acc,
                                  {.twist_degrees = twist_degrees, .tolerance = tolerance});
            }
            py::dict out;
            out["y"] = to_numpy(std::move(s.y));
            out["energy"] = s.energy;
            out["residual"] = s.residual;
            out["offset"] = to_numpy(s.offset);
            out["sphere_torque"] = to_numpy(s.sphere_torque);
            out["evaluations"] = s.evaluations;
            return out;
          },
          py::arg("b") = py::make_tuple(0.0, 0.0, -1.0), py::arg("tolerance") = 1e-5,
          py::arg("twist_degrees") = 2.0,
          R"doc(The held rest state under b (model/rest_state.hpp, LBFGSpp): what capsflow.rest_state(config,
mode="held") finds with scipy, as the settled start (run.start = "settled") computes it. A dict
with y, energy, residual, offset (x_r - r_c), sphere_torque and evaluations. ValueError for a
capsule without a sphere or b = 0, RuntimeError when the residual ends above 10 x tolerance.)doc");

  py::class_<Integrator>(m, "RungeKutta", R"doc(
Explicit Runge-Kutta for dy/dt = f(y, t) with fixed dt (time/runge_kutta.hpp): "rk2" = Heun
(the paper's second-order Runge-Kutta), "rk4" = classical four-stage. advance(f, step, dt, y)
returns y after one step from t = step dt, calling f(y, step, fraction, time) -> dydt at every
stage (stage time (step + fraction) dt), e.g. to drive CapsuleModel.evaluate with a body
acceleration written in Python.)doc")
      .def(py::init([](const std::string& type, Eigen::Index size) {
             if (size <= 0) throw py::value_error("size must be > 0");
             Integrator i;
             i.rk.emplace(parse_integrator(type), size);
             i.size = size;
             return i;
           }),
           py::arg("integrator") = "rk2", py::arg("size"))
      .def(
          "advance",
          [](Integrator& i, const py::function& f, std::int64_t step, double dt,
             const py::object& y0) {
            Eigen::VectorXd y = to_vector(y0, "y", i.size);
            const Derivative rhs = [&](const Eigen::VectorXd& state, const StageTime& when,
                                       Eigen::VectorXd& dydt) {
              const py::object r =
                  f(to_numpy(Eigen::VectorXd(state)), when.step, when.fraction, when.time);
              dydt = to_vector(r, "dydt returned by f", i.size);
            };
            i.rk->advance(rhs, step, dt, y);
            return to_numpy(std::move(y));
          },
          py::arg("f"), py::arg("step"), py::arg("dt"), py::arg("y"))
      .def_property_readonly("order",
                             [](const Integrator& i) { return integrator_order(i.rk->type()); });
}

}  // namespace capsflow::python
