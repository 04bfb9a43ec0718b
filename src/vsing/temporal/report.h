// The temporal analysis of one trajectory: per-step single-image, batch (smoother), filter and window
// covariance metrics, the cylinder crossings, and the CSV / JSON they are written to.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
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

/// Key numbers: sizes, options, crossings, extremes of every metric, Monte Carlo agreement away from the
/// cylinder (|d| > exclusion) and at the crossings, timings.
nlohmann::json temporal_summary(const TemporalResult& r, const TemporalOptions& opt, double sigma_hint,
                                double exclusion);

}  // namespace vsing::temporal
