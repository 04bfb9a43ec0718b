// One servo control step (all tasks + solve) at the paper scenario's start pose: closed form (eq. 19), with
// velocity bounds (active-set QP), and the classical law's SVD for reference. The λ_min steps also run along
// a real trajectory (the warm start then sees what a run sees), next to their baseline: the bare Eigen LDLT
// solve of the same stacked problem (H = Jᵀ W J, g = Jᵀ W r, solve), measured in the same run. steps/s counters.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <nlopt.hpp>

#include "vsing/core/interaction.h"
#include "vsing/core/metric_gradient.h"
#include "vsing/servo/config.h"
#include "vsing/servo/controller.h"
#include "vsing/servo/qp.h"
#include "vsing/servo/simulate.h"
#include "vsing/config/scenario.h"
#include "vsing/singular/singular_set.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
struct Setup {
  ServoScene scene;
  Pose w_T_c;
  Features f;
  Setup() {
    scene.points = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
    scene.s = VecX::Ones(6);
    scene.w_T_desired = look_at(Vec3(-0.28, -0.04, 0.5), Vec3(-0.0067, 0.0067, 0));
    scene.desired = observe(scene.w_T_desired, scene.points);
    w_T_c = look_at(Vec3(0.30, 0.04, 0.5), Vec3(-0.0067, 0.0067, 0));
    f = observe(w_T_c, scene.points);
  }
};
ControllerConfig eq19(MetricKind m) {
  ControllerConfig c;
  c.active_vision.enabled = true;
  c.active_vision.weight = 0.01;
  c.active_vision.gain = 0.1;
  c.active_vision.spec.metric.kind = m;
  c.active_vision.spec.derivative = MetricDerivative::Full;
  c.active_vision.spec.normalization = MetricNormalization::LogRate;
  c.position.enabled = true;
  c.position.goal = Vec3(-0.28, -0.04, 0.5);
  c.regularization = 1e-4;
  return c;
}
void run(benchmark::State& st, const ControllerConfig& c) {
  Setup s;
  Controller ctl(c, std::nullopt);
  MatX6 L;
  for (auto _ : st) benchmark::DoNotOptimize(ctl.step(s.scene, s.w_T_c, s.f, L).v);
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
// Poses and features of the eq. (19) λ_min run of the paper scenario (1,500 steps, around the cylinder).
struct Trajectory {
  Setup s;
  std::vector<Pose, Eigen::aligned_allocator<Pose>> poses;
  std::vector<Features> f;
  explicit Trajectory(const ControllerConfig& c) {
    SimConfig sim;
    sim.points = s.scene.points;
    sim.s = s.scene.s;
    sim.w_T_desired = s.scene.w_T_desired;
    sim.controller = c;
    sim.dt = 0.01;
    sim.duration = 15.0;
    sim.stop_at_convergence = false;
    for (const auto& step : simulate(sim, s.w_T_c).trajectory.steps) {
      poses.push_back(step.w_T_c);
      f.push_back(observe(step.w_T_c, s.scene.points));
    }
  }
};
void along(benchmark::State& st, const ControllerConfig& c) {
  const Trajectory tr(c);
  Controller ctl(c, std::nullopt);
  MatX6 L;
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(ctl.step(tr.s.scene, tr.poses[k], tr.f[k], L).v);
    if (++k == tr.f.size()) k = 0;
  }
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
// The baseline: the stacked rows of the same eq. (19) problem (visual 6, active vision 1, position 3,
// regularization 6) at every pose of the trajectory, then per iteration only H, g and the LDLT solve.
void ldlt_along(benchmark::State& st, const ControllerConfig& c) {
  const Trajectory tr(c);
  Controller ctl(c, std::nullopt);
  MatX6 L;
  using Stacked = Eigen::Matrix<double, 16, 6>;
  std::vector<Stacked, Eigen::aligned_allocator<Stacked>> J(tr.f.size());
  std::vector<Eigen::Matrix<double, 16, 1>, Eigen::aligned_allocator<Eigen::Matrix<double, 16, 1>>> r(tr.f.size()),
      w(tr.f.size());
  for (std::size_t k = 0; k < tr.f.size(); ++k) {
    (void)ctl.step(tr.s.scene, tr.poses[k], tr.f[k], L);
    int at = 0;
    for (const TaskEntry& t : ctl.tasks()) {
      const int m = static_cast<int>(t.rows.J.rows());
      J[k].middleRows(at, m) = t.rows.J;
      r[k].segment(at, m) = t.rows.r;
      w[k].segment(at, m).setConstant(t.weight);
      at += m;
    }
  }
  std::size_t k = 0;
  for (auto _ : st) {
    const Mat6 H = J[k].transpose() * w[k].asDiagonal() * J[k];
    const Vec6 g = J[k].transpose() * w[k].cwiseProduct(r[k]);
    benchmark::DoNotOptimize(Eigen::LDLT<Mat6>(H).solve(g).eval());
    if (++k == tr.f.size()) k = 0;
  }
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
void BM_StepEq7(benchmark::State& st) {
  const ControllerConfig c;
  run(st, c);
}
void BM_StepEq19Trace(benchmark::State& st) { run(st, eq19(MetricKind::Trace)); }
void BM_StepEq19LambdaMin(benchmark::State& st) { run(st, eq19(MetricKind::LambdaMin)); }
void BM_StepEq19LambdaMinAlong(benchmark::State& st) { along(st, eq19(MetricKind::LambdaMin)); }
void BM_StepEq19TraceAlong(benchmark::State& st) { along(st, eq19(MetricKind::Trace)); }
void BM_LdltStackedBaselineAlong(benchmark::State& st) { ldlt_along(st, eq19(MetricKind::LambdaMin)); }
// λ_min's gradient alone along the trajectory: warm-started inverse iteration vs the full eigen-solver.
void lmin_gradient(benchmark::State& st, bool warm_start) {
  const Trajectory tr(eq19(MetricKind::LambdaMin));
  MetricGradient g;
  EigenWarmStart warm;
  std::size_t k = 0;
  for (auto _ : st) {
    metric_gradient(tr.f[k], tr.s.scene.s, {MetricKind::LambdaMin}, g, warm_start ? &warm : nullptr);
    benchmark::DoNotOptimize(g.d_v_full);
    if (++k == tr.f.size()) k = 0;
  }
  st.counters["warm_share"] = warm_start ? static_cast<double>(warm.warm_solves) /
                                               static_cast<double>(std::max(1L, warm.warm_solves + warm.full_solves))
                                         : 0.0;
  st.counters["iterations"] = static_cast<double>(warm.iterations) / static_cast<double>(std::max(1L, warm.warm_solves));
}
void BM_LambdaMinGradientWarm(benchmark::State& st) { lmin_gradient(st, true); }
void BM_LambdaMinGradientFullEigen(benchmark::State& st) { lmin_gradient(st, false); }
// A whole simulated run (measurement, metrics, classical reference, control step, events; no per-step log).
void BM_SimulateRunEq19LambdaMin(benchmark::State& st) {
  Setup s;
  SimConfig sim;
  sim.points = s.scene.points;
  sim.s = s.scene.s;
  sim.w_T_desired = s.scene.w_T_desired;
  sim.controller = eq19(MetricKind::LambdaMin);
  sim.dt = 0.01;
  sim.duration = 9.99;
  sim.stop_at_convergence = false;
  sim.log_stride = 0;
  long steps = 0;
  for (auto _ : st) steps += simulate(sim, s.w_T_c).summary.steps;
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
// The same run with four points (the paper's three plus one 5 cm above their plane; its singular set, two
// isolated centres, computed once as a campaign does): issue 30's target is within 1.3x of the three-point
// run above, measured in the same program.
void BM_SimulateRunEq19LambdaMinFourPoints(benchmark::State& st) {
  Setup s;
  SimConfig sim;
  sim.points = s.scene.points;
  sim.points.push_back(Vec3(0.0, 0.0, 0.05));
  sim.s = VecX::Ones(8);
  sim.w_T_desired = s.scene.w_T_desired;
  sim.singular = singular::singular_locus(sim.points);
  sim.controller = eq19(MetricKind::LambdaMin);
  sim.dt = 0.01;
  sim.duration = 9.99;
  sim.stop_at_convergence = false;
  sim.log_stride = 0;
  long steps = 0;
  for (auto _ : st) steps += simulate(sim, s.w_T_c).summary.steps;
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
void BM_StepEq19LambdaMinBounded(benchmark::State& st) {
  ControllerConfig c = eq19(MetricKind::LambdaMin);
  c.velocity_bounds.linear = 0.05;
  c.velocity_bounds.angular = 0.1;
  run(st, c);
}
void BM_StepEq7Bounded(benchmark::State& st) {
  ControllerConfig c;
  c.velocity_bounds.linear = 0.05;
  c.velocity_bounds.angular = 0.1;
  run(st, c);
}
void BM_QpBounds(benchmark::State& st) {
  QpProblem p;
  Mat6 M;
  for (int i = 0; i < 36; ++i) M(i) = std::sin(1.7 * i + 0.3);
  p.H = M.transpose() * M + 0.1 * Mat6::Identity();
  for (int i = 0; i < 6; ++i) p.g[i] = 3 * std::cos(2.1 * i);
  p.A.resize(12, 6);
  p.A.setZero();
  p.b.resize(12);
  for (int i = 0; i < 6; ++i) {
    p.A(2 * i, i) = 1;
    p.A(2 * i + 1, i) = -1;
    p.b[2 * i] = p.b[2 * i + 1] = 0.5;
  }
  for (auto _ : st) benchmark::DoNotOptimize(solve_qp(p).v);
}
// The active-set alternative on the same 12-row problem: NLopt's SLSQP (a general SQP; the bounds as the
// 12 inequality rows, tolerances 1e-10), started at 0.
double slsqp_obj(unsigned, const double* x, double* grad, void* d) {
  const QpProblem& p = *static_cast<const QpProblem*>(d);
  const Eigen::Map<const Vec6> v(x);
  const Vec6 gr = p.H * v + p.g;
  if (grad) Eigen::Map<Vec6>{grad} = gr;
  return 0.5 * v.dot(p.H * v) + p.g.dot(v);
}
struct SlsqpRow {
  const QpProblem* p;
  int row;
};
double slsqp_con(unsigned, const double* x, double* grad, void* d) {
  const SlsqpRow& r = *static_cast<const SlsqpRow*>(d);
  if (grad) Eigen::Map<Vec6>{grad} = r.p->A.row(r.row).transpose();
  return r.p->A.row(r.row).dot(Eigen::Map<const Vec6>(x)) - r.p->b[r.row];
}
void BM_QpBoundsNloptSlsqp(benchmark::State& st) {
  QpProblem p;
  Mat6 M;
  for (int i = 0; i < 36; ++i) M(i) = std::sin(1.7 * i + 0.3);
  p.H = M.transpose() * M + 0.1 * Mat6::Identity();
  for (int i = 0; i < 6; ++i) p.g[i] = 3 * std::cos(2.1 * i);
  p.A.setZero(12, 6);
  p.b.resize(12);
  for (int i = 0; i < 6; ++i) {
    p.A(2 * i, i) = 1;
    p.A(2 * i + 1, i) = -1;
    p.b[2 * i] = p.b[2 * i + 1] = 0.5;
  }
  const Vec6 ref = solve_qp(p).v;
  double err = 0;
  for (auto _ : st) {
    nlopt::opt opt(nlopt::LD_SLSQP, 6);
    opt.set_min_objective(slsqp_obj, &p);
    std::vector<SlsqpRow> rows(12);
    for (int i = 0; i < 12; ++i) {
      rows[i] = {&p, i};
      opt.add_inequality_constraint(slsqp_con, &rows[i], 1e-12);
    }
    opt.set_xtol_rel(1e-10);
    opt.set_maxeval(500);
    std::vector<double> x(6, 0.0);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
    }
    err = (Eigen::Map<Vec6>(x.data()) - ref).norm();
    benchmark::DoNotOptimize(x.data());
  }
  st.counters["|v - v_qp|"] = err;  // the same solution, to the tolerance
}
void BM_ClassicalSvd(benchmark::State& st) {
  Setup s;
  const MatX6 L = interaction_matrix(s.f);
  const VecX e = s.f.xy - s.scene.desired.xy;
  for (auto _ : st) benchmark::DoNotOptimize(classical_velocity(L, e, 1.0));
}
}  // namespace
BENCHMARK(BM_StepEq7);
BENCHMARK(BM_StepEq19Trace);
BENCHMARK(BM_StepEq19LambdaMin);
BENCHMARK(BM_StepEq19TraceAlong);
BENCHMARK(BM_StepEq19LambdaMinAlong);
BENCHMARK(BM_LdltStackedBaselineAlong);
BENCHMARK(BM_LambdaMinGradientWarm);
BENCHMARK(BM_LambdaMinGradientFullEigen);
BENCHMARK(BM_SimulateRunEq19LambdaMin)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateRunEq19LambdaMinFourPoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepEq7Bounded);
BENCHMARK(BM_StepEq19LambdaMinBounded);
BENCHMARK(BM_QpBounds);
BENCHMARK(BM_QpBoundsNloptSlsqp);
BENCHMARK(BM_ClassicalSvd);

// The C++ side of tests/bench/bench_python.py: simulate() of 1000 steps (dt 0.01 s, 10 s, no early stop) with
// the eq. 19 λ_min controller parsed from the same mapping vsing.simulate receives.
void BM_Simulate1000Steps(benchmark::State& st) {
  const Points3 pts = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  const Scenario sc = scenario_from_points(pts, "bench", 1.0);
  const Vec3 c = sc.centroid();
  SimConfig cfg;
  cfg.points = pts;
  cfg.s = sc.noise.information_diagonal();
  cfg.w_T_desired = look_at(Vec3(-0.28, -0.04, 0.5), c);
  cfg.controller = parse_controller(
      YamlSection::parse("visual: {weight: 1.0, gain: 1.0}\n"
                         "active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}\n"
                         "position: {weight: 1.0, gain: 1.0, goal: desired}\nregularization: 1.0e-4\n",
                         "bench"),
      sc, cfg.w_T_desired.w_c);
  cfg.dt = 0.01, cfg.duration = 10.0, cfg.stop_at_convergence = false;
  const Pose start = look_at(Vec3(0.30, 0.04, 0.5), c);
  std::size_t steps = 0;
  for (auto _ : st) {
    const SimResult r = simulate(cfg, start);
    steps = r.trajectory.steps.size();
    benchmark::DoNotOptimize(r.summary.final_error);
  }
  st.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Simulate1000Steps)->Unit(benchmark::kMillisecond);
