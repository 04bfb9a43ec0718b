// Eq. (19) of the paper, the weighted multi-task QP: one named place for the law the servo is built around.
#pragma once

#include "vsing/servo/solver.h"

namespace vsing::servo {

/// Eq. (19) (eq. 7 and 17 are its special cases):
///
///     v = argmin_v  w_vs f_vs(v) + w_F f_F(v) + w_pos f_pos(v) + w ‖v‖²    subject to  A v ≤ b,
///
/// with f_k(v) = ½‖J_k v − r_k‖² the stacked tasks (visual eq. 6, active vision eq. 16, position eq. 18;
/// the regularization entry is the paper's w‖v‖² = 2w·½‖v‖², see regularization_task.h) and the optional inequalities (velocity bounds, field of
/// view, λ_min(F) ≥ ε). The weights are the stack entries'. Without inequalities the minimum is the closed
/// form H v = −g, H = Σ w_k J_kᵀ J_k, g = −Σ w_k J_kᵀ r_k (WeightedLeastSquares); with them the active-set
/// QP (ActiveSetSolver). Which of the two is fixed by the configuration, not by the rows of one step, so a
/// step whose λ_min row drops out is solved the same way as its neighbours.
class Eq19Controller {
 public:
  explicit Eq19Controller(bool constrained, QpOptions qp = {}) : constrained_(constrained), qp_(qp) {}
  bool constrained() const { return constrained_; }
  SolveOutput solve(const TaskStack& stack) const {
    return constrained_ ? qp_.solve(stack) : closed_form_.solve(stack);
  }

 private:
  bool constrained_;
  WeightedLeastSquares closed_form_;
  ActiveSetSolver qp_;
};

}  // namespace vsing::servo
