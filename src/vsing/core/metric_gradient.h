// FIM optimality metrics m(F) and their derivatives: with respect to the image coordinates with depths
// held (the paper's L_F, eq. 11 and 14, generalized to n points and to det, log det, λ_min, soft-min), with
// respect to the depths, and with respect to the camera velocity (eq. 15, and the full derivative).
#pragma once

#include <string>

#include "vsing/core/projection.h"

namespace vsing {

enum class MetricKind { Trace, Det, LogDet, LambdaMin, SoftMin };

struct MetricSpec {
  MetricKind kind = MetricKind::Trace;
  /// Temperature τ of the soft-min m = −τ log Σ exp(−λ_i / τ) (≤ λ_min, → λ_min as τ → 0).
  double softmin_tau = 0.05;
};

/// "trace", "det", "logdet", "lambda_min", "softmin". Throws vsing::Error naming the valid choices.
MetricKind parse_metric(const std::string& name);
std::string to_string(MetricKind kind);

/// m(F) and its matrix gradient G = ∂m/∂F (symmetric): I (trace), det(F) F⁻¹ = adj F (det), F⁻¹ (log det),
/// u uᵀ (λ_min, u its unit eigenvector; valid while λ_min is simple), Σ w_i u_i u_iᵀ with softmax weights
/// (soft-min). Computed from the eigen-decomposition of F, so adj F stays finite on the cylinder.
struct MetricValue {
  double value = 0;
  Mat6 G = Mat6::Zero();
};
MetricValue metric_of_fisher(const Mat6& F, const MetricSpec& spec);

/// Derivatives of m(F(L(p, Z))) at one pose.
struct MetricGradient {
  double value = 0;
  RowX d_image;       ///< ∂m/∂(x1, y1, ..., xn, yn), depths held: the paper's L_F (eq. 11, 14)
  RowX d_depth;       ///< ∂m/∂(Z1, ..., Zn), image coordinates held
  Row6 d_v_paper;     ///< L_F L: the paper's ṁ = L_F L v (eq. 15), which ignores the depth change
  Row6 d_v_full;      ///< L_F L + Σ_i ∂m/∂Z_i L_Zi with L_Zi = [0, 0, −1, −y_i Z_i, x_i Z_i, 0]
};

/// s: diagonal of S (size 2n). dm = ⟨G, dF⟩, dF = dLᵀ S L + Lᵀ S dL, hence ∂m/∂q = 2 ⟨S L G, ∂L/∂q⟩.
MetricGradient metric_gradient(const Features& f, const VecX& s, const MetricSpec& spec);

/// m at one set of features (value only; same numbers as metric_gradient().value).
double metric_value(const Features& f, const VecX& s, const MetricSpec& spec);

}  // namespace vsing
