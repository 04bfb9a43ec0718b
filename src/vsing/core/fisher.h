// Measurement noise model and the Fisher information F = Lᵀ S L of the image points (eq. 8, 12).
#pragma once

#include "vsing/core/types.h"

namespace vsing {

/// Per-point image noise, standard deviations in normalized image units (σ_normalized = σ_px / f).
struct NoiseModel {
  VecX sigma_x;  ///< size n
  VecX sigma_y;  ///< size n

  /// σx = σy = sigma for all n points. Throws vsing::Error unless sigma > 0 and finite.
  static NoiseModel uniform(int n, double sigma);
  /// σ in pixels with focal lengths fx, fy in pixels: σx = σ_px / fx, σy = σ_px / fy.
  static NoiseModel from_pixels(int n, double sigma_px, double fx, double fy);

  int size() const { return static_cast<int>(sigma_x.size()); }
  /// Diagonal of S (eq. 12), size 2n: (1/σx1², 1/σy1², 1/σx2², ...).
  VecX information_diagonal() const;
  /// True when every σ is the same (then σ(S^½ L) = σ(L) / σ).
  bool is_isotropic() const;
};

/// F = Lᵀ diag(s) L (eq. 8), s the diagonal of S. Precondition: s.size() == L.rows().
Mat6 fisher_information(const MatX6& L, const VecX& s);

}  // namespace vsing
