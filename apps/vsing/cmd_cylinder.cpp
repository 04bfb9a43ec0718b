// `vsing cylinder`: reconstruct the singularity cylinder from sampled poses (made on the fly around the
// points, or read from a map's samples) and compare it with the analytic one; and the `cylinder` stage of
// `vsing run`.
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <iostream>
#include <sstream>

#include "command.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/pose_csv.h"
#include "vsing/reconstruct/isolated.h"
#include "vsing/reconstruct/options.h"
#include "vsing/reconstruct/reconstruct.h"
#include "vsing/reconstruct/reconstruct_json.h"
#include "vsing/singular/singular_set.h"
#include "vsing/singular/singular_set_json.h"

namespace vsing::app {
namespace {

namespace rec = vsing::reconstruct;
namespace sing = vsing::singular;

struct CylinderOptions {
  std::string points, samples, out, field, frame = rec::box_frame_name(rec::ReconstructOptions{}.box.frame);
  rec::ReconstructOptions r;
  bool no_figures = false;
  int threads = 0;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

/// Refuses an automatic box whose grid does not fit in memory (8 bytes per node for the sampled field),
/// before any work: `--cells 2000` asks for billions of nodes.
void check_box_memory(const Points3& pts, const rec::ReconstructOptions& o, const std::string& where, const std::string& field) {
  const rec::SweepBox box = pts.size() >= 4 ? rec::auto_box_any(pts, o.box) : rec::auto_box(pts, o.box);
  const double nodes = static_cast<double>(box.n[0]) * box.n[1] * box.n[2];
  const double bytes = 8.0 * nodes;
  const double fit = std::floor(o.box.cells * std::cbrt(memory_limit() / bytes));
  char what[96];
  std::snprintf(what, sizeof what, "%.3g grid nodes of %d x %d x %d", nodes, box.n[0], box.n[1], box.n[2]);
  check_memory(where, field, bytes, what, field + " <= " + std::to_string(static_cast<long>(std::max(4.0, fit))));
}

// The scenario's `reconstruct:` section for the cylinder stage of `vsing run` (a 32-cell box by default).
rec::ReconstructSection stage_section(const Scenario& sc) {
  rec::ReconstructSection rs;
  if (auto s = sc.section("reconstruct")) rs = rec::parse_reconstruct_section(*s);
  return rs;
}

/// What the cylinder step found: a reconstruction, or (n >= 4 points) the isolated-singularity search.
struct CylinderReport {
  std::optional<rec::Reconstruction> reconstruction;
  std::optional<rec::IsolatedReport> isolated;
  std::optional<Points3> exact_points;
  std::optional<sing::SingularSet> exact;  ///< n >= 4: the exact singular set (the grid search cross-checks it)
  int grid_misses = 0;                    ///< exact centres in the box, points in front, no grid minimum near
  int grid_spurious = 0;                  ///< singular grid minima with no exact centre near
};

/// The exact set's JSON with the grid search's agreement: which exact centres (inside the box, every point
/// well in front) the grid missed, and which singular grid minima are not exact centres.
nlohmann::json exact_json(CylinderReport& rep) {
  nlohmann::json j = sing::to_json(*rep.exact);
  const rec::IsolatedReport& iso = *rep.isolated;
  const double tol = iso.box.step.maxCoeff();
  nlohmann::json missed = nlohmann::json::array();
  for (const sing::SingularCentre& c : rep.exact->centres) {
    if (!iso.box.contains(c.position) || !std::isfinite(rec::sigma_ratio(*rep.exact_points, c.position))) continue;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& m : iso.minima) d = std::min(d, (m.position - c.position).norm());
    if (d > tol) missed.push_back({c.position.x(), c.position.y(), c.position.z()});
  }
  int spurious = 0;
  for (const auto& m : iso.minima) {
    if (!m.singular) continue;
    double d = std::numeric_limits<double>::infinity();
    for (const sing::SingularCentre& c : rep.exact->centres) d = std::min(d, (m.position - c.position).norm());
    spurious += d > tol;
  }
  rep.grid_misses = static_cast<int>(missed.size());
  rep.grid_spurious = spurious;
  j["grid_cross_check"] = {{"missed_by_grid", missed}, {"grid_singular_not_exact", spurious}, {"distance_tolerance", tol}};
  return j;
}

/// Runs the reconstruction (or, for n >= 4 points, the isolated-singularity search) and writes every output
/// into `dir`, registering it in `manifest`. Returns the report.
CylinderReport reconstruct_into(const std::optional<Points3>& pts, const std::string& samples,
                                const rec::ReconstructOptions& o, const std::filesystem::path& dir,
                                const std::string& prefix, Manifest& manifest, bool plots,
                                std::unique_ptr<OutputLock>* claim = nullptr) {
  CylinderReport report;
  // The command's own directory is claimed (locked, the previous outputs retired) only once the inputs are
  // read: --samples may be a map in that very directory, listed by its manifest.
  const auto make_dir = [&] {
    if (claim) *claim = claim_output_dir(dir, "cylinder");
    else if (prefix.empty()) ensure_writable_dir(dir);
    else ensure_writable_subdir(dir);  // run's cylinder/: vsing's own
  };
  if (samples.empty() && pts && pts->size() >= 4) {
    // No cylinder is expected: say what there is.
    const rec::SweepBox box = rec::auto_box_any(*pts, o.box);
    report.isolated = rec::find_isolated_singularities(*pts, box);
    nlohmann::json j = rec::to_json(*report.isolated);
    try {
      report.exact = sing::singular_set(*pts);
      report.exact_points = *pts;
      j["exact"] = exact_json(report);
    } catch (const GeometryError& e) {  // a collinear triple or repeated points: named, the grid still runs
      j["exact"] = {{"error", e.what()}};
    }
    make_dir();
    write_json_atomic(dir / "report.json", j);
    manifest.add_output(prefix + "report.json", "json", "local minima of sigma_min/sigma_max and singular positions (n >= 4: no cylinder expected)");
    return report;
  }
  const std::filesystem::path file = samples.empty() ? std::filesystem::path() : rec::find_map_samples(samples, o.field);
  report.reconstruction = samples.empty() ? rec::reconstruct_from_points(*pts, o)
                                          : rec::reconstruct_from_cloud(rec::read_sample_cloud(file), file.string(), pts, o);
  const rec::Reconstruction& r = *report.reconstruction;
  make_dir();  // only once there is something to write: bad input leaves no directory
  for (const auto& f : rec::write_reconstruction(r, dir)) manifest.add_output(f, prefix);
  if (plots)
    run_analysis_script("reconstruct_plots.py", {dir.string()}, [&manifest, prefix] {
      manifest.add_output(prefix + "cylinder_top.png", "png", "top view: samples, fitted circle, analytic circumcircle");
      manifest.add_output(prefix + "cylinder_3d.png", "png", "3D view of the samples and the fitted cylinder");
    });
  return report;
}

std::string summary_line(const CylinderReport& rep) {
  std::ostringstream s;
  if (const auto& iso = rep.isolated) {
    s << iso->singular_count() << " singular position(s) among " << iso->minima.size()
      << " local minima of σ_min/σ_max (min " << iso->grid_min_ratio << ")";
    if (rep.exact)
      s << "; exact set: " << rep.exact->centres.size() << " centre(s) in the whole space ("
        << (rep.exact->certified ? "certified" : "not certified") << "), " << rep.grid_misses
        << " missed by the grid box";
    return s.str();
  }
  const rec::Reconstruction& r = *rep.reconstruction;
  const rec::CylinderFit* b = r.best();
  s << r.samples.size() << " singular samples (" << r.samples.method << "), fit " << (b ? b->method : std::string("none"));
  if (const auto v = r.best_vs_analytic()) {
    s << ": radius error " << v->radius_rel << " (rel), axis angle " << v->axis_angle_deg << "°, axis offset " << v->axis_offset;
  } else if (b) {
    s << ": radius " << b->cylinder.radius;
  }
  return s.str();
}

void run_cylinder(CylinderOptions o) {
  if (o.points.empty() && o.samples.empty()) throw InputError("command line", 0, "--points", "missing, expected --points P.csv and/or --samples FILE");
  protect_input(o.points);
  protect_input(o.samples);
  std::optional<Points3> pts;
  if (!o.points.empty()) {
    pts = read_points_csv(o.points);
    validate_points(*pts, o.points, 0, "points");
    if (pts->size() < 3) throw InputError(o.points, 0, "points", "need at least three points, got " + std::to_string(pts->size()));
  }
  o.r.field = o.field;
  if (auto f = rec::parse_box_frame(o.frame)) o.r.box.frame = *f;
  else throw InputError("", 0, "--box-frame", "expected 'plane' or 'world', found '" + o.frame + "'");
  if (!(o.r.box.h_max > o.r.box.h_min))
    throw InputError("command line", 0, "--h-max", "found " + default_text(o.r.box.h_max) + ", expected a number > --h-min (" + default_text(o.r.box.h_min) + ")");
  validate_flags([&] { o.r.check(); });  // the checks of the scenario's reconstruct section
  if (pts && o.samples.empty()) check_box_memory(*pts, o.r, "command line", "--cells");
  const std::filesystem::path dir(o.out);
  check_output_dir(dir);
  std::unique_ptr<OutputLock> claim;  // taken in reconstruct_into, after the inputs are read
  ThreadLimit limit(o.threads);
  Manifest manifest("cylinder");
  const auto t0 = std::chrono::steady_clock::now();
  const CylinderReport rep = reconstruct_into(pts, o.samples, o.r, dir, "", manifest, !o.no_figures, &claim);
  manifest.set_timing("total", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  manifest.json()["options"] = o.options;
  manifest.write(dir / "manifest.json");
  std::cout << "vsing cylinder: " << summary_line(rep) << "\nresults in "
            << std::filesystem::absolute(dir).lexically_normal().string() << "\n";
}

void add_box_options(CLI::App* sub, rec::ReconstructOptions& r) {
  // The bounds are the schema's (reconstruct/options.h), the defaults the struct's.
  using R = rec::ReconstructOptions;
  sub->add_option("--cells", r.box.cells, "grid cells along the longest side of the automatic box (memory grows as cells³)")
      ->check(schema_check<R>("cells"));
  sub->add_option("--half-width", r.box.half_width, "in-plane half-width of the box, in circumradii")->check(schema_check<R>("half_width"));
  sub->add_option("--h-min", r.box.h_min, "lowest height above the plane, in circumradii")->check(schema_check<R>("h_min"));
  sub->add_option("--h-max", r.box.h_max, "highest height above the plane, in circumradii (> --h-min)")->check(schema_check<R>("h_max"));
}

CommandRegistrar reg(30, [](CLI::App& root) {
  auto o = std::make_shared<CylinderOptions>();
  auto* sub = root.add_subcommand("cylinder", "reconstruct the singularity cylinder from sampled poses and compare it with the analytic one");
  sub->add_option("--points", o->points, "object points CSV (X,Y,Z); alone: samples a box around them");
  sub->add_option("--samples", o->samples, "map samples (.pcd/.ply/.csv with x,y,z and a signed field or sigma_min), or a map directory holding one");
  sub->add_option("--field", o->field, "field of --samples to use (default: g, signed_field, det_signed, det_identity, det_L, else sigma_min)");
  sub->add_option("-o,--output", o->out, "output DIRECTORY")->required();
  add_box_options(sub, o->r);
  sub->add_option("--box-frame", o->frame, "axes of the automatic box: plane (triangle frame) or world")
      ->check(one_of(rec::box_frame_choices().names()));
  sub->add_option("--sigma-threshold", o->r.sigma_threshold, "scattered sigma_min samples: threshold")
      ->check(positive_number())->default_str("the 2 % quantile");
  sub->add_option("--seed", o->r.seed, "seed of CGAL's RANSAC")->check(schema_check<rec::ReconstructOptions>("seed"));
  sub->add_flag("!--no-cgal", o->r.cgal, "skip CGAL's Efficient_RANSAC");
  sub->add_flag("!--no-pcl", o->r.pcl, "skip PCL's SAC segmentation");
  add_no_figures_flag(sub, o->no_figures);
  add_threads_option(sub, o->threads);
  sub->callback([o, sub] {
    o->options = options_json(*sub);
    run_cylinder(*o);
  });
});

// Stage of `vsing run`: the default scenario's cylinder (a 32-cell box: a fraction of a second).
RunStageRegistrar stage(30, "cylinder", [](RunContext& rc) {
  const Scenario& sc = rc.scenario;
  ThreadLimit limit(rc.threads);
  const rec::ReconstructSection rs = stage_section(sc);
  const CylinderReport rep = reconstruct_into(sc.points, "", rs.options, rc.out_dir / "cylinder", "cylinder/", rc.manifest, rs.plots && rc.figures);
  nlohmann::json summary = rep.reconstruction ? rec::result_json(*rep.reconstruction) : rec::to_json(*rep.isolated);
  if (rep.exact) summary["exact"] = sing::to_json(*rep.exact);
  rc.summary["cylinder"] = summary;
  rc.log << "  cylinder: " << summary_line(rep) << "\n";
}, [](const Scenario& sc) {
  check_box_memory(sc.points, stage_section(sc).options, sc.file.string(), "reconstruct.cells");
});

}  // namespace
}  // namespace vsing::app
