// Camera trajectories for the temporal analysis: timed pose sequences read from pose lists (TUM, pose CSV,
// ...), written as TUM, and generated (a line that crosses the singularity cylinder twice, a circle around it).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/config/schema.h"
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

  /// line or circle; vsing::Error "expected line or circle, found '…'" for anything else.
  static std::string kind_name(Kind k);
  static Kind parse_kind(const std::string& name);
  /// The keys of a generated trajectory (a `temporal.trajectories[]` item, `vsing temporal-trajectory`).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.choice("kind", o.kind, config::choices<Kind>({Kind::Line, Kind::Circle}, &kind_name, &parse_kind),
             "line: crosses the cylinder twice when |offset| < 1 < half_length; circle: around the axis");
    // 1e7 poses (the servo's step limit) is a 1.4 GB trajectory before any analysis: more is a mistake.
    v.integer("n", o.n, config::in_range(2, 10000000), "poses", "poses of the trajectory");
    v.number("duration", o.duration, config::greater_than(0), "s", "its duration");
    v.number("height", o.height, config::any_number(), "m", "height above the points' plane, along the cylinder's axis");
    v.number("offset", o.offset, config::any_number(), "radii", "line: distance of the line from the axis");
    v.number("half_length", o.half_length, config::greater_than(0), "radii", "line: half its length");
    v.number("radius", o.radius, config::greater_than(0), "radii", "circle: its radius");
    v.number("turns", o.turns, config::greater_than(0), "", "circle: turns about the axis");
  }

  /// Throws InputError("", 0, field, message) for the first value outside its schema's bounds, `field` being
  /// its scenario key: 2 <= n <= 1e7, duration, half_length, radius, turns finite and > 0, height and offset
  /// finite.
  void check() const;
};
/// Throws InputError from spec.check(), or vsing::Error for a pose looking at its own centre.
Trajectory generate_trajectory(const TrajectorySpec& spec, const Cylinder& cyl, const Vec3& first_point,
                               const Vec3& target);

}  // namespace vsing::temporal
