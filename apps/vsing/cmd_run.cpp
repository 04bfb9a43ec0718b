// `vsing run`: the main job. Runs every registered stage on a scenario (the bundled default one when none
// is given) and writes the resolved scenario, a manifest, a summary, report.md and report.html beside the
// outputs. The figures are drawn by the figure server while the stages go on.
#include <chrono>
#include <iostream>
#include <sstream>

#include "command.h"
#include "run_report.h"
#include "vsing/io/atomic_file.h"

namespace vsing::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  int threads = 0;
  std::vector<std::string> only;
  bool no_figures = false;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

void run_main(const RunOptions& o) {
  const std::filesystem::path file = o.scenario.empty() ? default_scenario_path() : resolve_scenario(o.scenario);
  const auto stages = run_stages();
  std::string names;
  for (const auto& st : stages) names += (names.empty() ? "" : ", ") + st.name;
  for (const auto& name : o.only)
    if (std::none_of(stages.begin(), stages.end(), [&](const RunStage& st) { return st.name == name; }))
      throw InputError("command line", 0, "--only", "no stage named '" + name + "', expected some of " + names);
  protect_input(file);
  const Scenario sc = load_scenario(file);
  // Every selected stage checks its part of the scenario before anything is written.
  auto selected = [&](const RunStage& st) { return o.only.empty() || std::find(o.only.begin(), o.only.end(), st.name) != o.only.end(); };
  for (const auto& st : stages)
    if (selected(st) && st.check) st.check(sc);
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path("vsing-out") / sc.name : std::filesystem::path(o.out);
  const auto claim = claim_output_dir(out, "run");  // one run per directory; the previous run's outputs go
  clean_stale_temporaries(out);
  const auto t0 = std::chrono::steady_clock::now();
  Manifest manifest("run");
  manifest.json()["scenario"] = {{"name", sc.name}, {"file", std::filesystem::absolute(file).string()}, {"description", sc.description}};
  manifest.json()["options"] = o.options;
  nlohmann::json summary;
  summary["scenario"] = sc.name;
  write_file_atomic(out / "scenario.resolved.yaml", sc.resolved_yaml());
  manifest.add_output("scenario.resolved.yaml", "yaml", "the scenario with every default filled in");
  std::ostringstream log;
  RunContext rc{sc, out, manifest, summary, o.threads, log, !o.no_figures};
  set_figures_enabled(!o.no_figures);
  {
    FigureBatch figures;  // pictures are queued and drawn while the next stages compute
    for (const auto& st : stages) {
      if (!selected(st)) continue;
      const auto s0 = std::chrono::steady_clock::now();
      std::cerr << "vsing run: " << st.name << " ...\n";
      st.run(rc);
      manifest.set_timing(st.name, std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
    }
    write_json_atomic(out / "summary.json", summary);
    manifest.add_output("summary.json", "json", "key numbers of every stage");
    // report.html reads what the stages wrote, so it is queued last; it draws beside the pictures.
    run_analysis_script("report_html.py", {out.string(), "--allow-empty"}, [&] {
      if (std::filesystem::exists(out / "report.html"))  // not without plotly
        manifest.add_output("report.html", "html", "the interactive report: 3-D scene, maps, servo, validation, temporal (opens offline)");
    });
    const auto w0 = std::chrono::steady_clock::now();
    const int jobs = figures.wait();
    manifest.set_timing("figures_wait", std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    double wall = 0, cpu = 0;
    nlohmann::json per_job = nlohmann::json::array();
    for (const auto& t : figures.timings()) {
      wall += t.seconds, cpu += t.cpu_seconds;
      per_job.push_back({{"job", t.job}, {"seconds", t.seconds}, {"cpu_seconds", t.cpu_seconds}});
    }
    manifest.json()["figures"] = {{"jobs", jobs}, {"seconds", wall}, {"cpu_seconds", cpu}, {"per_job", per_job}};
  }
  manifest.add_output("report.md", "md", "the run's report: key numbers as tables, figures with captions");
  write_file_atomic(out / "report.md", run_report_markdown(out, summary, manifest.json()));
  manifest.set_timing("total", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  manifest.write(out / "manifest.json");
  std::cout << "vsing run: scenario '" << sc.name << "' (" << sc.points.size() << " points)\n" << log.str();
  std::cout << "  report: " << (out / "report.md").string();
  if (std::filesystem::exists(out / "report.html") && !o.no_figures) std::cout << ", " << (out / "report.html").string();
  std::cout << "\n";
  std::cout << "results in " << std::filesystem::absolute(out).lexically_normal().string()
            << " (manifest.json lists every output)\n";
}

CommandRegistrar reg(0, [](CLI::App& root) {
  auto opts = std::make_shared<RunOptions>();
  auto* sub = root.add_subcommand("run", "the main job: every stage on a scenario (default: the bundled one)");
  sub->add_option("scenario", opts->scenario, "scenario YAML, or the NAME of a bundled one (`vsing scenarios` lists them; default: default)");
  sub->add_option("-o,--output", opts->out, "output DIRECTORY")->default_str("./vsing-out/<scenario name>");
  std::string names;
  for (const auto& st : run_stages()) names += (names.empty() ? "" : ", ") + st.name;
  sub->add_option("--only", opts->only, "run only these stages (" + names + ")")->delimiter(',');
  add_threads_option(sub, opts->threads);
  add_no_figures_flag(sub, opts->no_figures, "skip every picture and the HTML report (the Markdown report is still written)");
  sub->callback([opts, sub] {
    opts->options = options_json(*sub);
    run_main(*opts);
  });
});

}  // namespace
}  // namespace vsing::app
