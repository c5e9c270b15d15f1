#include "model/rest_state.hpp"

#include <LBFGS.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "mesh/geometry.hpp"
#include "stokes/uniform_pressure.hpp"

namespace capsflow {
namespace {

// Thrown from the objective once a state meets the tolerance: LBFGSpp's own tests use the
// gradient's 2-norm in the scaled variables, not the force residual.
struct Converged {};

// The held problem in the variables v = [z (3N, node-major) | x_r (3)].
class HeldRestProblem {
 public:
  HeldRestProblem(const CapsuleModel& model, const Eigen::Vector3d& b, const Eigen::VectorXd& start,
                  double tolerance)
      : model_(model),
        b_(b),
        start_(start),
        surface_(model.setup().reference_membrane),
        n_(model.layout().membrane_nodes()),
        tolerance_(tolerance) {}

  Eigen::Index size() const { return 3 * n_ + 3; }

  // The state of v: the membrane scaled to V0 about the origin, the start's orientation.
  Eigen::VectorXd state(const Eigen::VectorXd& v) {
    surface_.nodes = Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, n_);
    volume_ = enclosed_volume(surface_);
    scale_ = std::cbrt(model_.reference_volume() / volume_);
    Eigen::VectorXd y = start_;
    model_.layout().membrane(y) = scale_ * surface_.nodes;
    model_.layout().set_sphere_centre(y, v.tail<3>());
    return y;
  }

  // The largest nodal load of the first state evaluated: the residual's scale.
  void set_load_scale(const Eigen::VectorXd& v) {
    PotentialGradient g;
    model_.potential_energy(state(v), b_, g);
    load_ = g.nodes.cwiseAbs().maxCoeff();
  }

  // |dU/dx_i - p N_i| at the state of v (after operator() or state()), relative.
  double residual(const PotentialGradient& g) {
    nodal_normal_integrals(surface_, normals_);
    normals_ *= scale_ * scale_;  // N_i(x) = s^2 N_i(z): areas scale as s^2
    const double pressure = g.nodes.cwiseProduct(normals_).sum() / normals_.squaredNorm();
    return (g.nodes - pressure * normals_).cwiseAbs().maxCoeff() / load_;
  }

  double operator()(const Eigen::VectorXd& v, Eigen::VectorXd& gradient) {
    ++evaluations_;
    const Eigen::VectorXd y = state(v);
    const double energy = model_.potential_energy(y, b_, g_);
    const Eigen::Map<const Eigen::Matrix3Xd> z(v.data(), 3, n_);
    nodal_normal_integrals(surface_, normals_);  // dV/dz_i at z
    Eigen::Map<Eigen::Matrix3Xd> dz(gradient.data(), 3, n_);
    dz = scale_ * g_.nodes - (g_.nodes.cwiseProduct(z).sum() * scale_ / (3.0 * volume_)) * normals_;
    gradient.tail<3>() = g_.sphere_centre;
    if (energy < best_energy_) {
      best_energy_ = energy;
      best_ = v;
    }
    if (residual(g_) < tolerance_ && g_.sphere_centre.cwiseAbs().maxCoeff() < tolerance_ * load_) {
      best_ = v;
      throw Converged{};
    }
    return energy;
  }

  const Eigen::VectorXd& best() const { return best_; }
  double best_energy() const { return best_energy_; }
  int evaluations() const { return evaluations_; }

 private:
  const CapsuleModel& model_;
  Eigen::Vector3d b_;
  Eigen::VectorXd start_;
  SurfaceMesh surface_;  // at z
  Eigen::Index n_;
  double tolerance_;
  double load_ = 1.0;
  double volume_ = 0.0, scale_ = 1.0;
  Eigen::Matrix3Xd normals_;
  PotentialGradient g_;
  Eigen::VectorXd best_;
  double best_energy_ = std::numeric_limits<double>::infinity();
  int evaluations_ = 0;
};

// The membrane of y turned by `degrees` about the capsule's axis through its volume centre.
void twist_membrane(const CapsuleModel& model, double degrees, Eigen::VectorXd& y) {
  SurfaceMesh surface = model.membrane_surface(y);
  const Vec3 pivot = volume_centre(surface);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0,
                        Vec3::Unit(static_cast<int>(model.setup().major_axis)))
          .toRotationMatrix();
  auto x = model.layout().membrane(y);
  x = (turn * (x.colwise() - pivot)).colwise() + pivot;
}

}  // namespace

RestState held_rest_state(const CapsuleModel& model, const Eigen::Vector3d& b,
                          const RestStateOptions& options, const Eigen::VectorXd& start) {
  if (!model.setup().sphere)
    throw std::invalid_argument(
        "rest state: capsule.sphere = false: without the heavy sphere the light inner fluid makes "
        "the capsule rise, so it has no rest state under gravity");
  if (!b.allFinite() || b.isZero(0.0))
    throw std::invalid_argument(
        "rest state: b must be finite and not zero (b = 0 leaves the "
        "reference state at rest)");
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw std::invalid_argument("rest state: tolerance must be in (0, 1)");
  if (options.max_iterations < 1)
    throw std::invalid_argument("rest state: max_iterations must be >= 1");
  Eigen::VectorXd y0 = start.size() == 0 ? model.initial_state() : start;
  if (y0.size() != model.layout().size() || !y0.allFinite())
    throw std::invalid_argument("rest state: the start must be a finite state of size " +
                                std::to_string(model.layout().size()));
  if (options.twist_degrees != 0.0) twist_membrane(model, options.twist_degrees, y0);

  HeldRestProblem problem(model, b, y0, options.tolerance);
  Eigen::VectorXd v(problem.size());
  v.head(problem.size() - 3) = Eigen::Map<const Eigen::VectorXd>(y0.data(), problem.size() - 3);
  v.tail<3>() = model.layout().sphere_centre(y0);
  problem.set_load_scale(v);

  // Backtracking, not an interpolating line search: a trial step that inverts the membrane gives
  // a NaN energy, on which backtracking just halves the step.
  LBFGSpp::LBFGSParam<double> param;
  param.m = 30;
  param.epsilon = 0.0;  // the objective stops the search (Converged)
  param.epsilon_rel = 0.0;
  param.max_iterations = options.max_iterations;
  param.max_linesearch = 20;
  // No progress: U lowered by less than 1e-15 (a few of its rounding units) over 20 iterations.
  param.past = 20;
  param.delta = 1e-15;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(param);
  // A line search that fails on U's round-off ends the attempt; a fresh one from the best state
  // (the curvature memory cleared) often goes on. Stop once an attempt no longer lowers U.
  std::string stopped;
  double previous = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (attempt > 0) v = problem.best();
    try {
      double energy = 0.0;
      const int iterations = solver.minimize(problem, v, energy);
      stopped = iterations >= options.max_iterations ? "the iteration limit"
                                                     : "no progress in U (its round-off)";
      break;
    } catch (const Converged&) {
      stopped.clear();
      break;
    } catch (const std::exception& e) {
      stopped = std::string("the line search: ") + e.what();
    }
    if (!(problem.best_energy() < previous)) break;
    previous = problem.best_energy();
  }

  RestState out;
  out.y = problem.state(problem.best());
  PotentialGradient g;
  out.energy = model.potential_energy(out.y, b, g);
  out.residual = problem.residual(g);
  out.offset = model.layout().sphere_centre(out.y) - volume_centre(model.membrane_surface(out.y));
  out.sphere_torque = -g.sphere_rotation;
  out.evaluations = problem.evaluations();
  if (out.residual > 10.0 * options.tolerance) {
    char message[200];
    std::snprintf(message, sizeof message,
                  "rest state: L-BFGS stopped at relative residual %.1e (tolerance %.0e) after %d "
                  "evaluations, ended by ",
                  out.residual, options.tolerance, out.evaluations);
    throw std::runtime_error(message + stopped);
  }
  return out;
}

}  // namespace capsflow
