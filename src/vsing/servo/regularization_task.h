// The regularization term of eq. (7), (17) and (19), as a task.
#pragma once

#include "vsing/servo/task.h"

namespace vsing::servo {

/// The regularization of eq. (7), (17), (19): J = I₆, r = 0. The scenario's `regularization` w is the paper's
/// w: the cost term is w‖v‖² = (2w)·½‖v‖², so its stack entry (which weighs ½‖Jv − r‖²) carries 2w and the
/// normal equations gain 2w·I (eq. 7: (LᵀL + 2w I) v = −λ Lᵀe).
class RegularizationTask : public Task {
 public:
  std::string name() const override { return "regularization"; }
  int dim(const ServoScene&) const override { return 6; }
  void update(const TaskInput& in, double gain, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  /// The weight of ½‖v‖² in the cost for the scenario's (the paper's) `regularization` w: 2w.
  static double cost_weight(double w) { return 2.0 * w; }
};

}  // namespace vsing::servo
