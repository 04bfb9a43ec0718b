// The λ_min(F) ≥ ε inequality.
#include "vsing/servo/lambda_min_constraint.h"

#include <cmath>

#include "vsing/servo/solver.h"

namespace vsing::servo {

void LambdaMinConstraint::update(const TaskInput& in, TaskStack& stack) const {
  metric_gradient(in.f, in.scene.s, {MetricKind::LambdaMin, 0.05}, grad_, &warm_);
  const MetricGradient& g = grad_;
  if (g.d_v_full.allFinite() && std::isfinite(g.value)) stack.add_constraint(-g.d_v_full, o_.gain * (g.value - o_.epsilon));
}

VecX LambdaMinConstraint::quantity(const ServoScene& scene, const Pose& w_T_c, const Pose&) const {
  // The row is −dλ_min/dv with the depths moving too: the derivative of −λ_min at the true features.
  VecX q(1);
  q[0] = -metric_value(observe(w_T_c, scene.points), scene.s, {MetricKind::LambdaMin, 0.05});
  return q;
}

}  // namespace vsing::servo
