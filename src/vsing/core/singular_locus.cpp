// Distances to a singular locus (singular_locus.h).
#include "vsing/core/singular_locus.h"

#include <algorithm>
#include <cmath>

namespace vsing {

SingularLocus SingularLocus::of_cylinder(const Cylinder& c) {
  SingularLocus s;
  s.kind = Kind::Cylinder;
  s.cylinder = c;
  return s;
}

SingularLocus SingularLocus::of_points(std::vector<Vec3> centres) {
  SingularLocus s;
  s.kind = centres.empty() ? Kind::None : Kind::Points;
  s.centres = std::move(centres);
  return s;
}

double SingularLocus::distance(const Vec3& w_c) const {
  switch (kind) {
    case Kind::Cylinder: return cylinder.signed_distance(w_c);
    case Kind::Points: {
      double best = std::numeric_limits<double>::infinity();
      for (const Vec3& c : centres) best = std::min(best, (w_c - c).norm());
      return best;
    }
    case Kind::None: break;
  }
  return std::numeric_limits<double>::infinity();
}

namespace {

// |u + t w| over t in [0, 1]: u, w the components normal to the axis of (a − centre) and (b − a).
SegmentApproach cylinder_approach(const Cylinder& cy, const Vec3& a, const Vec3& b) {
  const Vec3& n = cy.axis;
  const Vec3 u0 = a - cy.center, w0 = b - a;
  const Vec3 u = u0 - n * n.dot(u0), w = w0 - n * n.dot(w0);
  const double ww = w.squaredNorm();
  const double tmin = ww > 0 ? std::clamp(-u.dot(w) / ww, 0.0, 1.0) : 0.0;
  const double rho0 = u.norm(), rho1 = (u + w).norm(), rho_min = (u + tmin * w).norm();
  const double r = cy.radius;
  SegmentApproach s;
  // ρ is convex along the segment: it falls from ρ0 to ρ_min (at tmin), then rises to ρ1.
  s.crosses = (rho0 - r < 0) != (rho1 - r < 0) || (rho_min < r && rho0 > r && rho1 > r);
  if (rho_min > r) {
    s.distance = rho_min - r;
    s.t = tmin;
    return s;
  }
  const double rho_max = std::max(rho0, rho1);
  if (rho_max < r) {
    s.distance = r - rho_max;
    s.t = rho0 >= rho1 ? 0.0 : 1.0;
    return s;
  }
  // ρ(t) = r somewhere: |u + t w|² = r², a quadratic ww t² + 2 (u·w) t + (u·u − r²) = 0; the first root
  // in [0, 1] (on the falling branch when ρ0 >= r, else on the rising one).
  s.distance = 0;
  const double B = u.dot(w), C = u.squaredNorm() - r * r;
  if (!(ww > 0)) {
    s.t = 0;
    return s;
  }
  const double disc = std::max(0.0, B * B - ww * C);
  const double sq = std::sqrt(disc);
  const double t_fall = (-B - sq) / ww, t_rise = (-B + sq) / ww;
  s.t = std::clamp(rho0 >= r ? t_fall : t_rise, 0.0, 1.0);
  return s;
}

}  // namespace

SegmentApproach SingularLocus::closest_approach(const Vec3& a, const Vec3& b) const {
  SegmentApproach s;
  switch (kind) {
    case Kind::Cylinder: return cylinder_approach(cylinder, a, b);
    case Kind::Points: {
      const Vec3 w = b - a;
      const double ww = w.squaredNorm();
      for (const Vec3& c : centres) {
        const double t = ww > 0 ? std::clamp((c - a).dot(w) / ww, 0.0, 1.0) : 0.0;
        const double d = (a + t * w - c).norm();
        if (d < s.distance) s.distance = d, s.t = t;
      }
      return s;
    }
    case Kind::None: break;
  }
  return s;
}

const char* to_string(SingularLocus::Kind k) {
  switch (k) {
    case SingularLocus::Kind::None: return "none";
    case SingularLocus::Kind::Cylinder: return "cylinder";
    case SingularLocus::Kind::Points: return "points";
  }
  return "?";
}

}  // namespace vsing
