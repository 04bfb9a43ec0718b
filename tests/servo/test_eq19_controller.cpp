// Tests of vsing/servo/eq19_controller: the configuration, not a step's rows, picks the closed form or the QP.
#include <gtest/gtest.h>

#include "vsing/servo/eq19_controller.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
/// One task J = I6, r = (1, 2, 3, 0, 0, 0): the unconstrained minimum of ½‖v − r‖² is v = r exactly.
TaskRows identity_task() {
  TaskRows t;
  t.J = TaskMat::Identity(6, 6);
  t.r = TaskVec::Zero(6);
  t.r << 1, 2, 3, 0, 0, 0;
  return t;
}
}  // namespace

TEST(ServoEq19Controller, UnconstrainedIsTheClosedForm) {
  const TaskRows t = identity_task();
  TaskStack st;
  st.tasks = {{&t, 1.0, 0}};
  const Eq19Controller c(false);
  EXPECT_FALSE(c.constrained());
  const SolveOutput out = c.solve(st);
  EXPECT_EQ(out.status, SolveStatus::Ok);
  EXPECT_LT((out.v - Vec6(t.r)).norm(), 1e-15);
  EXPECT_LT((out.v - WeightedLeastSquares().solve(st).v).norm(), 1e-15);
}

TEST(ServoEq19Controller, ConstrainedClipsAtTheBoundAndAgreesWithoutActiveRows) {
  const TaskRows t = identity_task();
  TaskStack st;
  st.tasks = {{&t, 1.0, 0}};
  const Eq19Controller c(true);
  EXPECT_TRUE(c.constrained());
  // No constraint row this step (e.g. the λ_min row dropped out): still the QP, with the same minimum v = r.
  EXPECT_LT((c.solve(st).v - Vec6(t.r)).norm(), 1e-12);
  // vx ≤ 0.5: the cost is separable (H = I), so the minimum clips vx to 0.5 and keeps the others at r.
  Row6 a = Row6::Zero();
  a[0] = 1.0;
  st.add_constraint(a, 0.5);
  const SolveOutput out = c.solve(st);
  EXPECT_EQ(out.status, SolveStatus::Ok);
  Vec6 expect;
  expect << 0.5, 2, 3, 0, 0, 0;
  EXPECT_LT((out.v - expect).norm(), 1e-12);
  EXPECT_LT((out.v - ActiveSetSolver().solve(st).v).norm(), 1e-15);
}
