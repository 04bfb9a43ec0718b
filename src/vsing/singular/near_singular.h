// The near-singular set of n measured points: every camera centre where σ_min/σ_max of the stacked L has a
// local minimum below a threshold τ. The exact set answers "where does L lose rank for these rational
// points?"; a user with rounded (measured) points asks "where is L within τ of losing rank?" — six points
// written to 6 decimals near a horopter have no exact centre, yet the ratio is 1e-8 at the horopter's
// camera centre (docs/design.md, "Exact and near").
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "vsing/core/types.h"

namespace vsing::singular {

struct NearSingularOptions {
  /// A local minimum of σ_min/σ_max below τ is a near-singular centre. 1e-5: points rounded to 6 decimals
  /// around an exact configuration give ~1e-8 (three orders below), while the smallest local minima of six
  /// generic N(0, 1) points measured 2.4e-4 and 8.8e-4 (tests/singular/test_near_singular.cpp): 1.4 orders above.
  double tau = 1e-5;
  /// Seeds: the exact centres of the max_subsets four-point subsets of largest volume (all of them when fewer).
  int max_subsets = 8;
  /// Centres closer than merge_tol × (longest edge) are one centre.
  double merge_tol = 1e-6;
  /// Evaluations of the ratio per local minimization (NLopt BOBYQA on log(ratio)).
  int max_evaluations = 600;
  /// The ratio is taken only where every point is within this angle of the look-at axis (rad; 80°): σ_max
  /// grows as 1/Z, so a point seen near 90° (depth → 0) drives the ratio to 0 with no rank loss at all.
  double max_angle = 80 * M_PI / 180;
};

struct NearCentre {
  Vec3 position = Vec3::Zero();
  double sigma_ratio = 0;  ///< σ_min/σ_max at the look-at pose to the centroid, at the local minimum
  std::array<int, 4> subset{{-1, -1, -1, -1}};  ///< the four points whose exact centre seeded it
  bool admissible = false;                      ///< outside the points' convex hull
  double cone_half_angle = 0;  ///< the smallest cone at the centre holding every point (rad; NaN: inadmissible)
};

struct NearSingularSet {
  double tau = 0;
  std::vector<NearCentre> centres;  ///< sorted by ratio, smallest first
  int subsets = 0;                  ///< four-point subsets whose exact sets seeded the search
  int seeds = 0;                    ///< exact subset centres tried
  int local_minima = 0;             ///< distinct local minima found (below τ or not)
  double smallest_ratio = 0;        ///< the smallest ratio at any local minimum found (+inf: none)
};

/// The near-singular centres of `points` (n >= 4; n = 3 is the cylinder, exactly singular everywhere on it:
/// throws GeometryError, as for repeated points or collinear triples). Deterministic (seeds in subset order,
/// a fixed minimizer), independent of the thread count. Throws GeometryError for options out of range.
NearSingularSet near_singular_set(const Points3& points, const NearSingularOptions& options = {});

}  // namespace vsing::singular
