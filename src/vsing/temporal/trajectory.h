// Camera trajectories for the temporal analysis: timed pose sequences read from pose lists (TUM, pose CSV,
// ...), written as TUM, and generated (a line that crosses the singularity cylinder twice, a circle around it).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/cylinder.h"
#include "vsing/core/pose.h"
#include "vsing/io/pose_io.h"

namespace vsing::temporal {

struct Trajectory {
  std::vector<double> t;   ///< strictly increasing times (seconds)
  std::vector<Pose> w_T_c;  ///< camera poses, same size as t
  int size() const { return static_cast<int>(w_T_c.size()); }
};

/// Reads a trajectory file with read_pose_list (vsing/io/pose_io.h): `format`, else by extension (.csv,
/// .tum, .kitti, .vpm, .vpp), else a pose CSV when the first line has commas, else TUM `t tx ty tz qx qy qz
/// qw` ('#' comments). Times: TUM's, a CSV's optional `t` column, else t_k = k·default_dt. Throws
/// InputError (file, line, field) on a bad number, a non-unit quaternion (|‖q‖ − 1| > 1e-6), times that do
/// not increase strictly (at the line of the later pose), or fewer than 2 poses.
Trajectory read_trajectory(const std::filesystem::path& path, double default_dt = 1.0,
                           std::optional<PoseFormat> format = std::nullopt);

/// Writes TUM `t tx ty tz qx qy qz qw` (17 significant digits), atomically.
void write_tum(const std::filesystem::path& path, const Trajectory& traj);

/// A generated trajectory: camera centres at height `height` above the points' plane (along the cylinder
/// axis), each camera looking at `target` (the centroid) with look_at's up = e2 (so a camera looking down
/// keeps a steady roll), n poses at uniform times over [0, duration].
///  - Line: the centres run along e1 (towards the first point, in the plane) from −half_length·r to
///    +half_length·r, offset by `offset`·r along e2 from the axis; with |offset| < 1 < half_length it
///    crosses the cylinder twice, at s = ±r·√(1 − offset²).
///  - Circle: the centres run on a circle of radius `radius`·r about the axis over `turns` turns, starting on
///    e1; with radius > 1 it goes around the cylinder without touching it (signed distance (radius−1)·r).
struct TrajectorySpec {
  enum class Kind { Line, Circle } kind = Kind::Line;
  int n = 400;
  double duration = 4.0;
  double height = 0.5;
  double offset = 0.5;       ///< line: distance of the line from the axis, in radii
  double half_length = 2.0;  ///< line: half length, in radii
  double radius = 1.5;       ///< circle: radius in radii
  double turns = 1.0;        ///< circle

  /// Throws InputError("", 0, field, message) for the first bad value, `field` being its scenario key:
  /// 2 <= n <= 1e7, duration, half_length, radius, turns finite and > 0, height and offset finite.
  void check() const;
};
/// Throws InputError from spec.check(), or vsing::Error for a pose looking at its own centre.
Trajectory generate_trajectory(const TrajectorySpec& spec, const Cylinder& cyl, const Vec3& first_point,
                               const Vec3& target);

}  // namespace vsing::temporal
