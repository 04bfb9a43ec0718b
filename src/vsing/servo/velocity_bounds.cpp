// Velocity bounds as QP rows.
#include "vsing/servo/velocity_bounds.h"

#include "vsing/servo/solver.h"

namespace vsing::servo {

void VelocityBounds::update(const TaskInput&, TaskStack& stack) const {
  for (int i = 0; i < 6; ++i) {
    const std::optional<double>& bound = i < 3 ? o_.linear : o_.angular;
    if (!bound) continue;
    Row6 a = Row6::Zero();
    a[i] = 1.0;
    stack.add_constraint(a, *bound);
    stack.add_constraint(-a, *bound);
  }
}

VecX VelocityBounds::quantity(const ServoScene&, const Pose& w_T_c, const Pose& w_T_lin) const {
  // The twist from the linearization pose: its rate is v, so the rows ±e_i are the derivatives of ±δ_i.
  const Vec6 d = se3_log(w_T_lin.inverse() * w_T_c);
  VecX q(dim(ServoScene{}));
  int at = 0;
  for (int i = 0; i < 6; ++i) {
    if (!(i < 3 ? o_.linear : o_.angular)) continue;
    q[at++] = d[i];
    q[at++] = -d[i];
  }
  return q;
}

}  // namespace vsing::servo
