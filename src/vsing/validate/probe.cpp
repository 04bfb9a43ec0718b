// Probes: one controller on the campaign's starts, cached.
#include "vsing/validate/probe.h"
#include "vsing/validate/campaign.h"

#include <algorithm>
#include <cstdio>


namespace vsing::validate {

ProbeRates probe_rates(const std::vector<RunRecord>& records, double radius, const std::string& cell) {
  ProbeRates p;
  p.cell = cell;
  p.runs = static_cast<long>(records.size());
  if (records.empty()) return p;
  long succ = 0, avoid = 0;
  std::vector<double> dmin, pvc;
  double clear = 0;
  for (const auto& r : records) {
    succ += r.outcome == Outcome::Desired;
    avoid += r.crossings == 0;
    dmin.push_back(r.min_abs_distance);
    pvc.push_back(r.peak_v_classical);
    if (r.crossings == 0) clear += std::min(1.0, std::max(0.0, r.min_abs_distance / radius));
  }
  p.success = wilson_interval(succ, p.runs);
  p.avoidance = wilson_interval(avoid, p.runs);
  p.median_min_distance = quantile(dmin, 0.5);
  p.worst_min_distance = *std::min_element(dmin.begin(), dmin.end());
  p.median_peak_v_classical = quantile(pvc, 0.5);
  p.max_peak_v_classical = *std::max_element(pvc.begin(), pvc.end());
  p.clearance = clear / static_cast<double>(p.runs);
  return p;
}

Campaign probe_campaign(const Campaign& base, const servo::ControllerConfig& cfg) {
  Campaign c = base;
  c.controllers = {{cfg.name, cfg, -1}};
  c.grids.clear();
  c.pose_check.enabled = false;
  c.cloud_stride = 0;
  return c;
}

namespace {
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}
}  // namespace

ProbeRates run_probe(const Campaign& base, const servo::ControllerConfig& cfg, const ProbeOptions& o) {
  const Campaign c = probe_campaign(base, cfg);
  EngineOptions eo;
  eo.threads = o.threads;
  eo.progress = false;
  eo.compute = o.compute;
  // The name is not part of the key (blocks hold the name: it is "probe" there), so two explorations that meet
  // at the same setting share the probe; the key is the probe campaign's fingerprint (starts, settings and the
  // controller), so a campaign with other settings in the same directory gets probes of its own.
  Campaign named = c;
  if (!o.dir.empty()) {
    named.controllers[0].name = "probe";
    named.controllers[0].config.name = "probe";
    char hex[32];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(campaign_fingerprint(named))));
    eo.state_dir = o.dir / "probes" / hex;
  }
  const EngineResult r = run_campaign(named, eo);
  ProbeRates p = probe_rates(r.records, base.cylinder.radius, cfg.name);
  p.reused = r.computed_blocks == 0;
  return p;
}

}  // namespace vsing::validate
