// FIM optimality metrics m(F) and their derivatives: with respect to the image coordinates with depths
// held (the paper's L_F, eq. 11 and 14, generalized to n points and to det, log det, λ_min, soft-min), with
// respect to the depths, and with respect to the camera velocity (eq. 15, and the full derivative).
#pragma once

#include <string>

#include "vsing/core/projection.h"
#include "vsing/core/schema.h"

namespace vsing {

enum class MetricKind { Trace, Det, LogDet, LambdaMin, SoftMin };

/// "trace", "det", "logdet", "lambda_min", "softmin". Throws vsing::Error naming the valid choices.
MetricKind parse_metric(const std::string& name);
std::string to_string(MetricKind kind);
inline config::Choices<MetricKind> metric_choices() {
  return config::choices<MetricKind>({MetricKind::Trace, MetricKind::Det, MetricKind::LogDet, MetricKind::LambdaMin, MetricKind::SoftMin},
                                     &to_string, &parse_metric);
}

struct MetricSpec {
  MetricKind kind = MetricKind::Trace;
  /// Temperature τ of the soft-min m = −τ log Σ exp(−λ_i / τ) (≤ λ_min, → λ_min as τ → 0).
  double softmin_tau = 0.05;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.choice("metric", o.kind, metric_choices(), "m(F): T-, D-, log D- or E-optimality, or the soft-min of F's eigenvalues");
    v.number("softmin_tau", o.softmin_tau, config::greater_than(0), "", "τ of the soft-min m = −τ log Σ exp(−λ_i / τ)");
  }
};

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

/// The smallest eigenpair of F carried from one call to the next (one per servo run): λ_min needs only it,
/// and along a trajectory the previous eigenvector is an excellent start.
struct EigenWarmStart {
  bool valid = false;
  Vec6 u = Vec6::Zero();
  bool has_previous = false;       ///< u_previous holds the eigenvector of the call before (start extrapolation)
  Vec6 u_previous = Vec6::Zero();
  long warm_solves = 0, full_solves = 0;  ///< how each call was answered (tests, benchmarks)
  long iterations = 0;                    ///< inverse-iteration steps over all warm calls
};

/// Smallest eigenpair (λ, u) of a symmetric positive semi-definite F by shifted inverse iteration from
/// `warm.u`, the shift renewed every step at σ = ρ − ‖r‖ (ρ the Rayleigh quotient, r the residual): quadratic
/// convergence from a good start. Every shift is proven below λ_min by a successful Cholesky factorization of
/// F − σI (Sylvester's inertia; else σ = −64 ε‖F‖), so the iteration converges to the smallest eigenpair; the
/// result is accepted when ‖r‖ ≤ 64 ε‖F‖_max and F − (ρ − m)I is positive definite (m = 2‖r‖ + 64 ε‖F‖ +
/// 1e-9 ρ: nothing below). Otherwise — no valid warm start, 8 steps without convergence (a near-double
/// λ_min), non-finite input — the full SelfAdjointEigenSolver (metric_of_fisher's numbers). Updates warm;
/// λ is clamped at 0 like metric_of_fisher's.
void smallest_eigenpair(const Mat6& F, EigenWarmStart& warm, double& lambda, Vec6& u);

/// metric_gradient into `out`, allocation-free once `out` has held n points (up to 16; beyond, as above).
/// With `warm`, λ_min uses smallest_eigenpair (results within ~1e-12 relative of the cold path).
void metric_gradient(const Features& f, const VecX& s, const MetricSpec& spec, MetricGradient& out,
                     EigenWarmStart* warm = nullptr);

/// m at one set of features (value only; same numbers as metric_gradient().value).
double metric_value(const Features& f, const VecX& s, const MetricSpec& spec);

}  // namespace vsing
