// Tests of vsing/servo/qp: the active-set QP against CGAL's exact QP solver and NLopt SLSQP on random
// problems (incl. degenerate and infeasible ones) and KKT conditions (the solvers on top: test_solver.cpp).
// CGAL stays in this translation unit.
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gtest/gtest.h>

#include <Eigen/QR>

#include <nlopt.hpp>
#include <random>

#include "vsing/servo/qp.h"
#include "vsing/servo/solver.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
QpProblem random_problem(std::mt19937& rng, int m, bool degenerate) {
  std::normal_distribution<double> g;
  QpProblem p;
  Mat6 M;
  for (int i = 0; i < 36; ++i) M(i) = g(rng);
  p.H = M.transpose() * M + 0.1 * Mat6::Identity();
  for (int i = 0; i < 6; ++i) p.g[i] = 3 * g(rng);
  p.A.resize(m, 6);
  p.b.resize(m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < 6; ++j) p.A(i, j) = g(rng);
    p.b[i] = g(rng);
  }
  if (degenerate && m >= 4) {
    p.A.row(1) = p.A.row(0);  // a duplicated constraint
    p.b[1] = p.b[0];
    p.A.row(3) = 2.0 * p.A.row(2);  // a scaled copy, tighter
    p.b[3] = 2.0 * p.b[2] - 0.1;
  }
  return p;
}

struct Oracle {
  bool feasible = false;
  Vec6 v = Vec6::Zero();
};

Oracle cgal_solve(const QpProblem& p) {
  CGAL::Quadratic_program<double> qp(CGAL::SMALLER, false, 0, false, 0);
  for (int i = 0; i < p.constraints(); ++i) {
    for (int j = 0; j < 6; ++j) qp.set_a(j, i, p.A(i, j));
    qp.set_b(i, p.b[i]);
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) qp.set_d(i, j, p.H(i, j));  // CGAL's 2D = H for ½ vᵀ H v
    qp.set_c(i, p.g[i]);
  }
  const auto s = CGAL::solve_quadratic_program(qp, CGAL::Gmpzf());
  Oracle o;
  o.feasible = !s.is_infeasible();
  if (o.feasible) {
    int j = 0;
    for (auto it = s.variable_values_begin(); it != s.variable_values_end(); ++it, ++j) o.v[j] = CGAL::to_double(*it);
  }
  return o;
}

struct NlData {
  const QpProblem* p;
  int row;
};
double nl_obj(unsigned, const double* x, double* grad, void* d) {
  const QpProblem& p = *static_cast<const QpProblem*>(d);
  const Eigen::Map<const Vec6> v(x);
  const Vec6 gr = p.H * v + p.g;
  if (grad) {
    Eigen::Map<Vec6> gm(grad);
    gm = gr;
  }
  return 0.5 * v.dot(p.H * v) + p.g.dot(v);
}
double nl_con(unsigned, const double* x, double* grad, void* d) {
  const NlData& nd = *static_cast<const NlData*>(d);
  const Eigen::Map<const Vec6> v(x);
  if (grad) {
    Eigen::Map<Vec6> gm(grad);
    gm = nd.p->A.row(nd.row).transpose();
  }
  return nd.p->A.row(nd.row).dot(v) - nd.p->b[nd.row];
}
Vec6 nlopt_solve(const QpProblem& p, const Vec6& x0) {
  nlopt::opt opt(nlopt::LD_SLSQP, 6);
  opt.set_min_objective(nl_obj, const_cast<QpProblem*>(&p));
  std::vector<NlData> data(p.constraints());
  for (int i = 0; i < p.constraints(); ++i) {
    data[i] = {&p, i};
    opt.add_inequality_constraint(nl_con, &data[i], 1e-12);
  }
  opt.set_xtol_rel(1e-12);
  opt.set_ftol_rel(1e-14);
  opt.set_maxeval(2000);
  std::vector<double> x(x0.data(), x0.data() + 6);
  double f;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
  }
  return Eigen::Map<Vec6>(x.data());
}
}  // namespace

TEST(ServoQp, MatchesCgalExactSolverOnRandomProblems) {
  std::mt19937 rng(11);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int m = 4 + trial % 14;
    const QpProblem p = random_problem(rng, m, trial % 3 == 0);
    const QpResult r = solve_qp(p);
    const Oracle o = cgal_solve(p);
    ASSERT_TRUE(r.v.allFinite());
    if (!o.feasible) {
      EXPECT_EQ(r.status, QpStatus::Infeasible) << "trial " << trial;
      ++infeasible;
      continue;
    }
    ++feasible;
    ASSERT_EQ(r.status, QpStatus::Optimal) << "trial " << trial;
    // CGAL is exact (Gmpzf); ours is double: agreement to ~1e-8 relative is the conditioning of H (≥ 0.1 I).
    EXPECT_LT((r.v - o.v).norm(), 1e-7 * (1 + o.v.norm())) << "trial " << trial;
    // KKT: stationarity H v + g + Aᵀ λ = 0, λ ≥ 0, complementarity.
    const Vec6 stat = p.H * r.v + p.g + p.A.transpose() * r.multipliers;
    EXPECT_LT(stat.norm(), 1e-8 * (1 + p.g.norm()));
    for (int i = 0; i < m; ++i) {
      EXPECT_GE(r.multipliers[i], 0.0);
      EXPECT_LE(p.A.row(i).dot(r.v) - p.b[i], 1e-8);
      // Complementarity: a constraint with a positive multiplier is tight (to round-off of ‖a‖‖v‖).
      if (r.multipliers[i] > 1e-12) {
        EXPECT_LT(std::abs(p.A.row(i).dot(r.v) - p.b[i]), 1e-9 * (1 + std::abs(p.b[i]) + p.A.row(i).norm() * r.v.norm()));
      }
    }
  }
  EXPECT_GT(feasible, 60);  // the random set covers both outcomes
  EXPECT_GT(infeasible, 0);
}

TEST(ServoQp, MatchesNloptSlsqpOnFeasibleProblems) {
  std::mt19937 rng(12);
  int compared = 0, agree = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const QpProblem p = random_problem(rng, 8, false);
    const QpResult r = solve_qp(p);
    if (r.status != QpStatus::Optimal) continue;
    const Vec6 x = nlopt_solve(p, Vec6::Zero());
    // SLSQP is a local SQP method that sometimes stops early; ours must never be worse than a feasible
    // SLSQP point, and must agree with it (to the ~1e-6 that SLSQP reaches with the tolerances set here) on most problems.
    const double viol = (p.A * x - p.b).maxCoeff();
    const double f_ours = 0.5 * r.v.dot(p.H * r.v) + p.g.dot(r.v), f_nl = 0.5 * x.dot(p.H * x) + p.g.dot(x);
    if (viol <= 1e-8) {
      EXPECT_LE(f_ours, f_nl + 1e-9 * (1 + std::abs(f_nl))) << "trial " << trial;
    }
    agree += (r.v - x).norm() < 1e-5 * (1 + r.v.norm());
    ++compared;
  }
  EXPECT_GT(compared, 30);
  EXPECT_GE(agree, compared * 9 / 10);
}

TEST(ServoQp, InfeasibleAndInvalidProblemsGiveAStatusNeverNaN) {
  QpProblem p;
  p.g << 1, 2, 3, 4, 5, 6;
  p.A.resize(2, 6);
  p.b.resize(2);
  p.A.setZero();
  p.A(0, 0) = 1;
  p.b[0] = -1;  // v0 ≤ −1
  p.A(1, 0) = -1;
  p.b[1] = -1;  // v0 ≥ 1
  QpResult r = solve_qp(p);
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_TRUE(r.v.allFinite());
  p.H(2, 2) = -1;  // not positive definite
  r = solve_qp(p);
  EXPECT_EQ(r.status, QpStatus::InvalidInput);
  EXPECT_TRUE(r.v.allFinite());
  p.H.setIdentity();
  p.g[0] = std::nan("");
  r = solve_qp(p);
  EXPECT_EQ(r.status, QpStatus::InvalidInput);
  EXPECT_TRUE(r.v.allFinite());
}

TEST(ServoQp, BoxBoundsClipTheUnconstrainedMinimumOfASeparableProblem) {
  // H = I, g = −(3, −3, 0.5, 0, 0, 0), |v_i| ≤ 1: the solution is the clipped −g = (1, −1, 0.5, 0, 0, 0).
  QpProblem p;
  p.g << -3, 3, -0.5, 0, 0, 0;
  for (int i = 0; i < 6; ++i) {
    Row6 a = Row6::Zero();
    a[i] = 1;
    const int m = p.constraints();
    p.A.conservativeResize(m + 2, 6);
    p.b.conservativeResize(m + 2);
    p.A.row(m) = a;
    p.A.row(m + 1) = -a;
    p.b[m] = p.b[m + 1] = 1;
  }
  const QpResult r = solve_qp(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  Vec6 expect;
  expect << 1, -1, 0.5, 0, 0, 0;
  EXPECT_LT((r.v - expect).norm(), 1e-14);
  EXPECT_EQ(r.active, 2);
}
