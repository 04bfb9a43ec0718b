// The positioning task (eq. 18).
#include "vsing/servo/position_task.h"


namespace vsing::servo {

void PositionTask::update(const TaskInput& in, double gain, TaskRows& out) const {
  out.e = in.w_T_c.w_R_c.transpose() * (w_goal_ - in.w_T_c.w_c);
  out.J.setZero(3, 6);
  out.J.leftCols<3>().setIdentity();
  out.r = gain * out.e;
  out.degenerate = false;
  out.identity = true;
}

std::optional<VecX> PositionTask::quantity(const ServoScene&, const Pose& w_T_c, const Pose& w_T_lin) const {
  // The centre's displacement in the linearization frame: its rate is the translational velocity.
  return VecX(w_T_lin.w_R_c.transpose() * (w_T_c.w_c - w_T_lin.w_c));
}

}  // namespace vsing::servo
