// Rank, conditioning and Fisher-information metrics of a stacked interaction matrix, in forms that stay
// accurate next to the singularity cylinder.
#pragma once

#include "vsing/core/eigen6.h"
#include "vsing/core/types.h"

namespace vsing {

/// Default relative tolerance of the numerical rank: σ_i counts when σ_i > rtol · σ_max.
inline constexpr double kDefaultRankRtol = 1e-10;

/// Everything vsing reports about L (2n × 6) and F = Lᵀ S L.
struct Metrics {
  Vec6 sigma = Vec6::Zero();  ///< singular values of L, descending; zero-padded when 2n < 6
  int rank = 0;               ///< #{σ_i > rank_rtol σ_1}
  double cond = 0;            ///< σ_1 / σ_6 (+inf when σ_6 = 0)
  double det_L = 0;           ///< det L when L is square (n = 3), NaN otherwise
  double trace_F = 0;         ///< T-optimality
  double det_F = 0;           ///< D-optimality
  double logdet_F = 0;        ///< log det F (−inf when singular)
  double lambda_min_F = 0;    ///< E-optimality
  double lambda_max_F = 0;
  double sigma_min() const { return sigma[5]; }
  double sigma_max() const { return sigma[0]; }
};

/// Metrics of L (2n × 6) with S = diag(s).
///
/// Square L (three points): σ_1..σ_5 are square roots of the eigenvalues of LᵀL (eigen6.h), and
/// σ_6 = |det L| / (σ_1⋯σ_5) with det L from a pivoted LU, so σ_6 keeps a relative accuracy of about
/// ε·cond(L) instead of ε·cond(L)² next to the cylinder. det F = det(L)² ∏ s_i,
/// λ_min(F) = σ_min(S^½ L)², trace F = Σ s_r ‖L_r‖². Other sizes use a Jacobi SVD.
Metrics compute_metrics(const MatX6& L, const VecX& s, double rank_rtol = kDefaultRankRtol);

/// The fixed-size square path of compute_metrics (no allocation).
Metrics compute_metrics3(const Mat6& L, const Vec6& s, double rank_rtol = kDefaultRankRtol);
/// compute_metrics3 of the first `lanes` matrices of a batch (eigen6.h), bit for bit the one-matrix results;
/// what sweeps use (the batched kernels run several matrices in vector registers at once). Lanes past
/// `lanes` are computed but not written: fill them with any finite matrix.
void compute_metrics3(const Batch6& L, const Vec6& s, double rank_rtol, Metrics (&out)[kLanes6], int lanes = kLanes6);

}  // namespace vsing
