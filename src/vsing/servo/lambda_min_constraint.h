// The E-optimality inequality λ̇_min(F) ≥ −γ (λ_min − ε) the paper suggests, and its options.
#pragma once

#include "vsing/core/schema.h"
#include "vsing/core/metric_gradient.h"
#include "vsing/servo/constraint.h"

namespace vsing::servo {

/// The `lambda_min` options: the floor ε and the gain γ.
struct LambdaMinOptions {
  bool enabled = false;
  double epsilon = 1e-3;
  double gain = 5.0;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("epsilon", o.epsilon, config::at_least(0), "", "ε of λ̇_min ≥ −γ (λ_min − ε)");
    v.number("gain", o.gain, config::greater_than(0), "1/s", "γ of λ̇_min ≥ −γ (λ_min − ε)");
  }
};

/// One row: −(dλ_min/dv) v ≤ γ (λ_min − ε), with the full derivative (depth change included); no row when
/// the derivative is not finite (a double λ_min). λ_min is warm-started from the previous step.
class LambdaMinConstraint : public Constraint {
 public:
  explicit LambdaMinConstraint(const LambdaMinOptions& o) : o_(o) {}
  std::string name() const override { return "lambda_min"; }
  int dim(const ServoScene&) const override { return 1; }
  void update(const TaskInput& in, TaskStack& stack) const override;
  VecX quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;

 private:
  LambdaMinOptions o_;
  // One constraint per controller, i.e. per run on one thread: scratch and warm start carried across steps.
  mutable MetricGradient grad_;
  mutable EigenWarmStart warm_;
};

}  // namespace vsing::servo
