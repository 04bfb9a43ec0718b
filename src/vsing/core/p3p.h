// The (up to four) camera poses that see three world points at the same image (P3P, Grunert's distance
// equations), to say which solution a servo run converged to.
#pragma once

#include <vector>

#include "vsing/core/pose.h"

namespace vsing {

/// All poses w_T_c with observe(w_T_c, w_points).xy == xy (normalized image coordinates of three points).
/// Depth d1 of the first point is scanned on (0, d_max] for sign changes of the four branches of the
/// distance equations, refined by bisection; a tangential double root (a camera exactly on the cylinder)
/// can be missed. Sorted by distance of the centre to w_points' centroid, duplicates merged.
std::vector<Pose> p3p_solutions(const Points3& w_points, const Eigen::VectorXd& xy, int samples = 4000);

/// Rigid transform mapping camera-frame points onto world points (Kabsch/Horn): w_p = w_R_c c_p + w_c.
Pose absolute_orientation(const Points3& c_points, const Points3& w_points);

}  // namespace vsing
