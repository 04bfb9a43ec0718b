// `vsing servo`: runs a scenario's servo experiments (the paper's Sec. V) and writes per experiment the
// per-step CSV, the trajectory (PLY, PCD, TUM), a JSON summary and the figures; and the servo stage of
// `vsing run`.
#include <tbb/parallel_for.h>

#include <chrono>
#include <iostream>
#include <sstream>

#include <cmath>

#include "command.h"
#include "vsing/core/format_number.h"
#include "vsing/io/atomic_file.h"
#include "vsing/singular/singular_set.h"
#include "vsing/servo/output_json.h"
#include "vsing/servo/plan_check.h"

namespace vsing::app {
namespace {

using namespace vsing::servo;

struct ServoOptions {
  std::string scenario, out;
  std::vector<std::string> only;
  bool no_figures = false, no_variants = false, no_clouds = false;
  int threads = 0;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

nlohmann::json scene_json(const Scenario& sc, const Experiment& ex) {
  nlohmann::json j;
  for (const auto& p : sc.points) j["points"].push_back({p.x(), p.y(), p.z()});
  // The singular set the run was measured against (the top view draws it): the cylinder, or every real
  // isolated centre (exact, vsing singular-set).
  const SingularLocus& s = ex.sim.singular ? *ex.sim.singular : singular::singular_locus(sc.points);
  j["singular_kind"] = to_string(s.kind);
  if (s.kind == SingularLocus::Kind::Cylinder) {
    const Cylinder& c = s.cylinder;
    j["cylinder"] = {{"center", {c.center.x(), c.center.y(), c.center.z()}},
                     {"axis", {c.axis.x(), c.axis.y(), c.axis.z()}},
                     {"radius", c.radius}};
  }
  for (const Vec3& c : s.centres) j["singular_centres"].push_back({c.x(), c.y(), c.z()});
  if (s.kind == SingularLocus::Kind::Points) j["near_miss_radius"] = ex.sim.near_miss_radius;
  const Features fd = observe(ex.sim.w_T_desired, sc.points);
  for (int i = 0; i < fd.xy.size(); ++i) j["desired_xy"].push_back(fd.xy[i]);
  const Features fs = observe(ex.w_T_start, sc.points);
  for (int i = 0; i < fs.xy.size(); ++i) j["start_xy"].push_back(fs.xy[i]);
  j["start_centre"] = {ex.w_T_start.w_c.x(), ex.w_T_start.w_c.y(), ex.w_T_start.w_c.z()};
  j["desired_centre"] = {ex.sim.w_T_desired.w_c.x(), ex.sim.w_T_desired.w_c.y(), ex.sim.w_T_desired.w_c.z()};
  const ControllerConfig& c = ex.sim.controller;
  if (c.position.enabled) j["goal"] = {c.position.goal.x(), c.position.goal.y(), c.position.goal.z()};
  j["title"] = ex.name + (ex.description.empty() ? "" : ": " + ex.description);
  if (c.active_vision.enabled) j["metric"] = to_string(c.active_vision.spec.metric.kind);
  if (sc.camera) j["camera"] = {{"fx", sc.camera->fx}, {"fy", sc.camera->fy}, {"u0", sc.camera->u0},
                                {"v0", sc.camera->v0}, {"width", sc.camera->width}, {"height", sc.camera->height}};
  return j;
}

// Runs every experiment (and its variants) and writes the outputs; returns the combined summary.
nlohmann::json run_plan(const Scenario& sc, const ServoPlan& plan, const std::filesystem::path& out,
                        const ServoOptions& o, Manifest& manifest, const std::string& prefix, std::ostream& log) {
  nlohmann::json all = nlohmann::json::object();
  for (const auto& ex : plan.experiments) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), ex.name) == o.only.end()) continue;
    const auto dir = out / ex.name;
    ensure_writable_subdir(dir);  // vsing names it: never a link (the files would land elsewhere)
    const std::string rel = prefix + ex.name + "/";
    const SimResult r = simulate(ex.sim, ex.w_T_start);
    write_steps_csv(dir / "steps.csv", r.trajectory);
    manifest.add_output(rel + "steps.csv", "csv", ex.name + ": per-step log");
    write_tum(dir / "trajectory.tum", r.trajectory);
    manifest.add_output(rel + "trajectory.tum", "tum", ex.name + ": camera poses (t tx ty tz qx qy qz qw)");
    if (!o.no_clouds) {
      const PointCloud cloud = trajectory_cloud(r.trajectory);
      write_ply(dir / "trajectory.ply", cloud);
      write_pcd(dir / "trajectory.pcd", cloud);
      manifest.add_output(rel + "trajectory.ply", "ply", ex.name + ": camera centres with t and metrics");
      manifest.add_output(rel + "trajectory.pcd", "pcd", ex.name + ": camera centres with t and metrics");
    }
    ExperimentReport report;
    report.experiment = ex.name;
    report.description = ex.description;
    report.controller = ex.sim.controller;
    report.sim = ex.sim;
    report.summary = r.summary;
    report.events = r.trajectory.events;
    if (ex.variants && !o.no_variants) {
      // The variants are independent simulations: run in parallel, tabulated in their order.
      const auto configs = active_vision_variants(ex.sim.controller);
      std::vector<VariantRow> rows(configs.size());
      tbb::parallel_for(std::size_t(0), configs.size(), [&](std::size_t k) {
        SimConfig sim = ex.sim;
        sim.controller = configs[k];
        rows[k] = {configs[k].name, configs[k].active_vision.spec, simulate(sim, ex.w_T_start).summary};
      });
      report.variants = std::move(rows);
    }
    const nlohmann::json js = experiment_json(report);
    write_file_atomic(dir / "scene.json", scene_json(sc, ex).dump(2));
    write_json_atomic(dir / "summary.json", js);
    manifest.add_output(rel + "summary.json", "json", ex.name + ": summary, events, variants");
    manifest.add_output(rel + "scene.json", "json", ex.name + ": points, cylinder, references (for the figures)");
    if (!o.no_figures) {
      run_analysis_script("servo_figures.py", {dir.string()}, [&manifest, rel, name = ex.name] {
        for (const char* fig : {"top_view", "image", "errors", "v_classical", "metric"})
          manifest.add_output(rel + fig + std::string(".png"), "png", name + ": " + fig);
      });
    }
    const Summary& s = r.summary;
    log << "  servo " << ex.name << ": " << (s.converged ? "converged" : "not converged") << " (|e| "
        << s.final_error << "), "
        << (s.singular_kind == SingularLocus::Kind::Cylinder
                ? std::to_string(s.crossings) + " cylinder crossings, min |d| " + format_number(s.min_abs_distance)
            : s.singular_kind == SingularLocus::Kind::Points
                ? "closest approach " + format_number(s.min_singular_distance) + " m to the singular centres (" +
                      (s.avoids_singular_set() ? "avoided" : "within") + " the near-miss radius " +
                      format_number(s.near_miss_radius) + " m)"
                : std::string("no singular centre"))
        << ", min sigma ratio " << format_number(s.min_sigma_ratio)
        << ", peak |v_classical| " << s.peak_v_classical << ", peak |v| " << s.peak_v
        << (s.at_desired_pose ? ", at the desired pose" : s.converged ? ", at another pose with the desired image" : "");
    if (report.variants)
      log << "; " << report.variants_avoiding() << "/20 active-vision variants avoid the singular set, "
          << report.variants_succeeding() << "/20 also reach the desired pose";
    log << "\n";
    nlohmann::json brief = js["summary"];
    if (js.contains("variants")) {
      brief["variants"] = js["variants"];
      brief["variants_avoiding"] = js["variants_avoiding"];
      brief["variants_succeeding"] = js["variants_succeeding"];
    }
    all[ex.name] = brief;
  }
  return all;
}

void run_servo(const ServoOptions& o) {
  const std::filesystem::path file =
      o.scenario.empty() ? data_dir() / "scenarios" / "paper_servo.yaml" : resolve_scenario(o.scenario);
  protect_input(file);
  const Scenario sc = load_scenario(file);
  const ServoPlan plan = parse_servo_plan(sc);
  if (plan.experiments.empty())
    throw InputError(file.string(), 0, "servo", "the scenario has no servo section with experiments");
  std::string names;
  for (const auto& ex : plan.experiments) names += (names.empty() ? "" : ", ") + ex.name;
  for (const auto& name : o.only) {
    bool found = false;
    for (const auto& ex : plan.experiments) found = found || ex.name == name;
    if (!found) throw InputError("command line", 0, "--only", "no experiment named '" + name + "' in " + file.string() + ", expected some of " + names);
  }
  check_plan(plan, sc);  // every experiment (and variant) before anything is written (servo/plan_check.h)
  const std::filesystem::path out(o.out);
  const auto claim = claim_output_dir(out, "servo");
  clean_stale_temporaries(out);
  ThreadLimit limit(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  Manifest manifest("servo");
  manifest.json()["scenario"] = {{"name", sc.name}, {"file", std::filesystem::absolute(file).string()}};
  manifest.json()["options"] = o.options;
  write_file_atomic(out / "scenario.resolved.yaml", sc.resolved_yaml());
  manifest.add_output("scenario.resolved.yaml", "yaml", "the scenario with every default filled in");
  std::ostringstream log;
  const nlohmann::json all = run_plan(sc, plan, out, o, manifest, "", log);
  write_json_atomic(out / "servo_summary.json", all);
  manifest.add_output("servo_summary.json", "json", "every experiment's summary");
  manifest.set_timing("servo", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  manifest.write(out / "manifest.json");
  std::cout << "vsing servo: scenario '" << sc.name << "'\n" << log.str();
}

CommandRegistrar reg(40, [](CLI::App& root) {
  auto opts = std::make_shared<ServoOptions>();
  auto* sub = root.add_subcommand("servo", "closed-loop servo experiments of the paper (eq. 7, 19) and variants");
  sub->add_option("scenario", opts->scenario, "scenario YAML with a servo section, or the NAME of a bundled one (`vsing scenarios`; default: paper_servo)");
  sub->add_option("-o,--output", opts->out, "output DIRECTORY")->required();
  sub->add_option("--only", opts->only, "run only these experiments");
  add_no_figures_flag(sub, opts->no_figures);
  sub->add_flag("--no-variants", opts->no_variants, "skip the metric x derivative x normalization table");
  sub->add_flag("--no-clouds", opts->no_clouds, "skip the PLY/PCD trajectory clouds");
  add_threads_option(sub, opts->threads);
  sub->callback([opts, sub] {
    opts->options = options_json(*sub);
    run_servo(*opts);
  });
});

// Stage of `vsing run`: the scenario's servo experiments (skipped when it has no servo section).
RunStageRegistrar stage(40, "servo", [](RunContext& rc) {
  const ServoPlan plan = parse_servo_plan(rc.scenario);
  if (plan.experiments.empty()) {
    rc.log << "  servo: no servo section in the scenario (skipped)\n";
    return;
  }
  ServoOptions o;
  o.no_figures = !rc.figures;
  const auto out = rc.out_dir / "servo";
  ensure_writable_subdir(out);
  ThreadLimit limit(rc.threads);
  rc.summary["servo"] = run_plan(rc.scenario, plan, out, o, rc.manifest, "servo/", rc.log);
}, [](const Scenario& sc) { check_plan(parse_servo_plan(sc), sc); });

}  // namespace
}  // namespace vsing::app
