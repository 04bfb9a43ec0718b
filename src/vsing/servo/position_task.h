// The positioning task of eq. (18) and its options.
#pragma once

#include "vsing/core/schema.h"
#include "vsing/servo/task.h"

namespace vsing::servo {

/// The `position` options of a controller: w_pos and λ of eq. (18) and (19), the goal (camera centre in the
/// world frame).
struct PositionOptions {
  bool enabled = false;
  double weight = 1.0, gain = 1.0;
  Vec3 goal = Vec3::Zero();
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.flag("enabled", o.enabled, "on when the section is given (enabled: false keeps it off)");
    v.number("weight", o.weight, config::at_least(0), "", "w_pos, the position task's weight in eq. (19)");
    v.number("gain", o.gain, config::at_least(0), "1/s", "λ of eq. (18)");
    v.custom("goal", "point [x, y, z] or 'desired'", "camera centre to reach, in the world frame (required)");
  }
};

/// Eq. (18): e_pos = c_R_w (c_goal − c), J = [I₃ 0], r = λ e_pos (moves the centre toward the goal).
class PositionTask : public Task {
 public:
  explicit PositionTask(const Vec3& w_goal) : w_goal_(w_goal) {}
  std::string name() const override { return "position"; }
  int dim(const ServoScene&) const override { return 3; }
  void update(const TaskInput& in, double gain, TaskRows& out) const override;
  std::optional<VecX> quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const override;
  const Vec3& goal() const { return w_goal_; }

 private:
  Vec3 w_goal_;
};

}  // namespace vsing::servo
