// The generic finite-difference tester of the servo's tasks and constraints: the rows a task or constraint
// writes at a pose must be the derivatives, along the camera velocity v, of the quantity it declares
// (q(w_T_lin · exp([δ])) at δ = 0), by central differences (check_jacobian.h).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "support/check_jacobian.h"
#include "vsing/core/interaction.h"
#include "vsing/servo/constraint.h"
#include "vsing/servo/solver.h"
#include "vsing/servo/task.h"

namespace vsing::test {

/// J (m × 6) against central differences of q(w_T_c.moved(δ, 1)) in δ, both divided by max |J| so that
/// quantities spanning many orders of magnitude (det F) get a relative tolerance. Step 1e-5 (the moved
/// pose's rotation is exact to ε, so the truncation error O(h²) dominates; rtol 1e-6 leaves a factor of
/// ~100 over it without hiding a wrong term, which is O(1) relative).
inline ::testing::AssertionResult check_rows_fd(const std::string& what, const Eigen::MatrixXd& J,
                                                const std::function<Eigen::VectorXd(const Pose&)>& q,
                                                const Pose& w_T_c, double rtol = 1e-6, double h = 1e-5) {
  const double scale = std::max(1e-300, J.cwiseAbs().maxCoeff());
  auto qs = [&](const Eigen::VectorXd& d) { return Eigen::VectorXd(q(w_T_c.moved(Vec6(d), 1.0)) / scale); };
  return check_jacobian(what, J / scale, qs, Eigen::VectorXd::Zero(6), rtol, h);
}

/// What check_task did: the rows were compared (true) or the task's J is a model (quantity() = nullopt).
enum class Checked { Derivative, Model };

/// Updates `task` at w_T_c (true features), checks dim() against the rows, a finite non-degenerate row
/// set, and J against the derivative of task.quantity(). `checked` says whether J was a derivative.
inline ::testing::AssertionResult check_task(const servo::Task& task, const servo::ServoScene& scene,
                                             const Pose& w_T_c, Checked* checked = nullptr, double gain = 0.7) {
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  const servo::TaskInput in{scene, w_T_c, f, L};
  servo::TaskRows rows;
  task.update(in, gain, rows);
  if (rows.J.rows() != task.dim(scene))
    return ::testing::AssertionFailure() << task.name() << ": dim() = " << task.dim(scene) << " but " << rows.J.rows()
                                         << " rows";
  if (rows.degenerate || !Eigen::MatrixXd(rows.J).allFinite() || !Eigen::VectorXd(rows.r).allFinite())
    return ::testing::AssertionFailure() << task.name() << ": degenerate or non-finite rows at a regular pose";
  const auto q0 = task.quantity(scene, w_T_c, w_T_c);
  if (checked) *checked = q0 ? Checked::Derivative : Checked::Model;
  if (!q0) return ::testing::AssertionSuccess();
  return check_rows_fd(task.name(), Eigen::MatrixXd(rows.J),
                       [&](const Pose& p) { return Eigen::VectorXd(*task.quantity(scene, p, w_T_c)); }, w_T_c);
}

/// Updates `c` at w_T_c (true features), checks the rows against dim() (exactly dim() at a regular pose)
/// and against the derivative of c.quantity().
inline ::testing::AssertionResult check_constraint(const servo::Constraint& c, const servo::ServoScene& scene,
                                                   const Pose& w_T_c) {
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  const servo::TaskInput in{scene, w_T_c, f, L};
  servo::TaskStack stack;
  stack.reserve_constraints(c.dim(scene));
  c.update(in, stack);
  if (stack.constraints() != c.dim(scene))
    return ::testing::AssertionFailure() << c.name() << ": dim() = " << c.dim(scene) << " but " << stack.constraints()
                                         << " rows at a regular pose";
  const Eigen::MatrixXd A = stack.A.topRows(stack.constraints());
  if (!A.allFinite() || !stack.b.head(stack.constraints()).allFinite())
    return ::testing::AssertionFailure() << c.name() << ": non-finite rows";
  return check_rows_fd(c.name(), A, [&](const Pose& p) { return Eigen::VectorXd(c.quantity(scene, p, w_T_c)); }, w_T_c);
}

}  // namespace vsing::test
