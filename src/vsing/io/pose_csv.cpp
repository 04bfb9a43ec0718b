// Point and pose CSV files.
#include "vsing/io/pose_csv.h"

#include <cmath>
#include <sstream>

#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"

namespace vsing {

Points3 read_points_csv(const std::filesystem::path& path) { return points_from_table(CsvTable::read(path)); }

Points3 points_from_table(const CsvTable& t) {
  const int cx = t.require("X"), cy = t.require("Y"), cz = t.require("Z");
  Points3 pts;
  for (std::size_t r = 0; r < t.rows(); ++r) pts.emplace_back(t.number(r, cx), t.number(r, cy), t.number(r, cz));
  if (pts.empty()) throw InputError(t.source(), 0, "", "no points: expected at least one row after the header");
  return pts;
}

std::vector<PoseRecord> read_poses_csv(const std::filesystem::path& path, bool* has_id) {
  return poses_from_table(CsvTable::read(path), has_id);
}

std::vector<PoseRecord> poses_from_table(const CsvTable& t, bool* has_id) {
  const int id = t.find("id");
  const char* names[] = {"cx", "cy", "cz", "qw", "qx", "qy", "qz"};
  int col[7];
  for (int i = 0; i < 7; ++i) col[i] = t.require(names[i]);
  if (has_id) *has_id = id >= 0;
  std::vector<PoseRecord> out;
  out.reserve(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = t.number(r, col[i]);
    const double qn = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (!(std::abs(qn - 1.0) <= 1e-6)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "quaternion (qw,qx,qy,qz) has norm " << qn << ", expected a unit quaternion (|norm - 1| <= 1e-6)";
      throw InputError(t.source(), t.line_of(r), "qw", msg.str());
    }
    PoseRecord rec;
    if (id >= 0) rec.id = t.cell(r, id);
    rec.w_T_c = Pose::from_quaternion(Vec3(v[0], v[1], v[2]), v[3], v[4], v[5], v[6]);
    out.push_back(std::move(rec));
  }
  return out;
}

void write_poses_csv(const std::filesystem::path& path, const std::vector<PoseRecord>& poses, bool with_id) {
  AtomicFile f(path);
  auto& o = f.stream();
  if (with_id) o << "id,";
  o << "cx,cy,cz,qw,qx,qy,qz\n";
  for (const auto& p : poses) {
    const auto q = p.w_T_c.quaternion();
    if (with_id) o << p.id << ',';
    o << format_double(p.w_T_c.w_c.x()) << ',' << format_double(p.w_T_c.w_c.y()) << ','
      << format_double(p.w_T_c.w_c.z()) << ',' << format_double(q.w()) << ',' << format_double(q.x()) << ','
      << format_double(q.y()) << ',' << format_double(q.z()) << '\n';
  }
  f.commit();
}

}  // namespace vsing
