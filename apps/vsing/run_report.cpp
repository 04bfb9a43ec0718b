// report.md of a run: curated tables (maps, cylinder fits, servo experiments, validation, temporal) and
// the figures with captions; the raw key/value listings stay in summary.json.
#include "run_report.h"

#include "vsing/io/input_file.h"

#include <cmath>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>

namespace vsing::app {
namespace {

using nlohmann::json;

// A Markdown table cell: '|' escaped.
std::string cell(std::string s) {
  for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}

// A number with 4 significant digits; "—" when absent or null (the stages write null for non-finite).
std::string num(const json& v, int digits = 4) {
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (!v.is_number()) return v.is_string() ? v.get<std::string>() : "—";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  std::ostringstream os;
  os.precision(digits);
  os << v.get<double>();
  return os.str();
}
std::string at(const json& j, const char* k, int digits = 4) { return j.is_object() && j.contains(k) ? num(j[k], digits) : "—"; }
std::string yes_no(const json& j, const char* k) {
  return j.is_object() && j.contains(k) && j[k].is_boolean() ? (j[k].get<bool>() ? "yes" : "no") : "—";
}
std::string percent(const json& v) {
  if (!v.is_number()) return "—";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << 100 * v.get<double>() << " %";
  return os.str();
}
std::string interval(const json& ci) {
  if (!ci.is_array() || ci.size() != 2 || !ci[0].is_number() || !ci[1].is_number()) return "";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << " [" << 100 * ci[0].get<double>() << ", " << 100 * ci[1].get<double>() << "]";
  return os.str();
}

json read_json_or_null(const std::filesystem::path& p) {
  if (!std::filesystem::exists(p)) return nullptr;
  // Only a regular file is read (a FIFO would block for ever): check_regular_input refuses the others.
  const json j = json::parse(read_input_file(p, std::uintmax_t(256) << 20), nullptr, false);
  return j.is_discarded() ? json(nullptr) : j;  // a damaged file is left out of the report, not a failure
}

// The keys of `obj` in the order the run wrote them (the manifest lists outputs as they were made, e.g.
// "servo/<name>/..."), then any others; nlohmann::json objects alone would sort them alphabetically.
std::vector<std::string> run_order(const json& obj, const json& manifest, const std::string& prefix) {
  std::vector<std::string> keys;
  const auto add = [&](const std::string& k) {
    if (obj.contains(k) && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  for (const auto& e : manifest.value("outputs", json::array())) {
    const std::string p = e.value("path", std::string());
    if (p.rfind(prefix, 0) == 0) add(p.substr(prefix.size(), p.find('/', prefix.size()) - prefix.size()));
  }
  for (const auto& [k, v] : obj.items()) add(k);
  return keys;
}

void eval_section(std::ostream& os, const json& e) {
  os << "## Evaluation poses\n\n" << at(e, "poses") << " poses, " << at(e, "valid") << " valid (every point in front of "
     << "the camera), " << at(e, "rank_deficient") << " rank-deficient (rank L < 6)";
  if (e.contains("min_sigma_min")) os << "; the smallest σ_min(L) is " << at(e, "min_sigma_min") << " at `" << e.value("min_sigma_min_pose", "?") << "`";
  os << ". Per-pose metrics: `eval.csv`.\n\n";
}

void sweep_section(std::ostream& os, const json& s) {
  os << "## Singularity maps\n\n| map | samples | valid | singular | min σ_min(L) | at (x, y, z) |\n|---|---:|---:|---:|---:|---|\n";
  for (const auto& [name, m] : s.items()) {
    const json& mn = m.value("min_sigma_min", json());
    std::string pos = "—";
    if (mn.is_object() && mn.contains("position") && mn["position"].is_array()) {
      pos.clear();
      for (const auto& c : mn["position"]) pos += (pos.empty() ? "" : ", ") + num(c, 3);
    }
    os << "| " << cell(name) << " | " << at(m, "samples") << " | " << at(m, "valid") << " | " << at(m, "singular") << " | "
       << (mn.is_object() ? at(mn, "value") : "—") << " | " << pos << " |\n";
  }
  os << "\nSingular: σ_min/σ_max below the scenario's threshold. Samples: `maps/<map>.{pcd,ply,csv}`.\n\n";
}

void cylinder_section(std::ostream& os, const json& result, const json& rep) {
  os << "## Cylinder reconstruction\n\n";
  if (rep.is_object() && rep.contains("samples"))
    os << rep["samples"].value("count", 0) << " singular samples (" << rep["samples"].value("method", std::string("?"))
       << "); every fit compared with the analytic cylinder (circumcircle of the points, axis normal to their plane).\n\n";
  os << "| fit | found | radius | radius error (rel) | axis angle (°) | axis offset | inliers | rms (all samples) |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|\n";
  if (rep.is_object() && rep.contains("fits") && rep["fits"].is_object()) {
    for (const auto& [k, f] : rep["fits"].items()) {
      const json& v = f.value("vs_analytic", json());
      const json& c = f.value("cylinder", json());
      os << "| " << cell(f.value("method", k)) << " | " << yes_no(f, "found") << " | " << at(c, "radius") << " | "
         << at(v, "radius_error_rel", 3) << " | " << at(v, "axis_angle_deg", 3) << " | " << at(v, "axis_offset", 3) << " | "
         << at(f, "inliers") << " | " << at(f, "rms_all_samples", 3) << " |\n";
    }
  }
  const json& v = result.value("vs_analytic", json());
  const json& c = result.value("cylinder", json());
  os << "| **result** (" << cell(result.value("fit", std::string("none"))) << ") | | " << at(c, "radius") << " | "
     << at(v, "radius_error_rel", 3) << " | " << at(v, "axis_angle_deg", 3) << " | " << at(v, "axis_offset", 3) << " | | |\n";
  if (rep.is_object() && rep.contains("analytic")) os << "| analytic | | " << at(rep["analytic"], "radius") << " | 0 | 0 | 0 | "
                                                      << at(rep["analytic"], "inliers") << " | " << at(rep["analytic"], "rms_all_samples", 3) << " |\n";
  os << "\nFull report: `cylinder/report.json`; meshes `cylinder/cylinder_mesh.{ply,off}`.\n\n";
}

void servo_section(std::ostream& os, const json& s, const std::vector<std::string>& order) {
  os << "## Servo experiments\n\n"
        "| experiment | converged | at desired pose | crossings | first crossing t (s) | min \\|d\\| (m) | min σ_min(L) | "
        "peak ‖v_classical‖ | peak ‖v‖ | final ‖e‖ |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  const json* variants = nullptr;
  std::string variants_of;
  for (const auto& name : order) {
    const json& e = s[name];
    const json& ct = e.value("crossing_times", json::array());
    os << "| " << cell(name) << " | " << yes_no(e, "converged") << " | " << yes_no(e, "at_desired_pose") << " | "
       << at(e, "crossings") << " | " << (ct.is_array() && !ct.empty() ? num(ct[0], 3) : "—") << " | "
       << at(e, "min_abs_distance", 3) << " | " << at(e, "min_sigma_min", 3) << " | " << at(e, "peak_v_classical", 3) << " | "
       << at(e, "peak_v", 3) << " | " << at(e, "final_error", 3) << " |\n";
    if (e.contains("variants") && e["variants"].is_array() && !variants) variants = &e["variants"], variants_of = name;
  }
  os << "\nA crossing is a sign change of the signed distance to the analytic cylinder; ‖v_classical‖ = ‖−λL⁺e‖ "
        "(not applied) grows without bound there. Per-step logs: `servo/<experiment>/steps.csv`.\n\n";
  if (variants) {
    int avoid = 0;
    for (const auto& v : *variants) avoid += v.value("avoids_cylinder", false);
    os << "### Active-vision variants of " << cell(variants_of) << "\n\n" << avoid << " of " << variants->size()
       << " metric × derivative × normalization variants avoid the cylinder.\n\n"
          "| variant | crossings | avoids | converged | min \\|d\\| (m) | peak ‖v_classical‖ | final ‖e‖ |\n|---|---:|---|---|---:|---:|---:|\n";
    for (const auto& v : *variants)
      os << "| " << cell(v.value("variant", std::string("?"))) << " | " << at(v, "crossings") << " | " << yes_no(v, "avoids_cylinder")
         << " | " << yes_no(v, "converged") << " | " << at(v, "min_abs_distance", 3) << " | " << at(v, "peak_v_classical", 3)
         << " | " << at(v, "final_error", 3) << " |\n";
    os << "\n";
  }
}

void validate_section(std::ostream& os, const json& v) {
  os << "## Validation campaign\n\n" << at(v, "runs") << " runs (" << at(v, "starts") << " starts × " << at(v, "controllers")
     << " controllers). Rates with 95 % bootstrap intervals.\n\n"
        "| controller | success | avoidance | other P3P solution | median peak ‖v_classical‖ | 95th pct peak ‖v_classical‖ |\n"
        "|---|---|---|---:|---:|---:|\n";
  if (v.contains("per_controller") && v["per_controller"].is_object())
    for (const auto& [name, c] : v["per_controller"].items())
      os << "| " << cell(name) << " | " << percent(c.value("success_rate", json())) << interval(c.value("success_ci95", json()))
         << " | " << percent(c.value("avoidance_rate", json())) << interval(c.value("avoidance_ci95", json())) << " | "
         << percent(c.value("other_solution_rate", json())) << " | " << at(c, "median_peak_v_classical", 3) << " | "
         << at(c, "p95_peak_v_classical", 3) << " |\n";
  if (v.contains("pose_check") && v["pose_check"].is_object()) {
    const json& pc = v["pose_check"];
    os << "\nPose-estimation check (Cramér–Rao bound): " << pc.value("sentence", std::string("—")) << "\n";
    if (pc.contains("bands") && pc["bands"].is_array() && !pc["bands"].empty()) {
      // Verdict counts as consistent / above / below, without (converged estimates) and with the non-converged runs.
      auto counts = [](const json& b, const char* key) {
        const json& vc = b.value(key, json());
        return at(vc, "consistent") + " / " + at(vc, "above") + " / " + at(vc, "below");
      };
      os << "\n| distance to the cylinder | points | consistent / above / below | median MSE / CRB | min | max | "
            "with the non-converged runs: consistent / above / below | median MSE / CRB |\n"
            "|---|---:|---:|---:|---:|---:|---:|---:|\n";
      for (const auto& b : pc["bands"])
        os << "| " << cell(b.value("band", std::string("?"))) << " | " << at(b, "points") << " | " << counts(b, "verdicts")
           << " | " << at(b, "median_trace_ratio", 3) << " | " << at(b, "min_trace_ratio", 3) << " | "
           << at(b, "max_trace_ratio", 3) << " | " << counts(b, "verdicts_all") << " | " << at(b, "median_trace_ratio_all", 3)
           << " |\n";
    }
  }
  if (v.contains("frontier") && v["frontier"].is_object() && v["frontier"].value("search", std::string()) == "bisect") {
    const json& f = v["frontier"];
    os << "\nFrontier of `" << f.value("axis", std::string("?")) << "` by bisection (log scale, to "
       << at(f, "resolution_decades", 3) << " decade): the bracket (fails, passes] of avoidance >= "
       << percent(f.value("min_avoidance", json())) << " and success >= " << percent(f.value("min_success", json()))
       << "; rates with Wilson 95 % intervals.\n\n| combination | status | bracket | success above | avoidance above | probes | monotone |\n"
          "|---|---|---|---|---|---:|---|\n";
    for (const auto& r : f.value("rows", json::array())) {
      const json& probes = r.value("probes", json::array());
      json above;
      for (const auto& p : probes)
        if (r.contains("above") && !r["above"].is_null() && p.value("value", 0.0) == r["above"].get<double>()) above = p;
      const auto ci = [](const json& e) {
        return e.is_object() ? percent(e.value("value", json())) + interval(e.value("ci95", json())) : std::string("—");
      };
      os << "| " << cell(r.value("combination", std::string("?"))) << " | " << cell(r.value("status", std::string("?"))) << " | "
         << (r["below"].is_null() ? std::string("—") : at(r, "below", 3)) << ", " << (r["above"].is_null() ? std::string("—") : at(r, "above", 3))
         << " | " << ci(above.value("success", json())) << " | " << ci(above.value("avoidance", json())) << " | "
         << at(r, "evaluations") << " | " << (r.value("monotone", true) ? "yes" : "no (" + r.value("pattern", std::string()) + ")") << " |\n";
    }
  }
  if (v.contains("searches") && v["searches"].is_array()) {
    os << "\nSearches (NLopt, on the campaign's starts): the best setting found, rates with Wilson 95 % intervals.\n\n"
          "| search | evaluations | best setting | success | avoidance | median min \\|d\\| | max peak ‖v_classical‖ | meets subject_to |\n"
          "|---|---:|---|---|---|---:|---:|---|\n";
    for (const auto& sj : v["searches"]) {
      const json& b = sj.value("best", json());
      std::string setting = "—";
      if (b.is_object() && b.contains("values")) {
        setting.clear();
        for (const auto& [k, x] : b["values"].items()) setting += (setting.empty() ? "" : ", ") + k + " = " + at(b["values"], k.c_str(), 3);
      }
      const auto ci = [](const json& e) {
        return e.is_object() ? percent(e.value("value", json())) + interval(e.value("ci95", json())) : std::string("—");
      };
      os << "| " << cell(sj.value("name", std::string("?"))) << " | " << at(sj, "evaluations") << " | " << cell(setting) << " | "
         << ci(b.is_object() ? b.value("success", json()) : json()) << " | " << ci(b.is_object() ? b.value("avoidance", json()) : json())
         << " | " << (b.is_object() ? at(b, "median_min_distance", 3) : "—") << " | "
         << (b.is_object() ? at(b, "max_peak_v_classical", 3) : "—") << " | "
         << (sj.value("best_meets_subject_to", false) ? "yes" : "no") << " |\n";
    }
  }
  os << "\nSuccess: converged to the desired pose; avoidance: no crossing of the cylinder. Per-run records: "
        "`validate/runs.csv`; every trajectory's camera centres: `validate/trajectories.ply` (and `.pcd`).\n\n";
}

void temporal_section(std::ostream& os, const json& t, const std::vector<std::string>& order) {
  os << "## Temporal uncertainty\n\n| trajectory | crossings | max tr F⁻¹ (finite steps) | steps with F singular | "
        "max tr, batch | max tr, filter | MC trace ratio away from the cylinder |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& name : order) {
    const json& s = t[name];
    const json& mc = s.value("monte_carlo", json());
    os << "| " << cell(name) << " | " << (s.contains("crossings") && s["crossings"].is_array() ? std::to_string(s["crossings"].size()) : "—")
       << " | " << at(s.value("single", json()), "max_trace", 3) << " | " << at(s.value("single", json()), "infinite_steps") << " | "
       << at(s.value("batch", json()), "max_trace", 3) << " | " << at(s.value("filter", json()), "max_trace", 3) << " | "
       << at(mc, "mean_trace_ratio_away", 3) << " |\n";
  }
  os << "\nThe single-image covariance F⁻¹ is infinite on the cylinder; the batch smoother, the causal filter and the "
        "finite window stay bounded through it.\n\n";
}

const std::map<std::string, std::string>& heat_captions() {
  static const std::map<std::string, std::string> m = {
      {"log10_sigma_min", "log₁₀ σ_min(L)"}, {"log10_lambda_min", "log₁₀ λ_min(F)"}, {"log10_det_F", "log₁₀ det F"},
      {"trace_F", "trace F"}, {"log10_cond", "log₁₀ cond(L)"}};
  return m;
}

}  // namespace

std::string figure_caption(const std::string& rel, const std::string& fallback) {
  const std::filesystem::path p(rel);
  const std::string file = p.filename().string(), parent = p.parent_path().filename().string();
  const std::string top = rel.substr(0, rel.find('/'));
  if (top == "maps") {
    const auto h = file.find(".heat_");
    if (h != std::string::npos) {
      // The tag between ".heat_" and the extension; of the file name itself (its stem may end before h + 6:
      // "x.heat_" has the stem "x", a manifest vsing did not write may list it).
      std::string tag = file.substr(h + 6);
      if (const auto dot = tag.rfind('.'); dot != std::string::npos) tag.resize(dot);
      const std::string map = file.substr(0, h);
      const auto it = heat_captions().find(tag);
      return "Map '" + map + "': " + (it != heat_captions().end() ? it->second : tag) +
             " over the plane, with the analytic cylinder's trace in red.";
    }
  }
  if (top == "cylinder") {
    if (file == "cylinder_top.png")
      return "Singular samples seen along the cylinder's axis, coloured by distance to the fit, with the fitted circle and the analytic circumcircle.";
    if (file == "cylinder_3d.png") return "The singular samples in 3-D with the fitted cylinder's generators.";
  }
  if (top == "servo") {
    static const std::map<std::string, std::string> s = {
        {"top_view.png", "camera path seen from above around the singularity cylinder (blue circle), from the start (×) to the desired pose (+)."},
        {"image.png", "image-plane trajectories of the points (black) towards their references (red)."},
        {"errors.png", "feature errors p − p* over time."},
        {"v_classical.png", "the classical velocity −λL⁺e over time (not applied); it peaks where the path meets the cylinder."},
        {"metric.png", "the active-vision metric (or trace F) and σ_min(L) over time."}};
    if (auto it = s.find(file); it != s.end()) return "Servo '" + parent + "': " + it->second;
  }
  if (top == "validate") {
    if (file == "outcomes_by_start.png") return "Start positions of the campaign seen from above, coloured by outcome, one panel per controller.";
    if (file == "distributions.png") return "Distributions per controller of peak ‖v_classical‖, peak ‖v‖, min |d| and min σ_min(L).";
    if (file == "pose_check.png") return "Empirical pose-estimation MSE over the Cramér–Rao bound against the distance to the cylinder.";
  }
  if (top == "temporal" && file == "temporal.png")
    return "Trajectory '" + parent + "': covariance trace and λ_max of the single-image, window, filter and batch estimates (log scale), crossings dashed.";
  return fallback.empty() ? file : fallback;
}

std::string run_report_markdown(const std::filesystem::path& dir, const json& summary, const json& manifest) {
  std::ostringstream os;
  // A sweep's or a validate's manifest names its scenario by file (a string), a run's by an object.
  const json sc = manifest.is_object() && manifest.contains("scenario") && manifest["scenario"].is_object() ? manifest["scenario"] : json::object();
  os << "# vsing run: " << summary.value("scenario", sc.value("name", std::string("?"))) << "\n\n";
  if (sc.contains("description") && sc["description"].is_string() && !sc["description"].get<std::string>().empty())
    os << sc["description"].get<std::string>() << "\n\n";
  bool html = false;
  for (const auto& e : manifest.value("outputs", json::array())) html = html || e.value("path", std::string()) == "report.html";
  os << (html ? "The interactive page is [report.html](report.html) (opens offline). " : "")
     << "Every output is listed in `manifest.json`; every number of every stage is in `summary.json`.\n\n";
  if (summary.contains("eval")) eval_section(os, summary["eval"]);
  if (summary.contains("sweep") && summary["sweep"].is_object()) sweep_section(os, summary["sweep"]);
  if (summary.contains("cylinder") && summary["cylinder"].is_object() && summary["cylinder"].contains("fit"))
    cylinder_section(os, summary["cylinder"], read_json_or_null(dir / "cylinder" / "report.json"));
  if (summary.contains("servo") && summary["servo"].is_object()) servo_section(os, summary["servo"], run_order(summary["servo"], manifest, "servo/"));
  if (summary.contains("validate") && summary["validate"].is_object()) validate_section(os, summary["validate"]);
  if (summary.contains("temporal") && summary["temporal"].is_object()) temporal_section(os, summary["temporal"], run_order(summary["temporal"], manifest, "temporal/"));

  // Figures, grouped by the stage directory they sit in.
  std::vector<std::pair<std::string, std::string>> pngs;
  for (const auto& e : manifest.value("outputs", json::array())) {
    const std::string path = e.value("path", std::string());
    if (e.value("kind", std::string()) == "png" && !path.empty())
      pngs.emplace_back(path, figure_caption(path, e.value("description", std::string())));
  }
  os << "## Figures\n\n";
  if (pngs.empty()) os << "No figures (run with pictures and a python3 with matplotlib to draw them).\n";
  std::string group;
  int n = 0;
  for (const auto& [p, caption] : pngs) {
    const std::string g = p.find('/') == std::string::npos ? "" : p.substr(0, p.find('/'));
    if (g != group && !g.empty()) os << "### " << g << "\n\n";
    group = g;
    os << "![" << p << "](" << p << ")\n\n**Figure " << ++n << ".** " << caption << "\n\n";
  }
  return os.str();
}

}  // namespace vsing::app
