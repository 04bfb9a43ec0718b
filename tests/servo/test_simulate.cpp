// Tests of vsing/servo/simulate and config: the paper's three experiments (data/scenarios/paper_servo.yaml)
// asserted on their summaries, runs on and near the cylinder free of NaN/inf, and bad input messages.
#include "vsing/servo/simulate.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <chrono>
#include <limits>
#include <thread>

#include "support/random_scene.h"
#include "vsing/core/cancel.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"
#include "vsing/servo/config.h"
#include "vsing/config/scenario.h"
#include "support/test_paths.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
const ServoPlan& paper_plan() {
  static const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/paper_servo.yaml");
  static const ServoPlan plan = parse_servo_plan(sc);
  return plan;
}
const Experiment& experiment(const std::string& name) {
  for (const auto& ex : paper_plan().experiments)
    if (ex.name == name) return ex;
  throw std::runtime_error("no experiment " + name);
}
Summary run(const std::string& name) {
  for (const auto& ex : paper_plan().experiments)
    if (ex.name == name) return simulate(ex.sim, ex.w_T_start).summary;
  ADD_FAILURE() << "no experiment " << name;
  return {};
}
}  // namespace

// Expected numbers: measured with this scenario when it was designed (docs/performance.md, measured results); the tolerances
// allow small numerical changes, not a change of behaviour.
TEST(ServoPaper, Eq7AloneConvergesWithoutCrossingToAnotherSolution) {
  const Summary s = run("eq7");
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.crossings, 0);
  EXPECT_FALSE(s.nonfinite);
  EXPECT_EQ(s.p3p_solutions, 2);
  EXPECT_NE(s.final_solution, s.desired_solution);  // the paper's "first issue": another P3P solution
  EXPECT_GT(s.final_position_error, 0.3);
}

TEST(ServoPaper, HeavyPositionTaskCrossesTwiceWithClassicalPeaksNear100) {
  const Summary s = run("eq19_no_av");
  EXPECT_EQ(s.crossings, 2);
  EXPECT_LT(s.min_abs_distance, 5e-3);
  EXPECT_GT(s.peak_v_classical, 40.0);   // measured 88.5
  EXPECT_LT(s.peak_v_classical, 250.0);
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_FALSE(s.nonfinite);
}

TEST(ServoPaper, FullEq19GoesAroundWithPeaksAnOrderOfMagnitudeLower) {
  const Summary no_av = run("eq19_no_av");
  const Summary s = run("eq19");
  EXPECT_EQ(s.crossings, 0);
  EXPECT_GT(s.min_abs_distance, 0.02);  // measured 0.052
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_LT(s.final_position_error, 1e-3);
  EXPECT_GT(no_av.peak_v_classical / s.peak_v_classical, 8.0);  // measured 88.5 / 4.23 ≈ 21
  EXPECT_FALSE(s.nonfinite);
}

TEST(ServoPaper, TraceTaskOfThePaperDoesNotAvoidTheCylinderHere) {
  // The variants table: every trace variant crosses; the full-derivative lambda_min / log-rate one avoids.
  const Experiment* ex = nullptr;
  for (const auto& e : paper_plan().experiments)
    if (e.name == "eq19") ex = &e;
  ASSERT_NE(ex, nullptr);
  int trace_crossing = 0, avoiding = 0;
  for (const auto& c : active_vision_variants(ex->sim.controller)) {
    if (c.active_vision.spec.metric.kind != MetricKind::Trace && c.active_vision.spec.metric.kind != MetricKind::LambdaMin) continue;
    SimConfig sim = ex->sim;
    sim.controller = c;
    const Summary s = simulate(sim, ex->w_T_start).summary;
    EXPECT_FALSE(s.nonfinite) << c.name;
    if (c.active_vision.spec.metric.kind == MetricKind::Trace) trace_crossing += s.crossings > 0;
    if (c.name == "lambda_min/full/log_rate") avoiding += s.crossings == 0;
  }
  EXPECT_EQ(trace_crossing, 4);
  EXPECT_EQ(avoiding, 1);
}

TEST(ServoSimulate, StartingOnOrNearTheCylinderStaysFinite) {
  // Every controller from starts on the cylinder (L singular) and at ±1e-9, ±1e-6, 1e-3 from it: no NaN or
  // inf anywhere in the log.
  const auto& base = experiment("eq19");
  const Points3& pts = base.sim.points;
  for (double d : {0.0, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3}) {
    const Pose near = look_at(test::centre_at_distance(pts, d, 0.5, 0.3), (pts[0] + pts[1] + pts[2]) / 3);
    for (const auto& c : active_vision_variants(base.sim.controller)) {
      SimConfig sim = base.sim;
      sim.controller = c;
      sim.duration = 0.2;
      const SimResult r = simulate(sim, near);
      EXPECT_FALSE(r.summary.nonfinite) << c.name << " d = " << d;
      if (d == 0.0) {
        EXPECT_LT(r.trajectory.steps.front().sigma_min, 1e-6);
      }
    }
  }
  const Pose start = look_at(test::centre_at_distance(pts, 0.0, 0.5, 0.3), (pts[0] + pts[1] + pts[2]) / 3);
  for (auto kind : {ControllerKind::Classical, ControllerKind::Hierarchical}) {
    SimConfig sim = base.sim;
    sim.controller.kind = kind;
    sim.duration = 0.3;
    EXPECT_FALSE(simulate(sim, start).summary.nonfinite) << to_string(kind);
  }
}

// Velocity bounds + the lambda_min inequality + the log-rate lambda_min task from a start on the cylinder:
// cond(H) ~ 1e14 there (the task row scales as 1/λ_min); the QP must keep the bounds (this caught an
// explicit-H⁻¹ version of the solver that lost the active constraints).
TEST(ServoSimulate, BoundedQpOnTheCylinderStaysFiniteAndBounded) {
  const auto& base = experiment("eq19");
  const Points3& pts = base.sim.points;
  const Pose start = look_at(test::centre_at_distance(pts, 0.0, 0.5, 0.3), (pts[0] + pts[1] + pts[2]) / 3);
  SimConfig sim = base.sim;
  sim.controller.velocity_bounds.linear = 0.5;
  sim.controller.velocity_bounds.angular = 1.0;
  sim.controller.lambda_min.enabled = true;
  sim.duration = 0.3;
  const SimResult r = simulate(sim, start);
  EXPECT_FALSE(r.summary.nonfinite);
  for (const auto& st : r.trajectory.steps) {
    EXPECT_LE(st.v.head<3>().cwiseAbs().maxCoeff(), 0.5 + 1e-9);
    EXPECT_LE(st.v.tail<3>().cwiseAbs().maxCoeff(), 1.0 + 1e-9);
  }
}

TEST(ServoSimulate, SeededNoiseIsDeterministic) {
  SimConfig sim = experiment("eq19").sim;
  sim.noise.image_sigma = 1e-3;
  sim.noise.depth_sigma = 0.05;
  sim.noise.seed = 9;
  sim.duration = 0.5;
  const Pose start = experiment("eq19").w_T_start;
  const auto a = simulate(sim, start), b = simulate(sim, start);
  ASSERT_EQ(a.trajectory.steps.size(), b.trajectory.steps.size());
  EXPECT_EQ(a.trajectory.steps.back().w_T_c.w_c, b.trajectory.steps.back().w_T_c.w_c);
}

namespace {
SimConfig simple_config() {
  SimConfig sim;
  sim.points = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  sim.s = VecX::Ones(6);
  sim.w_T_desired = look_at(Vec3(0.25, 0.05, 0.5), Vec3::Zero());
  sim.dt = 0.01;
  sim.duration = 10;
  sim.convergence_threshold = 1e-5;
  return sim;
}
}  // namespace

TEST(ServoSimulate, ClassicalLawDecaysTheErrorExponentially) {
  // With the true L (current features and depths), v = −λL⁻¹e gives e_{k+1} ≈ (1 − λ dt) e_k for small
  // motions: the max error after k steps is e0 (1 − λ dt)^k to first order in the step.
  SimConfig sim = simple_config();
  sim.controller.kind = ControllerKind::Classical;
  sim.controller.visual.gain = 2.0;
  const Pose start = look_at(Vec3(0.252, 0.049, 0.501), Vec3(0.001, 0, 0));
  const SimResult r = simulate(sim, start);
  ASSERT_TRUE(r.summary.converged);
  const double e0 = r.trajectory.steps.front().e_max;
  const double expected_steps = std::log(1e-5 / e0) / std::log(1 - 2.0 * 0.01);
  EXPECT_NEAR(r.summary.convergence_time / 0.01, expected_steps, 2.0);
}

TEST(ServoSimulate, StrictPriorityOfTheVisualTaskReproducesTheClassicalLaw) {
  // Level 0 = visual (L regular off the cylinder): its rows are met exactly, so the image error follows the
  // classical law whatever the position task below asks (a 100x weight would bend it in the weighted QP).
  SimConfig sim = simple_config();
  const Pose start = look_at(Vec3(0.26, 0.04, 0.52), Vec3(0.002, 0.001, 0));
  sim.controller.kind = ControllerKind::Classical;
  const SimResult a = simulate(sim, start);
  sim.controller.kind = ControllerKind::Hierarchical;
  sim.controller.position.enabled = true;
  sim.controller.position.weight = 100;
  sim.controller.position.goal = Vec3(0.0, 0.3, 0.4);
  sim.controller.priorities = {"visual", "position", "regularization"};
  const SimResult b = simulate(sim, start);
  ASSERT_EQ(a.trajectory.steps.size(), b.trajectory.steps.size());
  for (std::size_t k = 0; k < a.trajectory.steps.size(); k += 50)
    EXPECT_LT((a.trajectory.steps[k].e - b.trajectory.steps[k].e).norm(), 1e-9) << "step " << k;
}

TEST(ServoSimulate, FieldOfViewConstraintKeepsThePointsInTheImage) {
  // A position task pulls the camera 0.52 m sideways with no visual task: without the FOV inequality all
  // three points leave the 640x480 image; with it (20 px margin) none does.
  SimConfig sim = simple_config();
  sim.camera = Intrinsics{};
  sim.w_T_desired = look_at(Vec3(0, 0, 0.5), Vec3(-0.0067, 0.0067, 0));
  sim.stop_at_convergence = false;
  sim.duration = 2.0;
  sim.controller.visual.weight = 0.0;
  sim.controller.position.enabled = true;
  sim.controller.position.weight = 100;
  sim.controller.position.goal = Vec3(0.6, 0.0, 0.5);
  const Pose start = sim.w_T_desired;
  const Summary free = simulate(sim, start).summary;
  sim.controller.fov.enabled = true;
  sim.controller.fov.margin_px = 20;
  const SimResult r = simulate(sim, start);
  EXPECT_EQ(free.fov_exits, 3);
  EXPECT_EQ(r.summary.fov_exits, 0);
  EXPECT_EQ(r.summary.infeasible_steps, 0);
  EXPECT_FALSE(r.summary.converged);  // the image moved: "converged" at t = 0 does not stick
  const Intrinsics k;
  for (const auto& st : r.trajectory.steps)
    for (int i = 0; i < 3; ++i) {
      const double u = k.u0 + k.fx * st.xy[2 * i], v = k.v0 + k.fy * st.xy[2 * i + 1];
      EXPECT_GT(u, 20 - 1.0);  // the linearized inequality: at most ~1 px past the margin per step
      EXPECT_LT(u, k.width - 20 + 1.0);
      EXPECT_GT(v, 20 - 1.0);
      EXPECT_LT(v, k.height - 20 + 1.0);
    }
}

TEST(ServoController, AdaptiveWeightRisesAsSigmaMinFalls) {
  // w_eff = w · clamp((q0 / σ_min)², 1, max): compare with σ_min from compute_metrics at two poses.
  ControllerConfig c;
  c.active_vision.enabled = true;
  c.active_vision.weight = 0.01;
  c.active_vision.adaptive.enabled = true;
  c.active_vision.adaptive.on = AdaptiveQuantity::SigmaMin;
  c.active_vision.adaptive.threshold = 0.05;
  c.active_vision.adaptive.power = 2;
  c.active_vision.adaptive.max_factor = 1e3;
  Controller ctl(c, std::nullopt);
  SimConfig sim = simple_config();
  const ServoScene scene = make_scene(sim);
  MatX6 L;
  for (double d : {0.2, 0.01, 1e-4}) {
    const Pose p = look_at(test::centre_at_distance(sim.points, d, 0.5, 0.4), Vec3::Zero());
    const Features f = observe(p, sim.points);
    const double smin = compute_metrics(interaction_matrix(f), scene.s).sigma_min();
    const ControlStep st = ctl.step(scene, p, f, L);
    const double expected = 0.01 * std::clamp(std::pow(0.05 / smin, 2), 1.0, 1e3);
    EXPECT_NEAR(st.av_weight, expected, 1e-12 * expected) << "d = " << d;
  }
}

TEST(ServoSimulate, DepthErrorsAndImageNoiseStillConverge) {
  // IBVS with L at current features tolerates depth errors (Chaumette & Hutchinson 2006): a 30 % bias and
  // 5 % noise on Z still reach the threshold; image noise (σ = 1e-5) sets the error floor near σ.
  SimConfig sim = simple_config();
  sim.convergence_threshold = 1e-4;
  sim.noise.depth_bias = 0.3;
  sim.noise.depth_sigma = 0.05;
  sim.noise.image_sigma = 1e-5;
  const Pose start = look_at(Vec3(0.27, 0.02, 0.55), Vec3(0.01, 0, 0));
  const Summary s = simulate(sim, start).summary;
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.final_position_error, 1e-2);
}

// Beyond the paper, same start and goal (measured values in docs/performance.md).
TEST(ServoPaper, AdaptiveWeightAvoidsWithATenTimesLowerBaseWeight) {
  const Summary s = run("eq19_adaptive");
  EXPECT_EQ(s.crossings, 0);
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_GT(s.min_abs_distance, 0.02);  // measured 0.045
}

TEST(ServoPaper, AdaptiveWeightDoesNotRescueTheTraceTask) {
  const Summary s = run("eq19_adaptive_trace");
  EXPECT_EQ(s.crossings, 2);
  EXPECT_GT(s.peak_v_classical, 50.0);  // measured 186
}

TEST(ServoPaper, LambdaMinInequalityAvoidsDespiteTheHeavyPositionTask) {
  // The same weights as eq19_no_av (position weight 100), plus λ_min(F) ≥ 1e-4 as a QP inequality.
  const Summary no_av = run("eq19_no_av");
  const Summary s = run("eq19_lambda_min_inequality");
  EXPECT_EQ(s.crossings, 0);
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_EQ(s.infeasible_steps, 0);
  EXPECT_EQ(s.failed_steps, 0);
  EXPECT_GT(no_av.peak_v_classical / s.peak_v_classical, 8.0);  // measured 88.5 / 4.96 ≈ 18
}

// The caller's cancel token (vsing/core/cancel.h) is polled at every step: set from another thread 100 ms
// into a run of 10⁶ steps at dt = 1e-3 (tens of seconds, the log off), the run stops with Cancelled; a token
// set before the run stops it before the first step.
TEST(ServoSimulate, ACancelTokenStopsTheRun) {
  SimConfig sim = experiment("eq19").sim;
  sim.dt = 1e-3;
  sim.duration = 1000.0;
  sim.stop_at_convergence = false;
  sim.log_stride = 0;
  const Pose start = experiment("eq19").w_T_start;
  CancelToken token;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    token.request();
  });
  {
    const CancelScope scope(&token);
    EXPECT_THROW(simulate(sim, start), Cancelled);  // a run that ignored the token would return, after seconds
  }
  stopper.join();
  const CancelScope scope(&token);  // already set: not one step
  EXPECT_THROW(simulate(sim, start), Cancelled);
}

TEST(ServoSimulate, FourPointRunIsMeasuredAgainstItsIsolatedCentres) {
  // A regular tetrahedron of half-edge 0.1 (vertices ±0.1 with an even number of minus signs): by the hand
  // derivation of tests/singular/test_singular_set.cpp (RegularTetrahedronHasSixCentresOnTheAxes, scaled by
  // 0.1) its singular centres are the six points (±0.2, 0, 0), (0, ±0.2, 0), (0, 0, ±0.2).
  SimConfig sim;
  sim.points = {Vec3(0.1, 0.1, 0.1), Vec3(0.1, -0.1, -0.1), Vec3(-0.1, 0.1, -0.1), Vec3(-0.1, -0.1, 0.1)};
  sim.s = VecX::Ones(8);
  sim.w_T_desired = look_at(Vec3(0.1, 0.05, 0.8), Vec3::Zero());
  sim.controller.kind = ControllerKind::Classical;
  sim.controller.visual.gain = 1.0;
  sim.duration = 15;  // e falls as exp(−t): from ~0.5 to 1e-5 in ~11 s
  sim.convergence_threshold = 1e-5;
  const Pose start = look_at(Vec3(0.35, -0.1, 0.6), Vec3::Zero());
  const SimResult r = simulate(sim, start);
  const Summary& s = r.summary;
  ASSERT_EQ(s.singular_kind, SingularLocus::Kind::Points);
  EXPECT_TRUE(s.converged);
  EXPECT_TRUE(s.at_desired_pose);
  std::vector<Vec3> centres;
  for (int a = 0; a < 3; ++a)
    for (const double sg : {-0.2, 0.2}) centres.push_back(Vec3::Unit(a) * sg);
  double steps_min = std::numeric_limits<double>::infinity(), longest = 0, ratio_min = steps_min;
  for (std::size_t k = 0; k < r.trajectory.steps.size(); ++k) {
    const StepRecord& st = r.trajectory.steps[k];
    for (const Vec3& c : centres) steps_min = std::min(steps_min, (st.w_T_c.w_c - c).norm());
    if (k > 0) longest = std::max(longest, (st.w_T_c.w_c - r.trajectory.steps[k - 1].w_T_c.w_c).norm());
    // σ_min/σ_max from an SVD of L at the logged features (every step is logged: log_stride 1).
    const Eigen::JacobiSVD<MatX6> svd(interaction_matrix(observe(st.w_T_c, sim.points)));
    ratio_min = std::min(ratio_min, svd.singularValues()(5) / svd.singularValues()(0));
  }
  // The segments' closest approach is at most the steps' and at least it minus the longest step.
  EXPECT_LE(s.min_singular_distance, steps_min + 1e-15);
  EXPECT_GE(s.min_singular_distance, steps_min - longest);
  EXPECT_NEAR(s.min_sigma_ratio, ratio_min, 1e-12);
  EXPECT_EQ(s.avoids_singular_set(), s.min_singular_distance > sim.near_miss_radius);
  EXPECT_TRUE(std::isnan(s.min_abs_distance));
}

TEST(ServoSimulate, NearMissRadiusMustBePositive) {
  SimConfig sim = simple_config();
  sim.near_miss_radius = 0;
  try {
    sim.check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("near_miss_radius"), std::string::npos) << e.what();
  }
}
