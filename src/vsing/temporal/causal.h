// Causal variants of the per-step covariance: the filter (all past images and motion factors) and a
// finite-memory window (the last W steps only), by forward block elimination on the banded J.
#pragma once

#include <vector>

#include "vsing/temporal/batch_information.h"

namespace vsing::temporal {

/// A 6×6 matrix of +inf: the covariance of a pose that the information used does not determine.
Mat6 infinite_covariance();
bool is_infinite(const Mat6& C);

/// Σ(x_k | images and motion factors within steps [0, k]) for every k: the information filter (the newest
/// pose of a sliding-window smoother that marginalizes older poses exactly). Forward elimination keeps the
/// information of the last `bandwidth` poses; O(N). A step whose Schur complement onto x_k is singular
/// (relative eigenvalue ≤ rcond) gets infinite_covariance().
std::vector<Mat6> filter_marginals(const BatchInformation& bi, double rcond = 1e-13);

/// Σ(x_k | images and motion factors within steps [k − W + 1, k]): a causal tracker that remembers W steps
/// (W = 1: the single image). O(N·W).
std::vector<Mat6> window_marginals(const BatchInformation& bi, int window, double rcond = 1e-13);

}  // namespace vsing::temporal
