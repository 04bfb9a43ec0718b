// Dense Goldfarb–Idnani dual active-set QP for 6 unknowns.
#include "vsing/servo/qp.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <vector>

namespace vsing::servo {

std::string to_string(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::InvalidInput: return "invalid_input";
    case QpStatus::Inaccurate: return "inaccurate";
  }
  return "?";
}

namespace {
using ActiveCols = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
}  // namespace

// Works in the scaled variable y = Lᵀ v (H = L Lᵀ): the objective becomes ½‖y‖² + g̃ᵀy with g̃ = L⁻¹g and
// the constraints Ã y ≤ b with Ãᵀ = L⁻¹Aᵀ, so the active-set steps only need a QR of the active rows
// (no explicit H⁻¹, whose rounding ruins the active constraints when cond(H) is large near the cylinder).
QpResult solve_qp(const QpProblem& p, const QpOptions& opt) {
  QpResult res;
  const int m = p.constraints();
  if (p.b.size() != m || !p.H.allFinite() || !p.g.allFinite() || !p.A.allFinite() || !p.b.allFinite()) {
    res.multipliers.setZero(m);
    return res;
  }
  res.multipliers.setZero(m);
  const Mat6 Hs = 0.5 * (p.H + p.H.transpose());
  Eigen::LLT<Mat6> llt(Hs);
  const double hscale = Hs.diagonal().cwiseAbs().maxCoeff();
  if (llt.info() != Eigen::Success || !(hscale > 0) ||
      llt.matrixL().toDenseMatrix().diagonal().minCoeff() <= 1e-12 * std::sqrt(hscale)) {
    return res;  // InvalidInput: H must be positive definite
  }
  const Vec6 gt = llt.matrixL().solve(p.g);
  // Column i = ã_i. No rows, no solve: Eigen's triangular solve binds a reference to the first coefficient
  // of its right-hand side, a null pointer when it has no columns (UBSan: reference binding to null).
  Eigen::Matrix<double, 6, Eigen::Dynamic> At(6, m);
  if (m > 0) At = llt.matrixL().solve(p.A.transpose());
  auto to_v = [&](const Vec6& y) { return Vec6(llt.matrixU().solve(y)); };
  Vec6 y = -gt;
  res.v = to_v(y);

  ConstraintVec norms(m);
  for (int i = 0; i < m; ++i) norms[i] = std::max(1.0, p.A.row(i).norm());
  int act[6];
  double u[6];
  int k = 0;
  std::vector<char> is_active(static_cast<std::size_t>(m), 0);
  auto remove_active = [&](int j) {
    is_active[act[j]] = false;
    for (int q = j; q + 1 < k; ++q) {
      act[q] = act[q + 1];
      u[q] = u[q + 1];
    }
    --k;
  };
  auto finish = [&](QpStatus st) {
    res.status = st;
    res.v = to_v(y);
    res.multipliers.setZero(m);
    for (int j = 0; j < k; ++j) res.multipliers[act[j]] = u[j];
    res.active = k;
    if (st == QpStatus::Optimal) {
      // Every constraint, active ones included, must hold: otherwise accuracy was lost.
      for (int i = 0; i < m; ++i)
        if ((p.A.row(i).dot(res.v) - p.b[i]) / norms[i] > 1e3 * opt.feasibility_tol * (1 + std::abs(p.b[i])))
          res.status = QpStatus::Inaccurate;
    }
    if (!res.v.allFinite()) {
      res.v.setZero();
      res.status = QpStatus::Inaccurate;
    }
    return res;
  };

  int iter = 0;
  for (;;) {
    // The most violated inactive constraint (scaled by its row norm).
    int ip = -1;
    double worst = opt.feasibility_tol;
    for (int i = 0; i < m; ++i) {
      if (is_active[i]) continue;
      const double s = (At.col(i).dot(y) - p.b[i]) / norms[i];
      if (s > worst) {
        worst = s;
        ip = i;
      }
    }
    if (ip < 0) return finish(QpStatus::Optimal);
    double tp = 0;  // multiplier of constraint ip while it is being added
    for (;;) {
      if (++iter > opt.max_iterations) {
        res.iterations = iter - 1;
        return finish(QpStatus::MaxIterations);
      }
      res.iterations = iter;
      const Vec6 n = At.col(ip);
      // Step: dy = −(I − Q1 Q1ᵀ) ñ (stays on the active constraints), du = −R⁻¹ Q1ᵀ ñ.
      Vec6 dy;
      SmallVec du(k);
      if (k > 0) {
        ActiveCols N(6, k);
        for (int j = 0; j < k; ++j) N.col(j) = At.col(act[j]);
        const Eigen::HouseholderQR<ActiveCols> qr(N);
        const Mat6 Q = qr.householderQ();
        const SmallVec q1n = Q.leftCols(k).transpose() * n;
        dy = -(n - Q.leftCols(k) * q1n);
        du = -qr.matrixQR().topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(q1n);
      } else {
        dy = -n;
      }
      const double curvature = dy.squaredNorm();
      const bool dependent = k >= 6 || !(curvature > 1e-16 * n.squaredNorm());  // six active rows span R⁶
      // Dual step: the largest t keeping the active multipliers ≥ 0.
      double t2 = std::numeric_limits<double>::infinity();
      int jb = -1;
      const double du_tol = k > 0 ? 1e-13 * std::max(1.0, du.cwiseAbs().maxCoeff()) : 0.0;
      for (int j = 0; j < k; ++j) {
        if (du[j] < -du_tol) {
          const double t = -u[j] / du[j];
          if (t < t2) {
            t2 = t;
            jb = j;
          }
        }
      }
      if (dependent) {
        if (jb < 0) return finish(QpStatus::Infeasible);
        for (int j = 0; j < k; ++j) u[j] += t2 * du[j];
        tp += t2;
        remove_active(jb);
        continue;
      }
      const double s = n.dot(y) - p.b[ip];
      const double t1 = std::max(0.0, s) / curvature;
      const double t = std::min(t1, t2);
      y += t * dy;
      for (int j = 0; j < k; ++j) u[j] += t * du[j];
      tp += t;
      if (t1 <= t2) {
        act[k] = ip;
        u[k] = tp;
        is_active[ip] = true;
        ++k;
        break;
      }
      remove_active(jb);
    }
  }
}

}  // namespace vsing::servo
