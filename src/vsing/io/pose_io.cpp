// Pose lists: one reader and one writer for the pose CSV, TUM, KITTI and ViSP's matrix and pose-vector files.
#include "vsing/io/pose_io.h"

#include "vsing/io/input_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vsing/core/format_number.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"

namespace vsing {

namespace {

// The same tolerance as the pose CSV's quaternion norm: a file that is off by more is a data error, not
// rounding (ViSP's 10 significant digits leave ~1e-10).
constexpr double kRotationTol = 1e-6;
// The largest θ = ‖θu‖ of a ViSP pose vector: ulp(1e6) = 1.2e-10 rad, ViSP's own precision.
constexpr double kMaxThetaU = 1e6;

struct Token {
  std::string text;
  int line;
};

// Regular files only (a FIFO would block for ever, /dev/zero never ends): read_input_file says which.
std::string read_text(const std::filesystem::path& file) { return read_input_file(file); }

// The whitespace-separated tokens of each line that is neither blank nor a '#' comment.
std::vector<std::vector<Token>> token_lines(const std::string& text) {
  std::vector<std::vector<Token>> out;
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    std::vector<Token> tok;
    for (std::string s; ls >> s;) tok.push_back({s, ln});
    if (tok.empty()) continue;  // white space the blank test above does not know (\v, \f): a blank line
    out.push_back(std::move(tok));
  }
  return out;
}

double number(const std::string& file, const Token& t, const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(t.text.c_str(), &end);
  if (end == t.text.c_str() || *end != '\0') throw InputError(file, t.line, field, "expected a number, found '" + t.text + "'");
  if (!std::isfinite(v)) throw InputError(file, t.line, field, "expected a finite number, found '" + t.text + "'");
  return v;
}

std::string matrix_field(int row, int col) { return "m" + std::to_string(row) + std::to_string(col); }

// A rotation block read from a file: orthonormal within kRotationTol and proper (det +1), then projected
// onto SO(3) through its quaternion so that every pose vsing uses holds an exact rotation.
Mat3 checked_rotation(const Mat3& R, const std::string& file, int line, const std::string& field) {
  const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= kRotationTol)) {
    std::ostringstream m;
    m.precision(3);
    m << "the rotation block is not orthonormal (max |RᵀR − I| = " << err
      << "), expected a rotation matrix (within " << kRotationTol << ")";
    throw InputError(file, line, field, m.str());
  }
  if (R.determinant() < 0)
    throw InputError(file, line, field, "the rotation block has determinant −1 (a reflection), expected a rotation (+1)");
  return Eigen::Quaterniond(R).normalized().toRotationMatrix();
}

Pose checked_quaternion_pose(const std::string& file, int line, const Vec3& c, double qw, double qx, double qy,
                             double qz) {
  const double qn = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  if (!(std::abs(qn - 1.0) <= 1e-6)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "quaternion (qx,qy,qz,qw) has norm " << qn << ", expected a unit quaternion (|norm - 1| <= 1e-6)";
    throw InputError(file, line, "qw", msg.str());
  }
  return Pose::from_quaternion(c, qw, qx, qy, qz);
}

// c_T_o (ViSP: the object frame, here the world, seen from the camera) → w_T_c.
Pose from_c_T_o(const Mat3& c_R_o, const Vec3& c_t_o) { return Pose(c_R_o, c_t_o).inverse(); }

void need_poses(const std::string& file, const PoseList& l) {
  if (l.poses.empty()) throw InputError(file, 0, "", "no poses: expected at least one pose");
}

PoseList read_tum(const std::filesystem::path& path) {
  static const char* fields[] = {"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  const std::string file = path.string();
  PoseList l;
  for (const auto& tok : token_lines(read_text(path))) {
    if (tok.size() != 8)
      throw InputError(file, tok[0].line, "",
                       "expected 8 numbers 't tx ty tz qx qy qz qw' (TUM), found " + std::to_string(tok.size()));
    double v[8];
    for (int i = 0; i < 8; ++i) v[i] = number(file, tok[i], fields[i]);
    l.t.push_back(v[0]);
    l.poses.push_back({"", checked_quaternion_pose(file, tok[0].line, Vec3(v[1], v[2], v[3]), v[7], v[4], v[5], v[6])});
    l.lines.push_back(tok[0].line);
  }
  need_poses(file, l);
  return l;
}

PoseList read_kitti(const std::filesystem::path& path) {
  const std::string file = path.string();
  PoseList l;
  for (const auto& tok : token_lines(read_text(path))) {
    if (tok.size() != 12)
      throw InputError(file, tok[0].line, "",
                       "expected 12 numbers (the 3×4 pose [R | t] row by row, KITTI), found " + std::to_string(tok.size()));
    Mat3 R;
    Vec3 t;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = number(file, tok[4 * r + c], matrix_field(r, c));
      t(r) = number(file, tok[4 * r + 3], matrix_field(r, 3));
    }
    l.poses.push_back({"", Pose(checked_rotation(R, file, tok[0].line, "m00"), t)});
    l.lines.push_back(tok[0].line);
  }
  need_poses(file, l);
  return l;
}

// ViSP's load() reads whitespace-separated numbers regardless of the line layout (save() writes a matrix
// as 4 rows, a pose vector as 6 rows of one number, users often one pose per line): read the file as one
// stream of numbers cut into blocks of `n`; the last block may be short (see complete()).
std::vector<std::vector<Token>> blocks_of(const std::filesystem::path& path, std::size_t n) {
  std::vector<std::vector<Token>> out;
  for (auto& line : token_lines(read_text(path)))
    for (auto& t : line) {
      if (out.empty() || out.back().size() == n) out.emplace_back();
      out.back().push_back(std::move(t));
    }
  return out;
}

// A short block is the end of the file; checked when the reader reaches it, so that an error in an earlier
// block (often the cause: two numbers run together) is reported first.
void complete(const std::filesystem::path& path, const std::vector<Token>& b, std::size_t n, const char* what,
              const std::vector<std::string>& fields) {
  if (b.size() == n) return;
  throw InputError(path.string(), b.back().line, fields[b.size()],
                   "the file ends inside a pose: found " + std::to_string(b.size()) + " of the " + std::to_string(n) +
                       " numbers of " + what);
}

PoseList read_visp_matrix(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::vector<std::string> fields;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) fields.push_back(matrix_field(r, c));
  PoseList l;
  for (const auto& b : blocks_of(path, 16)) {
    complete(path, b, 16, "a 4×4 vpHomogeneousMatrix", fields);
    Mat4 M;
    for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = number(file, b[i], fields[i]);
    const double bottom[4] = {0, 0, 0, 1};
    for (int c = 0; c < 4; ++c)
      if (!(std::abs(M(3, c) - bottom[c]) <= kRotationTol))
        throw InputError(file, b[12 + c].line, fields[12 + c],
                         "expected the bottom row 0 0 0 1 of a homogeneous matrix, found '" + b[12 + c].text +
                             "' (a file of several save() calls needs a newline after each)");
    const Mat3 c_R_o = checked_rotation(M.topLeftCorner<3, 3>(), file, b[0].line, "m00");
    l.poses.push_back({"", from_c_T_o(c_R_o, M.topRightCorner<3, 1>())});
    l.lines.push_back(b[0].line);
  }
  need_poses(file, l);
  return l;
}

PoseList read_visp_pose_vector(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::vector<std::string> fields = {"tx", "ty", "tz", "tux", "tuy", "tuz"};
  PoseList l;
  for (const auto& b : blocks_of(path, 6)) {
    complete(path, b, 6, "a vpPoseVector (tx ty tz θux θuy θuz)", fields);
    double v[6];
    for (int i = 0; i < 6; ++i) v[i] = number(file, b[i], fields[i]);
    // θ = ‖θu‖ (stableNorm: no overflow for finite entries). ViSP writes θ in [0, π]; beyond kMaxThetaU the
    // double θ itself is rounded by more than 1e-10 rad (ViSP's own precision) and Rodrigues' formula
    // overflows past 1e154: refused, rather than a NaN pose labelled "behind the camera".
    const double angle = Vec3(v[3], v[4], v[5]).stableNorm();
    if (!(angle <= kMaxThetaU))
      throw InputError(file, b[3].line, fields[3],
                       "the rotation vector θu has norm " + format_number(angle) + " rad, expected at most " +
                           format_number(kMaxThetaU) + " rad (ViSP writes θ in [0, π])");
    l.poses.push_back({"", from_c_T_o(rotation_from_theta_u(Vec3(v[3], v[4], v[5])), Vec3(v[0], v[1], v[2]))});
    l.lines.push_back(b[0].line);
  }
  need_poses(file, l);
  return l;
}

std::string joined(const Vec3& v, char sep) {
  return format_double(v.x()) + sep + format_double(v.y()) + sep + format_double(v.z());
}

}  // namespace

const char* pose_format_name(PoseFormat f) {
  switch (f) {
    case PoseFormat::Csv: return "csv";
    case PoseFormat::Tum: return "tum";
    case PoseFormat::Kitti: return "kitti";
    case PoseFormat::VispMatrix: return "visp-matrix";
    case PoseFormat::VispPoseVector: return "visp-pose";
  }
  return "?";
}

std::optional<PoseFormat> parse_pose_format(const std::string& name) {
  for (auto f : {PoseFormat::Csv, PoseFormat::Tum, PoseFormat::Kitti, PoseFormat::VispMatrix, PoseFormat::VispPoseVector})
    if (name == pose_format_name(f)) return f;
  return std::nullopt;
}

std::string pose_format_choices() { return "auto, csv, tum, kitti, visp-matrix, visp-pose"; }

namespace {
std::optional<PoseFormat> format_of_extension(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".csv") return PoseFormat::Csv;
  if (ext == ".tum") return PoseFormat::Tum;
  if (ext == ".kitti") return PoseFormat::Kitti;
  if (ext == ".vpm") return PoseFormat::VispMatrix;
  if (ext == ".vpp") return PoseFormat::VispPoseVector;
  return std::nullopt;
}

[[noreturn]] void unknown_format(const std::filesystem::path& file, const std::string& why) {
  throw InputError(file.string(), 0, "",
                   "cannot tell the pose format (" + why +
                       "), expected the extension .csv, .tum, .kitti, .vpm (ViSP matrices) or .vpp (ViSP pose "
                       "vectors), or the format given explicitly (--pose-format, scenario key pose_format: one of " +
                       pose_format_choices() + ")");
}
}  // namespace

PoseFormat detect_pose_format(const std::filesystem::path& file, std::optional<PoseFormat> otherwise) {
  if (auto f = format_of_extension(file)) return *f;
  // A CSV under another name (vsing has always read any name as CSV): its header line has commas.
  const auto lines = token_lines(read_text(file));
  if (!lines.empty())
    for (const auto& t : lines[0])
      if (t.text.find(',') != std::string::npos) return PoseFormat::Csv;
  if (otherwise) return *otherwise;
  unknown_format(file, "extension '" + file.extension().string() + "' and no CSV header");
}

PoseFormat resolve_pose_format(const std::string& name, const std::filesystem::path& file, const std::string& where,
                               const std::string& field) {
  if (name.empty() || name == "auto") return detect_pose_format(file);
  if (auto f = parse_pose_format(name)) return *f;
  throw InputError(where, 0, field, "expected one of " + pose_format_choices() + ", found '" + name + "'");
}

namespace {
PoseList read_any_pose_list(const std::filesystem::path& file, std::optional<PoseFormat> format) {
  switch (format ? *format : detect_pose_format(file)) {
    case PoseFormat::Csv: {
      const CsvTable table = CsvTable::read(file);
      PoseList l;
      l.poses = poses_from_table(table, &l.has_id);
      const int tc = table.find("t");
      for (std::size_t r = 0; r < table.rows(); ++r) {
        l.lines.push_back(table.line_of(r));
        if (tc >= 0) l.t.push_back(table.number(r, tc));
      }
      need_poses(file.string(), l);
      return l;
    }
    case PoseFormat::Tum: return read_tum(file);
    case PoseFormat::Kitti: return read_kitti(file);
    case PoseFormat::VispMatrix: return read_visp_matrix(file);
    case PoseFormat::VispPoseVector: return read_visp_pose_vector(file);
  }
  throw Error("read_pose_list: unknown format");
}
}  // namespace

PoseList read_pose_list(const std::filesystem::path& file, std::optional<PoseFormat> format) {
  PoseList l = read_any_pose_list(file, format);
  // Every number read was finite; a pose computed from them must be too (an inversion or a rotation that
  // overflows): refused at its line, never passed on as a NaN pose.
  for (std::size_t k = 0; k < l.poses.size(); ++k) {
    const Pose& p = l.poses[k].w_T_c;
    if (!p.w_c.allFinite() || !p.w_R_c.allFinite())
      throw InputError(file.string(), k < l.lines.size() ? l.lines[k] : 0, "",
                       "the pose is not finite once converted to w_T_c (camera centre " + format_number(p.w_c.x()) + ", " +
                           format_number(p.w_c.y()) + ", " + format_number(p.w_c.z()) +
                           "), expected coordinates whose products stay within the range of a double");
  }
  return l;
}

void write_pose_list(const std::filesystem::path& file, const PoseList& list, std::optional<PoseFormat> format) {
  const auto by_ext = format ? format : format_of_extension(file);
  if (!by_ext) unknown_format(file, "extension '" + file.extension().string() + "'");
  const PoseFormat f = *by_ext;
  if (f == PoseFormat::Csv) return write_poses_csv(file, list.poses, list.has_id);
  if (!list.t.empty() && list.t.size() != list.poses.size())
    throw Error("write_pose_list: " + std::to_string(list.t.size()) + " times for " +
                std::to_string(list.poses.size()) + " poses");
  AtomicFile out(file);
  auto& o = out.stream();
  if (f == PoseFormat::Tum) o << "# t tx ty tz qx qy qz qw (camera centre, quaternion of w_R_c)\n";
  for (std::size_t k = 0; k < list.poses.size(); ++k) {
    const Pose& w_T_c = list.poses[k].w_T_c;
    const Pose c_T_o = w_T_c.inverse();  // ViSP's convention, world = object frame
    switch (f) {
      case PoseFormat::Tum: {
        const auto q = w_T_c.quaternion();
        o << format_double(list.t.empty() ? static_cast<double>(k) : list.t[k]) << ' ' << joined(w_T_c.w_c, ' ')
          << ' ' << format_double(q.x()) << ' ' << format_double(q.y()) << ' ' << format_double(q.z()) << ' '
          << format_double(q.w()) << '\n';
        break;
      }
      case PoseFormat::Kitti:
        for (int r = 0; r < 3; ++r)
          o << (r ? " " : "") << format_double(w_T_c.w_R_c(r, 0)) << ' ' << format_double(w_T_c.w_R_c(r, 1)) << ' '
            << format_double(w_T_c.w_R_c(r, 2)) << ' ' << format_double(w_T_c.w_c(r));
        o << '\n';
        break;
      case PoseFormat::VispMatrix:
        // Pose stores (R, t) of the transform it represents: for c_T_o that is (c_R_o, c_t_o).
        for (int r = 0; r < 3; ++r)
          o << format_double(c_T_o.w_R_c(r, 0)) << "  " << format_double(c_T_o.w_R_c(r, 1)) << "  "
            << format_double(c_T_o.w_R_c(r, 2)) << "  " << format_double(c_T_o.w_c(r)) << '\n';
        o << "0  0  0  1\n\n";
        break;
      case PoseFormat::VispPoseVector:
        o << joined(c_T_o.w_c, ' ') << ' ' << joined(theta_u_from_rotation(c_T_o.w_R_c), ' ') << '\n';
        break;
      case PoseFormat::Csv: break;
    }
  }
  out.commit();
}

Mat3 rotation_from_theta_u(const Vec3& theta_u) {
  const double t2 = theta_u.squaredNorm();
  const double t = std::sqrt(t2);
  // sin θ / θ and (1 − cos θ) / θ², with their series where the closed forms lose digits.
  double a, b;
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  const Mat3 W = skew(theta_u);
  return Mat3::Identity() + a * W + b * W * W;
}

Vec3 theta_u_from_rotation(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  const Vec3 v = q.vec();
  const double n = v.norm();
  if (n == 0.0) return Vec3::Zero();
  // θ = 2 atan2(‖v‖, |w|) ∈ [0, π]; the sign of w picks the axis direction that keeps θ ≤ π.
  const double theta = 2.0 * std::atan2(n, std::abs(q.w()));
  return (q.w() < 0 ? -theta : theta) / n * v;
}

}  // namespace vsing
