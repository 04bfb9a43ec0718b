// Bindings of vsing/servo: a scenario's experiment, or one closed loop from arrays and a controller dict
// (parsed by the `servo` section's controller parser), as per-step arrays and the summary.json numbers.
#include <cmath>
#include <limits>

#include "common.h"
#include "schema_py.h"
#include "vsing/servo/config.h"
#include "vsing/core/format_number.h"
#include "vsing/servo/output_json.h"
#include "vsing/servo/plan_check.h"

namespace vsing::py {
namespace {

using namespace vsing::servo;

py::dict trajectory_dict(const SimResult& r, const SimConfig& cfg) {
  const auto& st = r.trajectory.steps;
  const py::ssize_t K = static_cast<py::ssize_t>(st.size());
  const py::ssize_t n2 = K ? static_cast<py::ssize_t>(st[0].xy.size()) : 2 * static_cast<py::ssize_t>(cfg.points.size());
  py::array_t<double> t(K), pose({K, py::ssize_t(7)}), v({K, py::ssize_t(6)}), vc({K, py::ssize_t(6)}), xy({K, n2}), e({K, n2});
  py::array_t<double> e_norm(K), e_max(K), smin(K), det_L(K), trace_F(K), det_F(K), lmin(K), cyl(K), avm(K), avw(K), sd(K);
  py::array_t<int> status(K);
  for (py::ssize_t k = 0; k < K; ++k) {
    const StepRecord& s = st[static_cast<std::size_t>(k)];
    t.mutable_at(k) = s.t;
    pose_row(s.w_T_c, pose.mutable_data() + 7 * k);
    for (int i = 0; i < 6; ++i) v.mutable_at(k, i) = s.v[i], vc.mutable_at(k, i) = s.v_classical[i];
    for (py::ssize_t i = 0; i < n2; ++i) xy.mutable_at(k, i) = s.xy[i], e.mutable_at(k, i) = s.e[i];
    e_norm.mutable_at(k) = s.e_norm, e_max.mutable_at(k) = s.e_max, smin.mutable_at(k) = s.sigma_min;
    det_L.mutable_at(k) = s.det_L, trace_F.mutable_at(k) = s.trace_F, det_F.mutable_at(k) = s.det_F;
    lmin.mutable_at(k) = s.lambda_min_F, cyl.mutable_at(k) = s.cyl_distance, avm.mutable_at(k) = s.av_metric;
    avw.mutable_at(k) = s.av_weight, status.mutable_at(k) = static_cast<int>(s.solve_status);
    sd.mutable_at(k) = std::isfinite(s.singular_distance) ? s.singular_distance : std::numeric_limits<double>::quiet_NaN();
  }
  py::dict d;
  d["t"] = t, d["pose"] = pose, d["v"] = v, d["v_classical"] = vc, d["x"] = xy, d["e"] = e, d["e_norm"] = e_norm;
  d["e_max"] = e_max, d["sigma_min"] = smin, d["det_L"] = det_L, d["trace_F"] = trace_F, d["det_F"] = det_F;
  d["lambda_min_F"] = lmin, d["cyl_distance"] = cyl, d["av_metric"] = avm, d["av_weight"] = avw, d["solve_status"] = status;
  d["singular_distance"] = sd;
  d["summary"] = from_json(summary_json(r.summary));
  d["events"] = from_json(events_json(r.trajectory));
  d["controller"] = from_json(controller_json(cfg.controller));
  return d;
}

SimResult run(const SimConfig& cfg, const Pose& start, const std::string& where) {
  SimResult r;
  try {
    interruptible([&] { r = simulate(cfg, start); });
  } catch (const BehindCameraError& e) {
    throw ArgumentError(where + ": " + e.what());
  }
  return r;
}

py::dict servo_experiment(const std::shared_ptr<Scenario>& sc, const py::object& experiment_obj) {
  const std::string experiment = str_arg(experiment_obj, "experiment");
  const ServoPlan plan = parse_servo_plan(*sc);
  if (plan.experiments.empty()) throw InputError(sc->file.string(), 0, "servo", "the scenario has no servo section with experiments");
  std::string known;
  for (const auto& ex : plan.experiments) {
    if (ex.name == experiment) {
      check_experiment(ex, *sc);  // the checks of `vsing servo` before it runs: the same InputError
      py::dict d = trajectory_dict(run(ex.sim, ex.w_T_start, "start"), ex.sim);
      d["experiment"] = ex.name;
      return d;
    }
    known += (known.empty() ? "" : ", ") + ex.name;
  }
  throw ArgumentError("experiment: no experiment named '" + experiment + "' in the scenario (experiments: " + known + ")");
}

py::list experiment_names(const std::shared_ptr<Scenario>& sc) {
  py::list l;
  for (const auto& ex : parse_servo_plan(*sc).experiments) l.append(ex.name);
  return l;
}

// The simulation keywords are the scenario's simulation keys (SimConfig::schema: dt, duration, ..., noise),
// read with the module's argument errors; `sigma` is the scenario's image noise (S), not a simulation key.
py::dict simulate_arrays(const py::object& points, const py::object& start, const py::object& desired, const py::object& controller,
                         const py::object& sigma_obj, const py::kwargs& sim) {
  const Points3 pts = points_arg(points);
  const Pose w_T_start = pose_arg(start, "start"), w_T_desired = pose_arg(desired, "desired");
  const double sigma = positive_arg(sigma_obj, "sigma", " (image noise, normalized units)");
  SimConfig cfg;
  read_kwargs(sim, cfg);
  const double dt = cfg.dt, duration = cfg.duration;
  // The simulator's own limit, named after the arguments (it would say "duration / dt exceeds 1e7 steps").
  if (duration / dt > 1e7) throw ArgumentError("duration: " + format_number(duration) + " s at dt = " + format_number(dt) +
                                               " s is more than 1e7 steps, expected duration / dt <= 1e7");
  // Every step is logged and returned: the records and the arrays made of them (2 × 2n image numbers, 38 others
  // per step), refused up front when they cannot fit, as vsing.evaluate's results are.
  const double steps = std::ceil(duration / dt) + 1, n2 = 2.0 * static_cast<double>(pts.size());
  check_call_memory("duration", steps * (static_cast<double>(sizeof(StepRecord)) + 8.0 * (4.0 * n2 + 38.0)),
                    format_number(steps) + " logged steps of " + std::to_string(pts.size()) + " points");
  const Scenario sc = scenario_from_points(pts, "python", sigma);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!(w_T_desired.to_camera(pts[i]).z() > 1e-9))
      throw ArgumentError("desired: point " + std::to_string(i + 1) + " is behind the camera");
  }
  cfg.points = pts;
  cfg.s = sc.noise.information_diagonal();
  cfg.w_T_desired = w_T_desired;
  cfg.controller = parse_controller(section_from_dict(controller, "controller"), sc, w_T_desired.w_c);
  cfg.controller.name = "python";
  cfg.check();
  return trajectory_dict(run(cfg, w_T_start, "start"), cfg);
}

}  // namespace

void bind_servo(py::module_& m) {
  m.def("servo", &servo_experiment, py::arg("scenario"), py::arg("experiment"), "One experiment of the scenario's servo section.");
  m.def("experiment_names", &experiment_names, py::arg("scenario"));
  m.def("simulate", &simulate_arrays, py::arg("points"), py::arg("start"), py::arg("desired"), py::arg("controller"),
        py::arg("sigma") = 1.0, "One closed loop from arrays and a controller mapping; keywords: the simulation keys.");
  m.def("simulation_keys", [] { return fields_list<SimConfig>(); },
        "The simulation keywords of simulate() (the scenario's servo keys): key, type, default, allowed, unit, doc.");
}

}  // namespace vsing::py
