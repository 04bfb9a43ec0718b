// Weighted least squares, constrained QP, strict priorities and the classical pseudo-inverse law.
#include "vsing/servo/solver.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cassert>
#include <cmath>
#include <algorithm>
#include <map>

namespace vsing::servo {

std::string to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Ok: return "ok";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::Failed: return "failed";
  }
  return "?";
}

void TaskStack::reserve_constraints(int n) {
  if (A.rows() < n) {
    A.conservativeResize(n, 6);
    b.conservativeResize(n);
  }
}

void TaskStack::add_constraint(const Row6& a, double bi) {
  if (rows >= A.rows()) reserve_constraints(std::max(2 * static_cast<int>(A.rows()), rows + 1));
  A.row(rows) = a;
  b[rows] = bi;
  ++rows;
}

void normal_equations(const TaskStack& stack, Mat6& H, Vec6& g) {
  H.setZero();
  g.setZero();
  // Row by row: fixed-size rank-one updates (the dynamic-row products cost several times more here).
  for (const auto& t : stack.tasks) {
    const TaskRows& r = *t.rows;
    if (r.identity) {
      // Row i is e_i: w e_i e_iᵀ and −r_i w e_i, the terms of the dense update below that are not exact zeros.
      assert(r.J.isApprox(TaskMat::Identity(r.J.rows(), 6), 0.0));
      for (int i = 0; i < r.J.rows(); ++i) {
        H(i, i) += t.weight;
        g[i] -= r.r[i] * t.weight;
      }
      continue;
    }
    for (int i = 0; i < r.J.rows(); ++i) {
      const Row6 j = r.J.row(i);
      const Row6 wj = t.weight * j;
      H.noalias() += wj.transpose() * j;
      g.noalias() -= r.r[i] * wj.transpose();
    }
  }
}

namespace {
Vec6 pinv_solve(const Mat6& H, const Vec6& rhs, double rtol) {
  Eigen::JacobiSVD<Mat6> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec6 sv = svd.singularValues();
  Vec6 y = svd.matrixU().transpose() * rhs;
  for (int i = 0; i < 6; ++i) y[i] = sv[i] > rtol * sv[0] && sv[i] > 0 ? y[i] / sv[i] : 0.0;
  return svd.matrixV() * y;
}

Vec6 closed_form(const Mat6& H, const Vec6& g) {
  Eigen::LDLT<Mat6> ldlt(H);
  const double scale = H.diagonal().cwiseAbs().maxCoeff();
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() && scale > 0 &&
      ldlt.vectorD().minCoeff() > 1e-13 * scale) {
    Vec6 v = -ldlt.solve(g);
    if (v.allFinite()) return v;
  }
  if (!(scale > 0) || !H.allFinite() || !g.allFinite()) return Vec6::Zero();
  return pinv_solve(H, -g, 1e-13);
}
}  // namespace

SolveOutput WeightedLeastSquares::solve(const TaskStack& stack) const {
  assert(stack.constraints() == 0);
  Mat6 H;
  Vec6 g;
  normal_equations(stack, H, g);
  SolveOutput out;
  out.v = closed_form(H, g);
  if (!H.allFinite() || !g.allFinite()) out.status = SolveStatus::Failed;  // v = 0 is no solution: say so
  return out;
}

SolveOutput ActiveSetSolver::solve(const TaskStack& stack) const {
  QpProblem p;
  normal_equations(stack, p.H, p.g);
  p.A = stack.A.topRows(stack.rows);
  p.b = stack.b.head(stack.rows);
  const QpResult r = solve_qp(p, opt_);
  SolveOutput out;
  out.qp = r.status;
  out.iterations = r.iterations;
  if (r.status == QpStatus::Optimal) {
    out.v = r.v;
    return out;
  }
  out.status = r.status == QpStatus::Infeasible ? SolveStatus::Infeasible : SolveStatus::Failed;
  // Fallback: the unconstrained solution scaled into the constraints that v = 0 meets; v = 0 when the
  // problem itself holds non-finite numbers.
  if (!(p.H.allFinite() && p.g.allFinite() && p.A.allFinite() && p.b.allFinite())) {
    out.v.setZero();
    return out;
  }
  Vec6 v = closed_form(p.H, p.g);
  double alpha = 1.0;
  for (int i = 0; i < p.constraints(); ++i) {
    if (p.b[i] < 0) continue;
    const double av = p.A.row(i).dot(v);
    if (av > p.b[i]) alpha = std::min(alpha, p.b[i] / av);
  }
  out.v = alpha * v;
  if (!out.v.allFinite()) out.v.setZero();
  return out;
}

SolveOutput HierarchicalSolver::solve(const TaskStack& stack) const {
  assert(stack.constraints() == 0);
  std::map<int, std::vector<const StackEntry*>> levels;
  for (const auto& t : stack.tasks) levels[t.level].push_back(&t);
  Vec6 v = Vec6::Zero();
  Mat6 N = Mat6::Identity();
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 4 * kMaxTaskRows, 6>;
  using RowsVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4 * kMaxTaskRows, 1>;
  for (const auto& [lvl, entries] : levels) {
    (void)lvl;
    int rows = 0;
    for (const auto* e : entries) rows += static_cast<int>(e->rows->J.rows());
    if (rows > 4 * kMaxTaskRows) rows = 4 * kMaxTaskRows;
    Rows J(rows, 6);
    RowsVec r(rows);
    int at = 0;
    for (const auto* e : entries) {
      const int m = static_cast<int>(e->rows->J.rows());
      if (at + m > rows) break;
      const double sw = std::sqrt(std::max(0.0, e->weight));
      J.middleRows(at, m) = sw * e->rows->J;
      r.segment(at, m) = sw * e->rows->r;
      at += m;
    }
    // SVD of (JN)ᵀ (6 × rows: a dynamic column count, so thin factors are allowed): JN = V Σ Uᵀ with U the
    // right singular vectors of JN.
    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 4 * kMaxTaskRows> JNt = (J * N).transpose();
    Eigen::JacobiSVD<Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 4 * kMaxTaskRows>> svd(
        JNt, Eigen::ComputeFullU | Eigen::ComputeThinV);
    const auto& sv = svd.singularValues();
    // Threshold relative to J itself, not to JN: once the levels above use up a direction, JN is rounding
    // noise there, and inverting it relative to its own size would let this level overwrite them.
    const double tol = rtol_ * std::max(1e-300, J.norm());
    if (sv.size() == 0 || !(sv[0] > tol)) continue;
    const int k = static_cast<int>(sv.size());
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> y = svd.matrixV().transpose() * (r - J * v);
    Mat6 P = Mat6::Zero();  // (JN)⁺ (JN): projector on the kept right singular vectors
    Vec6 z = Vec6::Zero();
    for (int i = 0; i < k; ++i) {
      if (!(sv[i] > tol)) continue;
      z += svd.matrixU().col(i) * (y[i] / sv[i]);
      P += svd.matrixU().col(i) * svd.matrixU().col(i).transpose();
    }
    v += N * z;
    N = N - N * P;  // N·(I − (JN)⁺JN); N z already lies in range(N) since z ∈ row space of JN
  }
  SolveOutput out;
  out.v = v.allFinite() ? v : Vec6::Zero();
  if (!v.allFinite()) out.status = SolveStatus::Failed;
  return out;
}

Vec6 classical_velocity(const MatX6& L, const VecX& e, double gain, double rtol, double rcond_lower_bound) {
  if (L.rows() == 6) {
    // Square L (three points): L⁺ = L⁻¹ unless a singular value falls below rtol·σ₁. κ₂ ≤ 6 κ₁ and the LU
    // estimate of 1/κ₁ is taken with a margin of 100, so the fast path never replaces a truncated
    // pseudo-inverse; the SVD below handles the (rare) rest.
    const Mat6 Ls = L;
    const Eigen::PartialPivLU<Mat6> lu(Ls);
    // The estimate is a lower bound of ‖L⁻¹‖₁, so the estimated rcond is ≥ the true one ≥ the caller's
    // bound: a bound twice the threshold (a margin for rounding) decides without the estimate.
    if (rcond_lower_bound > 2 * 600.0 * rtol || lu.rcond() > 600.0 * rtol) {
      const Vec6 v = -gain * lu.solve(Vec6(e));
      if (v.allFinite()) return v;
    }
  }
  if (L.rows() > 6 && rcond_lower_bound > 2 * rtol) {
    // Tall L (n >= 4) of full column rank with σ_min ≥ 6·rcond_lower_bound·σ_max > rtol·σ_max (a margin of
    // 12): no singular value is truncated, so L⁺ e is the least-squares solution, which Householder QR gives
    // backward stably at a fraction of the SVD's cost (bench_servo: BM_SimulateRunEq19LambdaMinFourPoints).
    const Vec6 v = -gain * L.householderQr().solve(e);
    if (v.allFinite()) return v;
  }
  // SVD of Lᵀ (6 × 2n, dynamic columns: thin factors allowed): L = V Σ Uᵀ, L⁺ e = U Σ⁺ Vᵀ e.
  const Eigen::Matrix<double, 6, Eigen::Dynamic> Lt = L.transpose();
  Eigen::JacobiSVD<Eigen::Matrix<double, 6, Eigen::Dynamic>> svd(Lt, Eigen::ComputeFullU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const VecX y = svd.matrixV().transpose() * e;
  Vec6 v = Vec6::Zero();
  for (int i = 0; i < sv.size(); ++i)
    if (sv[i] > rtol * sv[0]) v += svd.matrixU().col(i) * (y[i] / sv[i]);
  v *= -gain;
  return v.allFinite() ? v : Vec6::Zero();
}

}  // namespace vsing::servo
