// Trajectory files (every pose list format, read through vsing/io/pose_io) and generated trajectories
// around the singularity cylinder.
#include "vsing/temporal/trajectory.h"

#include <cmath>

#include "vsing/core/format_number.h"
#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"
#include "vsing/config/yaml_section.h"

namespace vsing::temporal {

namespace {

void check_times(const std::string& file, const std::vector<double>& t, const std::vector<int>& lines) {
  if (t.size() < 2) throw InputError(file, 0, "", "a trajectory needs at least 2 poses, found " + std::to_string(t.size()));
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw InputError(file, lines[k], "t",
                       "times must increase strictly: " + format_double(t[k]) + " after " + format_double(t[k - 1]));
}

}  // namespace

Trajectory read_trajectory(const std::filesystem::path& path, double default_dt, std::optional<PoseFormat> format) {
  // A trajectory file without a telling extension is TUM unless it has a CSV header.
  const PoseList list = read_pose_list(path, format ? *format : detect_pose_format(path, PoseFormat::Tum));
  Trajectory tr;
  for (const auto& p : list.poses) tr.w_T_c.push_back(p.w_T_c);
  tr.t = list.t;
  if (tr.t.empty())  // a format without times (KITTI, ViSP, a CSV without t): t_k = k·default_dt
    for (std::size_t k = 0; k < list.poses.size(); ++k) tr.t.push_back(default_dt * static_cast<double>(k));
  check_times(path.string(), tr.t, list.lines);
  return tr;
}

void write_tum(const std::filesystem::path& path, const Trajectory& traj) {
  PoseList list;
  for (const auto& p : traj.w_T_c) list.poses.push_back({"", p});
  list.t = traj.t;
  write_pose_list(path, list, PoseFormat::Tum);
}

void TrajectorySpec::check() const { config::check_bounds(*this); }

std::string TrajectorySpec::kind_name(Kind k) { return k == Kind::Circle ? "circle" : "line"; }

TrajectorySpec::Kind TrajectorySpec::parse_kind(const std::string& name) {
  if (name == "line") return Kind::Line;
  if (name == "circle") return Kind::Circle;
  throw Error("expected line or circle, found '" + name + "'");
}

Trajectory generate_trajectory(const TrajectorySpec& s, const Cylinder& cyl, const Vec3& first_point,
                               const Vec3& target) {
  s.check();
  Vec3 e1 = first_point - cyl.center;
  e1 = (e1 - cyl.axis * cyl.axis.dot(e1)).normalized();
  const Vec3 e2 = cyl.axis.cross(e1);
  const Vec3 base = cyl.center + s.height * cyl.axis;
  const double r = cyl.radius;
  Trajectory tr;
  for (int k = 0; k < s.n; ++k) {
    const double u = static_cast<double>(k) / (s.n - 1);
    Vec3 c;
    if (s.kind == TrajectorySpec::Kind::Line) {
      c = base + s.offset * r * e2 + (2 * u - 1) * s.half_length * r * e1;
    } else {
      const double phi = 2 * M_PI * s.turns * u;
      c = base + s.radius * r * (std::cos(phi) * e1 + std::sin(phi) * e2);
    }
    tr.t.push_back(u * s.duration);
    // Up = e2 (horizontal): a camera looking down keeps a steady roll (with up along the axis, look_at's x
    // axis would swing by 180° when the camera passes over the target).
    tr.w_T_c.push_back(look_at(c, target, 0.0, e2));
  }
  return tr;
}

}  // namespace vsing::temporal
