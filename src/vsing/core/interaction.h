// Interaction matrix of an image point (eq. 4) and the stacked L of n points (eq. 3).
#pragma once

#include "vsing/core/projection.h"

namespace vsing {

/// Interaction matrix of the point (x, y) at depth Z, eq. (4) of the paper (ViSP's vpFeaturePoint):
///   [ −1/Z   0   x/Z   xy    −(1+x²)   y ]
///   [   0  −1/Z  y/Z  1+y²    −xy     −x ]
/// so that (ẋ, ẏ) = L v with v = (vx, vy, vz, ωx, ωy, ωz) in the camera frame. Precondition Z ≠ 0.
Mat26 interaction_point(double x, double y, double Z);

/// Stacked interaction matrix (2n × 6), rows x1, y1, x2, y2, ...
MatX6 interaction_matrix(const Features& f);

/// Fixed-size stacked L for three points (the square case); precondition f.size() == 3.
Mat6 interaction_matrix3(const Features& f);

/// Row of the depth rate: Ż = L_Z v with L_Z = [0, 0, −1, −yZ, xZ, 0].
Row6 depth_interaction(double x, double y, double Z);

}  // namespace vsing
