// Monte Carlo pose estimation against the Cramér–Rao bound.
#include "vsing/validate/pose_check.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "vsing/config/schema_csv.h"
#include "vsing/core/cancel.h"
#include "vsing/core/metrics.h"
#include "vsing/core/projection.h"
#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"
#include "vsing/io/memory_budget.h"
#include "vsing/runtime/thread_count.h"
#include "vsing/servo/simulate.h"
#include "vsing/validate/aggregate.h"
#include "vsing/validate/crb_ratio.h"
#include "vsing/validate/campaign.h"

namespace vsing::validate {

MatX6 pose_residual_jacobian(const Pose& w_T_c, const Points3& w_points) {
  const int n = static_cast<int>(w_points.size());
  MatX6 J(2 * n, 6);
  for (int i = 0; i < n; ++i) {
    const Vec3 cp = w_T_c.to_camera(w_points[static_cast<std::size_t>(i)]);
    if (!(cp.z() > 1e-9)) throw BehindCameraError(i, cp.z());
    const double X = cp.x(), Y = cp.y(), Z = cp.z();
    Eigen::Matrix<double, 2, 3> P;
    P << 1 / Z, 0, -X / (Z * Z), 0, 1 / Z, -Y / (Z * Z);
    // c_p(ξ) = exp(ξ)⁻¹ c_p ≈ c_p − ν − ω × c_p = c_p − ν + [c_p]× ω.
    Eigen::Matrix<double, 3, 6> D;
    D.leftCols<3>() = -Mat3::Identity();
    D.rightCols<3>() = skew(cp);
    J.middleRows(2 * i, 2) = P * D;
  }
  return J;
}

GaussNewtonResult estimate_pose_gn(const Points3& w_points, const VecX& xy_meas, const Pose& w_T_init,
                                   int max_iterations, double tol) {
  GaussNewtonResult g;
  g.w_T_c = w_T_init;
  g.best_w_T_c = w_T_init;
  Features f;
  for (int it = 0; it <= max_iterations; ++it) {
    if (!try_observe(g.w_T_c, w_points, f)) return g;  // a point went behind the camera: not converged
    const VecX r = f.xy - xy_meas;
    g.residual = r.norm();
    if (!std::isfinite(g.residual)) return g;
    if (g.residual < g.best_residual) g.best_residual = g.residual, g.best_w_T_c = g.w_T_c;
    if (r.cwiseAbs().maxCoeff() < tol) {
      g.converged = true;
      return g;
    }
    if (it == max_iterations) break;
    const MatX6 J = pose_residual_jacobian(g.w_T_c, w_points);
    const Mat6 JtJ = J.transpose() * J;
    const Vec6 step = -JtJ.ldlt().solve(J.transpose() * r);
    if (!step.allFinite()) return g;
    g.w_T_c = g.w_T_c.moved(step, 1.0);
    g.iterations = it + 1;
  }
  return g;
}

PoseCheckPoint pose_check_at(const Points3& w_points, const Pose& w_T_true, std::vector<Pose>& estimates, double sigma,
                             int iterations, std::uint64_t seed, std::uint64_t stream) {
  PoseCheckPoint p;
  const int n = static_cast<int>(w_points.size());
  p.samples = static_cast<int>(estimates.size());
  const Features f = observe(w_T_true, w_points);
  const MatX6 L = pose_residual_jacobian(w_T_true, w_points);
  const Mat6 F = L.transpose() * L / (sigma * sigma);
  Eigen::FullPivLU<Mat6> lu(F);
  const bool regular = lu.isInvertible();
  const Mat6 crb = regular ? Mat6(lu.inverse()) : Mat6::Constant(std::numeric_limits<double>::infinity());
  p.crb_trace = regular ? crb.trace() : std::numeric_limits<double>::infinity();
  p.crb_dims = regular ? effective_dimensions(crb) : 0.0;
  double sum_near = 0, sum_not_converged = 0;
  int not_converged = 0;
  VecX xy(2 * n);
  for (int j = 0; j < p.samples; ++j) {
    for (int m = 0; m < 2 * n; ++m)
      xy[m] = f.xy[m] + sigma * gaussian(seed, stream, static_cast<std::uint64_t>(j), static_cast<std::uint64_t>(m));
    const GaussNewtonResult g = estimate_pose_gn(w_points, xy, estimates[static_cast<std::size_t>(j)], iterations);
    if (!g.converged) {
      // The estimator's output for this image is its best iterate (the iterates near the fold can run off):
      // kept in the "with the non-converged runs" ratio, since leaving it out selects the images whose noise
      // kept a nearby solution.
      ++not_converged;
      sum_not_converged += se3_log(w_T_true.inverse() * g.best_w_T_c).squaredNorm();
      continue;
    }
    const double e2 = se3_log(w_T_true.inverse() * g.w_T_c).squaredNorm();
    estimates[static_cast<std::size_t>(j)] = g.w_T_c;
    ++p.converged;
    // Under efficiency ‖ξ‖² has mean tr(F⁻¹) and P(‖ξ‖² > 25 tr F⁻¹) < 1e-6 (χ²₁ tail at 25, the worst
    // case): such an estimate is a jump to another solution of the image (P3P), not a Gaussian error.
    if (e2 > 25 * p.crb_trace) {
      ++p.other_solution;
      continue;
    }
    sum_near += e2;
  }
  const int near = p.converged - p.other_solution, all = near + not_converged;
  if (near > 0) p.empirical_trace = sum_near / near;
  if (all > 0) p.empirical_trace_all = (sum_near + sum_not_converged) / all;
  if (regular && p.crb_trace > 0) {
    if (near > 0) p.trace_ratio = p.empirical_trace / p.crb_trace;
    if (all > 0) p.trace_ratio_all = p.empirical_trace_all / p.crb_trace;
    p.ci = crb_ratio_interval(p.trace_ratio, near, p.crb_dims, kPoseCheckLevel);
    p.ci_all = crb_ratio_interval(p.trace_ratio_all, all, p.crb_dims, kPoseCheckLevel);
  }
  p.verdict = crb_verdict(p.trace_ratio, p.ci);
  p.verdict_all = crb_verdict(p.trace_ratio_all, p.ci_all);
  return p;
}

std::vector<PoseCheckPoint> pose_check_run(const Campaign& c, int controller, long run) {
  servo::SimConfig sim = c.sim;
  sim.controller = c.controllers.at(static_cast<std::size_t>(controller)).config;
  const Pose start = start_pose(c, run);
  const servo::SimResult res = servo::simulate(sim, start);
  const auto& steps = res.trajectory.steps;
  const PoseCheckSpec& pc = c.pose_check;
  const std::uint64_t task = static_cast<std::uint64_t>(controller) * static_cast<std::uint64_t>(c.count) +
                             static_cast<std::uint64_t>(run);
  const std::uint64_t seed = mix64(c.seed ^ 0x5eedc0ffee123ULL);
  std::vector<Pose> est(static_cast<std::size_t>(pc.samples), start);  // each sample's tracked estimate
  std::vector<PoseCheckPoint> out;
  const CancelToken* cancel = current_cancel_token();
  for (std::size_t k = 0; k < steps.size(); k += static_cast<std::size_t>(pc.stride)) {
    throw_if_cancelled(cancel);
    const auto& st = steps[k];
    PoseCheckPoint p = pose_check_at(c.sim.points, st.w_T_c, est, pc.sigma, pc.iterations, seed, task * 1000003ULL + k);
    p.controller = controller;
    p.run = run;
    p.step = static_cast<int>(k);
    p.t = st.t;
    p.distance = st.singular_distance;
    p.sigma_min = st.sigma_min;
    out.push_back(p);
  }
  return out;
}

void check_pose_check_memory(const Campaign& c) {
  const PoseCheckSpec& pc = c.pose_check;
  if (!pc.enabled || pc.runs == 0) return;
  const double concurrent = static_cast<double>(std::max(1, hardware_threads()));
  const double per_sample = concurrent * static_cast<double>(sizeof(Pose));
  try {
    check_memory(pc.file, "validate.pose_check.samples", per_sample * static_cast<double>(pc.samples),
                 std::to_string(pc.samples) + " tracked poses per checked run x " + std::to_string(static_cast<int>(concurrent)) +
                     " runs checked at once",
                 "samples <= " + std::to_string(static_cast<long long>(std::floor(memory_limit() / per_sample))));
  } catch (const InputError& e) {
    throw InputError(e.file(), pc.samples_line, e.field(), e.message());
  }
}

std::vector<PoseCheckPoint> run_pose_check(const Campaign& c, int threads) {
  std::vector<std::pair<int, long>> jobs;
  if (!c.pose_check.enabled) return {};
  check_pose_check_memory(c);
  for (const auto& name : c.pose_check.controllers)
    for (std::size_t k = 0; k < c.controllers.size(); ++k)
      if (c.controllers[k].name == name)
        for (long r = 0; r < std::min<long>(c.pose_check.runs, c.count); ++r) jobs.emplace_back(static_cast<int>(k), r);
  std::vector<std::vector<PoseCheckPoint>> parts(jobs.size());
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  const CancelToken* cancel = current_cancel_token();  // the caller's, installed in every task
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t i) {
      const CancelScope scope(cancel);
      throw_if_cancelled(cancel);
      parts[i] = pose_check_run(c, jobs[i].first, jobs[i].second);
    });
  });
  std::vector<PoseCheckPoint> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

const config::Choices<CrbVerdict>& verdict_choices() {
  static const config::Choices<CrbVerdict> c{
      {CrbVerdict::Consistent, CrbVerdict::Above, CrbVerdict::Below, CrbVerdict::Undefined},
      [](CrbVerdict v) { return std::string(verdict_token(v)); },
      [](const std::string& s) {
        for (CrbVerdict v : {CrbVerdict::Consistent, CrbVerdict::Above, CrbVerdict::Below, CrbVerdict::Undefined})
          if (s == verdict_token(v)) return v;
        throw Error("unknown verdict '" + s + "', expected consistent, above, below or undefined");
      }};
  return c;
}

std::variant<std::string, long long> pose_check_column(const Campaign& c, const PoseCheckPoint& p, const std::string& key) {
  if (key == "controller") return c.controllers.at(static_cast<std::size_t>(p.controller)).name;
  throw Error("no derived pose check column '" + key + "'");
}

std::string pose_check_csv(const Campaign& c, const std::vector<PoseCheckPoint>& pts) {
  std::ostringstream os;
  os << config::csv_header<PoseCheckPoint>() << "\n";
  for (const auto& p : pts) {
    config::write_csv_row(os, p, [&](const std::string& key) { return pose_check_column(c, p, key); });
    os << "\n";
  }
  return os.str();
}

void VerdictCounts::add(CrbVerdict v) {
  switch (v) {
    case CrbVerdict::Consistent: ++consistent; break;
    case CrbVerdict::Above: ++above; break;
    case CrbVerdict::Below: ++below; break;
    case CrbVerdict::Undefined: ++undefined; break;
  }
}

PoseCheckSummary pose_check_summary(const std::vector<PoseCheckPoint>& pts) {
  struct Band {
    const char* name;
    double lo, hi;
  };
  const Band bands[] = {{"|d| < 0.01", 0, 0.01}, {"0.01 <= |d| < 0.05", 0.01, 0.05}, {"|d| >= 0.05", 0.05, 1e300}};
  PoseCheckSummary s;
  s.points = pts.size();
  for (const auto& p : pts) s.verdicts.add(p.verdict), s.verdicts_all.add(p.verdict_all);
  for (const auto& b : bands) {
    std::vector<double> ratios, ratios_all, conv, other;
    PoseCheckBand pb;
    pb.band = b.name, pb.lo = b.lo, pb.hi = b.hi;
    for (const auto& p : pts) {
      const double d = std::abs(p.distance);
      if (d < b.lo || d >= b.hi) continue;
      ++pb.points;
      if (p.verdict != CrbVerdict::Undefined) ratios.push_back(p.trace_ratio);
      if (p.verdict_all != CrbVerdict::Undefined) ratios_all.push_back(p.trace_ratio_all);
      conv.push_back(static_cast<double>(p.converged) / std::max(1, p.samples));
      other.push_back(static_cast<double>(p.other_solution) / std::max(1, p.samples));
      pb.verdicts.add(p.verdict);
      pb.verdicts_all.add(p.verdict_all);
    }
    if (!ratios.empty()) {
      pb.median_trace_ratio = quantile(ratios, 0.5);
      pb.min_trace_ratio = quantile(ratios, 0.0);
      pb.max_trace_ratio = quantile(ratios, 1.0);
    }
    if (!ratios_all.empty()) {
      pb.median_trace_ratio_all = quantile(ratios_all, 0.5);
      pb.min_trace_ratio_all = quantile(ratios_all, 0.0);
      pb.max_trace_ratio_all = quantile(ratios_all, 1.0);
    }
    if (!conv.empty()) {
      pb.median_converged_fraction = quantile(conv, 0.5);
      pb.max_other_solution_fraction = quantile(other, 1.0);
    }
    s.bands.push_back(pb);
  }
  return s;
}

std::string pose_check_sentence(const PoseCheckSummary& s) {
  const auto& v = s.verdicts;
  const auto& a = s.verdicts_all;
  std::ostringstream os;
  const long pct = std::lround(100 * s.level);
  os << "MSE / tr F⁻¹ of the converged estimates is " << verdict_words(CrbVerdict::Consistent) << " at " << v.consistent
     << " of " << s.points << " trajectory points, " << verdict_words(CrbVerdict::Above) << " at " << v.above << ", "
     << verdict_words(CrbVerdict::Below) << " at " << v.below;
  if (v.undefined) os << ", undefined at " << v.undefined;
  os << " (" << pct << " % Satterthwaite χ² interval for the number of estimates; about "
     << std::lround((1 - s.level) * static_cast<double>(s.points)) << " of " << s.points
     << " points fall outside it by chance alone); with the non-converged runs: consistent at " << a.consistent
     << ", above at " << a.above << ", below at " << a.below;
  if (a.undefined) os << ", undefined at " << a.undefined;
  os << ".";
  return os.str();
}

}  // namespace vsing::validate
