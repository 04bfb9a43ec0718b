// The closed-loop servo simulation.
#include "vsing/servo/simulate.h"

#include <cmath>
#include <algorithm>
#include <random>

#include "vsing/core/cylinder.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"
#include "vsing/servo/p3p.h"

namespace vsing::servo {

namespace {
// The P3P solutions depend only on the points and the desired image: a campaign's runs share them, and the
// 4,000-sample scan costs more than hundreds of control steps. Cached per thread, keyed on the exact inputs
// (so the results are those of a fresh solve).
const std::vector<Pose>& p3p_cached(const Points3& points, const VecX& xy) {
  thread_local bool have = false;
  thread_local Points3 key_points;
  thread_local VecX key_xy;
  thread_local std::vector<Pose> sols;
  const bool same = have && key_points.size() == points.size() && key_xy.size() == xy.size() && key_xy == xy &&
                    std::equal(points.begin(), points.end(), key_points.begin(),
                               [](const Vec3& a, const Vec3& b) { return a == b; });
  if (!same) {
    sols = p3p_solutions(points, xy);
    key_points = points;
    key_xy = xy;
    have = true;
  }
  return sols;
}
}  // namespace

void SimConfig::validate() const {
  if (points.size() < 3) throw Error("the servo needs at least three object points");
  if (static_cast<int>(points.size()) * 2 > kMaxTaskRows) throw Error("the servo takes at most 16 points");
  if (s.size() != 2 * static_cast<int>(points.size())) throw Error("S's diagonal must have 2n entries");
  if (!(dt > 0) || !std::isfinite(dt)) throw Error("dt must be > 0, found " + std::to_string(dt));
  if (!(duration > 0) || !std::isfinite(duration)) throw Error("duration must be > 0, found " + std::to_string(duration));
  if (duration / dt > 1e7) throw Error("duration / dt exceeds 1e7 steps");
  if (!(convergence_threshold > 0)) throw Error("convergence_threshold must be > 0");
  if (log_stride < 0) throw Error("log_stride must be >= 0, found " + std::to_string(log_stride));
  if (noise.image_sigma < 0 || noise.depth_sigma < 0 || !(noise.depth_bias > -1))
    throw Error("noise: image_sigma and depth_sigma must be >= 0 and depth_bias > -1");
  controller.validate();
}

ServoScene make_scene(const SimConfig& cfg) {
  ServoScene sc;
  sc.points = cfg.points;
  sc.s = cfg.s;
  sc.w_T_desired = cfg.w_T_desired;
  sc.desired = observe(cfg.w_T_desired, cfg.points);  // throws BehindCameraError
  return sc;
}

SimResult simulate(const SimConfig& cfg, const Pose& w_T_start) {
  cfg.validate();
  const ServoScene scene = make_scene(cfg);
  Controller ctl(cfg.controller, cfg.camera);
  const int n = static_cast<int>(cfg.points.size());
  std::optional<Cylinder> cyl;
  if (n == 3) cyl = singularity_cylinder(cfg.points);
  std::mt19937_64 rng(cfg.noise.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double classical_gain = cfg.classical_gain >= 0 ? cfg.classical_gain : cfg.controller.vs_gain;

  SimResult res;
  Trajectory& tr = res.trajectory;
  Summary& sm = res.summary;
  Pose T = w_T_start;
  (void)observe(T, cfg.points);  // BehindCameraError for a bad start
  const long max_steps = static_cast<long>(std::ceil(cfg.duration / cfg.dt - 1e-9));
  std::vector<char> inside(n, 1);
  MatX6 L_meas, L(2 * n, 6);
  Features f, fm;
  // One record reused every step (its vectors keep their storage); copied into the log at the stride.
  StepRecord rec;
  bool have_prev = false, last_logged = false;
  double prev_t = 0, prev_d = 0;
  sm.min_abs_distance = std::numeric_limits<double>::infinity();
  sm.min_sigma_min = std::numeric_limits<double>::infinity();
  for (long k = 0; k <= max_steps; ++k) {
    const double t = k * cfg.dt;
    if (!try_observe(T, cfg.points, f)) {
      sm.behind_camera = true;
      tr.events.push_back({t, "behind_camera", "a point went behind the camera: run stopped"});
      break;
    }
    rec.t = t;
    rec.w_T_c = T;
    rec.xy = f.xy;
    rec.e = f.xy - scene.desired.xy;
    rec.e_norm = rec.e.norm();
    rec.e_max = rec.e.cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i) L.middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
    const Metrics mt = compute_metrics(L, scene.s);
    rec.sigma_min = mt.sigma_min();
    rec.det_L = mt.det_L;
    rec.trace_F = mt.trace_F;
    rec.det_F = mt.det_F;
    rec.lambda_min_F = mt.lambda_min_F;
    rec.cyl_distance = cyl ? cyl->signed_distance(T.w_c) : std::numeric_limits<double>::quiet_NaN();
    rec.v_classical = classical_velocity(L, rec.e, classical_gain);
    if (cfg.camera) {
      for (int i = 0; i < n; ++i) {
        const bool in = cfg.camera->contains(f.xy[2 * i], f.xy[2 * i + 1]);
        if (in != static_cast<bool>(inside[i])) {
          tr.events.push_back({t, in ? "entered_fov" : "left_fov", "point " + std::to_string(i + 1)});
          if (!in) ++sm.fov_exits;
          inside[i] = in;
        }
      }
    }
    // Converged = below the threshold at the end; convergence_time = when it last went below.
    const bool converged_now = rec.e_max < cfg.convergence_threshold;
    if (converged_now && !sm.converged) {
      sm.converged = true;
      sm.convergence_time = t;
      tr.events.push_back({t, "converged", "max |e| < " + std::to_string(cfg.convergence_threshold)});
    } else if (!converged_now && sm.converged) {
      sm.converged = false;
      sm.convergence_time = -1;
      tr.events.push_back({t, "left_convergence", "max |e| >= " + std::to_string(cfg.convergence_threshold)});
    }
    // Measurement: noisy image points, estimated depths.
    fm = f;
    if (cfg.noise.image_sigma > 0)
      for (int i = 0; i < 2 * n; ++i) fm.xy[i] += cfg.noise.image_sigma * gauss(rng);
    if (cfg.noise.depth_bias != 0 || cfg.noise.depth_sigma > 0)
      for (int i = 0; i < n; ++i)
        fm.Z[i] *= std::max(1e-3, 1.0 + cfg.noise.depth_bias + cfg.noise.depth_sigma * gauss(rng));
    const ControlStep st = ctl.step(scene, T, fm, L_meas);
    rec.v = st.v;
    rec.av_metric = st.av_metric;
    rec.av_weight = st.av_weight;
    rec.solve_status = static_cast<int>(st.solve.status);
    sm.infeasible_steps += st.solve.status == SolveStatus::Infeasible;
    sm.failed_steps += st.solve.status == SolveStatus::Failed;
    sm.av_degenerate_steps += st.av_degenerate;
    const bool finite = rec.v.allFinite() && rec.v_classical.allFinite() && rec.xy.allFinite() &&
                        std::isfinite(rec.sigma_min) && std::isfinite(rec.trace_F) && std::isfinite(rec.det_F) &&
                        std::isfinite(rec.lambda_min_F) && (!cyl || std::isfinite(rec.cyl_distance)) &&
                        (!cfg.controller.active_vision || cfg.controller.kind == ControllerKind::Classical ||
                         std::isfinite(rec.av_metric));
    if (!finite && !sm.nonfinite) {
      sm.nonfinite = true;
      tr.events.push_back({t, "nonfinite", "a logged quantity is not finite"});
    }
    if (!rec.v.allFinite()) rec.v.setZero();
    sm.min_abs_distance = std::min(sm.min_abs_distance, std::abs(rec.cyl_distance));
    sm.min_sigma_min = std::min(sm.min_sigma_min, rec.sigma_min);
    sm.peak_v_classical = std::max(sm.peak_v_classical, rec.v_classical.norm());
    sm.peak_v = std::max(sm.peak_v, rec.v.norm());
    if (cyl && have_prev) {
      const double d0 = prev_d, d1 = rec.cyl_distance;
      if ((d0 < 0 && d1 >= 0) || (d0 >= 0 && d1 < 0)) {
        const double tc = prev_t + cfg.dt * d0 / (d0 - d1);
        ++sm.crossings;
        sm.crossing_times.push_back(tc);
        tr.events.push_back({tc, "cylinder_crossing", d0 < 0 ? "inside -> outside" : "outside -> inside"});
      }
    }
    have_prev = true;
    prev_t = rec.t;
    prev_d = rec.cyl_distance;
    ++sm.steps;
    last_logged = cfg.log_stride > 0 && k % cfg.log_stride == 0;
    if (last_logged) tr.steps.push_back(rec);
    if (converged_now && cfg.stop_at_convergence) break;
    if (k < max_steps) T = T.moved(st.v, cfg.dt);
  }
  if (sm.steps > 0) {
    if (!last_logged) tr.steps.push_back(rec);
    sm.final_error = rec.e_norm;
    sm.final_error_max = rec.e_max;
    sm.final_pose = rec.w_T_c;
  } else {
    sm.final_pose = T;
  }
  if (!std::isfinite(sm.min_abs_distance)) sm.min_abs_distance = 0;
  if (!std::isfinite(sm.min_sigma_min)) sm.min_sigma_min = 0;
  sm.final_position_error = (sm.final_pose.w_c - cfg.w_T_desired.w_c).norm();
  if (n == 3) {
    const std::vector<Pose>& sols = p3p_cached(cfg.points, scene.desired.xy);
    sm.p3p_solutions = static_cast<int>(sols.size());
    auto nearest = [&](const Vec3& c) {
      int best = -1;
      double bd = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < sols.size(); ++i) {
        const double d = (sols[i].w_c - c).norm();
        if (d < bd) {
          bd = d;
          best = static_cast<int>(i);
        }
      }
      return best;
    };
    sm.desired_solution = nearest(cfg.w_T_desired.w_c);
    sm.final_solution = nearest(sm.final_pose.w_c);
    sm.at_desired_pose = sm.converged && sm.final_solution >= 0 && sm.final_solution == sm.desired_solution;
  }
  return res;
}

}  // namespace vsing::servo
