// The JSON files of a campaign.
#include "vsing/validate/outputs_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "vsing/config/schema_json.h"
#include "vsing/servo/output_json.h"
#include "vsing/validate/campaign.h"
#include "vsing/validate/outputs.h"

namespace vsing::validate {

namespace {
nlohmann::json est(const Estimate& e) { return {{"value", e.value}, {"ci95", {e.lo, e.hi}}}; }
}  // namespace

nlohmann::json campaign_json(const Campaign& c) {
  nlohmann::json j = config::to_json(c);  // the schema's keys (Campaign::schema); the custom ones below
  j["count"] = c.count;
  j["runs"] = c.runs();
  const auto& r = c.region;
  if (r.kind == RegionKind::Box) {
    j["region"] = {{"kind", "box"}, {"min", {r.lo.x(), r.lo.y(), r.lo.z()}}, {"max", {r.hi.x(), r.hi.y(), r.hi.z()}}};
  } else if (r.kind == RegionKind::Shell && c.singular.kind == SingularLocus::Kind::Points) {
    j["region"] = {{"kind", "shell"}, {"distance", {r.d_lo, r.d_hi}}, {"around", c.shell_centres.size()}};
  } else if (r.kind == RegionKind::Shell) {
    j["region"] = {{"kind", "shell"},
                   {"distance", {r.d_lo, r.d_hi}},
                   {"height", {r.h_lo, r.h_hi}},
                   {"azimuth_deg", {r.az_lo * 180 / M_PI, r.az_hi * 180 / M_PI}}};
  } else {
    j["region"] = {{"kind", "list"}, {"poses", r.poses.size()}};
  }
  j["orientation"] = {{"look_at", {c.orientation.target.x(), c.orientation.target.y(), c.orientation.target.z()}},
                      {"jitter_deg", c.orientation.jitter_rad * 180 / M_PI}};
  const Pose& D = c.sim.w_T_desired;
  j["desired_centre"] = {D.w_c.x(), D.w_c.y(), D.w_c.z()};
  j["singular_kind"] = to_string(c.singular.kind);
  if (c.singular.kind == SingularLocus::Kind::Cylinder) {
    const Cylinder& cy = c.singular.cylinder;
    j["cylinder"] = {{"center", {cy.center.x(), cy.center.y(), cy.center.z()}},
                     {"axis", {cy.axis.x(), cy.axis.y(), cy.axis.z()}},
                     {"radius", cy.radius}};
  }
  for (const Vec3& k : c.singular.centres) j["singular_centres"].push_back({k.x(), k.y(), k.z()});
  for (const Vec3& k : c.shell_centres) j["shell_centres"].push_back({k.x(), k.y(), k.z()});
  j["distance_scale"] = c.distance_scale;
  for (const auto& p : c.sim.points) j["points"].push_back({p.x(), p.y(), p.z()});
  j["pose_check"]["controllers"] = c.pose_check.controllers;
  // Grid cells are listed under their grid (the per-controller figures draw the other controllers).
  for (const auto& nc : c.controllers)
    if (nc.grid < 0) j["controllers"].push_back({{"name", nc.name}, {"config", servo::controller_json(nc.config)}});
  if (!j.contains("controllers")) j["controllers"] = nlohmann::json::array();
  for (const auto& g : c.grids) {
    nlohmann::json jg = {{"name", g.name}, {"cells", g.cells}};
    for (const auto& a : g.axes) {
      nlohmann::json ja = {{"path", a.path}, {"kind", a.kind == AxisKind::Numeric ? "numeric" : "categorical"}};
      if (a.kind == AxisKind::Numeric) ja["values"] = a.numbers;
      else ja["values"] = a.labels;
      jg["axes"].push_back(ja);
    }
    for (long k = 0; k < g.cells; ++k) {
      const auto& nc = c.controllers[static_cast<std::size_t>(g.first + k)];
      jg["cell_controllers"].push_back({{"name", nc.name}, {"config", servo::controller_json(nc.config)}});
    }
    j["grids"].push_back(jg);
  }
  j["frontier"]["search"] = c.frontier.bisect ? "bisect" : "grid";
  if (c.frontier.bisect)
    j["frontier"].update({{"range", {c.frontier.lo, c.frontier.hi}},
                          {"scan", scan_values(c.frontier).size()}});
  for (const auto& sp : c.searches) j["searches"].push_back(search_json({sp}, {})[0]["spec"]);
  return j;
}

nlohmann::json aggregate_json(const Campaign& c, const std::vector<ControllerStats>& stats) {
  nlohmann::json j;
  j["count"] = c.count;
  j["seed"] = c.seed;
  j["bootstrap_resamples"] = c.bootstrap;
  j["note"] = "ci95: percentile bootstrap; p05 of the minima is the 95th percentile of closeness";
  for (const auto& s : stats) {
    j["controllers"].push_back({{"name", s.name},
                                {"runs", s.runs},
                                {"success_rate", est(s.success)},
                                {"avoidance_rate", est(s.avoidance)},
                                {"converged_rate", s.converged},
                                {"other_solution_rate", s.other_solution},
                                {"not_converged_rate", s.not_converged},
                                {"behind_camera_rate", s.behind_camera},
                                {"left_fov_rate", s.left_fov},
                                {"median_time_to_converge", s.median_time_to_converge},
                                {"peak_v_classical", {{"median", est(s.median_peak_v_classical)}, {"p95", est(s.p95_peak_v_classical)}}},
                                {"peak_v", {{"median", est(s.median_peak_v)}, {"p95", est(s.p95_peak_v)}}},
                                {"min_abs_distance", {{"median", est(s.median_min_distance)}, {"p05", est(s.p95_min_distance)}}},
                                {"min_sigma_min", {{"median", est(s.median_min_sigma)}, {"p05", est(s.p95_min_sigma)}}}});
  }
  return j;
}

nlohmann::json frontier_json(const std::vector<FrontierRow>& rows, const FrontierSpec& spec) {
  nlohmann::json j;
  j["axis"] = spec.axis;
  j["min_avoidance"] = spec.min_avoidance;
  j["min_success"] = spec.min_success;
  j["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json o = {{"grid", r.grid}, {"combination", r.combination}, {"found", r.found},
                        {"status", r.found ? "found" : "none in the grid"}, {"cell", r.cell},
                        {"success", r.success}, {"avoidance", r.avoidance}};
    o[r.found ? "smallest" : "best_cell_value"] = r.value;
    for (const auto& [k, v] : r.other) o["other_axes"][k] = v;
    j["rows"].push_back(o);
  }
  return j;
}

namespace {
nlohmann::json counts_json(const VerdictCounts& v) {
  return {{"consistent", v.consistent}, {"above", v.above}, {"below", v.below}, {"undefined", v.undefined}};
}
nlohmann::json probe_json(const ProbeRates& r) {
  return {{"cell", r.cell},
          {"runs", r.runs},
          {"success", est(r.success)},
          {"avoidance", est(r.avoidance)},
          {"median_min_distance", r.median_min_distance},
          {"worst_min_distance", r.worst_min_distance},
          {"median_peak_v_classical", r.median_peak_v_classical},
          {"max_peak_v_classical", r.max_peak_v_classical},
          {"clearance", r.clearance}};
}
}  // namespace

nlohmann::json bisect_json(const std::vector<BisectRow>& rows, const FrontierSpec& spec) {
  nlohmann::json j;
  j["axis"] = spec.axis;
  j["search"] = "bisect";
  j["range"] = {spec.lo, spec.hi};
  j["resolution_decades"] = spec.resolution_decades;
  j["min_avoidance"] = spec.min_avoidance;
  j["min_success"] = spec.min_success;
  j["interval"] = "Wilson 95 %";
  j["rows"] = nlohmann::json::array();
  for (const auto& row : rows) {
    const auto& b = row.result;
    nlohmann::json r = {{"grid", row.grid}, {"combination", row.combination}, {"status", to_string(b.status)},
                        {"evaluations", b.evaluations}, {"monotone", b.monotone()}, {"pass_monotone", b.pass_monotone},
                        {"avoidance_monotone", b.avoidance_monotone}, {"pattern", b.pattern}};
    r["other_axes"] = nlohmann::json::object();
    for (const auto& [k, v] : row.other) r["other_axes"][k] = v;
    r["below"] = b.below >= 0 ? nlohmann::json(b.probes[static_cast<std::size_t>(b.below)].value) : nlohmann::json(nullptr);
    r["above"] = b.above >= 0 ? nlohmann::json(b.probes[static_cast<std::size_t>(b.above)].value) : nlohmann::json(nullptr);
    r["upper_pass"] = b.upper_pass >= 0 ? nlohmann::json(b.probes[static_cast<std::size_t>(b.upper_pass)].value) : nlohmann::json(nullptr);
    r["upper_fail"] = b.upper_fail >= 0 ? nlohmann::json(b.probes[static_cast<std::size_t>(b.upper_fail)].value) : nlohmann::json(nullptr);
    r["probes"] = nlohmann::json::array();
    for (const auto& p : b.probes) {
      nlohmann::json pj = probe_json(p.rates);
      pj["value"] = p.value;
      pj["pass"] = p.pass;
      r["probes"].push_back(pj);
    }
    j["rows"].push_back(r);
  }
  return j;
}

nlohmann::json search_json(const std::vector<SearchSpec>& specs, const std::vector<SearchResult>& results) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto& s = specs[i];
    nlohmann::json sp;
    sp["name"] = s.name;
    for (const auto& d : s.space) sp["space"][d.path] = {{d.log ? "log" : "linear", {d.lo, d.hi}}};
    sp["constraints"] = nlohmann::json::array();
    for (const auto& k : s.constraints) sp["constraints"].push_back(k.text);
    sp["objective"] = s.objective;
    sp["subject_to"] = {{"success", s.min_success}, {"avoidance", s.min_avoidance}};
    sp["budget"] = s.budget;
    sp["seed"] = s.seed;
    sp["global"] = s.global;
    sp["local"] = s.local;
    sp["global_fraction"] = s.global_fraction;
    nlohmann::json j = {{"name", s.name}, {"spec", sp}};
    if (i < results.size()) {
      const auto& r = results[i];
      j["evaluations"] = r.trace.size();
      j["optimizer_calls"] = r.optimizer_calls;
      j["infeasible_calls"] = r.infeasible;
      j["global_status"] = r.global_status;
      j["local_status"] = r.local_status;
      j["best_meets_subject_to"] = r.best_meets;
      if (r.best >= 0) {
        const auto& e = r.trace[static_cast<std::size_t>(r.best)];
        nlohmann::json b = probe_json(e.rates);
        b["index"] = e.index;
        b["phase"] = e.phase;
        for (std::size_t k = 0; k < s.space.size(); ++k) b["values"][s.space[k].path] = e.values[k];
        b["surrogate"] = e.surrogate;
        j["best"] = b;
      } else {
        j["best"] = nullptr;
      }
    }
    a.push_back(j);
  }
  return a;
}

nlohmann::json to_json(const PoseCheckSummary& s) {
  nlohmann::json j;
  j["points"] = s.points;
  j["level"] = s.level;
  j["verdicts"] = counts_json(s.verdicts);
  j["verdicts_all"] = counts_json(s.verdicts_all);
  j["sentence"] = pose_check_sentence(s);
  j["criterion"] =
      "trace_ratio = tr(MSE)/tr(F^-1) over the n converged estimates near the true pose; trace_ratio_all over every "
      "sample but the other P3P solutions, a non-converged one with its last Gauss-Newton iterate. Interval of the "
      "true ratio: Satterthwaite-Welch scaled chi-square, nu = n (sum lambda)^2 / sum lambda^2 for the eigenvalues "
      "lambda of F^-1, [R nu / chi2_nu(1 - a/2), R nu / chi2_nu(a/2)] with a = 1 - level. Verdict: consistent with "
      "the bound when the interval contains 1, above the bound (the estimator is not efficient here) when it lies "
      "above 1, below the bound when below 1 (for an unbiased estimator: a bug, or the bias of keeping only "
      "converged estimates), undefined when no estimate or F singular. Estimates with |xi|^2 > 25 tr(F^-1) count "
      "as other P3P solutions (a tracker that jumped branch at the fold) and are in neither ratio.";
  j["verdict_words"] = nlohmann::json::object();
  for (CrbVerdict v : {CrbVerdict::Consistent, CrbVerdict::Above, CrbVerdict::Below, CrbVerdict::Undefined})
    j["verdict_words"][verdict_token(v)] = verdict_words(v);
  j["bands"] = nlohmann::json::array();
  for (const auto& b : s.bands) {
    nlohmann::json jb = {{"band", b.band}, {"points", b.points}, {"verdicts", counts_json(b.verdicts)},
                         {"verdicts_all", counts_json(b.verdicts_all)}};
    const std::pair<const char*, const std::optional<double>*> opt[] = {
        {"median_trace_ratio", &b.median_trace_ratio},         {"min_trace_ratio", &b.min_trace_ratio},
        {"max_trace_ratio", &b.max_trace_ratio},               {"median_trace_ratio_all", &b.median_trace_ratio_all},
        {"min_trace_ratio_all", &b.min_trace_ratio_all},       {"max_trace_ratio_all", &b.max_trace_ratio_all},
        {"median_converged_fraction", &b.median_converged_fraction},
        {"max_other_solution_fraction", &b.max_other_solution_fraction}};
    for (const auto& [key, value] : opt)
      if (*value) jb[key] = **value;
    j["bands"].push_back(jb);
  }
  return j;
}

nlohmann::json to_json(const CampaignSummary& s) {
  nlohmann::json j;
  j["runs"] = s.runs;
  j["starts"] = s.starts;
  j["controllers"] = s.controllers;
  j["steps"] = s.steps;
  j["cloud_points"] = s.cloud_points;
  for (const auto& st : s.per_controller)
    j["per_controller"][st.name] = {{"success_rate", st.success.value},
                                    {"success_ci95", {st.success.lo, st.success.hi}},
                                    {"avoidance_rate", st.avoidance.value},
                                    {"avoidance_ci95", {st.avoidance.lo, st.avoidance.hi}},
                                    {"other_solution_rate", st.other_solution},
                                    {"median_peak_v_classical", st.median_peak_v_classical.value},
                                    {"p95_peak_v_classical", st.p95_peak_v_classical.value}};
  if (s.grid_cells) {
    j["grid_cells"] = *s.grid_cells;
    j["frontier"] = frontier_json(s.frontier, s.frontier_spec);
  }
  if (!s.bisect.empty()) j["frontier"] = bisect_json(s.bisect, s.frontier_spec);
  if (!s.searches.empty()) j["searches"] = search_json(s.search_specs, s.searches);
  if (s.pose_check) j["pose_check"] = to_json(*s.pose_check);
  if (s.seconds) j["seconds"] = *s.seconds;
  return j;
}

}  // namespace vsing::validate
