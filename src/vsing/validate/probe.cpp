// Probes: one controller on the campaign's starts, cached.
#include "vsing/validate/probe.h"
#include "vsing/validate/campaign.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/checksum.h"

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

void check_probe_dirs(const std::filesystem::path& dir) {
  const std::filesystem::path probes = dir / "probes";
  check_output_subdir(probes);
  std::error_code ec;
  if (!std::filesystem::is_directory(std::filesystem::symlink_status(probes, ec))) return;
  for (const auto& e : std::filesystem::directory_iterator(probes, ec)) {
    check_output_subdir(e.path());
    check_output_subdir(e.path() / "blocks");
    std::error_code ec2;
    if (std::filesystem::is_directory(std::filesystem::symlink_status(e.path() / "blocks", ec2)))
      for (const auto& f : std::filesystem::directory_iterator(e.path() / "blocks", ec2)) {
        const auto st = std::filesystem::symlink_status(f.path(), ec2);
        if (!std::filesystem::is_regular_file(st))
          throw Error(f.path().string() + ": is not a regular file, expected a probe block vsing wrote (remove it)");
      }
  }
}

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
    // probes/ and probes/<hash>/ are vsing's own: a link there would put (and leave) blocks outside -o.
    ensure_writable_subdir(o.dir / "probes");
    eo.state_dir = o.dir / "probes" / hex64(fnv1a64(campaign_fingerprint(named)));
    ensure_writable_subdir(eo.state_dir);
  }
  const EngineResult r = run_campaign(named, eo);
  ProbeRates p = probe_rates(r.records, base.distance_scale, cfg.name);
  p.reused = r.computed_blocks == 0;
  return p;
}

}  // namespace vsing::validate
