// The inequality interface of the servo QP: a constraint writes rows a v ≤ b at each step, at most dim()
// of them, a number known before the first step (the stack sizes its storage with it). The constraints are
// in velocity_bounds.h, fov_constraint.h and lambda_min_constraint.h.
#pragma once

#include <string>

#include "vsing/core/pose.h"

#include "vsing/servo/task.h"

namespace vsing::servo {

struct TaskStack;

class Constraint {
 public:
  virtual ~Constraint() = default;
  virtual std::string name() const = 0;
  /// The most rows update() writes for this scene.
  virtual int dim(const ServoScene& scene) const = 0;
  /// Appends this step's rows to `stack` (at most dim(); fewer when a row cannot be linearized).
  virtual void update(const TaskInput& in, TaskStack& stack) const = 0;
  /// The quantities q(w_T_c) whose derivatives along v at `w_T_lin` (w_T_c = w_T_lin·exp([δ])) the rows a_i
  /// are, in the order update() writes them, for the generic finite-difference test.
  virtual VecX quantity(const ServoScene& scene, const Pose& w_T_c, const Pose& w_T_lin) const = 0;
};

}  // namespace vsing::servo
