// Feature sets where no cylinder is expected (four or more points, L is 2n × 6): the local minima of
// σ_min(L)/σ_max(L) over a box of camera centres, refined, and whether any of them is singular.
#pragma once

#include <string>
#include <vector>

#include "vsing/reconstruct/signed_field.h"

namespace vsing::reconstruct {

/// Box around any n >= 3 points: centred on the centroid, axes from the points' principal directions (the
/// normal of the best plane last), half-width `half_width` × the largest centroid distance, heights
/// [h_min, h_max] × that distance on the normal's side. For three points auto_box() is used instead.
SweepBox auto_box_any(const Points3& pts, const AutoBoxOptions& o = {});

/// σ_min / σ_max of L (compute_metrics) at the look-at pose from c to the centroid; NaN unless every point
/// is well in front (Z >= 0.05 |c − centroid|: near Z = 0, σ_max → ∞ would fake a small ratio).
double sigma_ratio(const Points3& pts, const Vec3& w_c);

struct SingularCandidate {
  Vec3 position = Vec3::Zero();
  double ratio = 0;      ///< σ_min/σ_max after refinement
  double sigma_min = 0;  ///< σ_min there (look-at orientation)
  bool singular = false; ///< ratio <= singular_ratio
};

struct IsolatedReport {
  SweepBox box;
  std::size_t points = 0;          ///< object points searched
  std::size_t nodes = 0;           ///< grid nodes evaluated
  double grid_min_ratio = 0;       ///< smallest σ_min/σ_max on the grid
  Vec3 grid_argmin = Vec3::Zero(); ///< where (world)
  std::vector<SingularCandidate> minima;  ///< refined local minima, ascending ratio
  std::size_t singular_count() const;
  /// "isolated singular positions found" or "no singular position in the box".
  std::string verdict() const;
};

/// Grid local minima (26-neighbourhood) of σ_min/σ_max, the `max_minima` deepest refined by NLopt BOBYQA
/// within one grid step; duplicates (closer than half a step) merged. Deterministic.
IsolatedReport find_isolated_singularities(const Points3& pts, const SweepBox& box, double singular_ratio = 1e-7,
                                           int max_minima = 12);

}  // namespace vsing::reconstruct
