// Seeded random triangles and camera poses for property tests: triangles in planes of any orientation, not
// centred at the origin, and camera poses that keep every point in front.
#pragma once

#include <random>

#include "vsing/core/cylinder.h"
#include "vsing/core/pose.h"
#include "vsing/core/projection.h"

namespace vsing::test {

/// Three points in a random plane around a random centre, with side lengths of order `scale`.
inline Points3 random_triangle(std::mt19937& rng, double scale = 0.1) {
  std::normal_distribution<double> g;
  for (;;) {
    Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    const Vec3 centre(g(rng) * 0.2, g(rng) * 0.2, g(rng) * 0.2);
    Points3 pts;
    for (int i = 0; i < 3; ++i) pts.push_back(centre + q * Vec3(scale * g(rng), scale * g(rng), 0.0));
    const double twoA = (pts[1] - pts[0]).cross(pts[2] - pts[0]).norm();
    const double l = std::max({(pts[1] - pts[0]).norm(), (pts[2] - pts[0]).norm(), (pts[2] - pts[1]).norm()});
    if (twoA > 0.05 * l * l) return pts;  // not nearly degenerate
  }
}

/// A camera centre at height h ∈ [0.5, 2]·(circumradius + scale) above the plane (normal side),
/// at a random radial distance, looking at a point near the centroid with a random roll; all Z > 0.3 r.
inline Pose random_view(std::mt19937& rng, const Points3& pts, double rho_over_r_max = 2.5) {
  std::uniform_real_distribution<double> u(0, 1);
  const Cylinder cyl = singularity_cylinder(pts);
  const Vec3 centroid = (pts[0] + pts[1] + pts[2]) / 3.0;
  Vec3 e1 = (pts[0] - cyl.center).normalized();
  const Vec3 e2 = cyl.axis.cross(e1);
  for (;;) {
    const double h = cyl.radius * (0.8 + 3.0 * u(rng));
    const double rho = cyl.radius * rho_over_r_max * u(rng);
    const double phi = 2 * M_PI * u(rng);
    const Vec3 c = cyl.center + h * cyl.axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
    const Vec3 target = centroid + 0.3 * cyl.radius * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    const Pose p = look_at(c, target, 2 * M_PI * u(rng));
    Features f;
    if (try_observe(p, pts, f, 0.3 * cyl.radius)) return p;  // ordinary views: no point grazing the lens
  }
}

/// A look-at camera centre at signed distance d from the cylinder, height h along its axis.
inline Vec3 centre_at_distance(const Points3& pts, double d, double h, double phi) {
  const Cylinder cyl = singularity_cylinder(pts);
  Vec3 e1 = (pts[0] - cyl.center).normalized();
  const Vec3 e2 = cyl.axis.cross(e1);
  return cyl.center + h * cyl.axis + (cyl.radius + d) * (std::cos(phi) * e1 + std::sin(phi) * e2);
}

}  // namespace vsing::test
