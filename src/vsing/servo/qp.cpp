// Dense Goldfarb–Idnani dual active-set QP for 6 unknowns.
#include "vsing/servo/qp.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace vsing::servo {

std::string to_string(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::InvalidInput: return "invalid_input";
  }
  return "?";
}

namespace {
using SmallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using ActiveRows = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
}  // namespace

QpResult solve_qp(const QpProblem& p, const QpOptions& opt) {
  QpResult res;
  const int m = p.constraints();
  if (m > kMaxConstraints || p.b.size() != m || !p.H.allFinite() || !p.g.allFinite() || !p.A.allFinite() ||
      !p.b.allFinite()) {
    res.multipliers.setZero(std::min(m, kMaxConstraints));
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
  const Mat6 Hinv = llt.solve(Mat6::Identity());
  Vec6 x = -(Hinv * p.g);
  res.v = x;

  ConstraintVec norms(m);
  for (int i = 0; i < m; ++i) norms[i] = std::max(1.0, p.A.row(i).norm());
  int act[6];
  double u[6];
  int k = 0;
  bool is_active[kMaxConstraints] = {};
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
    res.v = x;
    res.multipliers.setZero(m);
    for (int j = 0; j < k; ++j) res.multipliers[act[j]] = u[j];
    res.active = k;
    return res;
  };

  int iter = 0;
  for (;;) {
    // The most violated inactive constraint (scaled by its row norm).
    int ip = -1;
    double worst = opt.feasibility_tol;
    for (int i = 0; i < m; ++i) {
      if (is_active[i]) continue;
      const double s = (p.A.row(i).dot(x) - p.b[i]) / norms[i];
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
      const Vec6 n = p.A.row(ip).transpose();
      const Vec6 Hn = Hinv * n;
      Vec6 dx;
      SmallVec du(k);
      if (k > 0) {
        ActiveRows N(k, 6);
        for (int j = 0; j < k; ++j) N.row(j) = p.A.row(act[j]);
        const SmallMat M = N * Hinv * N.transpose();
        du = -M.ldlt().solve(N * Hn);
        dx = -(Hn + Hinv * N.transpose() * du);
      } else {
        dx = -Hn;
      }
      const double curvature = -n.dot(dx);  // = dxᵀ H dx ≥ 0
      const bool dependent = !(curvature > 1e-13 * n.dot(Hn));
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
      const double s = n.dot(x) - p.b[ip];
      const double t1 = std::max(0.0, s) / curvature;
      const double t = std::min(t1, t2);
      x += t * dx;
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
