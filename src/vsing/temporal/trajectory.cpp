// Trajectory files (TUM, pose CSV) and generated trajectories around the singularity cylinder.
#include "vsing/temporal/trajectory.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"

namespace vsing::temporal {

namespace {

Pose checked_pose(const std::string& file, int line, const Vec3& c, double qw, double qx, double qy, double qz,
                  const std::string& field) {
  const double qn = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  if (!(std::abs(qn - 1.0) <= 1e-6)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "quaternion has norm " << qn << ", expected a unit quaternion (|norm - 1| <= 1e-6)";
    throw InputError(file, line, field, msg.str());
  }
  return Pose::from_quaternion(c, qw, qx, qy, qz);
}

void check_times(const std::string& file, const std::vector<double>& t, const std::vector<int>& lines,
                 const std::string& field) {
  if (t.size() < 2) throw InputError(file, 0, "", "a trajectory needs at least 2 poses, found " + std::to_string(t.size()));
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw InputError(file, lines[k], field,
                       "times must increase strictly: " + format_double(t[k]) + " after " + format_double(t[k - 1]));
}

Trajectory read_csv_trajectory(const std::filesystem::path& path, double default_dt) {
  const CsvTable tab = CsvTable::read(path);
  const char* names[] = {"cx", "cy", "cz", "qw", "qx", "qy", "qz"};
  int col[7];
  for (int i = 0; i < 7; ++i) col[i] = tab.require(names[i]);
  const int tc = tab.find("t");
  Trajectory tr;
  std::vector<int> lines;
  for (std::size_t r = 0; r < tab.rows(); ++r) {
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = tab.number(r, col[i]);
    tr.w_T_c.push_back(checked_pose(path.string(), tab.line_of(r), Vec3(v[0], v[1], v[2]), v[3], v[4], v[5], v[6], "qw"));
    tr.t.push_back(tc >= 0 ? tab.number(r, tc) : default_dt * static_cast<double>(r));
    lines.push_back(tab.line_of(r));
  }
  check_times(path.string(), tr.t, lines, "t");
  return tr;
}

Trajectory read_tum_trajectory(const std::filesystem::path& path, const std::string& text) {
  static const char* fields[] = {"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  Trajectory tr;
  std::vector<int> lines;
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string s; ls >> s;) tok.push_back(s);
    if (tok.size() != 8)
      throw InputError(path.string(), ln, "",
                       "expected 8 numbers 't tx ty tz qx qy qz qw' (TUM), found " + std::to_string(tok.size()));
    double v[8];
    for (int i = 0; i < 8; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(tok[i].c_str(), &end);
      if (end == tok[i].c_str() || *end != '\0' || !std::isfinite(v[i]))
        throw InputError(path.string(), ln, fields[i], "expected a finite number, found '" + tok[i] + "'");
    }
    tr.t.push_back(v[0]);
    tr.w_T_c.push_back(checked_pose(path.string(), ln, Vec3(v[1], v[2], v[3]), v[7], v[4], v[5], v[6], "qw"));
    lines.push_back(ln);
  }
  check_times(path.string(), tr.t, lines, "t");
  return tr;
}

}  // namespace

Trajectory read_trajectory(const std::filesystem::path& path, double default_dt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open the trajectory file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // The first meaningful line decides the format.
  std::istringstream ls(text);
  std::string line;
  while (std::getline(ls, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line.find(',') != std::string::npos) return read_csv_trajectory(path, default_dt);
    break;
  }
  return read_tum_trajectory(path, text);
}

void write_tum(const std::filesystem::path& path, const Trajectory& traj) {
  AtomicFile f(path);
  auto& o = f.stream();
  o << "# t tx ty tz qx qy qz qw (camera centre, w_R_c quaternion)\n";
  for (int k = 0; k < traj.size(); ++k) {
    const auto& p = traj.w_T_c[k];
    const auto q = p.quaternion();
    o << format_double(traj.t[k]) << ' ' << format_double(p.w_c.x()) << ' ' << format_double(p.w_c.y()) << ' '
      << format_double(p.w_c.z()) << ' ' << format_double(q.x()) << ' ' << format_double(q.y()) << ' '
      << format_double(q.z()) << ' ' << format_double(q.w()) << '\n';
  }
  f.commit();
}

void TrajectorySpec::validate() const {
  auto bad = [](const std::string& field, const std::string& message) { throw InputError("", 0, field, message); };
  if (n < 2) bad("n", "expected an integer >= 2");
  // The same wording as YamlSection::positive, so YAML and flags are refused alike.
  const std::pair<const char*, double> positive[] = {
      {"duration", duration}, {"half_length", half_length}, {"radius", radius}, {"turns", turns}};
  for (const auto& [field, v] : positive)
    if (!(v > 0) || !std::isfinite(v)) bad(field, "expected a number > 0, found " + std::to_string(v));
  if (!std::isfinite(height)) bad("height", "expected a finite number, found " + std::to_string(height));
  if (!std::isfinite(offset)) bad("offset", "expected a finite number, found " + std::to_string(offset));
}

Trajectory generate_trajectory(const TrajectorySpec& s, const Cylinder& cyl, const Vec3& first_point,
                               const Vec3& target) {
  s.validate();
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
