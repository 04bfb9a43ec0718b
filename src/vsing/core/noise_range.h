// The range of image noise σ (normalized units) with which the Fisher information can be formed.
#pragma once

namespace vsing {

/// S = 1/σ² and det F ∝ σ⁻¹² stay within a double for σ in [kMinNoiseSigma, kMaxNoiseSigma] (1e±240 at the
/// bounds, leaving 68 orders of magnitude for L itself). Below, F overflows (σ = 1e-300 made every temporal
/// uncertainty infinite); above, it underflows to 0. The one check of every σ: the scenario's noise section,
/// --sigma, the Python arguments, the temporal section's sigma, NoiseModel.
inline constexpr double kMinNoiseSigma = 1e-20, kMaxNoiseSigma = 1e20;
bool noise_sigma_ok(double sigma);
/// The message of a σ outside the range ("expected a number in [1e-20, 1e20] (...)").
inline constexpr const char* kNoiseSigmaExpected =
    "expected a number in [1e-20, 1e20] (normalized units; beyond, S = 1/sigma^2 and F overflow or vanish)";

}  // namespace vsing
