// The active-vision task of eq. (16) on a FIM metric m(F), its options and the adaptive weight.
#pragma once

#include "vsing/core/metric_gradient.h"
#include "vsing/servo/task.h"

namespace vsing::servo {

/// The derivative of m(F) in v: eq. (15) with the depths held ("depth_held", the paper's L_F L; old spelling
/// "paper") or the full one with the depth change ("full").
enum class MetricDerivative { DepthHeld, Full, Paper = DepthHeld };
/// ṁ = λ m ("proportional": eq. 16 with e_F = 1/m; old spelling "paper") or d(log m)/dt = λ ("log_rate":
/// scale-free, ṁ/m = λ).
enum class MetricNormalization { Proportional, LogRate, Paper = Proportional };
/// Names: "depth_held" / "full", "proportional" / "log_rate"; the old "paper" is accepted for either.
MetricDerivative parse_metric_derivative(const std::string& name);
MetricNormalization parse_metric_normalization(const std::string& name);
std::string to_string(MetricDerivative d);
std::string to_string(MetricNormalization n);

struct ActiveVisionSpec {
  MetricSpec metric;
  MetricDerivative derivative = MetricDerivative::DepthHeld;
  MetricNormalization normalization = MetricNormalization::Proportional;
};

/// What the adaptive weight watches: σ_min(L) or λ_min(F) at the measured features.
enum class AdaptiveQuantity { SigmaMin, LambdaMin };
/// "sigma_min", "lambda_min". Throws vsing::Error naming the choices.
AdaptiveQuantity parse_adaptive_quantity(const std::string& name);
std::string to_string(AdaptiveQuantity q);

/// Adaptive active-vision weight (the paper's Sec. V discussion): w_F,eff = w_F · clamp((q0 / q)^power, 1,
/// max_factor), q = σ_min(L) or λ_min(F) at the current features; w_F,eff = w_F while q ≥ q0, and it rises
/// as the camera nears the cylinder (q → 0) until max_factor.
struct AdaptiveWeight {
  bool enabled = false;
  AdaptiveQuantity on = AdaptiveQuantity::SigmaMin;
  double threshold = 0.1;  ///< q0
  double power = 2.0;
  double max_factor = 1e3;
  /// The factor multiplying w_F at quantity q (1 ≤ factor ≤ max_factor).
  double factor(double q) const;
};

/// The `active_vision` options of a controller: w_F and λ of eq. (16) and (19), the metric and its
/// derivative/normalization, the adaptive weight.
struct ActiveVisionOptions {
  bool enabled = false;
  double weight = 1.0, gain = 1.0;
  ActiveVisionSpec spec;
  AdaptiveWeight adaptive;
  /// Throws vsing::Error naming the field ("active_vision.gain", "active_vision.adaptive.power", ...).
  void check() const;
};

/// Eq. (16): one row. Proportional normalization: J = dm/dv, r = λ|m| (|m| so log det < 0 still asks for growth);
/// log rate: J = (dm/dv)/|m|, r = λ; for metric logdet, already a logarithm, log rate means J = dm/dv,
/// r = λ. e = 1/m. Non-finite derivatives (log det on the cylinder) make the row inactive (degenerate).
class ActiveVisionTask : public Task {
 public:
  explicit ActiveVisionTask(ActiveVisionSpec spec) : spec_(spec) {}
  std::string name() const override { return "active_vision"; }
  int dim(const ServoScene&) const override { return 1; }
  void update(const TaskInput& in, double gain, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  const ActiveVisionSpec& spec() const { return spec_; }
  /// How λ_min was computed so far (warm-started inverse iteration or the full eigen-solver).
  const EigenWarmStart& eigen_warm_start() const { return warm_; }

 private:
  ActiveVisionSpec spec_;
  // Scratch and the previous smallest eigenvector: a task belongs to one controller, i.e. to one run on one
  // thread, so update() may carry them from step to step.
  mutable MetricGradient grad_;
  mutable EigenWarmStart warm_;
};

}  // namespace vsing::servo
