// Bindings of vsing/temporal: the single-image versus temporal uncertainty of one trajectory, as the columns
// of temporal.csv and the numbers of temporal_summary.json.
#include "common.h"
#include "vsing/temporal/report.h"
#include "vsing/temporal/report_json.h"

namespace vsing::py {
namespace {

using namespace vsing::temporal;

py::dict run_temporal(const py::object& t_obj, const py::object& poses_obj, const py::object& points_obj, const std::string& prior,
                      double q, double q_rot, double sigma, int window, int monte_carlo, std::uint64_t seed, double exclusion) {
  const Points3 pts = points_arg(points_obj);
  if (pts.size() != 3) throw ArgumentError("points: the temporal analysis needs exactly three points, got " + std::to_string(pts.size()));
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
  TemporalOptions opt;
  try {
    opt.prior.kind = parse_motion_prior(prior);
  } catch (const Error& e) {
    throw ArgumentError(std::string("prior: ") + e.what());
  }
  if (!(q > 0)) throw ArgumentError("process_noise: expected a number > 0");
  opt.prior.q_trans = q;
  opt.prior.q_rot = q_rot > 0 ? q_rot : q;
  if (window < 1) throw ArgumentError("window: expected an integer >= 1");
  if (monte_carlo < 0) throw ArgumentError("monte_carlo: expected an integer >= 0");
  if (!(sigma > 0) || !std::isfinite(sigma)) throw ArgumentError("sigma: expected a finite number > 0");
  opt.window = window, opt.monte_carlo = monte_carlo, opt.seed = seed;
  // The context as `vsing temporal --points P --sigma S` makes it.
  const Scenario sc = scenario_from_points(pts, "points", 1.0);
  EvalContext ctx = make_eval_context(sc);
  ctx.s = VecX::Constant(2 * static_cast<int>(pts.size()), 1.0 / (sigma * sigma));
  const double excl = exclusion > 0 ? exclusion : 0.1 * ctx.cylinder->radius;
  TemporalResult r;
  {
    py::gil_scoped_release nogil;
    r = analyze_trajectory(traj, ctx, opt);
  }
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
  return out;
}

}  // namespace

void bind_temporal(py::module_& m) {
  m.def("temporal", &run_temporal, py::arg("t"), py::arg("poses"), py::arg("points"), py::arg("prior") = "random_walk",
        py::arg("process_noise") = 1e-4, py::arg("process_noise_rot") = -1.0, py::arg("sigma") = 1.0, py::arg("window") = 10,
        py::arg("monte_carlo") = 0, py::arg("seed") = 1, py::arg("exclusion") = -1.0, "temporal.csv's columns (dict).");
}

}  // namespace vsing::py
