// `vsing p3p`: every real P3P solution of three points and their image (given, or made from a pose), with
// multiplicity, positivity and the certificate of core/p3p, as CSV or JSON.
#include <cmath>
#include <iostream>
#include <sstream>

#include "command.h"
#include "vsing/core/p3p.h"
#include "vsing/core/projection.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"
#include "vsing/io/pose_csv.h"

namespace vsing::app {
namespace {

struct P3POptions {
  std::string points, pose, image, out;
  long row = 1;
  bool fast = false;
};

/// The image CSV: header x,y and three rows of normalized coordinates x = X/Z, y = Y/Z.
VecX read_image_csv(const std::string& file) {
  const CsvTable t = CsvTable::read(file);
  const int cx = t.require("x"), cy = t.require("y");
  if (t.rows() != 3)
    throw InputError(file, 0, "", "expected 3 image points (rows x,y), found " + std::to_string(t.rows()));
  VecX xy(6);
  for (std::size_t r = 0; r < 3; ++r) {
    xy[static_cast<Eigen::Index>(2 * r)] = t.number(r, cx);
    xy[static_cast<Eigen::Index>(2 * r + 1)] = t.number(r, cy);
  }
  return xy;
}

std::string csv_text(const P3PResult& r, const Pose* truth) {
  std::ostringstream s;
  s << "# vsing p3p: " << (r.certified ? "certified" : "fast (not certified)") << "; "
    << (r.degenerate ? "degenerate: infinitely many solutions (R ≡ 0), none listed"
                     : std::to_string(r.real_count()) + " real, " + std::to_string(r.positive_count()) + " positive")
    << "\n";
  s << "solution,v,v_lo,v_hi,multiplicity,positive,shared_ratio,depth1,depth2,depth3,cx,cy,cz,qw,qx,qy,qz,residual,"
       "distance_to_pose\n";
  int k = 0;
  for (const P3PSolution& p : r.solutions) {
    const Eigen::Quaterniond q = p.w_T_c.quaternion();
    const double d = truth ? (p.w_T_c.w_c - truth->w_c).norm() + (p.w_T_c.w_R_c - truth->w_R_c).norm()
                           : std::numeric_limits<double>::quiet_NaN();
    s << ++k << ',' << format_double(p.ratio) << ',' << format_double(p.v_lo) << ',' << format_double(p.v_hi) << ','
      << p.multiplicity << ',' << (p.positive ? 1 : 0) << ',' << (p.shared_ratio ? 1 : 0);
    for (int i = 0; i < 3; ++i) s << ',' << format_double(p.depths[i]);
    for (int i = 0; i < 3; ++i) s << ',' << format_double(p.w_T_c.w_c[i]);
    s << ',' << format_double(q.w()) << ',' << format_double(q.x()) << ',' << format_double(q.y()) << ','
      << format_double(q.z()) << ',' << format_double(p.residual) << ',' << format_double(d) << "\n";
  }
  return s.str();
}

nlohmann::json json_of(const P3PResult& r, const Pose* truth) {
  nlohmann::json j;
  j["certified"] = r.certified;
  j["degenerate"] = r.degenerate;
  j["real_solutions"] = r.real_count();
  j["positive_solutions"] = r.positive_count();
  j["quartic"] = nlohmann::json::array();
  for (double c : r.quartic) j["quartic"].push_back(c);
  j["solutions"] = nlohmann::json::array();
  for (const P3PSolution& p : r.solutions) {
    const Eigen::Quaterniond q = p.w_T_c.quaternion();
    nlohmann::json s{{"v", p.ratio},
                     {"v_box", {p.v_lo, p.v_hi}},
                     {"multiplicity", p.multiplicity},
                     {"positive", p.positive},
                     {"shared_ratio", p.shared_ratio},
                     {"depths", {p.depths[0], p.depths[1], p.depths[2]}},
                     {"pose", {p.w_T_c.w_c[0], p.w_T_c.w_c[1], p.w_T_c.w_c[2], q.w(), q.x(), q.y(), q.z()}},
                     {"residual", p.residual}};
    if (truth) s["distance_to_pose"] = (p.w_T_c.w_c - truth->w_c).norm() + (p.w_T_c.w_R_c - truth->w_R_c).norm();
    j["solutions"].push_back(s);
  }
  return j;
}

void run_p3p(const P3POptions& o) {
  if (o.pose.empty() == o.image.empty())
    throw InputError("command line", 0, "--pose", "expected exactly one of --pose POSES.csv or --image IMAGE.csv");
  const std::filesystem::path out(o.out);
  const std::string ext = out.extension().string();
  if (ext != ".csv" && ext != ".json")
    throw InputError("command line", 0, "--output", "expected a file ending in .csv or .json, found '" + o.out + "'");
  protect_input(o.points);
  protect_input(o.pose);
  protect_input(o.image);
  check_output_file(out);
  const Points3 pts = read_points_csv(o.points);
  validate_points(pts, o.points, 0, "points");
  if (pts.size() != 3) throw InputError(o.points, 0, "points", "expected 3 points, found " + std::to_string(pts.size()));
  VecX xy;
  std::optional<Pose> truth;
  std::string image_source = o.image;
  if (!o.pose.empty()) {
    const std::vector<PoseRecord> poses = read_poses_csv(o.pose);
    if (o.row < 1 || o.row > static_cast<long>(poses.size()))
      throw InputError("command line", 0, "--row",
                       "found " + std::to_string(o.row) + ", expected a pose row in [1, " + std::to_string(poses.size()) +
                           "] of " + o.pose);
    truth = poses[static_cast<std::size_t>(o.row - 1)].w_T_c;
    Features f;
    if (!try_observe(*truth, pts, f))
      throw InputError(o.pose, 0, "row " + std::to_string(o.row), "a point is behind the camera (Z <= 0): no image");
    xy = f.xy;
    image_source = o.pose;
  } else {
    xy = read_image_csv(o.image);
  }
  P3PResult r;
  try {
    r = o.fast ? p3p_fast(pts, xy) : p3p_certified(pts, xy);
  } catch (const GeometryError& e) {
    throw InputError(o.points + " and " + image_source, 0, "", e.what());
  }
  if (out.has_parent_path()) ensure_writable_dir(out.parent_path());
  const Pose* tp = truth ? &*truth : nullptr;
  if (ext == ".json") write_file_atomic(out, json_of(r, tp).dump(2) + "\n");
  else write_file_atomic(out, csv_text(r, tp));
  std::cerr << "vsing p3p: ";
  if (r.degenerate) std::cerr << "degenerate: infinitely many solutions";
  else std::cerr << r.real_count() << " real solution(s), " << r.positive_count() << " positive";
  std::cerr << (r.certified ? " (certified)" : " (fast path, not certified)") << " -> " << o.out << "\n";
}

CommandRegistrar reg(15, [](CLI::App& root) {
  auto o = std::make_shared<P3POptions>();
  auto* sub = root.add_subcommand("p3p", "every real P3P solution of three points and an image, with multiplicity (certified)");
  sub->add_option("--points", o->points, "object points CSV (X,Y,Z), three rows")->required();
  sub->add_option("--pose", o->pose, "camera poses CSV ([id,]cx,cy,cz,qw,qx,qy,qz): the image is that pose's (--row)");
  sub->add_option("--row", o->row, "which pose of --pose (1-based data row)")->check(integer_at_least(1));
  sub->add_option("--image", o->image, "image CSV (x,y normalized coordinates, three rows)");
  sub->add_flag("--fast", o->fast, "the floating path only (no certificate)");
  sub->add_option("-o,--output", o->out, "output FILE (a file, not a directory): .csv (one row per solution) or .json")->required();
  sub->callback([o] { run_p3p(*o); });
});

}  // namespace
}  // namespace vsing::app
