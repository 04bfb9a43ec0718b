// Pose estimation along campaign trajectories: Monte Carlo Gauss–Newton pose estimates from noisy image
// points, each started from that sample's previous estimate (a tracker), compared with the Cramér–Rao
// bound F⁻¹ = σ² (LᵀL)⁻¹ of the right-perturbation twist ξ (T_est = T_true · exp(ξ)). JSON: outputs_json.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vsing/validate/campaign.h"

namespace vsing::validate {

/// J = ∂ xy(T · exp(ξ)) / ∂ξ at ξ = 0 (2n × 6): per point P_i [−I, [c_p]×] with the projection Jacobian
/// P_i = [[1/Z, 0, −X/Z²], [0, 1/Z, −Y/Z²]]. Equal to the interaction matrix L (eq. 4). Throws
/// BehindCameraError for a point with Z ≤ 1e-9.
MatX6 pose_residual_jacobian(const Pose& w_T_c, const Points3& w_points);

struct GaussNewtonResult {
  Pose w_T_c;
  int iterations = 0;
  bool converged = false;   ///< ‖r‖∞ < tol within max_iterations, every point in front
  double residual = 0;      ///< ‖xy(T) − xy_meas‖ at the end
};

/// Gauss–Newton on the 6-dof pose: r(T) = xy(T) − xy_meas, T ← T · exp(−(JᵀJ)⁻¹ Jᵀ r).
GaussNewtonResult estimate_pose_gn(const Points3& w_points, const VecX& xy_meas, const Pose& w_T_init,
                                   int max_iterations = 20, double tol = 1e-12);

struct PoseCheckPoint {
  int controller = 0;
  long run = 0;
  int step = 0;
  double t = 0, distance = 0, sigma_min = 0;
  int samples = 0, converged = 0;
  int other_solution = 0;     ///< converged to a far pose (‖ξ‖² > 25 tr(F⁻¹)): another P3P branch, not in the MSE
  double crb_trace = 0;       ///< tr(F⁻¹), F = LᵀL / σ²
  double empirical_trace = 0; ///< tr(E[ξ ξᵀ]) over the converged samples near the true pose
  double trace_ratio = 0;     ///< empirical / CRB (≈ 1 where the linearized bound holds)
  bool holds = false;         ///< ≥ 95 % converged near the true pose and 0.8 ≤ ratio ≤ 1.25
};

/// The check at one true pose: `estimates.size()` Monte Carlo samples, sample j measured with noise drawn from
/// counters (seed, stream, j) and estimated by Gauss–Newton from estimates[j], which is replaced by the new
/// estimate when it converges. Fills samples, converged, the traces, the ratio and `holds`.
PoseCheckPoint pose_check_at(const Points3& w_points, const Pose& w_T_true, std::vector<Pose>& estimates, double sigma,
                             int iterations, std::uint64_t seed, std::uint64_t stream);

/// The check along the trajectory of (controller, run) (deterministic; seeded by the campaign seed).
std::vector<PoseCheckPoint> pose_check_run(const Campaign& c, int controller, long run);
/// Every run the spec asks for, in parallel over runs (order fixed: controllers as listed, then runs).
/// Refuses (InputError at validate.pose_check.samples, with its line) a pose check whose samples cannot fit in
/// memory: each checked run keeps one tracked estimate per sample, and up to one run per hardware thread is
/// checked at once. `vsing validate` calls it before it writes anything; run_pose_check calls it too.
void check_pose_check_memory(const Campaign& c);

std::vector<PoseCheckPoint> run_pose_check(const Campaign& c, int threads);

std::string pose_check_csv(const Campaign& c, const std::vector<PoseCheckPoint>& pts);
/// The check's points within one band of |distance to the cylinder|, lo <= |d| < hi.
struct PoseCheckBand {
  std::string band;         ///< its label, e.g. "|d| < 0.01"
  double lo = 0, hi = 0;    ///< scene units
  std::size_t points = 0;
  long holds = 0;           ///< points where the bound holds
  /// Over the band's points (none when it has none): quantiles of the trace ratio, the median converged
  /// fraction and the largest other-solution fraction.
  std::optional<double> median_trace_ratio, min_trace_ratio, max_trace_ratio, median_converged_fraction,
      max_other_solution_fraction;
};

/// Where the Cramér–Rao bound holds (pose_check.json).
struct PoseCheckSummary {
  std::size_t points = 0;
  long holds = 0;
  std::vector<PoseCheckBand> bands;  ///< |d| < 0.01, 0.01 <= |d| < 0.05, |d| >= 0.05
};

/// Counts and median ratios by distance band (|d| < 0.01, 0.01–0.05, ≥ 0.05), and where the bound holds.
PoseCheckSummary pose_check_summary(const std::vector<PoseCheckPoint>& pts);

}  // namespace vsing::validate
