// The regularization task (eq. 7).
#include "vsing/servo/regularization_task.h"

namespace vsing::servo {

void RegularizationTask::update(const TaskInput&, double, TaskRows& out) const {
  out.e.setZero(6);
  out.J.setIdentity(6, 6);
  out.r.setZero(6);
  out.degenerate = false;
  out.identity = true;
}

std::optional<VecX> RegularizationTask::quantity(const ServoScene&, const Pose& w_T_c, const Pose& w_T_lin) const {
  return VecX(se3_log(w_T_lin.inverse() * w_T_c));
}

}  // namespace vsing::servo
