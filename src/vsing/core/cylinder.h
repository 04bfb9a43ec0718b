// The singularity cylinder of three image points (Michel & Rives): through the three object points,
// axis normal to their plane through the circumcentre, radius the circumradius.
#pragma once

#include "vsing/core/types.h"

namespace vsing {

struct Cylinder {
  Vec3 center = Vec3::Zero();    ///< a point of the axis (the circumcentre for the analytic cylinder)
  Vec3 axis = Vec3::UnitZ();     ///< unit axis direction
  double radius = 0;

  /// Distance ρ from p to the axis.
  double axis_distance(const Vec3& p) const;
  /// ρ − r: negative inside the cylinder, zero on it.
  double signed_distance(const Vec3& p) const { return axis_distance(p) - radius; }
  /// Closest point of the axis to p.
  Vec3 axis_point(const Vec3& p) const { return center + axis * axis.dot(p - center); }
};

/// Triangle of three object points: area A, circumradius r = abc / (4A), circumcentre, unit normal.
struct TriangleGeometry {
  double area = 0;
  double circumradius = 0;
  Vec3 circumcenter = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

/// Throws vsing::GeometryError when two points coincide or the three are collinear (relative tolerance
/// `rel_tol` on 2A / (longest edge)²): the cylinder is then undefined and L is singular at every pose.
TriangleGeometry triangle_geometry(const Vec3& a, const Vec3& b, const Vec3& c, double rel_tol = 1e-9);

/// The analytic singularity cylinder; precondition points.size() == 3 (else vsing::GeometryError).
Cylinder singularity_cylinder(const Points3& points, double rel_tol = 1e-9);

/// Right-hand side of det(L)·(Z1 Z2 Z3)³ = (2A)² (r² − ρ²): an orientation-free signed field of the camera
/// centre whose zero set is the cylinder (positive inside).
double det_identity_rhs(const Points3& points, const Vec3& w_c);

}  // namespace vsing
