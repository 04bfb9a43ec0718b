// The CHOLMOD factorization of the batch information J and the selected inversion that gives the 6×6
// diagonal blocks of J⁻¹ (the per-step marginal covariances) without forming J⁻¹.
#pragma once

#include <memory>
#include <vector>

#include "vsing/temporal/batch_information.h"

namespace vsing::temporal {

/// J = Pᵀ L Lᵀ P by CHOLMOD (simplicial LLᵀ, CHOLMOD's fill-reducing ordering), through Eigen's
/// CholmodSupport. Throws GeometryError when J is not positive definite (an unobservable trajectory).
class InformationFactor {
 public:
  /// J_lower: the lower triangle of a symmetric matrix (assemble_lower()).
  explicit InformationFactor(const SparseMat& J_lower);
  ~InformationFactor();
  InformationFactor(const InformationFactor&) = delete;
  InformationFactor& operator=(const InformationFactor&) = delete;

  int size() const;
  /// J⁻¹ b.
  VecX solve(const VecX& b) const;
  /// Entries of L (with its diagonal).
  long factor_nonzeros() const;

  /// Selected inversion (Takahashi, Fox & Wagner 1973; Erisman & Tinney 1975) on the pattern of L:
  /// Σ = J⁻¹ satisfies Σ L = L⁻ᵀ; for i >= j in the pattern, from the last column to the first,
  ///   Σ_ij = δ_ij / l_jj² − (1 / l_jj) Σ_{k > j, L_kj ≠ 0} Σ_ik L_kj,
  /// which only needs Σ on the pattern of L (closed under the recursion since the filled graph is chordal).
  /// Returns the N diagonal 6×6 blocks of J⁻¹ in the original pose order; cost O(Σ_j |L_{*j}|²).
  std::vector<Mat6> marginal_blocks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsing::temporal
