// Bindings of vsing/temporal: the single-image versus temporal uncertainty of one trajectory, as the columns
// of temporal.csv and the numbers of temporal_summary.json.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "common.h"
#include "vsing/config/schema_json.h"
#include "vsing/core/noise_range.h"
#include "vsing/core/format_number.h"
#include "vsing/io/input_error.h"
#include "vsing/temporal/options.h"
#include "vsing/temporal/report.h"
#include "vsing/temporal/report_json.h"
#include "vsing/temporal/smoother.h"
#include "vsing/temporal/trajectory.h"

namespace vsing::py {
namespace {

using namespace vsing::temporal;

// The scene: a Scenario (its points, noise and `temporal:` section) or three points (no section), as
// `vsing temporal SCENARIO` and `vsing temporal --points P` load it.
std::shared_ptr<Scenario> scene_arg(const py::object& scene, bool& from_points) {
  from_points = !py::isinstance<Scenario>(scene);
  auto sc = from_points ? std::make_shared<Scenario>(scenario_from_points(points_arg(scene), "points", 1.0))
                        : scene.cast<std::shared_ptr<Scenario>>();
  if (sc->points.size() != 3)
    throw ArgumentError("points: the temporal analysis needs exactly three points, got " + std::to_string(sc->points.size()));
  return sc;
}

// The section's options and trajectories: the `options` dict when given (parsed as a `temporal:` section,
// errors at "temporal.<key>"), else the scenario's section, else the defaults.
TemporalSection section_arg(const Scenario& sc, bool from_points, const py::object& options) {
  if (!options.is_none()) return parse_temporal_section(section_from_dict(options, "temporal"));
  if (!from_points)
    if (auto sec = sc.section("temporal")) return parse_temporal_section(*sec);
  return {};
}

Trajectory trajectory_arg(const py::object& t_obj, const py::object& poses_obj) {
  const Array t = as_array(t_obj, "t");
  const PoseArray poses = poses_arg(poses_obj, "poses");
  if (t.ndim() != 1 || poses.single || static_cast<std::size_t>(t.shape(0)) != poses.size)
    throw ArgumentError("t: expected times of shape (N,) matching poses (N, 7) or (N, 4, 4)");
  if (poses.size < 2) throw ArgumentError("poses: expected at least 2 poses");
  require_finite(t, "t");
  Trajectory traj;
  for (std::size_t k = 0; k < poses.size; ++k) {
    if (k > 0 && !(t.at(k) > t.at(k - 1)))
      throw ArgumentError("t[" + std::to_string(k) + "]: expected strictly increasing times");
    traj.t.push_back(t.at(k));
    traj.w_T_c.push_back(poses.at(k, "poses"));
  }
  return traj;
}

py::dict trajectory_dict(const Trajectory& tr) {
  const auto N = static_cast<py::ssize_t>(tr.size());
  py::array_t<double> t(N), poses({N, py::ssize_t(7)});
  for (py::ssize_t k = 0; k < N; ++k) t.mutable_at(k) = tr.t[k], pose_row(tr.w_T_c[k], poses.mutable_data() + 7 * k);
  py::dict d;
  d["t"] = t, d["pose"] = poses;
  return d;
}

// The generated trajectories of the section (its list, else the stage's "crossing" and "around").
std::vector<NamedTrajectory> generated_specs(const TemporalSection& ts) {
  return ts.trajectories.empty() ? TemporalSection::default_trajectories() : ts.trajectories;
}

Trajectory generate(const NamedTrajectory& nt, const Scenario& sc) {
  return generate_trajectory(nt.spec, sc.cylinder(), sc.points[0], sc.centroid());
}

py::dict generated(const py::object& scene, const py::object& options) {
  bool from_points = false;
  const auto sc = scene_arg(scene, from_points);
  const TemporalSection ts = section_arg(*sc, from_points, options);
  py::dict out;
  for (const auto& nt : generated_specs(ts)) out[py::str(nt.name)] = trajectory_dict(generate(nt, *sc));
  return out;
}

// The trajectory: a generated one by name (its poses as generated, as `vsing run` analyses them), or (t, poses).
Trajectory trajectory_arg(const py::object& t_obj, const py::object& poses_obj, const TemporalSection& ts, const Scenario& sc) {
  if (!py::isinstance<py::str>(t_obj) || !poses_obj.is_none()) return trajectory_arg(t_obj, poses_obj);
  const std::string name = t_obj.cast<std::string>();
  std::string known;
  for (const auto& nt : generated_specs(ts)) {
    if (nt.name == name) return generate(nt, sc);
    known += (known.empty() ? "" : ", ") + nt.name;
  }
  throw ArgumentError("trajectory: no generated trajectory named '" + name + "' (the section has: " + known + ")");
}

// An override of one option (None: not given), checked by TemporalOptions::check under its own name.
template <class T>
bool given(const py::object& o, T& into, const char* name) {
  if (o.is_none()) return false;
  try {
    into = o.cast<T>();
  } catch (const py::cast_error&) {
    throw ArgumentError(std::string(name) + (std::is_integral_v<T> ? std::is_signed_v<T> ? ": expected an integer" : ": expected an integer >= 0"
                                                                 : ": expected a number") +
                        ", got " + std::string(py::str(py::repr(o))));
  }
  return true;
}

py::dict run_temporal(const py::object& t_obj, const py::object& poses_obj, const py::object& scene, const py::object& options,
                      const py::object& prior, const py::object& q_obj, const py::object& q_rot_obj, const py::object& sigma_obj,
                      const py::object& window_obj, const py::object& mc_obj, const py::object& seed_obj,
                      const py::object& exclusion_obj) {
  bool from_points = false;
  const auto sc = scene_arg(scene, from_points);
  const TemporalSection ts = section_arg(*sc, from_points, options);
  const Trajectory traj = trajectory_arg(t_obj, poses_obj, ts, *sc);
  // The section's values, then the arguments given, as `vsing temporal`'s flags override the section.
  TemporalOptions opt = ts.options;
  if (!prior.is_none()) {
    try {
      opt.prior.kind = parse_motion_prior(py::str(prior));
    } catch (const Error& e) {
      throw ArgumentError(std::string("prior: ") + e.what());
    }
  }
  double q = 0, q_rot = 0, sigma = 0, exclusion = 0;
  long window = 0, mc = 0;
  std::uint64_t seed = 0;
  const bool has_q = given(q_obj, q, "process_noise");
  if (has_q) opt.prior.q_trans = q;
  if (given(q_rot_obj, q_rot, "process_noise_rot")) opt.prior.q_rot = q_rot;
  else if (has_q) opt.prior.q_rot = q;
  auto as_int = [](long v, const char* name) {
    if (v > std::numeric_limits<int>::max()) throw ArgumentError(std::string(name) + ": expected an integer <= 2147483647, got " + std::to_string(v));
    if (v < std::numeric_limits<int>::min()) v = std::numeric_limits<int>::min();  // still below 1: check() names it
    return static_cast<int>(v);
  };
  if (given(window_obj, window, "window")) opt.window = as_int(window, "window");
  if (given(mc_obj, mc, "monte_carlo")) opt.monte_carlo = as_int(mc, "monte_carlo");
  if (given(seed_obj, seed, "seed")) opt.seed = seed;
  try {
    opt.check();
    // Every run's error is kept: refused before the first run when that cannot fit (as --monte-carlo).
    check_monte_carlo_memory(opt.monte_carlo, traj.size(), "arguments", "monte_carlo");
  } catch (const InputError& e) {
    throw ArgumentError(e.field() + ": " + e.message());  // the field is the argument's name
  }
  const bool has_sigma = given(sigma_obj, sigma, "sigma");
  if (has_sigma && !noise_sigma_ok(sigma))
    throw ArgumentError(std::string("sigma: ") + kNoiseSigmaExpected + ", got " + format_number(sigma));
  if (given(exclusion_obj, exclusion, "exclusion") && (!(exclusion > 0) || !std::isfinite(exclusion)))
    throw ArgumentError("exclusion: expected a finite number > 0 (metres)");
  // σ: the argument, else the section's, else the scenario's noise (as scene_context in `vsing temporal`).
  const double sigma_in = has_sigma ? sigma : ts.sigma.value_or(-1);
  EvalContext ctx = make_eval_context(*sc);
  if (sigma_in > 0) ctx.s = VecX::Constant(2 * static_cast<int>(sc->points.size()), 1.0 / (sigma_in * sigma_in));
  sigma = sigma_in > 0 ? sigma_in : 1.0 / std::sqrt(ctx.s[0]);
  const double excl = exclusion > 0 ? exclusion : 0.1 * ctx.cylinder()->radius;
  TemporalResult r;
  interruptible([&] {
    try {
      r = analyze_trajectory(traj, ctx, opt);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {  // about the poses given (e.g. too large a rotation between two steps): say so
      throw ArgumentError(std::string("trajectory: ") + e.what());
    }
  });
  const py::ssize_t N = r.N;
  py::dict d;
  py::array_t<long long> step(N);
  py::array_t<double> tt(N), cx(N), cy(N), cz(N), cyl(N);
  py::array_t<bool> observed(N);
  for (py::ssize_t k = 0; k < N; ++k) {
    step.mutable_at(k) = k, tt.mutable_at(k) = r.t[k], cyl.mutable_at(k) = r.cyl_distance[k];
    cx.mutable_at(k) = r.centre[k].x(), cy.mutable_at(k) = r.centre[k].y(), cz.mutable_at(k) = r.centre[k].z();
    observed.mutable_at(k) = r.observed[k] != 0;
  }
  d["step"] = step, d["t"] = tt, d["cx"] = cx, d["cy"] = cy, d["cz"] = cz, d["cyl_distance"] = cyl, d["observed"] = observed;
  const std::vector<std::pair<const char*, const std::vector<CovMetrics>*>> groups = {
      {"single", &r.single}, {"batch", &r.batch}, {"filter", &r.filter}, {"window", &r.window}};
  for (const auto& [g, v] : groups) {
    py::array_t<double> tr(N), de(N), lm(N);
    for (py::ssize_t k = 0; k < N; ++k) tr.mutable_at(k) = (*v)[k].trace, de.mutable_at(k) = (*v)[k].det, lm.mutable_at(k) = (*v)[k].lambda_max;
    d[py::str(std::string(g) + "_trace")] = tr, d[py::str(std::string(g) + "_det")] = de, d[py::str(std::string(g) + "_lambda_max")] = lm;
  }
  if (!r.mc.empty()) {
    py::array_t<double> mt(N), mr(N);
    for (py::ssize_t k = 0; k < N; ++k) mt.mutable_at(k) = r.mc[k].trace, mr.mutable_at(k) = r.mc[k].trace / r.batch[k].trace;
    d["mc_trace"] = mt, d["mc_ratio"] = mr;
  }
  py::list crossings;
  for (int k : r.crossings) crossings.append(k);
  py::dict out;
  out["columns"] = d;
  out["crossings"] = crossings;
  out["summary"] = from_json(temporal::to_json(temporal_summary(r, opt, sigma, excl)));
  nlohmann::json resolved = config::to_json(opt);  // prior, process_noise(_rot), window, monte_carlo, seed
  resolved["sigma"] = sigma;
  resolved["exclusion"] = excl;
  out["options"] = from_json(resolved);
  return out;
}

}  // namespace

void bind_temporal(py::module_& m) {
  m.def("temporal", &run_temporal, py::arg("t"), py::arg("poses"), py::arg("scene"), py::arg("options") = py::none(),
        py::arg("prior") = py::none(), py::arg("process_noise") = py::none(), py::arg("process_noise_rot") = py::none(),
        py::arg("sigma") = py::none(), py::arg("window") = py::none(), py::arg("monte_carlo") = py::none(),
        py::arg("seed") = py::none(), py::arg("exclusion") = py::none(), "temporal.csv's columns (dict).");
  m.def("temporal_trajectories", &generated, py::arg("scene"), py::arg("options") = py::none(),
        "The generated trajectories of a temporal section, by name (dict of {t, pose}).");
}

}  // namespace vsing::py
