// A specialised metrics kernel for the square three-point case, for sweeps: the same numbers as the core's
// compute_metrics3 (σ_1..σ_5 from the Gram matrix's eigenvalues, σ_6 = |det L| / (σ_1⋯σ_5), det F, λ(F),
// trace F) with a hand-written fixed-size Householder tridiagonalisation + implicit QL (values only) and a
// partial-pivoting LU determinant in place of Eigen's general solvers.
#pragma once

#include "vsing/core/metrics.h"

namespace vsing::map {

/// Eigenvalues (ascending) of a symmetric 6×6 matrix (only its lower triangle is read).
Vec6 symmetric_eigenvalues6(const Mat6& A);

/// det A by Gaussian elimination with partial pivoting.
double determinant6(const Mat6& A);

/// Singular values (descending) of a square 6×6 A: σ_1..σ_5 = √eig(AᵀA), σ_6 = min(|det A| / (σ_1⋯σ_5), σ_5),
/// which keeps σ_6 at relative accuracy ~ε·cond(A) next to the cylinder. Same scheme as
/// vsing::singular_values6; within 1e-9 relative of a Jacobi SVD while cond(A)² ε ≪ 1e-9.
Vec6 fast_singular_values6(const Mat6& A, double* det_out = nullptr);

/// compute_metrics3 through the kernels above.
Metrics fast_metrics3(const Mat6& L, const Vec6& s, double rank_rtol = kDefaultRankRtol);

}  // namespace vsing::map
