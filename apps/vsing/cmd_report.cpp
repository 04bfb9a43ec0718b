// `vsing report DIR`: (re)writes report.html for any output directory (a run, or the output of sweep,
// cylinder, servo, validate or temporal) from the files in it, and report.md when DIR holds a run.
#include <fstream>
#include <iostream>

#include "command.h"
#include "run_report.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_file.h"

namespace vsing::app {
namespace {

struct ReportOptions {
  std::string dir;
  bool html = true, markdown = true;
};

// A regular file only (a FIFO would block for ever), of bounded size, holding a JSON object.
nlohmann::json read_json_object(const std::filesystem::path& p) {
  const std::string text = read_input_file(p, std::uintmax_t(256) << 20);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(p.string(), 0, "", "not valid JSON, expected the JSON object vsing wrote");
  if (!j.is_object()) throw InputError(p.string(), 0, "", std::string("found a JSON ") + j.type_name() + ", expected an object");
  return j;
}

void add_once(nlohmann::json& manifest, const std::string& path, const std::string& kind, const std::string& desc) {
  for (const auto& e : manifest.value("outputs", nlohmann::json::array()))
    if (e.value("path", std::string()) == path) return;
  manifest["outputs"].push_back({{"path", path}, {"kind", kind}, {"description", desc}});
}

std::string markdown(const std::filesystem::path& dir, const nlohmann::json& summary, const nlohmann::json& manifest) {
  try {
    return run_report_markdown(dir, summary, manifest);
  } catch (const nlohmann::json::exception& e) {
    // A member of another type than vsing writes ("servo": {"eq7": 3}): the files, not vsing, are wrong.
    throw InputError((dir / "summary.json").string(), 0, "", std::string("a member has an unexpected type (") + e.what() +
                                                                 "), expected the summary.json a vsing run writes (with manifest.json)");
  }
}

void run_report_command(const ReportOptions& o) {
  const std::filesystem::path dir(o.dir);
  if (!std::filesystem::is_directory(dir))
    throw InputError(o.dir, 0, "DIR", "expected an output directory of vsing (run, sweep, cylinder, servo, validate or temporal)");
  ensure_writable_dir(dir);
  const bool is_run = std::filesystem::exists(dir / "summary.json");
  // Every input is checked before the page is drawn: regular files, JSON of the expected shape.
  nlohmann::json manifest = std::filesystem::exists(dir / "manifest.json") ? read_manifest(dir / "manifest.json") : nlohmann::json();
  const nlohmann::json summary = is_run ? read_json_object(dir / "summary.json") : nlohmann::json();
  for (const char* f : {"report.html", "report.md", "manifest.json"}) check_output_file(dir / f);  // no link replaced
  if (o.markdown && is_run && manifest.is_object()) (void)markdown(dir, summary, manifest);  // its errors before any write
  if (manifest.is_object() && !manifest.contains("outputs")) manifest["outputs"] = nlohmann::json::array();
  bool html = false;
  if (o.html) {
    if (!run_analysis_script("report_html.py", {dir.string()}))
      throw Error("report.html: no python3 with matplotlib, numpy and plotly was found (Debian: python3-matplotlib "
                  "python3-plotly), or pictures are off");
    html = std::filesystem::exists(dir / "report.html");
    if (html && manifest.is_object())
      add_once(manifest, "report.html", "html", "the interactive report: 3-D scene, maps, servo, validation, temporal (opens offline)");
  }
  if (o.markdown && is_run && manifest.is_object()) {
    add_once(manifest, "report.md", "md", "the run's report: key numbers as tables, figures with captions");
    write_file_atomic(dir / "report.md", markdown(dir, summary, manifest));
  }
  if (manifest.is_object() && std::filesystem::exists(dir / "manifest.json")) write_json_atomic(dir / "manifest.json", manifest);
  std::cout << "vsing report: ";
  if (html) std::cout << (dir / "report.html").string();
  if (o.markdown && is_run) std::cout << (html ? ", " : "") << (dir / "report.md").string();
  else if (o.markdown) std::cout << (html ? " " : "") << "(no summary.json: report.md is written for `vsing run` directories only)";
  std::cout << "\n";
}

CommandRegistrar reg(70, [](CLI::App& root) {
  auto o = std::make_shared<ReportOptions>();
  auto* sub = root.add_subcommand("report", "write the interactive HTML report (and, for a run, the Markdown report) of an output directory (docs/report.md)");
  sub->add_option("dir", o->dir, "output directory of vsing run, sweep, cylinder, servo, validate or temporal")->required();
  sub->add_flag("!--no-html", o->html, "skip the HTML page");
  sub->add_flag("!--no-markdown", o->markdown, "skip the Markdown report");
  sub->callback([o] { run_report_command(*o); });
});

}  // namespace
}  // namespace vsing::app
