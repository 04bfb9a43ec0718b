// `vsing sweep`: singularity maps of a scenario's `sweep:` section, or one quick map from the command line;
// and the sweep stage of `vsing run` (the default scenario's maps with their pictures).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "command.h"
#include "vsing/core/noise_range.h"
#include "cmd_map_common.h"
#include "vsing/core/format_number.h"
#include "vsing/runtime/output_lock.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/pose_csv.h"
#include "vsing/io/pose_io.h"
#include "vsing/map/quick_map.h"
#include "vsing/runtime/mpi_world.h"

namespace vsing::app {
namespace {

struct SweepCli {
  std::string scenario, points, out, name = "slice", slice, look_at, poses, map;
  bool vertical = false, box = false, cylindrical = false, fov = false;
  std::vector<double> extent, r, theta, z, cone, fixed;
  std::vector<long> resolution;
  std::vector<std::string> fields;
  double roll = 0, azimuth = 0, sigma = 1.0, singular_threshold = std::numeric_limits<double>::quiet_NaN();
  long seed = 1, chunk_size = -1, max_chunks = -1;  // chunk_size -1: not given
  int threads = 0;
  std::string shard, formats = "pcd,ply,csv";
  std::string pose_format;  // of --poses
  bool keep_parts = false, no_figures = false, mpi = false;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

// The quick map's request from the flags (vsing/map/quick_map.h owns its meaning and its checks).
map::QuickMapRequest quick_request(const SweepCli& o) {
  const int kinds = !o.slice.empty() + o.vertical + o.box + o.cylindrical + !o.poses.empty();
  if (kinds != 1) throw InputError("command line", 0, "", "give exactly one of --slice, --vertical, --box, --cylindrical, --poses");
  map::QuickMapRequest q;
  q.name = o.name;
  q.slice = !o.slice.empty() ? o.slice : o.vertical ? "vertical" : o.box ? "box" : o.cylindrical ? "cylindrical" : "";
  q.poses = o.poses;
  q.pose_format = o.pose_format;
  q.extent = o.extent;
  q.resolution.assign(o.resolution.begin(), o.resolution.end());
  q.azimuth_deg = o.azimuth;
  q.r = o.r, q.theta_deg = o.theta, q.z = o.z;
  if (!o.look_at.empty()) q.look_at = o.look_at;
  q.roll_deg = o.roll;
  q.fixed = o.fixed;
  q.cone = o.cone;
  q.seed = static_cast<double>(o.seed);
  q.fields = o.fields;
  if (!std::isnan(o.singular_threshold)) q.singular_threshold = o.singular_threshold;
  q.fov = o.fov;
  return q;
}

// The flag of a request's member: "--" + the member with '_' as '-', but for the three flags named otherwise;
// `slice` is the flag that gave the grid.
std::string flag_of(const std::string& member, const SweepCli& o) {
  if (member.empty()) return member;
  if (member == "slice") return !o.slice.empty() ? "--slice" : o.vertical ? "--vertical" : o.box ? "--box" : "--cylindrical";
  static const std::pair<const char*, const char*> renamed[] = {{"roll_deg", "--roll"}, {"azimuth_deg", "--azimuth"}, {"theta_deg", "--theta"}};
  for (const auto& [m, flag] : renamed)
    if (member == m) return flag;
  std::string flag = "--" + member;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void run_sweep(const SweepCli& o) {
  protect_input(o.scenario);
  protect_input(o.points);
  protect_input(o.poses);
  Scenario sc;
  if (!o.scenario.empty()) {
    if (!o.points.empty()) throw InputError("command line", 0, "--points", "give a scenario or --points, not both");
    const auto file = resolve_scenario(o.scenario);
    protect_input(file);
    sc = load_scenario(file);
  } else if (!o.points.empty()) {
    const Points3 pts = read_points_csv(o.points);
    validate_points(pts, o.points, 0, "points");
    sc = scenario_from_points(pts, "sweep", o.sigma);
  } else {
    // Neither: the bundled scenario, as for run and validate (docs/commands.md, SCENARIO).
    protect_input(default_scenario_path());
    sc = load_scenario(default_scenario_path());
  }
  const bool quick = !o.slice.empty() || o.vertical || o.box || o.cylindrical || !o.poses.empty();
  std::vector<map::MapSpec> maps;
  if (quick) {
    try {
      maps = {map::quick_map(quick_request(o), sc)};
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;  // e.g. the --poses file's own errors keep their file and line
      throw InputError("command line", 0, flag_of(e.field(), o), e.message());
    }
  } else {
    const auto sw = sc.section("sweep");
    if (!sw) throw InputError(sc.file.string(), 0, "sweep", "the scenario has no 'sweep:' section; give a quick map (--slice, --box, ...)");
    maps = map::parse_sweep_section(*sw, sc);
    if (!o.map.empty()) {
      std::vector<map::MapSpec> sel;
      for (const auto& m : maps)
        if (m.name == o.map) sel.push_back(m);
      if (sel.empty()) throw InputError(sc.file.string(), 0, "--map", "no map named '" + o.map + "' in the scenario");
      maps = sel;
    }
  }
  for (auto& m : maps)
    if (o.chunk_size > 0) m.chunk_size = static_cast<std::uint64_t>(o.chunk_size);
  map::SweepOptions so = sweep_options(o.threads, o.shard, o.max_chunks, o.keep_parts, o.formats);
  const std::filesystem::path out(o.out);
  // Under MPI: rank r of K computes shard r/K into the shared directory, rank 0 assembles.
  std::unique_ptr<MpiWorld> mpi;
  if (use_mpi(o.mpi)) {
    if (!o.shard.empty()) throw InputError("command line", 0, "--shard", "under MPI the ranks are the shards, expected no --shard");
    if (o.max_chunks >= 0) throw InputError("command line", 0, "--max-chunks", "not supported under MPI, expected no --max-chunks");
    mpi = std::make_unique<MpiWorld>();
    if (mpi->size() == 1) {
      mpi.reset();
    } else {
      so.shard_index = mpi->rank(), so.shard_count = mpi->size();
      so.progress = mpi->rank() == 0;
    }
  }
  // Everything is checked before the first write: the output directory, and that no map's resumable
  // state belongs to another sweep (a refused rerun leaves the previous maps untouched).
  check_output_dir(out);
  const EvalContext ctx = make_eval_context(sc);
  for (const auto& m : maps) map::check_resumable(m, ctx, sc.camera, out);
  ensure_writable_dir(out);
  // One run per output directory; MPI ranks share theirs (rank 0 holds the lock for all of them).
  std::optional<OutputLock> lock;
  if (!mpi || mpi->rank() == 0) {
    lock.emplace(out);
    retire_previous_outputs(out, "sweep");  // the manifest goes first: an unfinished sweep (exit 2) leaves none
  }
  so.log = !mpi || mpi->rank() == 0 ? &std::cerr : nullptr;
  if (!mpi) {
    clean_stale_temporaries(out);
    for (const auto& m : maps) clean_stale_temporaries(out / (m.name + ".parts"));
  }
  Manifest manifest("sweep");
  nlohmann::json specs = nlohmann::json::array();
  for (const auto& m : maps) specs.push_back(map::to_json(m));
  manifest.json()["maps"] = specs;
  manifest.json()["scenario"] = sc.file.empty() ? std::string(o.points) : sc.file.string();
  manifest.json()["options"] = o.options;
  if (mpi) {
    std::string err;
    try {
      for (const auto& m : maps) map::run_map(m, make_eval_context(sc), sc.camera, out, so);
    } catch (const std::exception& e) {
      err = e.what();
    }
    const bool all_ok = mpi->all(err.empty());
    if (!err.empty()) throw Error(err);
    if (!all_ok) throw Error("another MPI rank failed (see its message)");
    if (mpi->rank() != 0) return;
    manifest.json()["mpi_ranks"] = mpi->size();
    map::SweepOptions whole = so;
    whole.shard_index = 0, whole.shard_count = 1;
    for (const auto& m : maps) {
      map::MapRun r = map::merge_map(m.name, {out}, out, whole);
      r.chunks_computed = r.chunks_total;  // by all ranks
      if (!o.keep_parts) std::filesystem::remove_all(out / (m.name + ".parts"));
      finish_map(r, out, manifest, !o.no_figures && so.pcd);
      print_map_summary(std::cerr, r);
    }
    manifest.write(out / "manifest.json");
    return;
  }
  bool incomplete = false;
  for (const auto& m : maps) {
    const map::MapRun r = map::run_map(m, make_eval_context(sc), sc.camera, out, so);
    if (!r.complete) {
      incomplete = incomplete || so.shard_count == 1;
      std::cerr << "vsing sweep: map '" << m.name << "': " << r.chunks_present << "/" << r.chunks_total << " chunks done"
                << (so.shard_count > 1 ? " (shard " + o.shard + "; join the shards with vsing merge)"
                                       : "; rerun the same command to continue")
                << "\n";
      continue;
    }
    finish_map(r, out, manifest, !o.no_figures && so.pcd);
    print_map_summary(std::cerr, r);
  }
  if (incomplete) throw CLI::RuntimeError(2);  // exit 2: resumable, not finished  // no manifest: nothing of an unfinished sweep looks complete
  manifest.write(out / "manifest.json");
}

CommandRegistrar reg(20, [](CLI::App& root) {
  auto o = std::make_shared<SweepCli>();
  auto* sub = root.add_subcommand("sweep", "singularity maps: metrics of L and F over a grid of camera poses");
  sub->add_option("scenario", o->scenario, "scenario YAML with a 'sweep:' section, or a bundled scenario's NAME (`vsing scenarios`; default: default)");
  sub->add_option("--points", o->points, "object points CSV (X,Y,Z), instead of a scenario");
  sub->add_option("-o,--output", o->out, "output DIRECTORY")->required();
  sub->add_option("--map", o->map, "run only this map of the scenario");
  sub->add_option("--name", o->name, "name of the quick map");
  sub->add_option("--slice", o->slice, "planar slice: z=H (horizontal), x=C or y=C (vertical planes)");
  sub->add_flag("--vertical", o->vertical, "vertical slice through the cylinder's axis (extent: radial lo,hi, height lo,hi)");
  sub->add_option("--azimuth", o->azimuth, "azimuth of the vertical slice from the first point, degrees")->check(finite_number());
  sub->add_flag("--box", o->box, "3D box (extent: x_lo,x_hi,y_lo,y_hi,z_lo,z_hi)");
  sub->add_flag("--cylindrical", o->cylindrical, "cylindrical grid (r, θ, z) around the cylinder's axis");
  sub->add_option("--r", o->r, "cylindrical: r lo,hi")->delimiter(',')->check(finite_number());
  sub->add_option("--theta", o->theta, "cylindrical: θ lo,hi in degrees (default 0,360)")->delimiter(',')->check(finite_number());
  sub->add_option("--z", o->z, "cylindrical: height lo,hi along the axis")->delimiter(',')->check(finite_number());
  sub->add_option("--poses", o->poses, "pose list CSV ([id,]cx,cy,cz,qw,qx,qy,qz), or another format (--pose-format)");
  sub->add_option("--pose-format", o->pose_format, "format of --poses: " + pose_format_choices() + " (default auto: by extension)");
  sub->add_option("--extent", o->extent, "ranges lo,hi per axis (write --extent=-0.3,0.3,... for negative numbers)")
      ->delimiter(',')->check(finite_number());
  sub->add_option("--resolution", o->resolution, "samples per axis: N or N,M[,K]")->delimiter(',')->check(integer_at_least(1));
  sub->add_option("--look-at", o->look_at, "look-at target: centroid (default), circumcentre or x,y,z");
  sub->add_option("--roll", o->roll, "roll about the optical axis, degrees")->check(finite_number());
  sub->add_option("--cone", o->cone, "K,HALF_ANGLE_DEG: K seeded orientations in a cone around the look-at (min/max/mean)")
      ->delimiter(',')->check(finite_number());
  sub->add_option("--seed", o->seed, "seed of the cone orientations")->check(integer_at_least(0));
  sub->add_option("--fixed", o->fixed, "fixed orientation qw,qx,qy,qz (w_R_c)")->delimiter(',')->check(finite_number());
  sub->add_option("--fields", o->fields, "fields to record (default: all; docs/commands.md lists them)")->delimiter(',');
  sub->add_option("--singular-threshold", o->singular_threshold, "singular = σ_min/σ_max below this")
      ->check(finite_number())->default_str(default_text(map::MapSpec{}.singular_threshold));
  sub->add_flag("--fov", o->fov, "valid also requires the points inside the scenario camera's image");
  sub->add_option("--sigma", o->sigma, "image noise σ with --points (normalized units)")->check(number_in(kMinNoiseSigma, kMaxNoiseSigma));
  add_map_engine_options(sub, o->threads, o->shard, o->max_chunks, o->keep_parts, o->formats, o->no_figures);
  sub->add_option("--chunk-size", o->chunk_size, "samples per chunk (part of the sweep's identity)")
      ->check(integer_in(1, 1L << 22))->default_str(std::to_string(map::MapSpec{}.chunk_size));
  sub->add_flag("--mpi", o->mpi, "run as MPI ranks (automatic under mpirun): rank r computes shard r/N, rank 0 assembles");
  sub->callback([o, sub] {
    o->options = options_json(*sub);
    run_sweep(*o);
  });
});

// Stage of `vsing run`: the scenario's maps (a horizontal slice, a vertical slice, a coarse volume).
RunStageRegistrar stage(20, "sweep", [](RunContext& rc) {
  const Scenario& sc = rc.scenario;
  const auto sw = sc.section("sweep");
  if (!sw) {
    rc.log << "  sweep: the scenario has no 'sweep:' section\n";
    return;
  }
  const auto maps = map::parse_sweep_section(*sw, sc);
  const std::filesystem::path dir = rc.out_dir / "maps";
  for (const auto& m : maps) map::check_map_outputs(m.name, dir);
  ensure_writable_subdir(dir);
  map::SweepOptions so;
  so.threads = rc.threads;
  nlohmann::json s = nlohmann::json::object();
  for (const auto& m : maps) {
    const map::MapRun r = map::run_map(m, make_eval_context(sc), sc.camera, dir, so);
    finish_map(r, dir, rc.manifest, rc.figures, "maps/");
    s[m.name] = {{"samples", r.samples}, {"valid", r.summary.valid}, {"singular", r.summary.singular},
                 {"min_sigma_min", map::to_json(r.summary).at("min_sigma_min")}};
    rc.log << "  sweep: map '" << m.name << "': " << r.samples << " samples, " << r.summary.singular
           << " singular\n";
  }
  rc.summary["sweep"] = s;
}, [](const Scenario& sc) {
  if (const auto sw = sc.section("sweep")) (void)map::parse_sweep_section(*sw, sc);
});

}  // namespace
}  // namespace vsing::app
