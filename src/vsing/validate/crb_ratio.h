// The sampling interval of a Monte Carlo ratio tr(MSE) / tr(F⁻¹) for the number of estimates, and the verdict
// it gives: consistent with the Cramér–Rao bound, above it (not efficient) or below it.
#pragma once

#include "vsing/core/types.h"

namespace vsing::validate {

/// Quantile of the χ² distribution with `dof` (> 0, real) degrees of freedom at probability p in (0, 1)
/// (Boost.Math's inverse regularized incomplete gamma function).
double chi2_quantile(double p, double dof);

/// The effective number of dimensions of a covariance C: (tr C)² / tr(C²) = (Σλ)² / Σλ² ∈ [1, 6] for the
/// eigenvalues λ of C (6 when C ∝ I, 1 when one direction dominates). 0 when C is not finite and positive.
double effective_dimensions(const Mat6& C);

/// The interval of the true ratio E‖e‖² / tr(C) from the observed ratio R = (1/n) Σ‖e_i‖² / tr(C) of n
/// estimates. Under efficiency (e_i ~ N(0, C) independent), n R tr(C) = Σ_k λ_k χ²_n: a weighted sum of χ²
/// whose mean and variance the Satterthwaite–Welch scaled χ² matches, so R ≈ χ²_ν / ν with
/// ν = n · effective_dimensions(C). Interval: [R ν / χ²_ν(1 − α/2), R ν / χ²_ν(α/2)], α = 1 − level; it
/// contains 1 exactly when R lies in [χ²_ν(α/2) / ν, χ²_ν(1 − α/2) / ν].
struct CrbRatioInterval {
  double dof = 0;        ///< ν (0: undefined)
  double lo = 0, hi = 0; ///< the interval of the true ratio (both 0 when undefined)
};
CrbRatioInterval crb_ratio_interval(double ratio, long n, double effective_dims, double level = 0.95);

/// What the interval says about the bound. For an unbiased estimator, Below means a bug or the selection
/// bias of keeping only the estimates that converged.
enum class CrbVerdict { Consistent, Above, Below, Undefined };

/// Consistent when lo ≤ 1 ≤ hi, Above when lo > 1, Below when hi < 1, Undefined when ν = 0 or the ratio
/// is not finite.
CrbVerdict crb_verdict(double ratio, const CrbRatioInterval& ci);

/// The token of the CSV column: consistent, above, below, undefined.
const char* verdict_token(CrbVerdict v);
/// The words of the reports: "consistent with the bound", "above the bound (the estimator is not efficient
/// here)", "below the bound", "undefined (no estimate near the true pose, or F singular)".
const char* verdict_words(CrbVerdict v);

}  // namespace vsing::validate
