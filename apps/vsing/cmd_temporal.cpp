// `vsing temporal`: single-image versus temporal (batch smoother, filter, finite window) pose uncertainty
// along a trajectory; `vsing temporal-trajectory`: the generated test trajectories; and the temporal stage
// of `vsing run` (a line crossing the singularity cylinder twice and a circle around it).
#include <iostream>

#include "command.h"
#include "vsing/config/schema_json.h"
#include "vsing/core/noise_range.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/pose_csv.h"
#include "vsing/temporal/options.h"
#include "vsing/temporal/report.h"
#include "vsing/temporal/report_json.h"
#include "vsing/temporal/smoother.h"
#include "vsing/temporal/trajectory.h"

namespace vsing::app {
namespace {

using namespace vsing::temporal;

struct TemporalCliOptions {
  // The defaults --help shows are TemporalOptions' (its schema's), not spelled again here.
  std::string trajectory, points, scenario, out, prior = to_string(TemporalOptions{}.prior.kind);
  // Options given on the command line (they override the scenario's temporal section).
  bool has_prior = false, has_q = false, has_q_rot = false, has_sigma = false, has_window = false, has_mc = false,
       has_seed = false;
  double q = TemporalOptions{}.prior.q_trans, q_rot = -1, sigma = -1, dt = 1.0, exclusion = -1;
  int window = TemporalOptions{}.window, monte_carlo = TemporalOptions{}.monte_carlo;
  std::uint64_t seed = TemporalOptions{}.seed;
  bool no_figures = false;
  int threads = 0;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

// Loads the scene: the scenario argument, --points, or the bundled default scenario.
Scenario load_scene(const std::string& points, const std::string& scenario) {
  protect_input(points);
  protect_input(scenario);
  if (!points.empty() && !scenario.empty())
    throw InputError("command line", 0, "--points", "given with a scenario, expected either a scenario or --points");
  if (!points.empty()) {
    const Points3 pts = read_points_csv(points);
    validate_points(pts, points, 0, "points");
    return scenario_from_points(pts, "points", 1.0);
  }
  const auto file = scenario.empty() ? default_scenario_path() : resolve_scenario(scenario);
  protect_input(file);
  return load_scenario(file);
}

EvalContext scene_context(const Scenario& sc, double sigma) {
  if (sc.points.size() != 3) throw InputError(sc.file.string(), 0, "points", "the temporal analysis needs exactly three points");
  EvalContext ctx = make_eval_context(sc);
  if (sigma > 0) ctx.s = VecX::Constant(2 * static_cast<int>(sc.points.size()), 1.0 / (sigma * sigma));
  return ctx;
}

// Analysis + CSV + JSON + PNG in `dir` (created only once the analysis has succeeded). Returns the summary.
TemporalSummary analyze_to_dir(const Trajectory& traj, const EvalContext& ctx, const TemporalOptions& opt,
                               double sigma, double exclusion, const std::filesystem::path& dir, bool plot,
                               Manifest* manifest, const std::string& rel) {
  const TemporalResult r = analyze_trajectory(traj, ctx, opt);
  TemporalSummary s = temporal_summary(r, opt, sigma, exclusion);
  rel.empty() ? ensure_writable_dir(dir) : ensure_writable_subdir(dir);  // temporal/<name>/ of a run: vsing's own
  write_temporal_csv(dir / "temporal.csv", r);
  write_tum(dir / "trajectory.tum", traj);
  write_json_atomic(dir / "temporal_summary.json", to_json(s));
  if (manifest) {
    manifest->add_output(rel + "temporal.csv", "csv", "per-step single-image, batch, filter and window covariance metrics");
    manifest->add_output(rel + "trajectory.tum", "tum", "the analysed trajectory (t tx ty tz qx qy qz qw)");
    manifest->add_output(rel + "temporal_summary.json", "json", "crossings, extremes, Monte Carlo agreement, timings");
  }
  if (plot)
    run_analysis_script("temporal_plots.py", {(dir / "temporal.csv").string(), (dir / "temporal_summary.json").string(), (dir / "temporal.png").string()},
                        [manifest, rel] {
                          if (manifest) manifest->add_output(rel + "temporal.png", "png", "single-image vs temporal uncertainty, cylinder crossings marked");
                        });
  return s;
}

void run_temporal(const TemporalCliOptions& o) {
  const Scenario sc = load_scene(o.points, o.scenario);
  // Defaults: the scenario's temporal section (none with --points), then the command line.
  TemporalSection ts;
  if (!o.points.empty()) ts.options.prior.q_trans = ts.options.prior.q_rot = o.q;
  else if (auto sec = sc.section("temporal")) ts = parse_temporal_section(*sec);
  TemporalOptions opt = ts.options;
  if (o.has_prior) opt.prior.kind = parse_motion_prior(o.prior);
  if (o.has_q) opt.prior.q_trans = o.q;
  if (o.has_q_rot) opt.prior.q_rot = o.q_rot;
  else if (o.has_q) opt.prior.q_rot = o.q;
  if (o.has_window) opt.window = o.window;
  if (o.has_mc) opt.monte_carlo = o.monte_carlo;
  if (o.has_seed) opt.seed = o.seed;
  validate_flags([&] { opt.check(); });  // the section's values passed it already: a bad one is a flag
  const double sigma_in = o.has_sigma ? o.sigma : ts.sigma.value_or(-1);
  const EvalContext ctx = scene_context(sc, sigma_in);
  protect_input(o.trajectory);
  const Trajectory traj = read_trajectory(o.trajectory, o.dt);
  check_monte_carlo_memory(opt.monte_carlo, traj.size(), "command line", "--monte-carlo");
  check_output_dir(o.out);
  for (const char* f : {"temporal.csv", "trajectory.tum", "temporal_summary.json", "temporal.png", "manifest.json"})
    check_output_file(std::filesystem::path(o.out) / f);  // e.g. the input trajectory is DIR/trajectory.tum
  std::unique_ptr<OutputLock> claim;  // an existing directory: locked, the previous outputs retired
  if (std::filesystem::is_directory(o.out)) claim = claim_output_dir(o.out, "temporal");
  ThreadLimit limit(o.threads);
  const double sigma = sigma_in > 0 ? sigma_in : 1.0 / std::sqrt(ctx.s[0]);
  const double excl = o.exclusion > 0 ? o.exclusion : 0.1 * ctx.cylinder()->radius;
  Manifest manifest("temporal");
  manifest.json()["options"] = o.options;
  nlohmann::json resolved = config::to_json(opt);  // prior, process_noise(_rot), window, monte_carlo, seed
  resolved["trajectory"] = o.trajectory;
  resolved["sigma"] = sigma;
  manifest.json()["resolved"] = resolved;
  const std::filesystem::path dir(o.out);
  const auto s = analyze_to_dir(traj, ctx, opt, sigma, excl, dir, !o.no_figures, &manifest, "");
  manifest.write(dir / "manifest.json");
  std::cerr << "vsing temporal: " << traj.size() << " steps, " << s.crossings.size() << " cylinder crossings -> "
            << o.out << "\n";
}

struct GenOptions {
  std::string points, scenario, out, kind = TrajectorySpec::kind_name(TrajectorySpec{}.kind);
  TrajectorySpec spec;
};

void run_generate(const GenOptions& o) {
  const Scenario sc = load_scene(o.points, o.scenario);
  check_output_file(o.out);
  if (sc.points.size() != 3)
    throw InputError(o.points.empty() ? sc.file.string() : o.points, 0, "points",
                     std::to_string(sc.points.size()) + " points, expected exactly three for a generated trajectory");
  TrajectorySpec spec = o.spec;
  spec.kind = TrajectorySpec::parse_kind(o.kind);  // --kind's check admitted it
  validate_flags([&] { spec.check(); });  // the checks of the scenario's temporal.trajectories
  const Trajectory tr = generate_trajectory(spec, sc.cylinder(), sc.points[0], sc.centroid());
  const std::filesystem::path out(o.out);
  if (out.has_parent_path()) ensure_writable_dir(out.parent_path());
  write_tum(out, tr);
  std::cerr << "vsing temporal-trajectory: " << tr.size() << " poses -> " << o.out << "\n";
}

CommandRegistrar reg(50, [](CLI::App& root) {
  auto o = std::make_shared<TemporalCliOptions>();
  auto* sub = root.add_subcommand("temporal", "single-image vs temporal pose uncertainty along a trajectory (batch "
                                              "information with a motion prior, CHOLMOD)");
  sub->add_option("scenario", o->scenario, "scenario YAML or a bundled scenario's NAME (`vsing scenarios`; default: default); its temporal section gives the defaults");
  sub->add_option("--trajectory", o->trajectory, "TUM (t tx ty tz qx qy qz qw) or pose CSV ([id,][t,]cx,cy,cz,qw,qx,qy,qz)")->required();
  sub->add_option("--points", o->points, "object points CSV (X,Y,Z), exactly three, instead of a scenario");
  reject_option(sub, "--scenario", "the scenario as the first argument (vsing temporal SCENARIO --trajectory FILE)", true);
  sub->add_option("--prior", o->prior, "motion prior")->check(one_of(config::find_field<TemporalOptions>("prior")->choices));
  sub->add_option("--process-noise", o->q, "process-noise density q (translation; random walk m²/s, constant velocity m²/s³)")
      ->check(schema_check<TemporalOptions>("process_noise"));
  sub->add_option("--process-noise-rot", o->q_rot, "rotation process-noise density")
      ->check(schema_check<TemporalOptions>("process_noise_rot"))->default_str("= --process-noise");
  sub->add_option("--sigma", o->sigma, "image noise σ in normalized units")->check(number_in(kMinNoiseSigma, kMaxNoiseSigma))->default_str("the scenario's");
  sub->add_option("--window", o->window, "steps of the finite-memory causal tracker")->check(integer_in(1, 1000000));
  sub->add_option("--dt", o->dt, "time step of a pose CSV without a t column")->check(positive_number());
  sub->add_option("--monte-carlo", o->monte_carlo, "Gauss-Newton smoother runs for the empirical check (0: none)")
      ->check(schema_check<TemporalOptions>("monte_carlo"));
  sub->add_option("--seed", o->seed, "Monte Carlo seed (run i uses seed + i)")->check(schema_check<TemporalOptions>("seed"));
  sub->add_option("--exclusion", o->exclusion, "|signed distance| below which a step counts as near the cylinder")
      ->check(positive_number())->default_str("0.1 r");
  add_no_figures_flag(sub, o->no_figures, "skip the PNG");
  add_threads_option(sub, o->threads);
  sub->add_option("-o,--output", o->out, "output DIRECTORY")->required();
  sub->callback([o, sub] {
    o->has_prior = sub->count("--prior") > 0;
    o->has_q = sub->count("--process-noise") > 0;
    o->has_q_rot = sub->count("--process-noise-rot") > 0;
    o->has_sigma = sub->count("--sigma") > 0;
    o->has_window = sub->count("--window") > 0;
    o->has_mc = sub->count("--monte-carlo") > 0;
    o->has_seed = sub->count("--seed") > 0;
    o->options = options_json(*sub);
    run_temporal(*o);
  });

  auto g = std::make_shared<GenOptions>();
  auto* gen = root.add_subcommand("temporal-trajectory", "generate a TUM trajectory: a line crossing the singularity "
                                                         "cylinder twice, or a circle around it");
  gen->add_option("scenario", g->scenario, "scenario YAML or a bundled scenario's NAME (`vsing scenarios`; default: default)");
  gen->add_option("--kind", g->kind, "line or circle")->check(one_of(config::find_field<TrajectorySpec>("kind")->choices));
  gen->add_option("--points", g->points, "object points CSV (X,Y,Z), instead of a scenario");
  reject_option(gen, "--scenario", "the scenario as the first argument (vsing temporal-trajectory SCENARIO -o FILE)", true);
  gen->add_option("--n", g->spec.n, "poses")->check(schema_check<TrajectorySpec>("n"));
  gen->add_option("--duration", g->spec.duration, "seconds")->check(schema_check<TrajectorySpec>("duration"));
  gen->add_option("--height", g->spec.height, "height above the points' plane along the cylinder axis")->check(schema_check<TrajectorySpec>("height"));
  gen->add_option("--offset", g->spec.offset, "line: distance from the axis in radii (|offset| < 1 crosses twice)")->check(schema_check<TrajectorySpec>("offset"));
  gen->add_option("--half-length", g->spec.half_length, "line: half length in radii")->check(schema_check<TrajectorySpec>("half_length"));
  gen->add_option("--radius", g->spec.radius, "circle: radius in radii (> 1 stays outside)")->check(schema_check<TrajectorySpec>("radius"));
  gen->add_option("--turns", g->spec.turns, "circle: turns")->check(schema_check<TrajectorySpec>("turns"));
  gen->add_option("-o,--output", g->out, "output TUM FILE (a file, not a directory)")->required();
  gen->callback([g] { run_generate(*g); });
});

// Stage of `vsing run`: the scenario's `temporal` section (defaults when absent).
RunStageRegistrar stage(50, "temporal", [](RunContext& rc) {
  const Scenario& sc = rc.scenario;
  if (sc.points.size() != 3) {
    rc.log << "  temporal: skipped (needs three points)\n";
    return;
  }
  TemporalSection ts;
  if (auto sec = sc.section("temporal")) ts = parse_temporal_section(*sec);
  const TemporalOptions& opt = ts.options;
  const double sigma = ts.sigma.value_or(-1);
  const std::vector<NamedTrajectory> trajs = ts.trajectories.empty() ? TemporalSection::default_trajectories() : ts.trajectories;
  const EvalContext ctx = scene_context(sc, sigma);
  const double sig = sigma > 0 ? sigma : 1.0 / std::sqrt(ctx.s[0]);
  ThreadLimit limit(rc.threads);
  nlohmann::json all;
  ensure_writable_subdir(rc.out_dir / "temporal");
  for (const auto& nt : trajs) {
    const Trajectory tr = generate_trajectory(nt.spec, sc.cylinder(), sc.points[0], sc.centroid());
    const std::string rel = "temporal/" + nt.name + "/";
    const auto s = analyze_to_dir(tr, ctx, opt, sig, 0.1 * ctx.cylinder()->radius, rc.out_dir / rel, rc.figures, &rc.manifest, rel);
    all[nt.name] = to_json(s);
    rc.log << "  temporal " << nt.name << ": " << tr.size() << " steps, " << s.crossings.size()
           << " crossings, max tr(F^-1) finite " << s.single.max_trace.value_or(0.0) << " ("
           << s.single.infinite_steps << " infinite), max tr(batch) " << s.batch.max_trace.value_or(0.0);
    if (s.monte_carlo && s.monte_carlo->mean_trace_ratio_away)
      rc.log << ", MC trace ratio away " << *s.monte_carlo->mean_trace_ratio_away;
    rc.log << "\n";
  }
  rc.summary["temporal"] = all;
}, [](const Scenario& sc) {
  if (sc.points.size() != 3) return;  // the stage is skipped
  TemporalSection ts;
  if (auto sec = sc.section("temporal")) ts = parse_temporal_section(*sec);
  (void)scene_context(sc, ts.sigma.value_or(-1));
  for (const auto& nt : ts.trajectories) check_monte_carlo_memory(ts.options.monte_carlo, static_cast<std::size_t>(nt.spec.n), sc.file.string(), "temporal.monte_carlo");
  if (ts.trajectories.empty()) check_monte_carlo_memory(ts.options.monte_carlo, static_cast<std::size_t>(TrajectorySpec{}.n), sc.file.string(), "temporal.monte_carlo");
});

}  // namespace
}  // namespace vsing::app
