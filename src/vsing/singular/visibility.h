// Whether a camera at a singular centre could see the points: the half-angle of the smallest cone at the
// centre that holds every point (the field of view a camera there needs), and whether a camera's image holds
// that cone. A centre can be singular yet unreachable by any real camera (inside the points' hull, or needing
// a field of view beyond the lens): the counts of `vsing singular-set` split by it.
#pragma once

#include "vsing/core/camera.h"
#include "vsing/core/types.h"

namespace vsing::singular {

/// The half-angle (rad) of the smallest circular cone with apex `w_c` that holds every point of `points`:
/// the minimal spherical cap of the unit directions (p_i − c)/|p_i − c|, found exactly over the caps through
/// two (diametral) or three of them. NaN when no open half-space at c holds every point (c inside the
/// points' convex hull, or at a point): no orientation sees them all.
double enclosing_cone_half_angle(const Points3& points, const Vec3& w_c);

/// The half-angle (rad) of the largest cone around the optical axis inside the image: the smallest angle
/// from the principal point to an image border, atan(min(u0, width − u0) / fx) and likewise in v.
double inscribed_half_angle(const Intrinsics& camera);

/// The camera sees every point from some orientation at w_c: the points' cone fits in the image's inscribed
/// cone (optical axis on the cone's axis). Sufficient, not necessary: a rectangle holds more than its
/// inscribed cone, so a centre reported unseen may still be seen with a turned camera.
bool camera_sees_all(const Intrinsics& camera, double cone_half_angle);

}  // namespace vsing::singular
