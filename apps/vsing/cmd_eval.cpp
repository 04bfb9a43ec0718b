// `vsing eval`: the metrics of L and F at each pose of a pose file; and the eval stage of `vsing run`.
#include <iostream>

#include "command.h"
#include "vsing/core/noise_range.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/eval_csv.h"
#include "vsing/io/pose_csv.h"
#include "vsing/io/pose_io.h"

namespace vsing::app {
namespace {

struct EvalOptions {
  std::string points, poses, out, pose_format;
  double sigma = 1.0;
  double rank_rtol = kDefaultRankRtol;
  int threads = 0;
};

void run_eval(const EvalOptions& o) {
  // The output must not be one of the inputs, nor anything but a regular file: checked before reading.
  protect_input(o.points);
  protect_input(o.poses);
  check_output_file(o.out);
  const Points3 pts = read_points_csv(o.points);
  validate_points(pts, o.points, 0, "points");
  const PoseList list = read_pose_list(o.poses, resolve_pose_format(o.pose_format, o.poses, "command line", "--pose-format"));
  const auto& recs = list.poses;
  const bool has_id = list.has_id;
  Scenario sc = scenario_from_points(pts, "eval", o.sigma);
  sc.rank_rtol = o.rank_rtol;
  std::vector<Pose> poses;
  std::vector<std::string> ids;
  for (const auto& r : recs) {
    poses.push_back(r.w_T_c);
    ids.push_back(r.id);
  }
  const std::filesystem::path out(o.out);
  if (out.has_parent_path()) ensure_writable_dir(out.parent_path());
  const auto evs = write_eval_csv(out, make_eval_context(sc), poses, has_id ? &ids : nullptr);
  std::size_t behind = 0, nonfinite = 0;  // counted by reason: a non-finite pose is not "behind the camera"
  for (const auto& e : evs) {
    behind += !e.valid && e.reason == InvalidReason::BehindCamera;
    nonfinite += !e.valid && e.reason == InvalidReason::NonFinite;
  }
  std::cerr << "vsing eval: " << evs.size() << " poses -> " << o.out;
  if (behind) std::cerr << " (" << behind << " with a point behind the camera: valid = 0)";
  if (nonfinite) std::cerr << " (" << nonfinite << " whose numbers are not finite: valid = 0, reason non_finite)";
  std::cerr << "\n";
}

CommandRegistrar reg(10, [](CLI::App& root) {
  auto opts = std::make_shared<EvalOptions>();
  auto* sub = root.add_subcommand("eval", "metrics of L and F at each pose of a pose CSV");
  sub->add_option("--points", opts->points, "object points CSV (X,Y,Z)")->required();
  sub->add_option("--poses", opts->poses, "camera poses CSV ([id,]cx,cy,cz,qw,qx,qy,qz), or another format (--pose-format)")->required();
  sub->add_option("--pose-format", opts->pose_format, "format of --poses: " + pose_format_choices() + " (default auto: by extension, see docs/conventions.md)");
  sub->add_option("-o,--output", opts->out, "output CSV FILE (a file, not a directory)")->required();
  sub->add_option("--sigma", opts->sigma, "image noise σx = σy in normalized units")->check(number_in(kMinNoiseSigma, kMaxNoiseSigma));
  sub->add_option("--rank-rtol", opts->rank_rtol, "relative tolerance of the numerical rank")->check(positive_number());
  add_threads_option(sub, opts->threads, true);
  sub->callback([opts] { run_eval(*opts); });
});

// Stage of `vsing run`: the scenario's evaluation poses.
RunStageRegistrar stage(10, "eval", [](RunContext& rc) {
  const Scenario& sc = rc.scenario;
  std::vector<Pose> poses;
  std::vector<std::string> ids;
  for (const auto& p : sc.eval_poses) {
    poses.push_back(p.w_T_c);
    ids.push_back(p.name);
  }
  const auto evs = write_eval_csv(rc.out_dir / "eval.csv", make_eval_context(sc), poses, &ids);
  rc.manifest.add_output("eval.csv", "csv", "metrics of L and F at the scenario's evaluation poses");
  nlohmann::json s;
  s["poses"] = evs.size();
  int valid = 0, rank_deficient = 0;
  double min_smin = std::numeric_limits<double>::infinity();
  std::string at;
  for (std::size_t k = 0; k < evs.size(); ++k) {
    if (!evs[k].valid) continue;
    ++valid;
    rank_deficient += evs[k].metrics.rank < 6;
    if (evs[k].metrics.sigma_min() < min_smin) {
      min_smin = evs[k].metrics.sigma_min();
      at = ids[k];
    }
  }
  s["valid"] = valid;
  s["rank_deficient"] = rank_deficient;
  if (valid) {
    s["min_sigma_min"] = min_smin;
    s["min_sigma_min_pose"] = at;
  }
  rc.summary["eval"] = s;
  rc.log << "  eval: " << evs.size() << " poses, " << valid << " valid, " << rank_deficient
         << " rank-deficient (min σ_min " << min_smin << " at " << at << ")\n";
});

}  // namespace
}  // namespace vsing::app
