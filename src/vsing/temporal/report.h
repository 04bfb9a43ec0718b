// The temporal analysis of one trajectory: per-step single-image, batch (smoother), filter and window
// covariance metrics, the cylinder crossings, the typed summary of their key numbers, and the CSV they are
// written to (the summary's JSON: report_json.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/evaluate.h"
#include "vsing/temporal/options.h"
#include "vsing/temporal/smoother.h"
#include "vsing/temporal/trajectory.h"

namespace vsing::temporal {

/// trace, det and λ_max of a 6×6 covariance (+inf for an infinite one).
struct CovMetrics {
  double trace = 0, det = 0, lambda_max = 0;
};
CovMetrics covariance_metrics(const Mat6& C);

/// Metrics of F⁻¹ for one image: +inf when L has numerical rank < 6 (on the cylinder, or no image), else
/// trace Σ 1/λ_i, det 1/det F, λ_max 1/λ_min(F) with λ_min(F) from compute_metrics (accurate near the
/// cylinder).
CovMetrics single_image_metrics(const PoseEvaluation& ev, const Mat6& F);

struct TemporalResult {
  int N = 0;
  std::vector<double> t, cyl_distance;
  std::vector<Vec3> centre;
  std::vector<unsigned char> observed;
  std::vector<CovMetrics> single, batch, filter, window, mc;
  std::vector<Mat6> batch_cov;
  std::vector<int> crossings;  ///< k such that the signed distance changes sign (or is 0) between k−1 and k
  long factor_nonzeros = 0;
  int mc_failed = 0;
  double seconds_assemble = 0, seconds_factor = 0, seconds_marginals = 0, seconds_causal = 0, seconds_mc = 0;
};

/// Runs the whole analysis. ctx: points, S, the cylinder (three points), tolerances.
TemporalResult analyze_trajectory(const Trajectory& traj, const EvalContext& ctx, const TemporalOptions& opt);

/// Per-step CSV: step, t, cx, cy, cz, cyl_distance, observed, single_*, batch_*, filter_*, window_*
/// (* = trace, det, lambda_max) and, with Monte Carlo, mc_trace, mc_ratio (= mc_trace / batch_trace).
void write_temporal_csv(const std::filesystem::path& path, const TemporalResult& r);

/// The extremes of one covariance column over the trajectory.
struct CovExtremes {
  std::size_t infinite_steps = 0;     ///< steps whose covariance is infinite (no information)
  std::optional<double> max_trace;    ///< the largest finite trace (m² + rad², the 6×6 twist covariance); none if all infinite
  std::optional<double> max_trace_t;  ///< its time, s
  double max_lambda_max_finite = 0;   ///< the largest finite λ_max (0 when none)
};

/// One cylinder crossing (see TemporalResult::crossings): the traces at step k.
struct CrossingSummary {
  int step = 0;
  double t = 0;  ///< s
  double single_trace = 0, batch_trace = 0, filter_trace = 0, window_trace = 0;
};

/// Monte Carlo agreement: mean of mc_trace / batch_trace away from the cylinder (|d| > exclusion) and near it.
struct MonteCarloSummary {
  int runs = 0, failed = 0;
  std::uint64_t seed = 1;
  double exclusion_distance = 0;                ///< scene units
  std::optional<double> mean_trace_ratio_away;  ///< none when no step is away
  std::optional<double> mean_trace_ratio_near;  ///< none when no step is near
  int steps_away = 0, steps_near = 0;
};

/// Key numbers of an analysis: sizes, options, crossings, extremes of every metric, Monte Carlo agreement,
/// timings (temporal_summary.json).
struct TemporalSummary {
  int steps = 0;
  MotionPrior prior = MotionPrior::RandomWalk;
  double q_trans = 0, q_rot = 0;       ///< process-noise densities (units of the prior, see PriorOptions)
  double sigma = 0;                    ///< image noise standard deviation (normalized image units)
  int window_steps = 0;
  long factor_nonzeros = 0;            ///< non-zeros of the CHOLMOD factor
  std::vector<CrossingSummary> crossings;
  CovExtremes single, batch, filter, window;
  double max_single_over_batch_trace_finite = 0;  ///< how much time helps: largest single / batch trace ratio
  std::optional<MonteCarloSummary> monte_carlo;   ///< when Monte Carlo runs were made
  double seconds_assemble = 0, seconds_factor = 0, seconds_marginals = 0, seconds_causal = 0, seconds_mc = 0;
};

/// The summary of `r` (run with `opt`); `sigma_hint` is reported as sigma, `exclusion` separates the
/// Monte Carlo steps away from the cylinder (|d| > exclusion) from those near it.
TemporalSummary temporal_summary(const TemporalResult& r, const TemporalOptions& opt, double sigma_hint,
                                 double exclusion);

}  // namespace vsing::temporal
