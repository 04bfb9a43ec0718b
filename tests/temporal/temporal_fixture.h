// Shared scene for the temporal tests: the default scenario's three points, S = I/σ², and trajectories that
// cross the singularity cylinder or go around it.
#pragma once

#include "vsing/core/cylinder.h"
#include "vsing/temporal/trajectory.h"

namespace vsing::test {

inline Points3 default_points() {
  return {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
}

inline VecX information_diag(double sigma, int n = 3) { return VecX::Constant(2 * n, 1.0 / (sigma * sigma)); }

inline temporal::Trajectory line_trajectory(int n, double duration = 2.0) {
  const Points3 p = default_points();
  temporal::TrajectorySpec s;
  s.kind = temporal::TrajectorySpec::Kind::Line;
  s.n = n;
  s.duration = duration;
  return temporal::generate_trajectory(s, singularity_cylinder(p), p[0], (p[0] + p[1] + p[2]) / 3.0);
}

inline temporal::Trajectory circle_trajectory(int n, double duration = 2.0) {
  const Points3 p = default_points();
  temporal::TrajectorySpec s;
  s.kind = temporal::TrajectorySpec::Kind::Circle;
  s.n = n;
  s.duration = duration;
  return temporal::generate_trajectory(s, singularity_cylinder(p), p[0], (p[0] + p[1] + p[2]) / 3.0);
}

}  // namespace vsing::test

namespace vsing::test {

/// A look-at pose of the generated trajectories' kind (up = e2) whose centre lies exactly on the cylinder,
/// at height 0.5 where the default line (offset 0.5 r) crosses it: ρ = r, azimuth 30° from e1.
inline Pose on_cylinder_pose() {
  const Points3 p = default_points();
  const Cylinder cyl = singularity_cylinder(p);
  Vec3 e1 = p[0] - cyl.center;
  e1 = (e1 - cyl.axis * cyl.axis.dot(e1)).normalized();
  const Vec3 e2 = cyl.axis.cross(e1);
  const Vec3 c = cyl.center + 0.5 * cyl.axis + cyl.radius * (std::sqrt(0.75) * e1 + 0.5 * e2);
  return look_at(c, (p[0] + p[1] + p[2]) / 3.0, 0.0, e2);
}

}  // namespace vsing::test
