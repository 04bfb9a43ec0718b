// Pose estimation along campaign trajectories: Monte Carlo Gauss–Newton pose estimates from noisy image
// points, each started from that sample's previous estimate (a tracker), compared with the Cramér–Rao
// bound F⁻¹ = σ² (LᵀL)⁻¹ of the right-perturbation twist ξ (T_est = T_true · exp(ξ)) through the sampling
// interval of tr(MSE) / tr(F⁻¹) for the number of estimates (crb_ratio.h). JSON: outputs_json.h.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "vsing/core/pose.h"
#include "vsing/core/schema.h"
#include "vsing/validate/crb_ratio.h"

namespace vsing::validate {

struct Campaign;  // campaign.h

/// The verdicts by their tokens (verdict_token), for PoseCheckPoint's schema.
const config::Choices<CrbVerdict>& verdict_choices();

/// J = ∂ xy(T · exp(ξ)) / ∂ξ at ξ = 0 (2n × 6): per point P_i [−I, [c_p]×] with the projection Jacobian
/// P_i = [[1/Z, 0, −X/Z²], [0, 1/Z, −Y/Z²]]. Equal to the interaction matrix L (eq. 4). Throws
/// BehindCameraError for a point with Z ≤ 1e-9.
MatX6 pose_residual_jacobian(const Pose& w_T_c, const Points3& w_points);

struct GaussNewtonResult {
  Pose w_T_c;
  int iterations = 0;
  bool converged = false;   ///< ‖r‖∞ < tol within max_iterations, every point in front
  double residual = 0;      ///< ‖xy(T) − xy_meas‖ at the end
  /// The iterate with the smallest residual (w_T_c when converged): the estimate of an image that has no
  /// nearby solution, where the iterates themselves may run off.
  Pose best_w_T_c;
  double best_residual = std::numeric_limits<double>::infinity();
};

/// Gauss–Newton on the 6-dof pose: r(T) = xy(T) − xy_meas, T ← T · exp(−(JᵀJ)⁻¹ Jᵀ r).
GaussNewtonResult estimate_pose_gn(const Points3& w_points, const VecX& xy_meas, const Pose& w_T_init,
                                   int max_iterations = 20, double tol = 1e-12);

/// The confidence level of the per-point interval of tr(MSE) / tr(F⁻¹).
inline constexpr double kPoseCheckLevel = 0.95;

struct PoseCheckPoint {
  int controller = 0;
  long run = 0;
  int step = 0;
  double t = 0, distance = 0, sigma_min = 0;
  int samples = 0, converged = 0;
  int other_solution = 0;     ///< converged to a far pose (‖ξ‖² > 25 tr(F⁻¹)): another P3P branch, not in the MSE
  double crb_trace = 0;       ///< tr(F⁻¹), F = LᵀL / σ²
  double crb_dims = 0;        ///< effective_dimensions(F⁻¹): ν = estimates × crb_dims
  /// Without the non-converged runs: over the converged estimates near the true pose (converged − other_solution).
  double empirical_trace = 0; ///< tr(E[ξ ξᵀ])
  double trace_ratio = 0;     ///< empirical / CRB (0 when undefined)
  CrbRatioInterval ci;        ///< kPoseCheckLevel interval of the ratio
  CrbVerdict verdict = CrbVerdict::Undefined;
  /// With the non-converged runs: every sample but the other solutions (samples − other_solution), a
  /// non-converged one with its Gauss–Newton iterate of smallest residual.
  double empirical_trace_all = 0, trace_ratio_all = 0;
  CrbRatioInterval ci_all;
  CrbVerdict verdict_all = CrbVerdict::Undefined;

  /// The columns of pose_check.csv in their order, declared once: pose_check_csv and vsing.validate's numpy
  /// columns are visitors of this list; "controller" (the controller's name) is derived (pose_check_column).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    using config::any_number;
    using config::at_least;
    v.custom("controller", "text", "the controller's name");
    v.integer("run", o.run, at_least(0), "", "the run (start) index");
    v.integer("step", o.step, at_least(0), "", "the step along the run");
    v.number("t", o.t, any_number(), "s", "its time");
    v.number("distance", o.distance, any_number(), "m", "distance of the camera centre to the singular set (signed for the cylinder)");
    v.number("sigma_min", o.sigma_min, any_number(), "", "sigma_min(L) there");
    v.integer("samples", o.samples, at_least(0), "", "Monte Carlo samples");
    v.integer("converged", o.converged, at_least(0), "", "Gauss-Newton estimates that converged");
    v.integer("other_solution", o.other_solution, at_least(0), "", "converged to another P3P branch");
    v.number("crb_trace", o.crb_trace, any_number(), "", "tr(F^-1)");
    v.number("crb_dims", o.crb_dims, any_number(), "", "effective dimensions of F^-1");
    v.number("empirical_trace", o.empirical_trace, any_number(), "", "tr(E[xi xi^T]) of the estimates near the pose");
    v.number("trace_ratio", o.trace_ratio, any_number(), "", "empirical / CRB");
    v.number("ratio_lo", o.ci.lo, any_number(), "", "the ratio's interval");
    v.number("ratio_hi", o.ci.hi, any_number(), "", "");
    v.choice("verdict", o.verdict, verdict_choices(), "consistent, above, below or undefined");
    v.number("empirical_trace_all", o.empirical_trace_all, any_number(), "", "the same with the non-converged runs");
    v.number("trace_ratio_all", o.trace_ratio_all, any_number(), "", "");
    v.number("ratio_all_lo", o.ci_all.lo, any_number(), "", "");
    v.number("ratio_all_hi", o.ci_all.hi, any_number(), "", "");
    v.choice("verdict_all", o.verdict_all, verdict_choices(), "");
  }
};

/// The derived column of pose_check.csv (declared custom in PoseCheckPoint::schema): "controller", the
/// controller's name. vsing::Error for another key.
std::variant<std::string, long long> pose_check_column(const Campaign& c, const PoseCheckPoint& p, const std::string& key);

/// The check at one true pose: `estimates.size()` Monte Carlo samples, sample j measured with noise drawn from
/// counters (seed, stream, j) and estimated by Gauss–Newton from estimates[j], which is replaced by the new
/// estimate when it converges. Fills the counts, the traces, the ratios, their intervals and verdicts.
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
/// How many points got each verdict.
struct VerdictCounts {
  long consistent = 0, above = 0, below = 0, undefined = 0;
  void add(CrbVerdict v);
  long total() const { return consistent + above + below + undefined; }
};

/// The check's points within one band of |distance to the cylinder|, lo <= |d| < hi.
struct PoseCheckBand {
  std::string band;         ///< its label, e.g. "|d| < 0.01"
  double lo = 0, hi = 0;    ///< scene units
  std::size_t points = 0;
  VerdictCounts verdicts;       ///< without the non-converged runs
  VerdictCounts verdicts_all;   ///< with them
  /// Over the band's points with a defined ratio (none when it has none): quantiles of the trace ratio
  /// without and with the non-converged runs; over all its points: the median converged fraction and the
  /// largest other-solution fraction.
  std::optional<double> median_trace_ratio, min_trace_ratio, max_trace_ratio, median_trace_ratio_all,
      min_trace_ratio_all, max_trace_ratio_all, median_converged_fraction, max_other_solution_fraction;
};

/// The verdicts of the check (pose_check.json).
struct PoseCheckSummary {
  std::size_t points = 0;
  double level = kPoseCheckLevel;
  VerdictCounts verdicts, verdicts_all;
  std::vector<PoseCheckBand> bands;  ///< |d| < 0.01, 0.01 <= |d| < 0.05, |d| >= 0.05
};

/// Counts of the verdicts and quantiles of the ratios by distance band (|d| < 0.01, 0.01–0.05, ≥ 0.05).
PoseCheckSummary pose_check_summary(const std::vector<PoseCheckPoint>& pts);

/// The summary sentence (the same words in the command's output, pose_check.json, report.md and Python):
/// "MSE / tr F⁻¹ of the converged estimates is consistent with the bound at A of N trajectory points, above
/// the bound (the estimator is not efficient here) at B, below the bound at C (…); with the non-converged
/// runs: consistent at A', above at B', below at C'."
std::string pose_check_sentence(const PoseCheckSummary& s);

}  // namespace vsing::validate
