// The eval table.
#include "vsing/io/eval_csv.h"

#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"

namespace vsing {

std::vector<std::string> eval_columns(int n, bool with_id, bool with_cylinder) {
  std::vector<std::string> c;
  if (with_id) c.push_back("id");
  for (int i = 1; i <= n; ++i) {
    c.push_back("x" + std::to_string(i));
    c.push_back("y" + std::to_string(i));
  }
  for (int i = 1; i <= n; ++i) c.push_back("Z" + std::to_string(i));
  for (int i = 1; i <= 6; ++i) c.push_back("sigma_" + std::to_string(i));
  for (const char* s : {"rank", "cond", "det_L", "trace_F", "det_F", "logdet_F", "lambda_min_F", "lambda_max_F"})
    c.push_back(s);
  if (with_cylinder) c.push_back("cyl_distance");
  c.push_back("valid");
  c.push_back("reason");
  return c;
}

std::string eval_row(const PoseEvaluation& ev, int n, const std::string* id, bool with_cylinder) {
  std::string r;
  auto put = [&r](const std::string& s) {
    if (!r.empty()) r += ',';
    r += s;
  };
  if (id) {
    r = *id;
    if (r.empty()) r = " ";  // keep the cell count; an empty id is rare and harmless
  }
  const std::string nan = "nan";
  for (int i = 0; i < 2 * n; ++i) put(ev.valid ? format_double(ev.features.xy[i]) : nan);
  for (int i = 0; i < n; ++i) put(ev.valid ? format_double(ev.features.Z[i]) : nan);
  const Metrics& m = ev.metrics;
  for (int i = 0; i < 6; ++i) put(ev.valid ? format_double(m.sigma[i]) : nan);
  put(ev.valid ? std::to_string(m.rank) : nan);
  for (double v : {m.cond, m.det_L, m.trace_F, m.det_F, m.logdet_F, m.lambda_min_F, m.lambda_max_F})
    put(ev.valid ? format_double(v) : nan);
  if (with_cylinder) put(format_double(ev.cyl_distance));
  put(ev.valid ? "1" : "0");
  r += ',';  // the reason is empty for a valid pose
  r += ev.valid ? "" : to_string(ev.reason);
  return r;
}

std::vector<PoseEvaluation> write_eval_csv(const std::filesystem::path& out, const EvalContext& ctx,
                                           const std::vector<Pose>& poses, const std::vector<std::string>* ids) {
  const int n = static_cast<int>(ctx.points.size());
  const bool cyl = (ctx.cylinder() != nullptr);
  AtomicFile f(out);
  auto& o = f.stream();
  const auto cols = eval_columns(n, ids != nullptr, cyl);
  for (std::size_t i = 0; i < cols.size(); ++i) o << (i ? "," : "") << cols[i];
  o << '\n';
  std::vector<PoseEvaluation> evs;
  evs.reserve(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    evs.push_back(evaluate_pose(poses[k], ctx));
    o << eval_row(evs.back(), n, ids ? &(*ids)[k] : nullptr, cyl) << '\n';
  }
  f.commit();
  return evs;
}

}  // namespace vsing
