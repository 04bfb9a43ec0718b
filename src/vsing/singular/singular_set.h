// The whole real singular set of the stacked 2n × 6 L of n object points, by exact algebra: the
// intersection of the C(n, 3) triple cylinders, eliminated with rational arithmetic (GMP), real roots
// isolated with Sturm sequences, then polished in double and checked with σ_min(L).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vsing/core/cylinder.h"
#include "vsing/core/singular_locus.h"
#include "vsing/core/types.h"

namespace vsing::singular {

/// One real singular camera centre.
struct SingularCentre {
  Vec3 position = Vec3::Zero();
  /// σ_min(L) at the look-at pose from `position` to the points' centroid (every point with Z ≠ 0, some
  /// may be behind: the rank of L does not depend on the orientation); NaN when a depth vanishes there.
  double sigma_min = 0;
  double sigma_ratio = 0;          ///< σ_min / σ_max at the same pose (NaN as sigma_min)
  bool admissible = false;         ///< some orientation sees every point strictly in front (C ∉ conv(points))
  /// The half-angle (rad) of the smallest cone at the centre holding every point: the field of view a camera
  /// there needs (visibility.h); NaN when not admissible.
  double cone_half_angle = 0;
  /// Largest distance |ρ_k − r_k| to a triple cylinder (exact rational for n <= 19 and the base four's
  /// cylinders, double for the others); never above error_bound for a certified centre.
  double residual = 0;
  /// Proven: |position − the exact centre| <= error_bound (exact interval arithmetic over the root box).
  double error_bound = 0;
  int pair = -1;                   ///< index of the mirror partner in SingularSet::centres (−1: none)
  Vec3 mirror = Vec3::Zero();      ///< 2O − C, O the centre of the sphere through the four base points
  int coincides_with_point = -1;   ///< index of an object point at this centre (L undefined there), else −1
  /// Existence and isolation proved exactly, error_bound within position_tol (SingularSetOptions), and the position
  /// re-checked on every triple cylinder; false: the centre exists but this position is not proved.
  bool certified = false;
};

/// The singular set of n object points.
struct SingularSet {
  std::size_t n_points = 0;
  /// Its geometry, what distances are measured to: the cylinder (n = 3), the centres' positions (n >= 4,
  /// kind Points), or nothing (kind None: no real centre, e.g. generic n >= 5 or coplanar non-concyclic
  /// points; `degeneracy` and `certificate` say which).
  SingularLocus locus;
  std::vector<SingularCentre> centres;  ///< in the order of locus.centres
  Vec3 sphere_centre = Vec3::Zero();  ///< O of the base four points (n >= 4, non-coplanar)
  std::vector<int> base;              ///< the four points the elimination used (indices), n >= 4
  /// Degree of the univariate eliminant (number of complex centre pairs of the base four points).
  int eliminant_degree = 0;
  int real_pairs = 0;      ///< real roots with a real centre pair
  int complex_pairs = 0;   ///< roots whose centre pair is not real
  /// The count is exact (every step decided in exact arithmetic) and every centre is certified.
  bool certified = false;
  /// What was proved or why not: e.g. "certified: eliminant of degree 3, Sturm count 3 real roots, 3 > 0".
  std::string certificate;
  std::string degeneracy;             ///< "" or the named degenerate configuration (coplanar, concyclic, ...)
  std::vector<std::string> warnings;  ///< near-degeneracies within tolerance, non-generic projections retried
  int projection_tries = 0;           ///< random rational coordinate changes tried before one was generic
  /// "cylinder", "points" or "none" (singular_set.json's `kind`).
  const char* kind() const { return to_string(locus.kind); }
  /// locus.distance: signed ρ − r for the cylinder, the distance to the nearest centre, +inf for none.
  double distance(const Vec3& w_c) const { return locus.distance(w_c); }
  /// The closest approach of the segment [a, b] (a servo step) to the set.
  SegmentApproach closest_approach(const Vec3& a, const Vec3& b) const { return locus.closest_approach(a, b); }
  double largest_sigma_min() const;
  /// Largest σ_min/σ_max at a returned centre: scale-free (σ_min alone grows as a centre nears an object
  /// point, where entries of L grow as 1/Z).
  double largest_sigma_ratio() const;
};

struct SingularSetOptions {
  /// Relative tolerance under which an input is *named* near-degenerate (coplanar: 6·volume / (longest
  /// edge)³; collinear triple: 2·area / (longest edge)²; repeated point: distance / longest edge).
  double degenerate_tol = 1e-9;
  /// Samples of the common cylinder checked with σ_min/σ_max when all points are concyclic.
  int concyclic_samples = 2000;
  /// A centre is certified only if its proven error bound is at most position_tol × (longest edge + its
  /// distance from the sphere centre O), plus the double rounding of its coordinates.
  double position_tol = 1e-9;
  /// Most bits (relative width 2^−bits) the exact root box of a centre is refined to before giving up.
  int max_root_bits = 4096;
};

/// Every real singular camera centre of the stacked L of `points` (n >= 3), exact and certified:
/// - n = 3: the analytic cylinder (`kind` = "cylinder");
/// - n = 4 non-coplanar: the intersection of the four triple cylinders (2 to 6 centres in pairs C, 2O − C);
/// - n >= 5: the centres of the best-conditioned non-coplanar four that lie on every other triple cylinder;
/// - coplanar points: the empty set, proved exactly unless all points are concyclic (a square): then the
///   cylinders coincide and the empty set is checked by sampling σ_min/σ_max on it (not certified).
/// Throws GeometryError for repeated points or collinear triples (exact or within `degenerate_tol`): L is then
/// singular on sets the cylinder argument does not describe. Deterministic, independent of the point order
/// up to rounding of the positions.
SingularSet singular_set(const Points3& points, const SingularSetOptions& options = {});

/// Throws GeometryError naming them for repeated points or a collinear triple (exactly, or within the
/// relative tolerance `tol`, SingularSetOptions::degenerate_tol): what singular_set refuses.
void check_singular_input(const Points3& points, double tol = 1e-9);

/// σ_min and σ_min/σ_max of the stacked L at the look-at pose from w_c to the points' centroid: the measure
/// of every centre, exact or near (points behind are allowed: the rank does not depend on the orientation);
/// NaN when a depth vanishes (a centre in the plane through an object point normal to the view).
std::pair<double, double> look_at_sigma(const Points3& points, const Vec3& w_c);

/// The geometry of singular_set(points): the cylinder for three points (closed form, no exact algebra),
/// else the exact centres (none for an empty set). Throws GeometryError as singular_set does.
SingularLocus singular_locus(const Points3& points, const SingularSetOptions& options = {});

/// One CSV row per centre: `x,y,z,sigma_min,sigma_ratio,admissible,pair,mirror_x,mirror_y,mirror_z,residual,
/// coincides_with_point,certified,error_bound` (17 significant digits; pair and point indices 0-based, −1 for none).
std::string centres_csv(const SingularSet& s);

/// A study over random four-point objects: vertices uniform in [−1, 1]³ or standard normal, object i drawn
/// from its own generator seeded by (seed, i), so results do not depend on the thread count.
struct SingularSetStudyRow {
  int centres = 0, admissible = 0;
  int within_30deg = 0, within_60deg = 0;  ///< admissible centres whose cone half-angle is at most 30° / 60°
  std::vector<double> cone_half_angles_deg;  ///< of the admissible centres, in the set's order
  bool certified = false;
  double largest_sigma_min = 0;
  double largest_sigma_ratio = 0;
  double seconds = 0;      ///< wall time of singular_set() on this object (not part of the deterministic outputs)
  double cpu_seconds = 0;  ///< its thread CPU time (what a loaded machine does not inflate)
};
struct SingularSetStudy {
  std::string distribution;
  std::uint64_t seed = 0;
  std::vector<SingularSetStudyRow> rows;      ///< by object index
  std::map<int, int> centres_histogram;       ///< centre count → objects
  std::map<int, int> admissible_histogram;    ///< admissible centre count → objects
  /// Every admissible centre's cone half-angle (degrees), by object then centre: the field of view it needs.
  std::vector<double> cone_half_angles_deg;
  int certified = 0;
  double largest_sigma_min = 0;
  double largest_sigma_ratio = 0;
  double wall_seconds = 0;
};
/// Throws GeometryError for an unknown distribution ("uniform" or "normal" expected).
SingularSetStudy singular_set_study(int objects, std::uint64_t seed, const std::string& distribution);
/// The objects of the study: object i's four vertices.
Points3 study_object(std::uint64_t seed, int index, const std::string& distribution);

}  // namespace vsing::singular
