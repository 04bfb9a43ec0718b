// Writers of servo runs.
#include "vsing/servo/output.h"

#include <cmath>
#include <limits>

#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"

namespace vsing::servo {

void write_steps_csv(const std::filesystem::path& file, const Trajectory& tr) {
  AtomicFile f(file);
  auto& o = f.stream();
  const int n = tr.steps.empty() ? 0 : static_cast<int>(tr.steps[0].xy.size() / 2);
  o << "t,cx,cy,cz,qw,qx,qy,qz";
  for (int i = 1; i <= n; ++i) o << ",x" << i << ",y" << i;
  for (int i = 1; i <= n; ++i) o << ",e_x" << i << ",e_y" << i;
  o << ",e_norm,vx,vy,vz,wx,wy,wz,vc_x,vc_y,vc_z,vc_wx,vc_wy,vc_wz,vc_norm,v_norm,sigma_min,det_L,trace_F,det_F,"
       "lambda_min_F,cyl_distance,av_metric,av_weight,solve_status,singular_distance\n";
  for (const auto& s : tr.steps) {
    const auto q = s.w_T_c.quaternion();
    o << format_double(s.t);
    for (int i = 0; i < 3; ++i) o << ',' << format_double(s.w_T_c.w_c[i]);
    o << ',' << format_double(q.w()) << ',' << format_double(q.x()) << ',' << format_double(q.y()) << ','
      << format_double(q.z());
    for (int i = 0; i < s.xy.size(); ++i) o << ',' << format_double(s.xy[i]);
    for (int i = 0; i < s.e.size(); ++i) o << ',' << format_double(s.e[i]);
    o << ',' << format_double(s.e_norm);
    for (int i = 0; i < 6; ++i) o << ',' << format_double(s.v[i]);
    for (int i = 0; i < 6; ++i) o << ',' << format_double(s.v_classical[i]);
    o << ',' << format_double(s.v_classical.norm()) << ',' << format_double(s.v.norm()) << ','
      << format_double(s.sigma_min) << ',' << format_double(s.det_L) << ',' << format_double(s.trace_F) << ','
      << format_double(s.det_F) << ',' << format_double(s.lambda_min_F) << ',' << format_double(s.cyl_distance) << ','
      << format_double(s.av_metric) << ',' << format_double(s.av_weight) << ',' << static_cast<int>(s.solve_status) << ','
      << format_double(std::isfinite(s.singular_distance) ? s.singular_distance : std::numeric_limits<double>::quiet_NaN()) << '\n';
  }
  f.commit();
}

void write_tum(const std::filesystem::path& file, const Trajectory& tr) {
  AtomicFile f(file);
  auto& o = f.stream();
  o << "# t tx ty tz qx qy qz qw (camera centre and w_R_c, world frame = object points)\n";
  for (const auto& s : tr.steps) {
    const auto q = s.w_T_c.quaternion();
    o << format_double(s.t) << ' ' << format_double(s.w_T_c.w_c.x()) << ' ' << format_double(s.w_T_c.w_c.y()) << ' '
      << format_double(s.w_T_c.w_c.z()) << ' ' << format_double(q.x()) << ' ' << format_double(q.y()) << ' '
      << format_double(q.z()) << ' ' << format_double(q.w()) << '\n';
  }
  f.commit();
}

PointCloud trajectory_cloud(const Trajectory& tr) {
  PointCloud c;
  c.field_names = {"t", "e_norm", "v_norm", "vc_norm", "sigma_min", "trace_F", "det_F", "lambda_min_F", "cyl_distance"};
  c.reserve(tr.steps.size());
  for (const auto& s : tr.steps) {
    const double vals[] = {s.t,       s.e_norm,  s.v.norm(),     s.v_classical.norm(), s.sigma_min,
                           s.trace_F, s.det_F,   s.lambda_min_F, s.cyl_distance};
    c.add(s.w_T_c.w_c, vals);
  }
  return c;
}

int ExperimentReport::variants_avoiding() const {
  int n = 0;
  if (variants)
    for (const auto& v : *variants) n += v.summary.avoids_singular_set();
  return n;
}

int ExperimentReport::variants_succeeding() const {
  int n = 0;
  if (variants)
    for (const auto& v : *variants) n += v.summary.success();
  return n;
}

}  // namespace vsing::servo
