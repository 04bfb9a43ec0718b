// `vsing validate`: a validation campaign (the scenario's validate section): many starts × many controllers,
// run in parallel, resumable, shardable; writes the per-run records, the aggregate table, the trajectory
// cloud, the pose-estimation check and the figures. Also the validate stage of `vsing run`.
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "command.h"
#include "vsing/io/atomic_file.h"
#include "vsing/runtime/mpi_world.h"
#include "vsing/validate/outputs.h"
#include "vsing/validate/outputs_json.h"
#include "vsing/validate/campaign.h"

namespace vsing::app {
namespace {

using namespace vsing::validate;

struct ValidateOptions {
  std::string scenario, out, shard;
  bool merge = false, no_figures = false, no_pose_check = false, mpi = false;
  long count = 0;
  int threads = 0;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

// Runs the campaign's figures scripts; `add` receives each PNG they wrote (relative to dir) once drawn.
void figures(const std::filesystem::path& dir, std::function<void(const OutputFile&)> add) {
  run_analysis_script("validate_plots.py", {dir.string()}, [dir, add] {
    const std::pair<const char*, const char*> figs[] = {
        {"outcomes_by_start.png", "validate: start positions over the circumcircle, coloured by outcome, per controller"},
        {"distributions.png", "validate: distributions of peak |v_classical|, peak |v|, min |d| and min sigma_min"},
        {"pose_check.png", "validate: empirical pose-estimation MSE / Cramer-Rao bound against the distance to the cylinder"},
        {"frontier.png", "validate: frontier bisections: every probe's avoidance and success (Wilson 95 %) against the axis"},
        {"search.png", "validate: searches: the evaluated points, coloured by avoidance, the best marked"}};
    for (const auto& [f, d] : figs)
      if (std::filesystem::exists(dir / f)) add({f, "png", d});
  });
  if (!std::filesystem::exists(dir / "grid.csv")) return;
  run_analysis_script("grid_plots.py", {dir.string()}, [dir, add] {
    const std::pair<const char*, const char*> figs[] = {
        {"grid_avoidance.png", "validate: heat maps of the avoidance rate over the grid's axes"},
        {"grid_success.png", "validate: heat maps of the success rate over the grid's axes"}};
    for (const auto& [f, d] : figs)
      if (std::filesystem::exists(dir / f)) add({f, "png", d});
  });
}

struct CampaignRun {
  CampaignOutputs outputs;
  EngineResult engine;
  double seconds = 0;
};

CampaignRun run_and_write(const Campaign& c, const std::filesystem::path& dir, const EngineOptions& eo,
                          bool pose_check) {
  CampaignRun cr;
  if (pose_check) check_pose_check_memory(c);  // before run_campaign writes its blocks
  const auto t0 = std::chrono::steady_clock::now();
  cr.engine = run_campaign(c, eo);
  cr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Campaign cc = c;
  if (!pose_check) cc.pose_check.enabled = false;
  // Frontier bisections and searches: their probes are campaigns of their own under dir/probes (cached).
  ProbeOptions po;
  po.threads = eo.threads;
  po.dir = eo.state_dir;
  po.compute = eo.compute;  // a merge replays the bisections from the cache (the searches run here: explore)
  const Explorations ex = explore(c, po);
  cr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto pc = run_pose_check(cc, eo.threads);
  cr.outputs = write_campaign_outputs(cc, cr.engine, pc, dir, eo.threads, &ex);
  cr.outputs.summary.seconds = cr.seconds;
  return cr;
}

// A frontier value as short text (4 significant digits).
std::string scalar_text(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

void log_summary(std::ostream& os, const std::string& prefix, const CampaignSummary& s) {
  std::map<std::string, const ControllerStats*> per;  // by name, as validate_summary.json lists them
  for (const auto& st : s.per_controller) per[st.name] = &st;
  for (const auto& [name, v] : per)
    os << prefix << name << ": success " << 100 * v->success.value << "%, avoidance " << 100 * v->avoidance.value
       << "%, converged at another solution " << 100 * v->other_solution << "%, median peak |v_classical| "
       << v->median_peak_v_classical.value << "\n";
  if (s.grid_cells && !s.frontier.empty()) {
    const FrontierSpec& f = s.frontier_spec;
    os << prefix << "frontier (smallest " << f.axis << " with avoidance >= " << 100 * f.min_avoidance
       << "% and success >= " << 100 * f.min_success << "%):\n";
    for (const auto& r : s.frontier)
      os << prefix << "  " << r.grid << " " << r.combination << ": "
         << (r.found ? scalar_text(r.value) : std::string("none in the grid")) << " (success " << 100 * r.success
         << "%, avoidance " << 100 * r.avoidance << "%, " << r.cell << ")\n";
  }
  if (!s.bisect.empty()) {
    os << prefix << "frontier bisection of " << s.frontier_spec.axis << " (bracket: fails, passes):\n";
    for (const auto& r : s.bisect) {
      const auto& b = r.result;
      os << prefix << "  " << r.grid << " " << r.combination;
      for (const auto& [k, v] : r.other) os << " " << k << "=" << v;
      os << ": ";
      const auto& hi = b.probes[static_cast<std::size_t>(b.above)];
      if (b.status == BisectStatus::Bracketed)
        os << "(" << scalar_text(b.probes[static_cast<std::size_t>(b.below)].value) << ", " << scalar_text(hi.value) << "]";
      else if (b.status == BisectStatus::AtLowerEnd)
        os << "<= " << scalar_text(hi.value);
      else
        os << "none in the range (best " << scalar_text(hi.value) << ")";
      os << " success " << 100 * hi.rates.success.value << "%, avoidance " << 100 * hi.rates.avoidance.value << "%, "
         << b.evaluations << " probes";
      if (b.upper_fail >= 0)
        os << ", fails again above [" << scalar_text(b.probes[static_cast<std::size_t>(b.upper_pass)].value) << ", "
           << scalar_text(b.probes[static_cast<std::size_t>(b.upper_fail)].value) << ")";
      os << (b.monotone() ? "" : ", not monotone: " + b.pattern) << "\n";
    }
  }
  for (std::size_t i = 0; i < s.searches.size() && i < s.search_specs.size(); ++i) {
    const auto& r = s.searches[i];
    os << prefix << "search " << r.name << ": " << r.trace.size() << " evaluations";
    if (r.best >= 0) {
      const auto& e = r.trace[static_cast<std::size_t>(r.best)];
      os << ", best";
      for (std::size_t k = 0; k < e.values.size(); ++k) os << " " << s.search_specs[i].space[k].path << "=" << scalar_text(e.values[k]);
      os << ": success " << 100 * e.rates.success.value << "%, avoidance " << 100 * e.rates.avoidance.value << "%"
         << (r.best_meets ? "" : " (subject_to not met)");
    }
    os << "\n";
  }
  if (s.pose_check)
    os << prefix << "pose check: " << pose_check_sentence(*s.pose_check) << "\n";
}

void run_validate(const ValidateOptions& o) {
  const std::filesystem::path file = o.scenario.empty() ? default_scenario_path() : resolve_scenario(o.scenario);
  protect_input(file);
  const Scenario sc = load_scenario(file);
  Campaign c = parse_campaign(sc);
  if (c.count == 0) throw InputError(file.string(), 0, "validate", "the scenario has no validate section, expected one");
  if (o.count > 0) {
    if (c.region.kind == RegionKind::List)
      throw InputError("command line", 0, "--count", "the scenario's start region is a list with a fixed number of starts, expected no --count");
    c.count = o.count;
  }
  if (!o.no_pose_check) check_pose_check_memory(c);  // before anything is written (blocks/ included)
  const bool mpi = use_mpi(o.mpi);
  if (mpi && (o.merge || !o.shard.empty()))
    throw InputError("command line", 0, o.merge ? "--merge" : "--shard", "under MPI the ranks are the shards, expected neither --shard nor --merge");
  if (!o.shard.empty() && o.merge)
    throw InputError("command line", 0, "--merge", "given with --shard, expected the shards first, then --merge alone");
  if (!o.shard.empty()) (void)parse_shard(o.shard);
  const std::filesystem::path out(o.out);
  // Every check of the state in DIR before the first output is touched (claim_output_dir retires the previous
  // run's outputs): another campaign's blocks, a FIFO or link among them, damaged blocks when merging, a link
  // at probes/ or probes/<hash>/.
  check_campaign_state(c, out, !o.merge);
  check_probe_dirs(out);
  ensure_writable_dir(out);
  // One writer per directory and no stale outputs (pose_check.* of an earlier run with the check): shards
  // of one campaign may share a directory, so --shard (and MPI, whose ranks are shards) takes no lock.
  std::unique_ptr<OutputLock> claim;
  if (o.shard.empty() && !mpi) claim = claim_output_dir(out, "validate");
  if (!mpi) {
    clean_stale_temporaries(out);
    clean_stale_temporaries(out / "blocks");
  }
  EngineOptions eo;
  eo.threads = o.threads;
  eo.state_dir = out;
  std::unique_ptr<MpiWorld> world;  // finalises MPI when the command returns
  if (mpi) {
    if (!MpiWorld::available()) throw InputError("command line", 0, "--mpi", "this vsing was built without MPI, expected a build configured with -DVSING_WITH_MPI=ON");
    world = std::make_unique<MpiWorld>();
    const MpiWorld& m = *world;
    eo.shard = m.rank();
    eo.shards = m.size();
    eo.progress = m.rank() == 0;
    // Ranks run concurrently: blocks are disjoint, and the fingerprint file every rank may create has the
    // same content and is renamed into place atomically.
    try {
      (void)run_campaign(c, eo);
      ProbeOptions po;
      po.threads = eo.threads;
      po.dir = eo.state_dir;
      (void)explore(c, po, m.rank(), m.size());  // this rank's frontier combinations (searches run on rank 0 after)
    } catch (const std::exception& e) {
      std::cerr << "vsing validate (rank " << m.rank() << "): " << e.what() << "\n";
      m.abort(1);
    }
    m.barrier();
    if (m.rank() != 0) return;
    eo.shards = 1;
    eo.shard = 0;
    eo.compute = false;  // rank 0 merges what every rank wrote
  } else if (!o.shard.empty()) {
    const Shard sh = parse_shard(o.shard);
    eo.shard = sh.index, eo.shards = sh.count;
    const auto t0 = std::chrono::steady_clock::now();
    const EngineResult r = run_campaign(c, eo);
    ProbeOptions po;
    po.threads = eo.threads;
    po.dir = eo.state_dir;
    const Explorations ex = explore(c, po, eo.shard, eo.shards);  // this shard's frontier combinations
    std::cout << "vsing validate: shard " << o.shard << ": " << r.computed_blocks << " blocks computed, "
              << r.reused_blocks << " reused, " << r.records.size() << " runs, "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s; "
              << r.missing_blocks << " of " << block_count(c) << " blocks still missing in "
              << (out / "blocks").string() << (r.missing_blocks ? "" : " (complete: run --merge)");
    if (!ex.frontier.empty()) std::cout << "; " << ex.frontier.size() << " frontier bisections";
    std::cout << "\n";
    return;
  }
  eo.compute = !o.merge;
  Manifest manifest("validate");
  manifest.json()["scenario"] = {{"name", sc.name}, {"file", std::filesystem::absolute(file).string()}};
  manifest.json()["options"] = o.options;
  const CampaignRun cr = run_and_write(c, out, eo, !o.no_pose_check);
  for (const auto& f : cr.outputs.files) manifest.add_output(f);
  if (!o.no_figures) figures(out, [&manifest](const OutputFile& f) { manifest.add_output(f); });
  write_json_atomic(out / "validate_summary.json", to_json(cr.outputs.summary));
  manifest.add_output("validate_summary.json", "json", "validate: key numbers");
  manifest.set_timing("validate", cr.seconds);
  manifest.json()["resume"] = {{"computed_blocks", cr.engine.computed_blocks}, {"reused_blocks", cr.engine.reused_blocks}};
  manifest.write(out / "manifest.json");
  std::cout << "vsing validate: " << c.runs() << " runs (" << c.count << " starts x " << c.controllers.size()
            << " controllers), " << cr.engine.computed_blocks << " blocks computed, " << cr.engine.reused_blocks
            << " reused, " << cr.seconds << " s\n";
  log_summary(std::cout, "  ", cr.outputs.summary);
}

CommandRegistrar reg(60, [](CLI::App& root) {
  auto o = std::make_shared<ValidateOptions>();
  auto* sub = root.add_subcommand("validate", "validation campaign: many starts x many controllers, one report");
  sub->add_option("scenario", o->scenario, "scenario YAML with a validate section, or the NAME of a bundled one (`vsing scenarios`; default: default)");
  sub->add_option("-o,--output", o->out, "output DIRECTORY (also the resume state: blocks/)")->required();
  sub->add_option("--shard", o->shard, "compute only shard i of N (i/N) into DIR/blocks; then --merge");
  sub->add_flag("--merge", o->merge, "write the outputs from the blocks already in DIR (every block must exist)");
  sub->add_option("--count", o->count, "override the number of starts")->check(integer_at_least(1))->default_str("the scenario's");
  sub->add_flag("--mpi", o->mpi, "run as MPI ranks (automatic under mpirun): rank i computes shard i/N, rank 0 merges");
  add_no_figures_flag(sub, o->no_figures);
  sub->add_flag("--no-pose-check", o->no_pose_check, "skip the Monte Carlo pose-estimation check");
  add_threads_option(sub, o->threads);
  sub->callback([o, sub] {
    o->options = options_json(*sub);
    run_validate(*o);
  });
});

// Stage of `vsing run`: the scenario's campaign (skipped without a validate section).
RunStageRegistrar stage(60, "validate", [](RunContext& rc) {
  const Campaign c = parse_campaign(rc.scenario);
  if (c.count > 0) {
    const auto dir = rc.out_dir / "validate";
    ensure_writable_subdir(dir);
    EngineOptions eo;
    eo.threads = rc.threads;
    eo.state_dir = dir;
    const CampaignRun cr = run_and_write(c, dir, eo, true);
    for (const auto& f : cr.outputs.files) rc.manifest.add_output(f, "validate/");
    if (rc.figures) figures(dir, [&m = rc.manifest](const OutputFile& f) { m.add_output(f, "validate/"); });
    rc.summary["validate"] = to_json(cr.outputs.summary);
    rc.log << "  validate: " << c.runs() << " runs (" << c.count << " starts x " << c.controllers.size()
           << " controllers) in " << cr.seconds << " s\n";
    log_summary(rc.log, "    ", cr.outputs.summary);
  } else {
    rc.log << "  validate: no validate section in the scenario (campaign skipped)\n";
  }
}, [](const Scenario& sc) {
  const Campaign c = parse_campaign(sc);
  if (c.count > 0) check_pose_check_memory(c);  // before `vsing run` writes anything
});

}  // namespace
}  // namespace vsing::app
