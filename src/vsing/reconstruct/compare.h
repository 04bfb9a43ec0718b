// Agreement between two cylinders, and distances of samples to a cylinder.
#pragma once

#include "vsing/core/cylinder.h"

namespace vsing::reconstruct {

struct CylinderComparison {
  double axis_angle_deg = 0;  ///< angle between the axes (unsigned direction), degrees
  double axis_offset = 0;     ///< distance from the reference axis point nearest `at` to the other axis
  double radius_abs = 0;      ///< |R − R_ref|
  double radius_rel = 0;      ///< |R − R_ref| / R_ref
};

/// `at`: where the axes are compared (the box centre): the offset is measured there.
CylinderComparison compare_cylinders(const Cylinder& c, const Cylinder& ref, const Vec3& at);

/// RMS of the distances of `pts` to the cylinder surface.
double rms_distance(const Points3& pts, const Cylinder& c);
/// Number of points with |distance| <= eps.
std::size_t count_inliers(const Points3& pts, const Cylinder& c, double eps);

}  // namespace vsing::reconstruct
