// Tests of vsing/servo/solver: the weighted least squares against normal equations solved by hand and
// against the QP, the strict priorities keeping the higher levels exact, and the classical law v = −λ L⁺ e.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "vsing/servo/solver.h"

using namespace vsing;
using namespace vsing::servo;

TEST(ServoSolvers, WeightedLeastSquaresOfATwoTaskProblemSolvedByHand) {
  // Task a: J = I6, r = (1, ..., 1), weight 1. Task b: J = e1ᵀ, r = 3, weight 2. By hand:
  // H = I + 2 e1 e1ᵀ = diag(3, 1, 1, 1, 1, 1), Σ w Jᵀ r = (1 + 2·3, 1, 1, 1, 1, 1) = (7, 1, ...), so
  // v = (7/3, 1, 1, 1, 1, 1): vx is pulled from 1 towards 3 in the ratio of the weights 1 : 2.
  TaskRows a, b;
  a.J = TaskMat::Identity(6, 6);
  a.r = TaskVec::Ones(6);
  b.J = TaskMat::Zero(1, 6);
  b.J(0, 0) = 1.0;
  b.r = TaskVec::Constant(1, 3.0);
  TaskStack st;
  st.tasks = {{&a, 1.0, 0}, {&b, 2.0, 0}};
  Mat6 H;
  Vec6 g;
  normal_equations(st, H, g);
  Mat6 H_hand = Mat6::Identity();
  H_hand(0, 0) = 3.0;
  Vec6 rhs_hand = Vec6::Ones();
  rhs_hand[0] = 7.0;
  EXPECT_LT((H - H_hand).norm(), 1e-15);
  EXPECT_LT((g + rhs_hand).norm(), 1e-15);  // g = −Σ w Jᵀ r
  const SolveOutput out = WeightedLeastSquares().solve(st);
  EXPECT_EQ(out.status, SolveStatus::Ok);
  Vec6 v_hand = Vec6::Ones();
  v_hand[0] = 7.0 / 3.0;
  EXPECT_LT((out.v - v_hand).norm(), 1e-14);  // a diagonal system: exact up to rounding
}

TEST(ServoSolvers, ClosedFormEqualsTheQpWithoutConstraints) {
  std::mt19937 rng(13);
  std::normal_distribution<double> g;
  TaskRows a, b;
  a.J.resize(6, 6);
  a.r.resize(6);
  b.J.resize(3, 6);
  b.r.resize(3);
  for (int i = 0; i < 36; ++i) a.J(i) = g(rng);
  for (int i = 0; i < 18; ++i) b.J(i) = g(rng);
  for (int i = 0; i < 6; ++i) a.r[i] = g(rng);
  for (int i = 0; i < 3; ++i) b.r[i] = g(rng);
  TaskStack st;
  st.clear();
  st.tasks = {{&a, 1.0, 0}, {&b, 10.0, 1}};
  const Vec6 v1 = WeightedLeastSquares().solve(st).v;
  const Vec6 v2 = ActiveSetSolver().solve(st).v;
  // Normal equations by hand: (Σ w JᵀJ) v = Σ w Jᵀ r.
  const Mat6 H = a.J.transpose() * a.J + 10.0 * b.J.transpose() * b.J;
  const Vec6 rhs = a.J.transpose() * a.r + 10.0 * b.J.transpose() * b.r;
  const Vec6 v3 = H.fullPivLu().solve(rhs);
  EXPECT_LT((v1 - v3).norm(), 1e-10 * v3.norm());
  EXPECT_LT((v2 - v3).norm(), 1e-10 * v3.norm());
}

TEST(ServoSolvers, StrictPrioritiesKeepHigherLevelsExact) {
  std::mt19937 rng(14);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 10; ++trial) {
    TaskRows l0, l1, l2;
    l0.J.resize(3, 6);
    l0.r.resize(3);
    l1.J.resize(2, 6);
    l1.r.resize(2);
    l2.J.resize(6, 6);
    l2.r.resize(6);
    for (int i = 0; i < 18; ++i) l0.J(i) = g(rng);
    for (int i = 0; i < 12; ++i) l1.J(i) = g(rng);
    for (int i = 0; i < 36; ++i) l2.J(i) = g(rng);
    for (int i = 0; i < 3; ++i) l0.r[i] = g(rng);
    for (int i = 0; i < 2; ++i) l1.r[i] = g(rng);
    for (int i = 0; i < 6; ++i) l2.r[i] = g(rng);
    TaskStack st;
    st.clear();
    // A huge weight on the lowest level must not disturb the levels above (unlike weighting).
    st.tasks = {{&l2, 1e6, 2}, {&l0, 1.0, 0}, {&l1, 1.0, 1}};
    const Vec6 v = HierarchicalSolver().solve(st).v;
    EXPECT_LT((l0.J * v - l0.r).norm(), 1e-10 * (1 + l0.r.norm()));
    EXPECT_LT((l1.J * v - l1.r).norm(), 1e-9 * (1 + l1.r.norm()));
    // The weighted solution with the same weights violates level 0 (a sanity check of the test).
    const Vec6 vw = WeightedLeastSquares().solve(st).v;
    EXPECT_GT((l0.J * vw - l0.r).norm(), 1e-3);
  }
}

TEST(ServoSolvers, ClassicalLawIsMinusGainTimesInverseOnRegularL) {
  std::mt19937 rng(15);
  std::normal_distribution<double> g;
  MatX6 L(6, 6);
  for (int i = 0; i < 36; ++i) L(i) = g(rng);
  VecX e(6);
  for (int i = 0; i < 6; ++i) e[i] = g(rng);
  const Vec6 v = classical_velocity(L, e, 0.5);
  const Vec6 ref = -0.5 * Mat6(L).fullPivLu().solve(Vec6(e));
  EXPECT_LT((v - ref).norm(), 1e-10 * ref.norm());
  // Rank-deficient L: the pseudo-inverse stays finite.
  L.row(5) = L.row(4);
  EXPECT_TRUE(classical_velocity(L, e, 0.5).allFinite());
  // ... and equals the minimum-norm least-squares solution (the square fast path must hand it to the SVD).
  const Vec6 ref_pinv = -0.5 * Eigen::MatrixXd(L).completeOrthogonalDecomposition().solve(Eigen::VectorXd(e));
  EXPECT_LT((classical_velocity(L, e, 0.5) - ref_pinv).norm(), 1e-9 * ref_pinv.norm());
  // Four points (8 × 6): the least-squares pseudo-inverse (LᵀL)⁻¹Lᵀ.
  MatX6 L8(8, 6);
  VecX e8(8);
  for (int i = 0; i < 48; ++i) L8(i) = g(rng);
  for (int i = 0; i < 8; ++i) e8[i] = g(rng);
  const Vec6 ref8 = -0.5 * (L8.transpose() * L8).ldlt().solve(L8.transpose() * e8);
  EXPECT_LT((classical_velocity(L8, e8, 0.5) - ref8).norm(), 1e-10 * ref8.norm());
}
