// Monte Carlo pose estimation against the Cramér–Rao bound.
#include "vsing/validate/pose_check.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "vsing/core/cancel.h"
#include "vsing/core/metrics.h"
#include "vsing/core/projection.h"
#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"
#include "vsing/io/memory_budget.h"
#include "vsing/io/thread_count.h"
#include "vsing/servo/simulate.h"
#include "vsing/validate/aggregate.h"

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
  Features f;
  for (int it = 0; it <= max_iterations; ++it) {
    if (!try_observe(g.w_T_c, w_points, f)) return g;  // a point went behind the camera: not converged
    const VecX r = f.xy - xy_meas;
    g.residual = r.norm();
    if (!std::isfinite(g.residual)) return g;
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
  p.crb_trace = lu.isInvertible() ? lu.inverse().trace() : std::numeric_limits<double>::infinity();
  Mat6 M = Mat6::Zero();
  VecX xy(2 * n);
  for (int j = 0; j < p.samples; ++j) {
    for (int m = 0; m < 2 * n; ++m)
      xy[m] = f.xy[m] + sigma * gaussian(seed, stream, static_cast<std::uint64_t>(j), static_cast<std::uint64_t>(m));
    const GaussNewtonResult g = estimate_pose_gn(w_points, xy, estimates[static_cast<std::size_t>(j)], iterations);
    if (!g.converged) continue;
    estimates[static_cast<std::size_t>(j)] = g.w_T_c;
    ++p.converged;
    const Vec6 xi = se3_log(w_T_true.inverse() * g.w_T_c);
    // A Gaussian error has ‖ξ‖² ≈ tr(F⁻¹); 25× that is a jump to another solution of the image (P3P).
    if (xi.squaredNorm() > 25 * p.crb_trace) {
      ++p.other_solution;
      continue;
    }
    M += xi * xi.transpose();
  }
  const int near = p.converged - p.other_solution;
  if (near > 0) p.empirical_trace = M.trace() / near;
  p.trace_ratio = std::isfinite(p.crb_trace) && p.crb_trace > 0 ? p.empirical_trace / p.crb_trace : 0.0;
  p.holds = near >= 0.95 * p.samples && p.trace_ratio >= 0.8 && p.trace_ratio <= 1.25;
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
    PoseCheckPoint p;
    p.controller = controller;
    p.run = run;
    p.step = static_cast<int>(k);
    p.t = st.t;
    p.distance = st.cyl_distance;
    p.sigma_min = st.sigma_min;
    p.samples = pc.samples;
    const PoseCheckPoint q = pose_check_at(c.sim.points, st.w_T_c, est, pc.sigma, pc.iterations, seed,
                                           task * 1000003ULL + k);
    p.samples = q.samples;
    p.converged = q.converged;
    p.other_solution = q.other_solution;
    p.crb_trace = q.crb_trace;
    p.empirical_trace = q.empirical_trace;
    p.trace_ratio = q.trace_ratio;
    p.holds = q.holds;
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

std::string pose_check_csv(const Campaign& c, const std::vector<PoseCheckPoint>& pts) {
  std::ostringstream os;
  os << "controller,run,step,t,distance,sigma_min,samples,converged,other_solution,crb_trace,empirical_trace,trace_ratio,holds\n";
  for (const auto& p : pts)
    os << c.controllers.at(static_cast<std::size_t>(p.controller)).name << ',' << p.run << ',' << p.step << ','
       << format_double(p.t) << ',' << format_double(p.distance) << ',' << format_double(p.sigma_min) << ','
       << p.samples << ',' << p.converged << ',' << p.other_solution << ',' << format_double(p.crb_trace) << ','
       << format_double(p.empirical_trace) << ',' << format_double(p.trace_ratio) << ',' << int(p.holds) << "\n";
  return os.str();
}

PoseCheckSummary pose_check_summary(const std::vector<PoseCheckPoint>& pts) {
  struct Band {
    const char* name;
    double lo, hi;
  };
  const Band bands[] = {{"|d| < 0.01", 0, 0.01}, {"0.01 <= |d| < 0.05", 0.01, 0.05}, {"|d| >= 0.05", 0.05, 1e300}};
  PoseCheckSummary s;
  s.points = pts.size();
  for (const auto& p : pts) s.holds += p.holds;
  for (const auto& b : bands) {
    std::vector<double> ratios, conv, other;
    PoseCheckBand pb;
    pb.band = b.name, pb.lo = b.lo, pb.hi = b.hi;
    for (const auto& p : pts) {
      const double d = std::abs(p.distance);
      if (d < b.lo || d >= b.hi) continue;
      ratios.push_back(p.trace_ratio);
      conv.push_back(static_cast<double>(p.converged) / std::max(1, p.samples));
      other.push_back(static_cast<double>(p.other_solution) / std::max(1, p.samples));
      pb.holds += p.holds;
    }
    pb.points = ratios.size();
    if (!ratios.empty()) {
      pb.median_trace_ratio = quantile(ratios, 0.5);
      pb.min_trace_ratio = quantile(ratios, 0.0);
      pb.max_trace_ratio = quantile(ratios, 1.0);
      pb.median_converged_fraction = quantile(conv, 0.5);
      pb.max_other_solution_fraction = quantile(other, 1.0);
    }
    s.bands.push_back(pb);
  }
  return s;
}

}  // namespace vsing::validate
