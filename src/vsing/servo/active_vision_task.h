// The active-vision task of eq. (16) on a FIM metric m(F), its options and the adaptive weight.
#pragma once

#include "vsing/core/schema.h"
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
inline config::Choices<MetricDerivative> derivative_choices() {
  return config::choices<MetricDerivative>({MetricDerivative::DepthHeld, MetricDerivative::Full}, &to_string, &parse_metric_derivative);
}
inline config::Choices<MetricNormalization> normalization_choices() {
  return config::choices<MetricNormalization>({MetricNormalization::Proportional, MetricNormalization::LogRate}, &to_string,
                                              &parse_metric_normalization);
}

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
inline config::Choices<AdaptiveQuantity> adaptive_quantity_choices() {
  return config::choices<AdaptiveQuantity>({AdaptiveQuantity::SigmaMin, AdaptiveQuantity::LambdaMin}, &to_string, &parse_adaptive_quantity);
}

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
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.choice("on", o.on, adaptive_quantity_choices(), "the quantity q watched at the measured features: σ_min(L) or λ_min(F)");
    v.number("threshold", o.threshold, config::greater_than(0), "", "q0: w_F is raised while q < q0");
    v.number("power", o.power, config::greater_than(0), "", "w_F,eff = w_F · clamp((q0 / q)^power, 1, max_factor)");
    v.number("max_factor", o.max_factor, config::at_least(1), "", "the largest factor on w_F");
  }
};

/// The `active_vision` options of a controller: w_F and λ of eq. (16) and (19), the metric and its
/// derivative/normalization, the adaptive weight.
struct ActiveVisionOptions {
  bool enabled = false;
  double weight = 1.0, gain = 1.0;
  ActiveVisionSpec spec;
  AdaptiveWeight adaptive;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.flag("enabled", o.enabled, "on when the section is given (enabled: false keeps it off)");
    v.number("weight", o.weight, config::at_least(0), "", "w_F, the active-vision task's weight in eq. (19)");
    v.number("gain", o.gain, config::at_least(0), "1/s", "λ of eq. (16)");
    MetricSpec::schema(o.spec.metric, v);
    v.choice("derivative", o.spec.derivative, derivative_choices(),
             "dm/dv: eq. (15) with the depths held (the paper's L_F L) or the full one (old spelling: paper)");
    v.choice("normalization", o.spec.normalization, normalization_choices(),
             "ṁ = λ m (eq. 16, e_F = 1/m) or d(log m)/dt = λ (old spelling: paper)");
    v.section("adaptive", o.adaptive, "the adaptive weight (Sec. V); on when the section is given", &o.adaptive.enabled);
  }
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
