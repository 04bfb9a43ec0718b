// The closed-loop servo simulation: measure, control, move; events and the summary on every step.
#include "vsing/servo/simulate.h"

#include "vsing/singular/singular_set.h"

#include <cmath>
#include <cstdio>

#include "vsing/config/schema.h"
#include "vsing/core/cancel.h"
#include "vsing/core/format_number.h"

namespace vsing::servo {


std::string steps_text(double steps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", steps);
  return buf;
}

void SimConfig::check() const {
  check_point_count(static_cast<int>(points.size()));
  if (s.size() != 2 * static_cast<int>(points.size())) throw Error("S's diagonal must have 2n entries");
  config::check_bounds(*this);
  if (duration / dt > 1e7)
    throw InputError("", 0, "duration", "duration / dt = " + steps_text(duration / dt) + " steps, expected at most 1e7");
  if (log_stride < 0) throw Error("log_stride must be >= 0, found " + std::to_string(log_stride));
  try {
    controller.check();
  } catch (const InputError& e) {
    throw InputError(e.file(), e.line(), "controller." + e.field(), e.message());
  }
}

ServoScene make_scene(const SimConfig& cfg) {
  ServoScene sc;
  sc.points = cfg.points;
  sc.s = cfg.s;
  sc.w_T_desired = cfg.w_T_desired;
  sc.desired = observe(cfg.w_T_desired, cfg.points);  // throws BehindCameraError
  sc.singular = cfg.singular ? *cfg.singular : singular::singular_locus(cfg.points);
  sc.near_miss_radius = cfg.near_miss_radius;
  return sc;
}

SimResult simulate(const SimConfig& cfg, const Pose& w_T_start) {
  cfg.check();
  const ServoScene scene = make_scene(cfg);
  Controller ctl(cfg.controller, cfg.camera);
  const int n = static_cast<int>(cfg.points.size());
  const bool cyl = scene.singular.kind == SingularLocus::Kind::Cylinder;
  const double classical_gain = cfg.classical_gain ? *cfg.classical_gain : cfg.controller.visual.gain;
  StepReference reference(scene, classical_gain);
  FeatureMeasurement measurement(cfg.noise);
  EventDetector events(n, cfg.camera, cfg.convergence_threshold);
  SummaryBuilder summary(scene.singular, scene.near_miss_radius);

  SimResult res;
  Trajectory& tr = res.trajectory;
  Pose T = w_T_start;
  (void)observe(T, cfg.points);  // BehindCameraError for a bad start
  const long max_steps = static_cast<long>(std::ceil(cfg.duration / cfg.dt - 1e-9));
  MatX6 L_meas;
  Features f, fm;
  // One record reused every step (its vectors keep their storage); copied into the log at the stride.
  StepRecord rec;
  bool last_logged = false, any_step = false, rec_exact = false;
  const bool check_av = cfg.controller.active_vision.enabled && cfg.controller.kind != ControllerKind::Classical;
  const CancelToken* cancel = current_cancel_token();
  for (long k = 0; k <= max_steps; ++k) {
    throw_if_cancelled(cancel);
    const double t = k * cfg.dt;
    if (!try_observe(T, cfg.points, f)) {
      events.behind_camera(t);
      break;
    }
    const bool logged = cfg.log_stride > 0 && k % cfg.log_stride == 0;
    const auto detail = logged ? StepReference::Detail::Full : StepReference::Detail::Summary;
    reference.record(t, T, f, rec, detail, summary.min_sigma_min(), summary.min_sigma_ratio());
    rec_exact = logged;
    events.field_of_view(t, f.xy);
    const bool converged_now = events.convergence(t, rec.e_max);
    measurement.measure(f, fm);
    const ControlStep st = ctl.step(scene, T, fm, L_meas);
    rec.v = st.v;
    rec.av_metric = st.av_metric;
    rec.av_weight = st.av_weight;
    rec.solve_status = st.solve.status;
    // Norms too: a velocity of 1e300 is finite but its norm (v_norm, the pose step) overflows; and the
    // measured features' L (image noise of 1e300 makes it inf, and the solver then returns v = 0).
    const bool finite = std::isfinite(rec.v.squaredNorm()) && std::isfinite(rec.v_classical.squaredNorm()) &&
                        L_meas.allFinite() && rec.xy.allFinite() &&
                        std::isfinite(rec.sigma_min) && std::isfinite(rec.trace_F) && std::isfinite(rec.det_F) &&
                        std::isfinite(rec.lambda_min_F) && (!cyl || std::isfinite(rec.cyl_distance)) &&
                        (!check_av || std::isfinite(rec.av_metric));
    if (!finite) events.nonfinite(t);
    if (!std::isfinite(rec.v.squaredNorm())) rec.v.setZero();
    summary.add(rec, st.solve.status, st.av_degenerate);
    if (cyl) events.cylinder_distance(rec.t, cfg.dt, rec.cyl_distance);
    any_step = true;
    last_logged = logged;
    if (last_logged) tr.steps.push_back(rec);
    if (converged_now && cfg.stop_at_convergence) break;
    if (k < max_steps) T = T.moved(st.v, cfg.dt);
  }
  if (any_step && !last_logged) {
    // The last step is always logged, with every metric: recompute the reference quantities of a step
    // recorded for the summary only (the same numbers a logged step gets; v and the solver's fields stay).
    if (!rec_exact) reference.record(rec.t, rec.w_T_c, observe(rec.w_T_c, cfg.points), rec);
    tr.steps.push_back(rec);
  }
  res.summary = summary.finish(events, any_step ? &rec : nullptr, T, scene);
  tr.events = std::move(events.events());
  return res;
}

}  // namespace vsing::servo
