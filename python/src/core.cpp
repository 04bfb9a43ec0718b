// Bindings of vsing/core: evaluate (the `vsing eval` table over many poses), L, F, metric gradients and the
// analytic singularity cylinder.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>
#include <optional>

#include "common.h"
#include "schema_py.h"
#include "vsing/core/cancel.h"
#include "vsing/core/evaluate.h"
#include "vsing/core/fisher.h"
#include "vsing/core/format_number.h"
#include "vsing/core/noise_range.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metric_gradient.h"
#include "vsing/core/p3p.h"
#include "vsing/core/projection.h"

namespace vsing::py {
namespace {

double sigma_arg(const py::handle& sigma) {
  const double s = positive_arg(sigma, "sigma", " (image noise, normalized units)");
  if (!noise_sigma_ok(s)) throw ArgumentError(std::string("sigma: ") + kNoiseSigmaExpected + ", got " + format_number(s));
  return s;
}

template <class T>
py::array_t<T> empty(std::vector<py::ssize_t> shape) {
  return py::array_t<T>(shape);
}

// An output array of `vsing.evaluate`: a new one (numpy's allocation, not zero-filled: every element is
// written once below), or the array `name` of `out` (an earlier result's arrays, reused: no allocation and no
// first touch of fresh pages, which costs as much as a fifth of the evaluation at 10⁶ poses).
template <class T>
py::array_t<T> output(const py::object& out, const char* name, const std::vector<py::ssize_t>& shape, const char* dtype) {
  if (out.is_none()) return py::array_t<T>(shape);
  const py::dict d = out.cast<py::dict>();
  auto expected = [&] {
    std::string s = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + (shape.size() == 1 ? ",)" : ")");
  };
  const std::string where = std::string("out.") + name;
  if (!d.contains(name)) throw ArgumentError(where + ": missing, expected an Evaluation of an earlier call");
  const py::object o = d[name];
  py::array a = py::array::ensure(o);
  if (!a || !py::isinstance<py::array_t<T>>(o) || a.dtype().kind() != py::dtype::of<T>().kind() ||
      a.itemsize() != static_cast<py::ssize_t>(sizeof(T)))
    throw ArgumentError(where + ": expected a numpy array of dtype " + dtype);
  bool same = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t i = 0; same && i < shape.size(); ++i) same = a.shape(static_cast<py::ssize_t>(i)) == shape[i];
  if (!same) throw ArgumentError(where + ": has another shape than this call's result, expected " + expected() +
                                 " (an Evaluation of as many poses and points)");
  if (!(a.flags() & py::array::c_style) || !a.writeable())
    throw ArgumentError(where + ": expected a writeable C-contiguous array");
  return py::reinterpret_borrow<py::array_t<T>>(o);
}

py::dict evaluate_ctx(const EvalContext& ctx, const PoseArray& poses, const py::object& threads_obj, const py::object& out) {
  const int threads = threads_arg(threads_obj);
  if (!out.is_none() && !py::isinstance<py::dict>(out)) throw ArgumentError("out: expected a vsing.Evaluation");
  const py::ssize_t N = static_cast<py::ssize_t>(poses.size), n = static_cast<py::ssize_t>(ctx.points.size());
  // The result's arrays (x, Z, σ, rank and 8 metrics in float64, valid and reason in bytes), refused up front
  // when they cannot fit, as vsing.sweep's samples are; an `out` of an earlier call allocates nothing.
  if (out.is_none())
    check_call_memory("poses", static_cast<double>(N) * (8.0 * static_cast<double>(3 * n + 15) + 2.0),
                      std::to_string(N) + " poses of " + std::to_string(n) + " points, 15 + 3n float64 each");
  auto xy = output<double>(out, "x", {N, 2 * n}, "float64"), Z = output<double>(out, "Z", {N, n}, "float64"),
       sig = output<double>(out, "sigma", {N, 6}, "float64");
  auto rank = output<double>(out, "rank", {N}, "float64");
  auto f = [&](const char* name) { return output<double>(out, name, {N}, "float64"); };
  auto cond = f("cond"), det_L = f("det_L"), trace_F = f("trace_F"), det_F = f("det_F"), logdet_F = f("logdet_F"),
       lmin = f("lambda_min_F"), lmax = f("lambda_max_F"), cyl = f("cyl_distance");
  auto valid = output<bool>(out, "valid", {N}, "bool");
  auto reason = output<std::uint8_t>(out, "reason_code", {N}, "uint8");
  EvalColumns cols{xy.mutable_data(), Z.mutable_data(), sig.mutable_data(), nullptr, cond.mutable_data(),
                   det_L.mutable_data(), trace_F.mutable_data(), det_F.mutable_data(), logdet_F.mutable_data(),
                   lmin.mutable_data(), lmax.mutable_data(), cyl.mutable_data(), valid.mutable_data(),
                   reason.mutable_data()};
  double* rank_out = rank.mutable_data();
  // Blocks of poses, each checked, converted and evaluated by one task into its own rows: the bytes do not
  // depend on the thread count. The first bad pose of the lowest block is reported, whichever task met it.
  constexpr std::size_t kBlock = 2048;
  const std::size_t blocks = (poses.size + kBlock - 1) / kBlock;
  std::vector<std::string> errors(blocks);
  interruptible([&] {
    const CancelToken* cancel = current_cancel_token();
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        std::vector<Pose> local;
        local.reserve(kBlock);
        std::vector<int> rank_block(kBlock);
        const std::string name = "poses";
        for (std::size_t b = r.begin(); b != r.end(); ++b) {
          throw_if_cancelled(cancel);
          const std::size_t lo = b * kBlock, hi = std::min(poses.size, lo + kBlock);
          local.clear();
          try {
            for (std::size_t k = lo; k < hi; ++k) local.push_back(poses.checked_at(k, name));
          } catch (const ArgumentError& e) {
            errors[b] = e.what();
            continue;
          }
          EvalColumns c = cols;
          const auto o2 = static_cast<std::ptrdiff_t>(lo);
          c.xy += o2 * 2 * n, c.Z += o2 * n, c.sigma += o2 * 6;
          c.rank = rank_block.data(), c.valid += o2, c.reason += o2;
          for (double** p : {&c.cond, &c.det_L, &c.trace_F, &c.det_F, &c.logdet_F, &c.lambda_min_F, &c.lambda_max_F, &c.cyl_distance})
            *p += o2;
          evaluate_poses(local.data(), local.size(), ctx, c);
          // The rank as the eval table writes it: NaN where the pose is invalid, like every other metric.
          for (std::size_t k = lo; k < hi; ++k)
            rank_out[k] = c.valid[k - lo] ? static_cast<double>(rank_block[k - lo]) : std::numeric_limits<double>::quiet_NaN();
        }
      });
    });
  }, poses.size < kInterruptibleMinPoses);
  for (const auto& e : errors)
    if (!e.empty()) throw ArgumentError(e);
  py::dict d;
  d["x"] = xy, d["Z"] = Z, d["sigma"] = sig, d["rank"] = rank, d["cond"] = cond, d["det_L"] = det_L;
  d["trace_F"] = trace_F, d["det_F"] = det_F, d["logdet_F"] = logdet_F, d["lambda_min_F"] = lmin;
  d["lambda_max_F"] = lmax, d["cyl_distance"] = cyl, d["valid"] = valid;
  d["reason_code"] = reason;
  d["single"] = poses.single;
  return d;
}

py::dict evaluate(const py::object& points_obj, const py::object& poses_obj, const py::object& sigma_obj,
                  const py::object& rank_rtol_obj, const py::object& threads, const py::object& out) {
  const Points3 pts = points_arg(points_obj);
  const PoseArray poses = poses_arg(poses_obj, "poses", /*check_finite=*/false);  // checked per block, in parallel
  const double sigma = sigma_arg(sigma_obj);
  const double rank_rtol = positive_arg(rank_rtol_obj, "rank_rtol");
  // The context exactly as `vsing eval` makes it.
  Scenario sc = scenario_from_points(pts, "eval", sigma);
  sc.rank_rtol = rank_rtol;
  return evaluate_ctx(make_eval_context(sc), poses, threads, out);
}

py::dict evaluate_scenario(const std::shared_ptr<Scenario>& sc, const py::object& poses_obj, const py::object& threads,
                           const py::object& out) {
  return evaluate_ctx(make_eval_context(*sc), poses_arg(poses_obj, "poses", false), threads, out);
}

Features features_at(const Pose& p, const Points3& pts, const PoseArray& poses, std::size_t k) {
  try {
    return observe(p, pts);
  } catch (const BehindCameraError& e) {
    throw ArgumentError((poses.single ? std::string("pose") : "pose[" + std::to_string(k) + "]") + ": " + e.what());
  }
}

py::array interaction(const py::object& points_obj, const py::object& pose_obj) {
  const Points3 pts = points_arg(points_obj);
  const PoseArray poses = poses_arg(pose_obj, "pose");
  const py::ssize_t n = static_cast<py::ssize_t>(pts.size()), N = static_cast<py::ssize_t>(poses.size);
  check_call_memory("pose", static_cast<double>(N) * static_cast<double>(2 * n * 6) * 8.0,
                    std::to_string(N) + " matrices L of " + std::to_string(2 * n) + " x 6");
  auto out = poses.single ? empty<double>({2 * n, 6}) : empty<double>({N, 2 * n, 6});
  double* o = out.mutable_data();
  interruptible([&] {  // pure C++ below (the errors are C++ exceptions until the GIL is back)
    const CancelToken* cancel = current_cancel_token();
    for (std::size_t k = 0; k < poses.size; ++k) {
      if (k % 1024 == 0) throw_if_cancelled(cancel);
      const MatX6 L = interaction_matrix(features_at(poses.at(k, "pose"), pts, poses, k));
      for (py::ssize_t r = 0; r < 2 * n; ++r)
        for (int c = 0; c < 6; ++c) o[(static_cast<py::ssize_t>(k) * 2 * n + r) * 6 + c] = L(r, c);
    }
  }, poses.size < kInterruptibleMinPoses);
  return std::move(out);
}

py::array fisher(const py::object& points_obj, const py::object& pose_obj, const py::object& sigma_obj) {
  const Points3 pts = points_arg(points_obj);
  const PoseArray poses = poses_arg(pose_obj, "pose");
  const double sigma = sigma_arg(sigma_obj);
  const VecX s = NoiseModel::uniform(static_cast<int>(pts.size()), sigma).information_diagonal();
  check_call_memory("pose", static_cast<double>(poses.size) * 36.0 * 8.0, std::to_string(poses.size) + " matrices F of 6 x 6");
  auto out = poses.single ? empty<double>({6, 6}) : empty<double>({static_cast<py::ssize_t>(poses.size), 6, 6});
  double* o = out.mutable_data();
  interruptible([&] {
    const CancelToken* cancel = current_cancel_token();
    for (std::size_t k = 0; k < poses.size; ++k) {
      if (k % 1024 == 0) throw_if_cancelled(cancel);
      const Mat6 F = fisher_information(interaction_matrix(features_at(poses.at(k, "pose"), pts, poses, k)), s);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) o[k * 36 + r * 6 + c] = F(r, c);
    }
  }, poses.size < kInterruptibleMinPoses);
  return std::move(out);
}

// `metric` names m(F); the other keywords are MetricSpec's keys other than it (softmin_tau), read by its schema.
py::dict gradient(const py::object& points_obj, const py::object& pose_obj, const py::object& metric,
                  const py::object& sigma_obj, const py::kwargs& options) {
  const Points3 pts = points_arg(points_obj);
  const PoseArray poses = poses_arg(pose_obj, "pose");
  const double sigma = sigma_arg(sigma_obj);
  MetricSpec spec;
  try {
    spec.kind = parse_metric(str_arg(metric, "metric"));
  } catch (const Error& e) {
    throw ArgumentError(std::string("metric: ") + e.what());
  }
  read_kwargs(options, spec, {"metric"});
  const VecX s = NoiseModel::uniform(static_cast<int>(pts.size()), sigma).information_diagonal();
  const py::ssize_t n = static_cast<py::ssize_t>(pts.size()), N = static_cast<py::ssize_t>(poses.size);
  auto shape = [&](std::vector<py::ssize_t> tail) {
    if (!poses.single) tail.insert(tail.begin(), N);
    return tail;
  };
  check_call_memory("pose", static_cast<double>(N) * static_cast<double>(13 + 3 * n) * 8.0,
                    std::to_string(N) + " gradients of " + std::to_string(13 + 3 * n) + " numbers");
  auto value = empty<double>(shape({})), image = empty<double>(shape({2 * n})), depth = empty<double>(shape({n})),
       held = empty<double>(shape({6})), full = empty<double>(shape({6}));
  double *pv = value.mutable_data(), *pi = image.mutable_data(), *pd = depth.mutable_data(), *ph = held.mutable_data(),
         *pf = full.mutable_data();
  interruptible([&] {
    const CancelToken* cancel = current_cancel_token();
    for (std::size_t k = 0; k < poses.size; ++k) {
      if (k % 1024 == 0) throw_if_cancelled(cancel);
      const MetricGradient g = metric_gradient(features_at(poses.at(k, "pose"), pts, poses, k), s, spec);
      pv[k] = g.value;
      for (py::ssize_t i = 0; i < 2 * n; ++i) pi[k * 2 * n + i] = g.d_image[i];
      for (py::ssize_t i = 0; i < n; ++i) pd[k * n + i] = g.d_depth[i];
      for (int i = 0; i < 6; ++i) ph[k * 6 + i] = g.d_v_paper[i], pf[k * 6 + i] = g.d_v_full[i];
    }
  }, poses.size < kInterruptibleMinPoses);
  py::dict d;
  d["value"] = poses.single ? py::object(py::float_(value.data()[0])) : py::object(value);
  d["image"] = image, d["depth"] = depth, d["depth_held"] = held, d["full"] = full;
  return d;
}

py::dict cylinder(const py::object& points_obj) {
  const Points3 pts = points_arg(points_obj);
  if (pts.size() != 3) throw ArgumentError("points: the singularity cylinder needs exactly three points, got " + std::to_string(pts.size()));
  const Cylinder c = singularity_cylinder(pts);
  py::dict d;
  auto v3 = [](const Vec3& v) {
    auto a = empty<double>({3});
    for (int i = 0; i < 3; ++i) a.mutable_data()[i] = v[i];
    return a;
  };
  d["centre"] = v3(c.center), d["axis"] = v3(c.axis), d["radius"] = c.radius;
  return d;
}

// vsing.p3p: every real P3P solution of three points and an image (given, or a pose's), as arrays.
py::dict p3p_py(const py::object& points_obj, const py::object& image, const py::object& pose, const py::object& certified_obj) {
  const Points3 pts = points_arg(points_obj);
  if (pts.size() != 3) throw ArgumentError("points: P3P needs exactly three points, got " + std::to_string(pts.size()));
  const bool certified = bool_arg(certified_obj, "certified");
  if (image.is_none() == pose.is_none()) throw ArgumentError("expected exactly one of image= (3, 2) or pose= (7,) / (4, 4)");
  VecX xy(6);
  if (!image.is_none()) {
    const Array a = as_array(image, "image");
    if (!((a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 2) || (a.ndim() == 1 && a.shape(0) == 6)))
      throw ArgumentError("image: expected shape (3, 2) of normalized coordinates x = X/Z, y = Y/Z (or (6,))");
    for (int i = 0; i < 6; ++i) xy[i] = a.data()[i];  // non-finite: p3p's own error (a point at infinity)
  } else {
    Features f;
    if (!try_observe(pose_arg(pose, "pose"), pts, f)) throw ArgumentError("pose: a point is behind the camera (Z <= 0): no image");
    xy = f.xy;
  }
  P3PResult r;
  {
    py::gil_scoped_release release;
    r = certified ? p3p_certified(pts, xy) : p3p_fast(pts, xy);
  }
  const py::ssize_t K = static_cast<py::ssize_t>(r.solutions.size());
  auto poses = empty<double>({K, 7}), depths = empty<double>({K, 3}), v = empty<double>({K}),
       box = empty<double>({K, 2}), residual = empty<double>({K});
  auto mult = empty<std::int64_t>({K});
  auto positive = empty<bool>({K}), shared = empty<bool>({K});
  auto quartic = empty<double>({5});
  for (int i = 0; i < 5; ++i) quartic.mutable_data()[i] = r.quartic[i];
  for (py::ssize_t k = 0; k < K; ++k) {
    const P3PSolution& s = r.solutions[static_cast<std::size_t>(k)];
    pose_row(s.w_T_c, poses.mutable_data() + 7 * k);
    for (int i = 0; i < 3; ++i) depths.mutable_data()[3 * k + i] = s.depths[i];
    v.mutable_data()[k] = s.ratio;
    box.mutable_data()[2 * k] = s.v_lo;
    box.mutable_data()[2 * k + 1] = s.v_hi;
    residual.mutable_data()[k] = s.residual;
    mult.mutable_data()[k] = s.multiplicity;
    positive.mutable_data()[k] = s.positive;
    shared.mutable_data()[k] = s.shared_ratio;
  }
  py::dict d;
  d["certified"] = r.certified, d["degenerate"] = r.degenerate, d["real"] = r.real_count(),
  d["positive_count"] = r.positive_count(), d["quartic"] = quartic;
  d["poses"] = poses, d["depths"] = depths, d["v"] = v, d["v_box"] = box, d["multiplicity"] = mult;
  d["positive"] = positive, d["shared_ratio"] = shared, d["residual"] = residual;
  return d;
}

py::object cylinder_distance(const py::object& centre, const py::object& axis, const py::object& radius, const py::object& centres) {
  const Array c = as_array(centre, "centre"), a = as_array(axis, "axis");
  for (const auto& [v, name] : {std::pair<const Array&, const char*>{c, "centre"}, {a, "axis"}}) {
    if (v.ndim() != 1 || v.shape(0) != 3) throw ArgumentError(std::string(name) + ": expected a vector of shape (3,)");
    require_finite(v, name);
  }
  Cylinder cyl;
  cyl.center = Vec3(c.at(0), c.at(1), c.at(2)), cyl.axis = Vec3(a.at(0), a.at(1), a.at(2));
  if (!(cyl.axis.norm() > 0)) throw ArgumentError("axis: expected a non-zero direction");
  cyl.axis.normalize();
  cyl.radius = real_arg(radius, "radius");
  if (!(cyl.radius >= 0) || !std::isfinite(cyl.radius)) throw ArgumentError("radius: expected a finite number >= 0 (metres)");
  const Array p = as_array(centres, "centres");
  const bool one = p.ndim() == 1;
  if (!(one && p.shape(0) == 3) && !(p.ndim() == 2 && p.shape(1) == 3))
    throw ArgumentError("centres: expected camera centres of shape (M, 3) or (3,)");
  require_finite(p, "centres");
  const py::ssize_t M = one ? 1 : p.shape(0);
  auto out = empty<double>({M});
  for (py::ssize_t k = 0; k < M; ++k) out.mutable_data()[k] = cyl.signed_distance(Vec3(p.data()[3 * k], p.data()[3 * k + 1], p.data()[3 * k + 2]));
  if (one) return py::float_(out.data()[0]);
  return std::move(out);
}

py::array look_at_poses(const py::object& centres, const py::object& target, const py::object& roll_obj) {
  const double roll = real_arg(roll_obj, "roll");
  if (!std::isfinite(roll)) throw ArgumentError("roll: expected a finite angle (radians), got " + format_number(roll));
  const Array p = as_array(centres, "centres"), t = as_array(target, "target");
  if (p.ndim() != 2 || p.shape(1) != 3) throw ArgumentError("centres: expected camera centres of shape (M, 3)");
  if (t.ndim() != 1 || t.shape(0) != 3) throw ArgumentError("target: expected a point of shape (3,)");
  require_finite(p, "centres");
  require_finite(t, "target");
  const Vec3 w_t(t.at(0), t.at(1), t.at(2));
  auto out = empty<double>({p.shape(0), 7});
  for (py::ssize_t k = 0; k < p.shape(0); ++k) {
    const Vec3 c(p.at(k, 0), p.at(k, 1), p.at(k, 2));
    try {
      pose_row(look_at(c, w_t, roll), out.mutable_data() + 7 * k);
    } catch (const Error& e) {
      throw ArgumentError("centres[" + std::to_string(k) + "]: " + e.what());
    }
  }
  return std::move(out);
}

}  // namespace

void bind_core(py::module_& m) {
  m.def("evaluate", &evaluate, py::arg("points"), py::arg("poses"), py::arg("sigma") = 1.0,
        py::arg("rank_rtol") = kDefaultRankRtol, py::arg("threads") = 0, py::arg("out") = py::none(),
        "The columns of `vsing eval` as arrays (dict); see vsing.evaluate.");
  m.def("evaluate_scenario", &evaluate_scenario, py::arg("scenario"), py::arg("poses"), py::arg("threads") = 0,
        py::arg("out") = py::none(),
        "evaluate with a scenario's points, S and tolerances (the eval stage of vsing run).");
  m.def("interaction_matrix", &interaction, py::arg("points"), py::arg("pose"), "Stacked L, (2n, 6) or (N, 2n, 6).");
  m.def("fisher", &fisher, py::arg("points"), py::arg("pose"), py::arg("sigma") = 1.0, "F = Lᵀ S L, (6, 6) or (N, 6, 6).");
  m.def("metric_gradient", &gradient, py::arg("points"), py::arg("pose"), py::arg("metric") = "lambda_min",
        py::arg("sigma") = 1.0, "m(F) and its derivatives (dict); keywords: the metric's options (softmin_tau).");
  m.def("metric_keys", [] { return fields_list<MetricSpec>({"metric"}); },
        "The metric's keywords of metric_gradient(): key, type, default, allowed, unit, doc.");
  m.def("singularity_cylinder", &cylinder, py::arg("points"), "centre, axis, radius of the analytic cylinder (dict).");
  m.def("p3p", &p3p_py, py::arg("points"), py::arg("image") = py::none(), py::arg("pose") = py::none(),
        py::arg("certified") = true, "Every real P3P solution (dict of arrays); see vsing.p3p.");
  m.def("cylinder_distance", &cylinder_distance, py::arg("centre"), py::arg("axis"), py::arg("radius"), py::arg("centres"),
        "Signed distance ρ − r of camera centres to a cylinder.");
  m.def("look_at", &look_at_poses, py::arg("centres"), py::arg("target"), py::arg("roll") = 0.0,
        "(M, 7) look-at poses [cx, cy, cz, qw, qx, qy, qz].");
}

}  // namespace vsing::py
