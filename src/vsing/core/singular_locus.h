// Where the stacked L of n object points loses rank, as geometry: the three-point cylinder, isolated camera
// centres (n >= 4), or nothing. The value every tool measures distances to (servo verdicts, campaigns, maps,
// eval tables); singular/singular_set.h computes it exactly and certifies it.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "vsing/core/cylinder.h"
#include "vsing/core/types.h"

namespace vsing {

/// The closest approach of a segment [a, b] to a singular locus.
struct SegmentApproach {
  double distance = std::numeric_limits<double>::infinity();  ///< min over the segment of |distance(p)|
  double t = 0;           ///< where, as a fraction of the segment (0 at a, 1 at b)
  bool crosses = false;   ///< the cylinder's signed distance changes sign on the segment (cylinder only)
};

struct SingularLocus {
  enum class Kind {
    None,      ///< no real singular camera centre (generic n >= 4 without one, coplanar non-concyclic points)
    Cylinder,  ///< n = 3 (or concyclic points): the cylinder through the points, axis normal to their plane
    Points,    ///< isolated centres (n >= 4)
  };
  Kind kind = Kind::None;
  Cylinder cylinder;          ///< Kind::Cylinder only
  std::vector<Vec3> centres;  ///< Kind::Points only (at least one)

  static SingularLocus none() { return {}; }
  static SingularLocus of_cylinder(const Cylinder& c);
  /// Kind::Points, or Kind::None when `centres` is empty.
  static SingularLocus of_points(std::vector<Vec3> centres);

  bool empty() const { return kind == Kind::None; }
  /// Cylinder: the signed distance ρ − r (negative inside); points: the Euclidean distance to the nearest
  /// centre (>= 0); none: +inf.
  double distance(const Vec3& w_c) const;
  /// The closest approach of the segment [a, b]: exact for the cylinder (ρ along a line is convex, so
  /// min |ρ − r| is 0 on a crossing, else at the segment's minimum of ρ or an end) and for the centres
  /// (point-to-segment distance); none: +inf. A servo step is the segment between its two camera centres.
  SegmentApproach closest_approach(const Vec3& a, const Vec3& b) const;
};

/// "none", "cylinder", "points" (the `kind` of JSON outputs and of Python's SingularSet).
const char* to_string(SingularLocus::Kind k);

}  // namespace vsing
