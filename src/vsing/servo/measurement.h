// What a simulated servo step measures: the features the controller sees (seeded image noise, depth
// errors) and the reference quantities logged from the true features (the metrics of L, the distance to
// the cylinder, the classical law's velocity).
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "vsing/core/schema.h"
#include "vsing/core/cylinder.h"
#include "vsing/core/metric_gradient.h"
#include "vsing/servo/solver.h"
#include "vsing/servo/task.h"

namespace vsing::servo {

struct SimNoise {
  double image_sigma = 0.0;      ///< std. dev. of Gaussian noise on each measured x, y (normalized units)
  double depth_bias = 0.0;       ///< Z_est = Z (1 + bias + N(0, depth_sigma)): relative depth-estimate error
  double depth_sigma = 0.0;
  std::uint64_t seed = 1;
  // The bounds: σ = 1 in normalized image units is already a 45° angular error on every point (1e300 made the
  // measured L infinite and the controller's v = 0 at every step); a relative depth σ above 1 would make most
  // depth estimates negative.
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("image_sigma", o.image_sigma, config::in_range(0, 1), "normalized image units",
             "std. dev. of the Gaussian noise on each measured x, y");
    v.number("depth_bias", o.depth_bias, config::greater_than(-1), "", "relative depth error: Z_est = Z (1 + bias + N(0, depth_sigma))");
    v.number("depth_sigma", o.depth_sigma, config::in_range(0, 1), "", "std. dev. of the relative depth error");
    v.integer("seed", o.seed, config::at_least(0), "", "seed of the run's noise generator");
  }
};

/// The features the controller measures: image points + N(0, image_sigma²), depths scaled by
/// max(1e-3, 1 + bias + N(0, depth_sigma²)); one seeded generator per run (noise drawn x1, y1, ..., then Z).
class FeatureMeasurement {
 public:
  explicit FeatureMeasurement(const SimNoise& noise) : noise_(noise), rng_(noise.seed) {}
  /// `out` = the measured features of the true ones (no allocation once `out` has this size).
  void measure(const Features& truth, Features& out);

 private:
  SimNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

/// One step of the per-step log.
struct StepRecord {
  double t = 0;
  Pose w_T_c;
  VecX xy, e;        ///< true image points and their error to p*
  double e_norm = 0, e_max = 0;
  Vec6 v = Vec6::Zero();            ///< applied
  Vec6 v_classical = Vec6::Zero();  ///< −λ L⁺ e at the true features (reference, Figs. 4 and 7)
  /// σ_min / σ_max of L (scale-free; a proven lower bound on a Summary step whose metrics were skipped).
  double sigma_ratio = 0;
  double sigma_min = 0, det_L = 0, trace_F = 0, det_F = 0, lambda_min_F = 0, cyl_distance = 0;
  /// SingularLocus::distance of the camera centre: the signed cylinder distance (three points), the distance
  /// to the nearest isolated centre (n >= 4), +inf without a singular set.
  double singular_distance = 0;
  double av_metric = 0, av_weight = 0;
  SolveStatus solve_status = SolveStatus::Ok;
};

/// The reference quantities of a step, from the true features: e, the metrics of L, the cylinder's signed
/// distance (NaN unless three points) and v_classical = −λ L⁺ e.
class StepReference {
 public:
  /// Full: every field exactly (a step that is logged). Summary: exactly what a run's summary takes from
  /// an unlogged step (e, v_classical, the distance; σ_min whenever it may be a new minimum of the run),
  /// the metrics being otherwise placeholders known to be finite: a campaign's steps, the per-step log
  /// being off, skip the full singular values of L on most steps.
  enum class Detail { Full, Summary };
  StepReference(const ServoScene& scene, double classical_gain);
  /// Fills rec's t, pose, features, errors, metrics, distance and v_classical (no allocation once rec's
  /// vectors have their size). With Detail::Summary, `min_sigma_so_far` is the run's smallest σ_min yet:
  /// σ_min (and every metric) is computed exactly unless a proven lower bound of σ_min exceeds it.
  /// `min_ratio_so_far` likewise for σ_min / σ_max.
  void record(double t, const Pose& w_T_c, const Features& f, StepRecord& rec, Detail detail = Detail::Full,
              double min_sigma_so_far = 0, double min_ratio_so_far = 0);
  bool has_cylinder() const { return scene_.singular.kind == SingularLocus::Kind::Cylinder; }
  /// Steps whose metrics were computed exactly / skipped (Detail::Summary), for tests and benchmarks.
  long exact_steps() const { return exact_; }
  long skipped_steps() const { return skipped_; }

 private:
  /// A lower bound of σ_min(L) from the warm-started smallest eigenpair of LᵀL, or −1 when none is proven
  /// cheaply (then the metrics are computed exactly).
  double sigma_min_lower_bound();

  const ServoScene& scene_;
  double gain_;
  MatX6 L_;
  EigenWarmStart warm_;
  double s_max_ = 0;
  double sigma_max_upper_ = 0;  ///< the last sigma_min_lower_bound()'s proven upper bound of σ_max(L)
  long exact_ = 0, skipped_ = 0;
};

}  // namespace vsing::servo
