// The linearized field-of-view inequalities.
#include "vsing/servo/fov_constraint.h"

#include "vsing/servo/solver.h"

namespace vsing::servo {

void FovConstraint::update(const TaskInput& in, TaskStack& stack) const {
  const NormalizedBounds& k = bounds_;
  const double g = o_.gain;
  for (int i = 0; i < in.f.size(); ++i) {
    const double x = in.f.xy[2 * i], y = in.f.xy[2 * i + 1];
    stack.add_constraint(in.L.row(2 * i), g * (k.x_hi - x));
    stack.add_constraint(-in.L.row(2 * i), g * (x - k.x_lo));
    stack.add_constraint(in.L.row(2 * i + 1), g * (k.y_hi - y));
    stack.add_constraint(-in.L.row(2 * i + 1), g * (y - k.y_lo));
  }
}

VecX FovConstraint::quantity(const ServoScene& scene, const Pose& w_T_c, const Pose&) const {
  const Features f = observe(w_T_c, scene.points);
  VecX q(4 * f.size());
  for (int i = 0; i < f.size(); ++i) {
    q[4 * i] = f.xy[2 * i];
    q[4 * i + 1] = -f.xy[2 * i];
    q[4 * i + 2] = f.xy[2 * i + 1];
    q[4 * i + 3] = -f.xy[2 * i + 1];
  }
  return q;
}

}  // namespace vsing::servo
