// Per-step temporal metrics, CSV and JSON summary.
#include "vsing/temporal/report.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "vsing/core/cancel.h"
#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"
#include "vsing/temporal/causal.h"
#include "vsing/temporal/selected_inverse.h"

namespace vsing::temporal {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

CovMetrics covariance_metrics(const Mat6& C) {
  if (is_infinite(C)) return {kInf, kInf, kInf};
  Eigen::SelfAdjointEigenSolver<Mat6> es(C, Eigen::EigenvaluesOnly);
  const Vec6 lam = es.eigenvalues();
  return {C.trace(), lam.prod(), lam[5]};
}

CovMetrics single_image_metrics(const PoseEvaluation& ev, const Mat6& F) {
  if (!ev.valid || ev.metrics.rank < 6 || !(ev.metrics.lambda_min_F > 0)) return {kInf, kInf, kInf};
  Eigen::SelfAdjointEigenSolver<Mat6> es(F, Eigen::EigenvaluesOnly);
  Vec6 lam = es.eigenvalues();
  lam[0] = ev.metrics.lambda_min_F;  // the accurate one (σ_6 from det L next to the cylinder)
  return {lam.cwiseInverse().sum(), 1.0 / ev.metrics.det_F, 1.0 / ev.metrics.lambda_min_F};
}

TemporalResult analyze_trajectory(const Trajectory& traj, const EvalContext& ctx, const TemporalOptions& opt) {
  TemporalResult r;
  r.N = traj.size();
  r.t = traj.t;
  const CancelToken* cancel = current_cancel_token();  // polled between the phases and at every step
  const auto t0 = std::chrono::steady_clock::now();
  const BatchInformation bi = build_batch_information(traj.w_T_c, traj.t, ctx.points, ctx.s, opt.prior, ctx.z_min);
  const SparseMat J = assemble_lower(bi);
  r.seconds_assemble = seconds_since(t0);
  throw_if_cancelled(cancel);
  const auto t1 = std::chrono::steady_clock::now();
  const InformationFactor fac(J);
  r.seconds_factor = seconds_since(t1);
  r.factor_nonzeros = fac.factor_nonzeros();
  throw_if_cancelled(cancel);
  const auto t2 = std::chrono::steady_clock::now();
  r.batch_cov = fac.marginal_blocks();
  r.seconds_marginals = seconds_since(t2);
  throw_if_cancelled(cancel);
  const auto t3 = std::chrono::steady_clock::now();
  const auto filt = filter_marginals(bi);
  const auto win = window_marginals(bi, opt.window);
  r.seconds_causal = seconds_since(t3);
  for (int k = 0; k < r.N; ++k) {
    if (k % 1024 == 0) throw_if_cancelled(cancel);
    const Pose& p = traj.w_T_c[k];
    const PoseEvaluation ev = evaluate_pose(p, ctx);
    r.centre.push_back(p.w_c);
    r.cyl_distance.push_back(ctx.cylinder() ? ctx.cylinder()->signed_distance(p.w_c) : std::nan(""));
    r.observed.push_back(bi.observed[k]);
    r.single.push_back(single_image_metrics(ev, bi.F[k]));
    r.batch.push_back(covariance_metrics(r.batch_cov[k]));
    r.filter.push_back(covariance_metrics(filt[k]));
    r.window.push_back(covariance_metrics(win[k]));
    if (k > 0 && ctx.cylinder() && (r.cyl_distance[k] == 0 || (r.cyl_distance[k] > 0) != (r.cyl_distance[k - 1] > 0)))
      r.crossings.push_back(k);
  }
  if (opt.monte_carlo > 0) {
    const auto t4 = std::chrono::steady_clock::now();
    const MonteCarloResult mc =
        monte_carlo_smoother(traj.w_T_c, traj.t, ctx.points, ctx.s, opt.prior, opt.monte_carlo, opt.seed, ctx.z_min);
    r.seconds_mc = seconds_since(t4);
    r.mc_failed = mc.failed;
    for (const auto& M : mc.error_moment) r.mc.push_back(covariance_metrics(M));
  }
  return r;
}

void write_temporal_csv(const std::filesystem::path& path, const TemporalResult& r) {
  AtomicFile f(path);
  auto& o = f.stream();
  o << "step,t,cx,cy,cz,cyl_distance,observed";
  for (const char* g : {"single", "batch", "filter", "window"})
    for (const char* m : {"trace", "det", "lambda_max"}) o << ',' << g << '_' << m;
  if (!r.mc.empty()) o << ",mc_trace,mc_ratio";
  o << '\n';
  for (int k = 0; k < r.N; ++k) {
    o << k << ',' << format_double(r.t[k]) << ',' << format_double(r.centre[k].x()) << ','
      << format_double(r.centre[k].y()) << ',' << format_double(r.centre[k].z()) << ','
      << format_double(r.cyl_distance[k]) << ',' << int(r.observed[k]);
    for (const auto* g : {&r.single, &r.batch, &r.filter, &r.window}) {
      const CovMetrics& c = (*g)[k];
      o << ',' << format_double(c.trace) << ',' << format_double(c.det) << ',' << format_double(c.lambda_max);
    }
    if (!r.mc.empty()) o << ',' << format_double(r.mc[k].trace) << ',' << format_double(r.mc[k].trace / r.batch[k].trace);
    o << '\n';
  }
  f.commit();
}

namespace {
CovExtremes extremes(const std::vector<CovMetrics>& v, const std::vector<double>& t) {
  CovExtremes e;
  std::size_t imax = 0, ninf = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k].trace)) ++ninf;
    else if (!std::isfinite(v[imax].trace) || v[k].trace > v[imax].trace) imax = k;
  }
  e.infinite_steps = ninf;
  if (ninf < v.size()) {
    e.max_trace = v[imax].trace;
    e.max_trace_t = t[imax];
  }
  double mx = 0;
  for (const auto& c : v)
    if (std::isfinite(c.lambda_max)) mx = std::max(mx, c.lambda_max);
  e.max_lambda_max_finite = mx;
  return e;
}
}  // namespace

TemporalSummary temporal_summary(const TemporalResult& r, const TemporalOptions& opt, double sigma_hint,
                                 double exclusion) {
  TemporalSummary s;
  s.steps = r.N;
  s.prior = opt.prior.kind;
  s.q_trans = opt.prior.q_trans;
  s.q_rot = opt.prior.q_rot;
  s.sigma = sigma_hint;
  s.window_steps = opt.window;
  s.factor_nonzeros = r.factor_nonzeros;
  for (int k : r.crossings)
    s.crossings.push_back({k, r.t[k], r.single[k].trace, r.batch[k].trace, r.filter[k].trace, r.window[k].trace});
  s.single = extremes(r.single, r.t);
  s.batch = extremes(r.batch, r.t);
  s.filter = extremes(r.filter, r.t);
  s.window = extremes(r.window, r.t);
  // How much the temporal information helps: the largest ratio single / batch trace over finite steps.
  double gain = 0;
  for (int k = 0; k < r.N; ++k)
    if (std::isfinite(r.single[k].trace)) gain = std::max(gain, r.single[k].trace / r.batch[k].trace);
  s.max_single_over_batch_trace_finite = gain;
  if (!r.mc.empty()) {
    MonteCarloSummary m;
    m.runs = opt.monte_carlo;
    m.failed = r.mc_failed;
    m.seed = opt.seed;
    m.exclusion_distance = exclusion;
    // Mean trace ratio over the steps away from the cylinder, and near it.
    double far = 0, near = 0;
    int nfar = 0, nnear = 0;
    for (int k = 0; k < r.N; ++k) {
      const double ratio = r.mc[k].trace / r.batch[k].trace;
      if (std::abs(r.cyl_distance[k]) > exclusion) far += ratio, ++nfar;
      else near += ratio, ++nnear;
    }
    if (nfar) m.mean_trace_ratio_away = far / nfar;
    if (nnear) m.mean_trace_ratio_near = near / nnear;
    m.steps_away = nfar;
    m.steps_near = nnear;
    s.monte_carlo = m;
  }
  s.seconds_assemble = r.seconds_assemble;
  s.seconds_factor = r.seconds_factor;
  s.seconds_marginals = r.seconds_marginals;
  s.seconds_causal = r.seconds_causal;
  s.seconds_mc = r.seconds_mc;
  return s;
}

}  // namespace vsing::temporal
