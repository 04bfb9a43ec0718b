// The regularization term of eq. (7), (17) and (19), as a task.
#pragma once

#include "vsing/servo/task.h"

namespace vsing::servo {

/// The regularization of eq. (7): J = I₆, r = 0. Its stack entry carries the scenario's `regularization`
/// w as the weight of ½‖v‖², i.e. the cost term is (w/2)‖v‖² — the paper's w‖v‖² with w halved. (This is
/// what vsing has always computed; every bundled result and golden number was produced with it.)
class RegularizationTask : public Task {
 public:
  std::string name() const override { return "regularization"; }
  int dim(const ServoScene&) const override { return 6; }
  void update(const TaskInput& in, double gain, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  /// The weight of ½‖v‖² in the cost for the scenario's `regularization` w: w itself.
  static double cost_weight(double w) { return w; }
};

}  // namespace vsing::servo
