// Velocity bounds |v_i| ≤ v_max as QP inequalities, and their options.
#pragma once

#include <optional>

#include "vsing/core/schema.h"
#include "vsing/servo/constraint.h"

namespace vsing::servo {

/// The `velocity_bounds` options: |v_x|, |v_y|, |v_z| ≤ linear (m/s), |ω_x|, |ω_y|, |ω_z| ≤ angular (rad/s).
struct VelocityBoundsOptions {
  std::optional<double> linear, angular;
  bool enabled() const { return linear || angular; }
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("linear", o.linear, config::greater_than(0), "m/s", "|v_x|, |v_y|, |v_z| at most (absent: unbounded)");
    v.number("angular", o.angular, config::greater_than(0), "rad/s", "|ω_x|, |ω_y|, |ω_z| at most (absent: unbounded)");
  }
};

/// ±v_i ≤ bound for each bounded component, in the order vx, vy, vz, wx, wy, wz (rows +e_i, −e_i).
class VelocityBounds : public Constraint {
 public:
  explicit VelocityBounds(const VelocityBoundsOptions& o) : o_(o) {}
  std::string name() const override { return "velocity_bounds"; }
  int dim(const ServoScene&) const override { return 6 * (o_.linear ? 1 : 0) + 6 * (o_.angular ? 1 : 0); }
  void update(const TaskInput& in, TaskStack& stack) const override;
  VecX quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;

 private:
  VelocityBoundsOptions o_;
};

}  // namespace vsing::servo
