// One RK2 (Heun) step of the coupled capsule model and its parts, at membrane icosphere levels
// 2-5 (162, 642, 2,562, 10,242 nodes; the paper's resolution is level 4) with the sphere at level
// 2:
// - CapsuleStepDouble / CapsuleStepMixed: two CapsuleModel::evaluate calls, at y and at y + dt k1
//   (the two stages), with solver.precision = "double" / "mixed"; CapsuleStepRatio075: double with
//   solver.subdivision_ratio = 0.75; CapsuleStepIsotropic[Mixed]: on mesh.membrane_mesh =
//   "isotropic";
// - the parts of one evaluate on the same state: MembraneForces (in-plane + bending + tethers),
//   MembraneFarField (the point-Stokeslet sum over the membrane nodes alone), MembraneSelf
//   (apply_self: far + near field), MembraneToSphere and SphereToMembrane (apply_to_points),
//   SphereMobility (the prefactorised rigid-body solve). Near field = MembraneSelf -
//   MembraneFarField.
// - FmaPeak: the FMA throughput of one core, in lane operations per second (an FMA counts as one
//   operation, as in the pair count of far_field.hpp), the floor against which OperatorApply
//   (apply_self at levels 3, 4, 5) is reported: counter "x_floor" = time / (N^2 ops_per_pair /
//   peak); FmaPeakAvx2: the same with the AVX-512 targets disabled (the AVX2 kernel's floor).
//   MembraneSelf and OperatorApply also report the near field's floor (its kernel points,
//   SingleLayerOperator::last_near_field_work, times kNearFieldOpsPerPoint / peak, a lower bound)
//   and x_floor against far + near floor; MembraneSelf's "step_floor_ms" is the lower bound of a
//   whole RK2 step: two membrane self-interactions at their floor on these threads (the sphere's
//   parts and the membrane forces not counted).
// - IntegratorStepRk2 / IntegratorStepRkc (and ...Mixed, solver.precision = "mixed"): one
//   RungeKutta::advance of the capsule on that state, rk2 at the level's default dt
//   (io/level_resolution.hpp) or, where that is unstable on this state, at kStabilityMargin of its
//   limit; rkc at kRkcDt with the stage count a run would choose (...LongDt: at kRkcLongDt).
//   ...Isotropic: on mesh.membrane_mesh = "isotropic", rk2 and rkc both at kRkcDt (rk2 at
//   kStabilityMargin of its limit where that is unstable).
//   "s_per_unit_time" = step time / dt and "h_per_realisation" (t = 0..kRealisationTime) are the
//   cost of simulated time to compare (docs/notes/rkc-integrator.md); rk2 is the baseline in the
//   same run.
// docs/performance.md explains the table and the command that regenerates it.
#include <benchmark/benchmark.h>
#include <hwy/targets.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "bench/fma_probe.hpp"
#include "io/level_resolution.hpp"
#include "io/simulation_config.hpp"
#include "mesh/icosphere.hpp"
#include "model/capsule_model.hpp"
#include "run/capsule_from_config.hpp"
#include "run/time_step_stability.hpp"
#include "stokes/far_field.hpp"
#include "time/runge_kutta.hpp"

namespace capsflow {
namespace {

constexpr double kDt = 1e-4;

SimulationConfig config_at(int level, const std::string& precision, double subdivision_ratio = 1.0,
                           const std::string& membrane_mesh = "icosphere") {
  std::string text = "[mesh]\nmembrane_level = " + std::to_string(level) + "\nsphere_level = 2\n";
  text += "membrane_mesh = \"" + membrane_mesh + "\"\n";
  text += "[solver]\nprecision = \"" + precision + "\"\n";
  text += "subdivision_ratio = " + std::to_string(subdivision_ratio) + "\n";
  return parse_simulation_config(text);
}

// A deformed state under a body acceleration, so that every load and velocity is non-zero.
struct StepProblem {
  CapsuleModel model;
  Eigen::VectorXd y, k1, k2, y2;
  Eigen::Vector3d b{3.0, -2.0, 10.0};

  StepProblem(int level, const std::string& precision, double subdivision_ratio = 1.0,
              const std::string& membrane_mesh = "icosphere")
      : model(make_capsule_setup(config_at(level, precision, subdivision_ratio, membrane_mesh))) {
    y = model.initial_state();
    auto x = model.layout().membrane(y);
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      x.col(i) += 0.03 * Vec3(std::sin(3.0 * x(2, i)), 0.2 * x(0, i), x(1, i) * x(1, i));
    model.layout().set_sphere_centre(y, Vec3(0.02, -0.01, 0.05));
    k1.resize(y.size());
    k2.resize(y.size());
    y2.resize(y.size());
  }

  void step() {
    model.evaluate(y, b, k1);
    y2 = y + kDt * k1;
    model.evaluate(y2, b, k2);
  }
};

void set_threads(benchmark::State& state) {
  const int threads = state.range(1) > 0 ? static_cast<int>(state.range(1)) : omp_get_num_procs();
  omp_set_num_threads(threads);
  state.counters["threads"] = threads;
}

void CapsuleStep(benchmark::State& state, const std::string& precision,
                 double subdivision_ratio = 1.0, const std::string& membrane_mesh = "icosphere") {
  set_threads(state);
  StepProblem p(static_cast<int>(state.range(0)), precision, subdivision_ratio, membrane_mesh);
  p.step();  // warm-up: buffers sized once
  for (auto _ : state) {
    p.step();
    benchmark::DoNotOptimize(p.k2.data());
  }
  state.counters["nodes"] = static_cast<double>(p.model.layout().membrane_nodes());
  // Hours for one paper realisation of 1e6 steps at this step time.
  state.counters["h_per_1e6_steps"] = benchmark::Counter(
      3600.0 / 1e6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void CapsuleStepDouble(benchmark::State& state) { CapsuleStep(state, "double"); }
void CapsuleStepMixed(benchmark::State& state) { CapsuleStep(state, "mixed"); }
// solver.subdivision_ratio = 0.75, the coarser near-field subdivision
// (docs/notes/near-field-options.md).
void CapsuleStepRatio075(benchmark::State& state) { CapsuleStep(state, "double", 0.75); }
// mesh.membrane_mesh = "isotropic": about the same nodes, near-equilateral triangles.
void CapsuleStepIsotropic(benchmark::State& state) {
  CapsuleStep(state, "double", 1.0, "isotropic");
}
void CapsuleStepIsotropicMixed(benchmark::State& state) {
  CapsuleStep(state, "mixed", 1.0, "isotropic");
}

// The dt rkc keeps at every level: the accuracy table's dt of levels 1-4
// (io/level_resolution.hpp), which rk2 cannot take at level 5.
constexpr double kRkcDt = 5e-4;
// rkc at twice that: where it costs a third of rk2 at level 5, as accurate as the level-4 default
// in r_c, with a forcing bias of its own (docs/notes/forcing-time-step.md).
constexpr double kRkcLongDt = 1e-3;
// The paper's realisation, t = 0..50.
constexpr double kRealisationTime = 50.0;

void IntegratorStep(benchmark::State& state, IntegratorType type, const std::string& precision,
                    double rkc_dt = kRkcDt, const std::string& membrane_mesh = "icosphere") {
  set_threads(state);
  const int level = static_cast<int>(state.range(0));
  StepProblem p(level, precision, 1.0, membrane_mesh);
  TimeConfig time;
  time.integrator = type;
  // On the isotropic mesh rk2 tries the accuracy dt of levels 1-4 at every level: level 5's 1e-4
  // is the icosphere's stability limit, not its own.
  const double rk2_dt = membrane_mesh == "isotropic" ? kRkcDt : level_resolution(level)->dt;
  time.dt = type == IntegratorType::rkc ? rkc_dt : rk2_dt;
  const TimeStepStability s = assess_time_step(p.model, p.b, p.y, time);
  if (type == IntegratorType::rk2 && s.unstable()) time.dt = kStabilityMargin * s.largest_stable_dt;
  RungeKutta integrator(type, p.y.size());
  if (type == IntegratorType::rkc) integrator.set_stages(s.stages);
  const Derivative f = [&](const Eigen::VectorXd& y, const StageTime&, Eigen::VectorXd& dydt) {
    p.model.evaluate(y, p.b, dydt);
  };
  const Eigen::VectorXd start = p.y;
  Eigen::VectorXd y = start;
  integrator.advance(f, 0, time.dt, y);  // warm-up: buffers sized once
  for (auto _ : state) {
    y = start;
    integrator.advance(f, 0, time.dt, y);
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["stages"] = integrator.stages();
  state.counters["dt"] = time.dt;
  state.counters["stiffest_rate"] = s.stiffest_rate;
  state.counters["steps_per_unit_time"] = 1.0 / time.dt;
  state.counters["s_per_unit_time"] = benchmark::Counter(
      time.dt, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["h_per_realisation"] = benchmark::Counter(
      3600.0 * time.dt / kRealisationTime,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void IntegratorStepRk2(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rk2, "double");
}
void IntegratorStepRkc(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rkc, "double");
}
void IntegratorStepRk2Mixed(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rk2, "mixed");
}
void IntegratorStepRkcMixed(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rkc, "mixed");
}
void IntegratorStepRkcLongDt(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rkc, "double", kRkcLongDt);
}
void IntegratorStepRkcLongDtMixed(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rkc, "mixed", kRkcLongDt);
}
void IntegratorStepRk2Isotropic(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rk2, "double", kRkcDt, "isotropic");
}
void IntegratorStepRk2IsotropicMixed(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rk2, "mixed", kRkcDt, "isotropic");
}
void IntegratorStepRkcIsotropic(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rkc, "double", kRkcDt, "isotropic");
}
void IntegratorStepRkcIsotropicMixed(benchmark::State& state) {
  IntegratorStep(state, IntegratorType::rkc, "mixed", kRkcDt, "isotropic");
}

// The parts of one evaluate on the state of StepProblem (the sphere's own nodes and traction).
struct Parts {
  StepProblem p;
  SingleLayerOperator membrane_op;
  std::unique_ptr<RigidBody> body;
  SingleLayerOperator sphere_op;
  // The sphere on curved elements (the model's default) and, as a baseline, flat ones.
  SingleLayerOptions sphere_options(SurfaceGeometry geometry) const {
    SingleLayerOptions o = p.model.setup().single_layer;
    o.geometry = geometry;
    return o;
  }
  SingleLayerOperator flat_sphere_op;
  Eigen::Matrix3Xd x, density, u_self, sphere_background, u_sphere, traction;
  std::vector<double> sx, sy, sz, wx, wy, wz, ux, uy, uz;

  Parts(int level, const std::string& precision)
      : p(level, precision),
        membrane_op(p.model.setup().reference_membrane, p.model.setup().single_layer),
        body(std::make_unique<RigidBody>(p.model.sphere_surface(p.y),
                                         p.model.layout().sphere_centre(p.y),
                                         sphere_options(SurfaceGeometry::sphere))),
        sphere_op(p.model.sphere_surface(p.y), sphere_options(SurfaceGeometry::sphere)),
        flat_sphere_op(p.model.sphere_surface(p.y), sphere_options(SurfaceGeometry::flat)) {
    x = p.model.layout().membrane(p.y);
    density.resize(3, x.cols());
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      density.col(i) = Vec3(std::sin(3.0 * x(0, i)), 0.5, x(2, i));
    membrane_op.apply_self(x, density, u_self);
    membrane_op.apply_to_points(x, density, body->nodes(), sphere_background);
    traction = body->mobility(sphere_background, Vec3(0, 0, 1), Vec3::Zero()).traction;
    sphere_op.apply_to_points(body->nodes(), traction, x, u_sphere);
    flat_sphere_op.apply_to_points(body->nodes(), traction, x, u_sphere);
    const Eigen::Index n = x.cols();
    for (auto* v : {&sx, &sy, &sz, &wx, &wy, &wz, &ux, &uy, &uz}) v->resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      sx[j] = x(0, j), sy[j] = x(1, j), sz[j] = x(2, j);
      wx[j] = density(0, j), wy[j] = density(1, j), wz[j] = density(2, j);
    }
  }
};

// Counters of an apply_self on n nodes whose near field evaluated `work`: the far field's floor
// (n^2 pairs), the near field's (its kernel points), both per apply on the benchmark's threads,
// and the measured time as a multiple of their sum. Returns that floor in seconds.
double report_floor(benchmark::State& state, double n, const NearFieldWork& work) {
  const double peak = state.counters["threads"] * bench::fma_peak_lane_ops_per_s();
  const double far_s = n * n * bench::kFarFieldOpsPerPair / peak;
  const double near_s =
      static_cast<double>(work.kernel_points()) * bench::kNearFieldOpsPerPoint / peak;
  state.counters["near_points_per_target"] = static_cast<double>(work.kernel_points()) / n;
  state.counters["ball_points_per_target"] = static_cast<double>(work.ball_points) / n;
  state.counters["piece_points_per_target"] = static_cast<double>(work.piece_points) / n;
  state.counters["far_floor_ms"] = 1e3 * far_s;
  state.counters["near_floor_ms"] = 1e3 * near_s;
  state.counters["x_floor"] = benchmark::Counter(
      far_s + near_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  return far_s + near_s;
}

// Times body(parts); returns the membrane operator's near-field work in its last call.
template <class Body>
NearFieldWork run_part(benchmark::State& state, Body&& body) {
  set_threads(state);
  Parts parts(static_cast<int>(state.range(0)), "double");
  body(parts);
  for (auto _ : state) {
    body(parts);
    benchmark::ClobberMemory();
  }
  state.counters["nodes"] = static_cast<double>(parts.x.cols());
  return parts.membrane_op.last_near_field_work();
}

void MembraneForces(benchmark::State& state) {
  Eigen::Matrix3Xd f;
  Vec3 force, torque;
  run_part(state, [&](Parts& q) {
    const CapsuleModel& m = q.p.model;
    m.mechanics().forces(q.x, *m.springs(), m.layout().sphere_centre(q.p.y),
                         m.layout().orientation(q.p.y), f, force, torque);
  });
}
void MembraneFarField(benchmark::State& state) {
  run_part(state, [](Parts& q) {
    const PointStokesletSources s{q.sx.data(),
                                  q.sy.data(),
                                  q.sz.data(),
                                  q.wx.data(),
                                  q.wy.data(),
                                  q.wz.data(),
                                  static_cast<std::ptrdiff_t>(q.sx.size())};
    stokeslet_point_sum(s, q.sx.data(), q.sy.data(), q.sz.data(), s.count, q.ux.data(), q.uy.data(),
                        q.uz.data());
  });
}
// An apply with bitwise the same sources as the operator's last one skips its preparation
// (single_layer.hpp). In a step the membrane's self-interaction and the sphere's traction are new
// on every call, so those benchmarks flip the density's sign each time; the membrane -> sphere
// apply follows the self-interaction with the same sources, so it is timed prepared.
void MembraneSelf(benchmark::State& state) {
  const NearFieldWork work = run_part(state, [](Parts& q) {
    q.density = -q.density;
    q.membrane_op.apply_self(q.x, q.density, q.u_self);
  });
  const double floor_s = report_floor(state, state.counters["nodes"], work);
  state.counters["step_floor_ms"] = 2e3 * floor_s;
}
void MembraneToSphere(benchmark::State& state) {
  run_part(state, [](Parts& q) {
    q.membrane_op.apply_to_points(q.x, q.density, q.body->nodes(), q.sphere_background);
  });
}
void SphereMobility(benchmark::State& state) {
  run_part(state, [](Parts& q) {
    benchmark::DoNotOptimize(q.body->mobility(q.sphere_background, Vec3(0, 0, 1), Vec3::Zero()));
  });
}
void SphereToMembrane(benchmark::State& state) {
  run_part(state, [](Parts& q) {
    q.traction = -q.traction;
    q.sphere_op.apply_to_points(q.body->nodes(), q.traction, q.x, q.u_sphere);
  });
}
void SphereToMembraneFlatSphere(benchmark::State& state) {
  run_part(state, [](Parts& q) {
    q.traction = -q.traction;
    q.flat_sphere_op.apply_to_points(q.body->nodes(), q.traction, q.x, q.u_sphere);
  });
}

// apply_self on an icosphere of N nodes against its floor (report_floor; one thread).
void OperatorApply(benchmark::State& state) {
  set_threads(state);
  const SurfaceMesh mesh = icosphere(static_cast<int>(state.range(0)), 1.0);
  const SingleLayerOperator op(mesh);
  Eigen::Matrix3Xd f = mesh.nodes, u;
  op.apply_self(mesh.nodes, f, u);
  for (auto _ : state) {
    f = -f;  // new sources every call, as in a time step (MembraneSelf)
    op.apply_self(mesh.nodes, f, u);
    benchmark::DoNotOptimize(u.data());
  }
  const double n = static_cast<double>(mesh.node_count());
  state.counters["nodes"] = n;
  report_floor(state, n, op.last_near_field_work());
}

void FmaPeak(benchmark::State& state) {
  double peak = 0.0;
  for (auto _ : state) peak = bench::measure_fma_peak();
  state.counters["lane_ops/s"] = peak;
  state.counters["ops_per_pair"] = bench::kFarFieldOpsPerPair;
  state.counters["pairs/s_floor"] = peak / bench::kFarFieldOpsPerPair;
}

// The same probe and floor with the AVX-512 targets disabled, as on an AVX2-only machine (the
// floor of single_layer_bench's FarFieldAvx2).
void FmaPeakAvx2(benchmark::State& state) {
  if ((hwy::SupportedTargets() & HWY_AVX2) == 0) state.SkipWithError("CPU lacks AVX2");
  // Last: in Highway 1.0.3 SupportedTargets() re-selects every detected target for dispatch.
  hwy::DisableTargets(HWY_AVX3 | HWY_AVX3_DL);
  double peak = 0.0;
  for (auto _ : state) peak = bench::measure_fma_peak();
  hwy::DisableTargets(0);
  state.counters["lane_ops/s"] = peak;
  state.counters["ops_per_pair"] = bench::kFarFieldAvx2OpsPerPair;
  state.counters["pairs/s_floor"] = peak / bench::kFarFieldAvx2OpsPerPair;
}

void step_levels(benchmark::internal::Benchmark* b) {
  for (int level : {2, 3, 4, 5})
    for (int threads : {1, 0}) b->Args({level, threads});
  b->ArgNames({"level", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}
void apply_levels(benchmark::internal::Benchmark* b) {
  for (int level : {3, 4, 5}) b->Args({level, 1});
  b->ArgNames({"level", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(FmaPeak)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(FmaPeakAvx2)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(CapsuleStepDouble)->Apply(step_levels);
BENCHMARK(CapsuleStepMixed)->Apply(step_levels);
BENCHMARK(CapsuleStepRatio075)->Apply(step_levels);
BENCHMARK(CapsuleStepIsotropic)->Apply(step_levels);
BENCHMARK(CapsuleStepIsotropicMixed)->Apply(step_levels);
BENCHMARK(MembraneForces)->Apply(step_levels);
BENCHMARK(MembraneFarField)->Apply(step_levels);
BENCHMARK(MembraneSelf)->Apply(step_levels);
BENCHMARK(MembraneToSphere)->Apply(step_levels);
BENCHMARK(SphereMobility)->Apply(step_levels);
BENCHMARK(SphereToMembrane)->Apply(step_levels);
BENCHMARK(SphereToMembraneFlatSphere)->Apply(step_levels);
BENCHMARK(OperatorApply)->Apply(apply_levels);
void integrator_levels(benchmark::internal::Benchmark* b) {
  for (int level : {2, 3, 4, 5})
    for (int threads : {1, 0}) b->Args({level, threads});
  b->ArgNames({"level", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(IntegratorStepRk2)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRkc)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRk2Mixed)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRkcMixed)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRkcLongDt)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRkcLongDtMixed)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRk2Isotropic)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRk2IsotropicMixed)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRkcIsotropic)->Apply(integrator_levels);
BENCHMARK(IntegratorStepRkcIsotropicMixed)->Apply(integrator_levels);

}  // namespace
}  // namespace capsflow

BENCHMARK_MAIN();
