// FIM metric values and their derivatives.
#include "vsing/core/metric_gradient.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"

namespace vsing {

MetricKind parse_metric(const std::string& name) {
  if (name == "trace") return MetricKind::Trace;
  if (name == "det") return MetricKind::Det;
  if (name == "logdet") return MetricKind::LogDet;
  if (name == "lambda_min") return MetricKind::LambdaMin;
  if (name == "softmin") return MetricKind::SoftMin;
  throw Error("unknown metric '" + name + "': expected one of trace, det, logdet, lambda_min, softmin");
}

std::string to_string(MetricKind kind) {
  switch (kind) {
    case MetricKind::Trace: return "trace";
    case MetricKind::Det: return "det";
    case MetricKind::LogDet: return "logdet";
    case MetricKind::LambdaMin: return "lambda_min";
    case MetricKind::SoftMin: return "softmin";
  }
  return "?";
}

MetricValue metric_of_fisher(const Mat6& F, const MetricSpec& spec) {
  MetricValue out;
  if (spec.kind == MetricKind::Trace) {
    out.value = F.trace();
    out.G.setIdentity();
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Mat6> es(F);
  const Vec6 lam = es.eigenvalues().cwiseMax(0.0);  // ascending
  const Mat6& U = es.eigenvectors();
  Vec6 w = Vec6::Zero();
  switch (spec.kind) {
    case MetricKind::Det: {
      out.value = lam.prod();
      for (int i = 0; i < 6; ++i) {
        double p = 1.0;
        for (int j = 0; j < 6; ++j)
          if (j != i) p *= lam[j];
        w[i] = p;
      }
      break;
    }
    case MetricKind::LogDet: {
      out.value = lam.array().log().sum();
      w = lam.cwiseInverse();
      break;
    }
    case MetricKind::LambdaMin: {
      out.value = lam[0];
      w.setZero();
      w[0] = 1.0;
      break;
    }
    case MetricKind::SoftMin: {
      const double tau = spec.softmin_tau;
      // Shifted by λ_min for overflow-free exponentials.
      const Vec6 e = (-(lam.array() - lam[0]) / tau).exp().matrix();
      const double sum = e.sum();
      out.value = lam[0] - tau * std::log(sum);
      w = e / sum;
      break;
    }
    case MetricKind::Trace: break;
  }
  out.G = U * w.asDiagonal() * U.transpose();
  return out;
}

namespace {
// For square L, det F = det(L)² ∏ s from a pivoted LU: accurate to ε·cond(L) where the eigenvalues of F
// are only accurate to ε·λ_max absolutely.
MetricValue stable_metric(const MatX6& L, const VecX& s, const MetricSpec& spec) {
  MetricValue mv = metric_of_fisher(fisher_information(L, s), spec);
  if (L.rows() == 6 && (spec.kind == MetricKind::Det || spec.kind == MetricKind::LogDet)) {
    const double logdet = 2.0 * std::log(std::abs(Mat6(L).partialPivLu().determinant())) + s.array().log().sum();
    mv.value = spec.kind == MetricKind::LogDet ? logdet : std::exp(logdet);
  }
  return mv;
}

void full_smallest(const Mat6& F, double& lambda, Vec6& u) {
  Eigen::SelfAdjointEigenSolver<Mat6> es(F);
  lambda = std::max(0.0, es.eigenvalues()[0]);
  u = es.eigenvectors().col(0);
}

// Up to 16 points the stacked L and B = 2 S L G live in fixed-capacity storage: no heap per call.
constexpr int kFastRows = 32;
using LFast = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kFastRows, 6>;

template <class LType>
void gradient_impl(const Features& f, const VecX& s, const MetricSpec& spec, MetricGradient& g, EigenWarmStart* warm,
                   LType& L, LType& B) {
  const int n = f.size();
  L.resize(2 * n, 6);
  for (int i = 0; i < n; ++i) L.template middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
  // F = Lᵀ S L as a sum of rank-one terms (fixed-size, no temporary of dynamic size).
  Mat6 F = Mat6::Zero();
  for (int r = 0; r < 2 * n; ++r) F.noalias() += s[r] * (L.row(r).transpose() * L.row(r));
  B.resize(2 * n, 6);
  if (spec.kind == MetricKind::LambdaMin && warm) {
    // G = u uᵀ: B = 2 S (L u) uᵀ, rank one.
    Vec6 u;
    smallest_eigenpair(F, *warm, g.value, u);
    for (int r = 0; r < 2 * n; ++r) B.row(r) = (2.0 * s[r] * L.row(r).dot(u)) * u.transpose();
  } else if (spec.kind == MetricKind::Trace) {
    g.value = F.trace();
    for (int r = 0; r < 2 * n; ++r) B.row(r) = 2.0 * s[r] * L.row(r);
  } else {
    // Square L with log det: the value and B come from the LU below, so F's eigen-decomposition is skipped.
    const bool square_logdet = n == 3 && spec.kind == MetricKind::LogDet;
    MetricValue mv;
    if (!square_logdet) mv = metric_of_fisher(F, spec);
    if (n == 3 && (spec.kind == MetricKind::Det || spec.kind == MetricKind::LogDet)) {
      const Mat6 Ls = L.template topRows<6>();
      const Eigen::PartialPivLU<Mat6> lu(Ls);
      const double logdet = 2.0 * std::log(std::abs(lu.determinant())) + s.array().log().sum();
      mv.value = spec.kind == MetricKind::LogDet ? logdet : std::exp(logdet);
      if (spec.kind == MetricKind::LogDet) {
        // d log det F = 2 tr(L⁻¹ dL) for square L: B = 2 L⁻ᵀ, accurate to ε·cond(L) where F⁻¹ from the
        // eigenvalues of F would only be accurate to ε·cond(L)².
        B = 2.0 * lu.inverse().transpose();
      }
    }
    g.value = mv.value;
    if (!square_logdet)
      for (int r = 0; r < 2 * n; ++r) B.row(r) = 2.0 * s[r] * (L.row(r) * mv.G);
  }
  g.d_image.resize(2 * n);
  g.d_depth.resize(n);
  g.d_v_full.setZero();
  g.d_v_paper.setZero();
  for (int i = 0; i < n; ++i) {
    const double x = f.xy[2 * i], y = f.xy[2 * i + 1], Z = f.Z[i], iz = 1.0 / Z;
    const Row6 bx = B.row(2 * i), by = B.row(2 * i + 1);
    // ∂L_x/∂x = [0 0 1/Z y −2x 0], ∂L_y/∂x = [0 0 0 0 −y −1], ∂L_x/∂y = [0 0 0 x 0 1],
    // ∂L_y/∂y = [0 0 1/Z 2y −x 0], ∂L_x/∂Z = [1/Z² 0 −x/Z² 0 0 0], ∂L_y/∂Z = [0 1/Z² −y/Z² 0 0 0].
    g.d_image[2 * i] = bx[2] * iz + bx[3] * y - 2 * bx[4] * x - by[4] * y - by[5];
    g.d_image[2 * i + 1] = bx[3] * x + bx[5] + by[2] * iz + 2 * by[3] * y - by[4] * x;
    g.d_depth[i] = iz * iz * (bx[0] - x * bx[2] + by[1] - y * by[2]);
    g.d_v_full += g.d_depth[i] * depth_interaction(x, y, Z);
    g.d_v_paper += g.d_image[2 * i] * L.row(2 * i) + g.d_image[2 * i + 1] * L.row(2 * i + 1);
  }
  g.d_v_full += g.d_v_paper;
}
}  // namespace

namespace {
// LDLᵀ factorization of F − σI for 6×6 without pivoting, unrolled at compile time (no square roots; Eigen's
// generic LLT costs several times more at this size). All pivots > 0 ⇔ F − σI positive definite
// (Sylvester's inertia): factor() returning true proves σ < λ_min.
struct Ldlt6 {
  double l[6][6];
  double inv_d[6];
  bool factor(const Mat6& A, double sigma) {
    double ld[6][6];  // ld[i][k] = l[i][k] d[k]
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
      double d = A(j, j) - sigma;
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) d -= ld[j][k] * l[j][k];
      if (!(d > 0)) return false;
      inv_d[j] = 1.0 / d;
#pragma GCC unroll 6
      for (int i = j + 1; i < 6; ++i) {
        double v = A(i, j);
#pragma GCC unroll 6
        for (int k = 0; k < j; ++k) v -= ld[i][k] * l[j][k];
        ld[i][j] = v;
        l[i][j] = v * inv_d[j];
      }
    }
    return true;
  }
  Vec6 solve(const Vec6& b) const {
    double y[6];
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i) {
      double v = b[i];
#pragma GCC unroll 6
      for (int k = 0; k < i; ++k) v -= l[i][k] * y[k];
      y[i] = v;
    }
    Vec6 x;
#pragma GCC unroll 6
    for (int i = 5; i >= 0; --i) {
      double v = y[i] * inv_d[i];
#pragma GCC unroll 6
      for (int k = i + 1; k < 6; ++k) v -= l[k][i] * x[k];
      x[i] = v;
    }
    return x;
  }
};
}  // namespace

void smallest_eigenpair(const Mat6& F, EigenWarmStart& w, double& lambda, Vec6& u) {
  const double scale = F.cwiseAbs().maxCoeff();
  if (w.valid && scale > 0 && F.allFinite()) {
    const double tol = 64 * std::numeric_limits<double>::epsilon() * scale;
    // Along a trajectory u moves smoothly: the linear extrapolation 2 u_k − u_{k−1} starts O(h²) away
    // instead of O(h), which saves inverse-iteration steps; the start only speeds up, the checks below decide.
    Vec6 x = w.u;
    if (w.has_previous) {
      const Vec6 p = 2.0 * w.u - w.u_previous;
      const double np = p.norm();
      if (np > 0.5 && std::isfinite(np)) x = p / np;
    }
    Vec6 Fx = F * x;
    double rho = x.dot(Fx), res = (Fx - rho * x).norm();
    bool converged = res <= tol;
    Ldlt6 facs[2];
    int cur = -1;          // the factorization in use (-1: none yet)
    double shift = 0;      // its shift: F − shift·I is proven positive definite
    double prev_res = res;
    // Shifted inverse iteration: σ = ρ − res is below λ_min when the start is closer to u₁ than the gap;
    // every σ is proven below λ_min by a successful factorization of F − σI, else σ = −tol (F ⪰ 0), so the
    // iteration can only converge to the smallest eigenpair. The shift is renewed (a new factorization)
    // once after the first step (the residual has then fallen by ~res/gap: the new shift converges in one
    // or two more steps) and afterwards while the residual falls slower than 20× per step.
    for (int it = 0; it < 8 && !converged; ++it) {
      if (cur < 0 || it == 1 || res > 0.05 * prev_res) {
        const int next = cur == 0 ? 1 : 0;
        const double sigma = rho - res - tol;
        if (facs[next].factor(F, sigma)) cur = next, shift = sigma;
        else if (cur < 0 && facs[next].factor(F, -tol)) cur = next, shift = -tol;
        else if (cur < 0) break;  // an earlier proven shift stays in use when a renewed one is not proven
      }
      const Vec6 y = facs[cur].solve(x);
      ++w.iterations;
      const double ny = y.norm();
      if (!(ny > 0) || !std::isfinite(ny)) break;
      x = y / ny;
      Fx.noalias() = F * x;
      rho = x.dot(Fx);
      prev_res = res;
      res = (Fx - rho * x).norm();
      converged = res <= tol;
    }
    if (converged) {
      // rho is an eigenvalue (within res); it is the smallest when F − (rho − m)I is positive definite. A
      // near-double λ_min (m covers it) leaves u anywhere in the pair's plane, as the full solver would.
      // The factorization in use proves it already when its shift is ≥ rho − m (F − (rho − m)I is then
      // F − shift·I plus a non-negative multiple of I); else one more factorization.
      const double m = 2 * res + tol + 1e-9 * std::abs(rho);
      if ((cur >= 0 && shift >= rho - m) || facs[0].factor(F, rho - m)) {
        lambda = std::max(0.0, rho);
        u = x;
        w.u_previous = w.u;
        w.has_previous = true;
        if (w.u_previous.dot(x) < 0) w.u_previous = -w.u_previous;  // u and −u are the same eigenvector
        w.u = x;
        ++w.warm_solves;
        return;
      }
    }
  }
  full_smallest(F, lambda, u);
  w.u = u;
  w.has_previous = false;  // the full solver's sign and, after a failed warm start, its vector are new
  w.valid = std::isfinite(lambda) && u.allFinite();
  ++w.full_solves;
}

void metric_gradient(const Features& f, const VecX& s, const MetricSpec& spec, MetricGradient& out,
                     EigenWarmStart* warm) {
  if (f.size() <= kFastRows / 2) {
    LFast L, B;
    gradient_impl(f, s, spec, out, warm, L, B);
  } else {
    MatX6 L, B;
    gradient_impl(f, s, spec, out, warm, L, B);
  }
}

MetricGradient metric_gradient(const Features& f, const VecX& s, const MetricSpec& spec) {
  MetricGradient g;
  metric_gradient(f, s, spec, g, nullptr);
  return g;
}

double metric_value(const Features& f, const VecX& s, const MetricSpec& spec) {
  return stable_metric(interaction_matrix(f), s, spec).value;
}

}  // namespace vsing
