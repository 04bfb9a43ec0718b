// The analytic singularity cylinder of three points.
#include "vsing/core/cylinder.h"

#include <Eigen/Geometry>
#include <cmath>

namespace vsing {

double Cylinder::axis_distance(const Vec3& p) const {
  const Vec3 d = p - center;
  return (d - axis * axis.dot(d)).norm();
}

TriangleGeometry triangle_geometry(const Vec3& a, const Vec3& b, const Vec3& c, double rel_tol) {
  const Vec3 ab = b - a, ac = c - a, bc = c - b;
  const double lab = ab.norm(), lac = ac.norm(), lbc = bc.norm();
  const double lmax = std::max({lab, lac, lbc});
  if (!(lmax > 0) || std::min({lab, lac, lbc}) <= rel_tol * lmax)
    throw GeometryError("two object points coincide: a three-point scene needs three distinct points");
  const Vec3 n2 = ab.cross(ac);  // 2A n
  const double twoA = n2.norm();
  if (!(twoA > rel_tol * lmax * lmax))
    throw GeometryError(
        "the three object points are collinear: rotation about their line is unobservable, L is singular at "
        "every pose and the singularity cylinder is undefined");
  TriangleGeometry t;
  t.area = 0.5 * twoA;
  t.normal = n2 / twoA;
  t.circumradius = lab * lac * lbc / (2.0 * twoA);
  // Circumcentre: a + (|ac|² (ab × ac) × ab + |ab|² ac × (ab × ac)) / (2 |ab × ac|²).
  t.circumcenter = a + (ac.squaredNorm() * n2.cross(ab) + ab.squaredNorm() * ac.cross(n2)) / (2.0 * twoA * twoA);
  return t;
}

Cylinder singularity_cylinder(const Points3& points, double rel_tol) {
  if (points.size() != 3)
    throw GeometryError("the singularity cylinder is defined for exactly three points, got " +
                        std::to_string(points.size()));
  const TriangleGeometry t = triangle_geometry(points[0], points[1], points[2], rel_tol);
  Cylinder cyl;
  cyl.center = t.circumcenter;
  cyl.axis = t.normal;
  cyl.radius = t.circumradius;
  return cyl;
}

double det_identity_rhs(const Points3& points, const Vec3& w_c) {
  const TriangleGeometry t = triangle_geometry(points[0], points[1], points[2]);
  Cylinder cyl{t.circumcenter, t.normal, t.circumradius};
  const double rho = cyl.axis_distance(w_c);
  const double twoA = 2.0 * t.area;
  return twoA * twoA * (t.circumradius - rho) * (t.circumradius + rho);
}

}  // namespace vsing
