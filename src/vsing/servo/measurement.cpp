// Measured features and the per-step reference quantities of a servo run.
#include "vsing/servo/measurement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"

namespace vsing::servo {

void FeatureMeasurement::measure(const Features& truth, Features& fm) {
  fm = truth;
  const int n = truth.size();
  if (noise_.image_sigma > 0)
    for (int i = 0; i < 2 * n; ++i) fm.xy[i] += noise_.image_sigma * gauss_(rng_);
  if (noise_.depth_bias != 0 || noise_.depth_sigma > 0)
    for (int i = 0; i < n; ++i)
      fm.Z[i] *= std::max(1e-3, 1.0 + noise_.depth_bias + noise_.depth_sigma * gauss_(rng_));
}

StepReference::StepReference(const ServoScene& scene, double classical_gain)
    : scene_(scene), gain_(classical_gain), L_(2 * static_cast<int>(scene.points.size()), 6) {
  s_max_ = scene.s.size() ? scene.s.cwiseAbs().maxCoeff() : 0.0;
}

double StepReference::sigma_min_lower_bound() {
  // Moderate entries only: then every metric of compute_metrics is finite (|det L| ≤ ∏ ‖row‖ for three points,
  // NaN by definition for n >= 4 and not logged on a Summary step; the products below stay far from
  // overflow) and the placeholders are honest. LᵀL is 6 × 6 for every n.
  if (L_.rows() < 6) return -1;
  const double lmax = L_.cwiseAbs().maxCoeff();
  if (!(lmax < 1e15) || !(s_max_ < 1e15) || !(s_max_ > 0)) return -1;
  Mat6 G = Mat6::Zero();  // LᵀL: its smallest eigenvalue is σ_min(L)²
  for (Eigen::Index r = 0; r < L_.rows(); ++r) G.noalias() += L_.row(r).transpose() * L_.row(r);
  double lambda = 0;
  Vec6 u;
  smallest_eigenpair(G, warm_, lambda, u);
  if (!std::isfinite(lambda)) return -1;
  // smallest_eigenpair proves λ_min ≥ λ − (2‖r‖ + 64ε‖G‖ + 1e-9 λ) (a factorization of G − (λ − m)I); the
  // margin below is wider (rounding of G itself and of that factorization), and σ_min from the exact path
  // is accurate to ~ε·σ_max: take 1e3·ε·σ_max off again.
  const double eps = std::numeric_limits<double>::epsilon();
  const double scale = G.cwiseAbs().maxCoeff();
  // λ_max(G) ≤ min(tr G, ‖G‖∞): an upper bound of σ_max² for the ratio's bound (record()).
  double row_max = 0;
  for (int r = 0; r < 6; ++r) row_max = std::max(row_max, G.row(r).cwiseAbs().sum());
  sigma_max_upper_ = std::sqrt(std::min(G.trace(), row_max)) * (1 + 1e-12);
  const double lo = lambda * (1 - 1e-6) - 1e4 * eps * 6 * scale;
  if (!(lo > 0)) return 0;
  return std::sqrt(lo) - 1e3 * eps * std::sqrt(6 * scale);
}

void StepReference::record(double t, const Pose& T, const Features& f, StepRecord& rec, Detail detail,
                           double min_sigma_so_far, double min_ratio_so_far) {
  const int n = f.size();
  rec.t = t;
  rec.w_T_c = T;
  rec.xy = f.xy;
  rec.e = f.xy - scene_.desired.xy;
  rec.e_norm = rec.e.norm();
  rec.e_max = rec.e.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) L_.middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
  rec.singular_distance = scene_.singular.distance(T.w_c);
  rec.cyl_distance = has_cylinder() ? scene_.singular.cylinder.signed_distance(T.w_c)
                                    : std::numeric_limits<double>::quiet_NaN();
  if (detail == Detail::Summary) {
    const double lo = sigma_min_lower_bound();
    // σ_max ≤ sigma_max_upper_ (set by the bound), so σ_min / σ_max ≥ lo / that: a proven lower bound of the
    // step's ratio too.
    const double ratio_lo = lo > 0 ? lo / sigma_max_upper_ : 0.0;
    if (lo > 0 && lo > min_sigma_so_far && ratio_lo > min_ratio_so_far) {
      // σ_min ≥ lo > the run's minimum and the ratio above the run's smallest: this step cannot lower
      // either. Finite placeholders (see the bound).
      ++skipped_;
      rec.sigma_min = lo;
      rec.sigma_ratio = ratio_lo;
      rec.det_L = rec.trace_F = rec.det_F = rec.lambda_min_F = 0;
      // rcond(L) ≥ σ_min / (6 σ_max) and σ_max ≤ ‖L‖_F.
      rec.v_classical = classical_velocity(L_, rec.e, gain_, 1e-12, lo / (6 * L_.norm()));
      return;
    }
  }
  ++exact_;
  const Metrics mt = compute_metrics(L_, scene_.s);
  rec.sigma_min = mt.sigma_min();
  rec.sigma_ratio = mt.sigma_max() > 0 ? mt.sigma_min() / mt.sigma_max() : 0.0;
  rec.det_L = mt.det_L;
  rec.trace_F = mt.trace_F;
  rec.det_F = mt.det_F;
  rec.lambda_min_F = mt.lambda_min_F;
  const double rcond_lo = mt.sigma_max() > 0 ? mt.sigma_min() / (6 * mt.sigma_max()) : 0.0;
  rec.v_classical = classical_velocity(L_, rec.e, gain_, 1e-12, std::isfinite(rcond_lo) ? rcond_lo : 0.0);
}

}  // namespace vsing::servo
