// FIM metric values and their derivatives.
#include "vsing/core/metric_gradient.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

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
}  // namespace

MetricGradient metric_gradient(const Features& f, const VecX& s, const MetricSpec& spec) {
  const int n = f.size();
  const MatX6 L = interaction_matrix(f);
  const MetricValue mv = stable_metric(L, s, spec);
  // B = 2 S L G: ∂m/∂q = Σ_rows B_r · ∂L_r/∂q.
  MatX6 B;
  if (L.rows() == 6 && spec.kind == MetricKind::LogDet) {
    // d log det F = 2 tr(L⁻¹ dL) for square L: B = 2 L⁻ᵀ, accurate to ε·cond(L) where F⁻¹ from the
    // eigenvalues of F would only be accurate to ε·cond(L)².
    B = 2.0 * Mat6(L).partialPivLu().inverse().transpose();
  } else {
    B = 2.0 * s.asDiagonal() * L * mv.G;
  }
  MetricGradient g;
  g.value = mv.value;
  g.d_image.resize(2 * n);
  g.d_depth.resize(n);
  g.d_v_full.setZero();
  for (int i = 0; i < n; ++i) {
    const double x = f.xy[2 * i], y = f.xy[2 * i + 1], Z = f.Z[i], iz = 1.0 / Z;
    const Row6 bx = B.row(2 * i), by = B.row(2 * i + 1);
    Row6 dLx_dx, dLy_dx, dLx_dy, dLy_dy, dLx_dZ, dLy_dZ;
    dLx_dx << 0, 0, iz, y, -2 * x, 0;
    dLy_dx << 0, 0, 0, 0, -y, -1;
    dLx_dy << 0, 0, 0, x, 0, 1;
    dLy_dy << 0, 0, iz, 2 * y, -x, 0;
    dLx_dZ << iz * iz, 0, -x * iz * iz, 0, 0, 0;
    dLy_dZ << 0, iz * iz, -y * iz * iz, 0, 0, 0;
    g.d_image[2 * i] = bx.dot(dLx_dx) + by.dot(dLy_dx);
    g.d_image[2 * i + 1] = bx.dot(dLx_dy) + by.dot(dLy_dy);
    g.d_depth[i] = bx.dot(dLx_dZ) + by.dot(dLy_dZ);
    g.d_v_full += g.d_depth[i] * depth_interaction(x, y, Z);
  }
  g.d_v_paper = g.d_image * L;
  g.d_v_full += g.d_v_paper;
  return g;
}

double metric_value(const Features& f, const VecX& s, const MetricSpec& spec) {
  return stable_metric(interaction_matrix(f), s, spec).value;
}

}  // namespace vsing
