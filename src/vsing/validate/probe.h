// A probe: one controller setting run on the campaign's paired starts as a campaign of its own (the same
// engine, blocks and fingerprint), cached under DIR/probes/<hash of the probe campaign>/ so that a frontier
// bisection or a parameter search that is run again (or resumed, or merged) reuses every probe it has.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsing/servo/controller.h"
#include "vsing/validate/aggregate.h"
#include "vsing/validate/engine.h"

namespace vsing::validate {

/// What a frontier or a search reads of one probe.
struct ProbeRates {
  std::string cell;            ///< the probe's controller name
  long runs = 0;
  Estimate success, avoidance;  ///< rates with their Wilson 95 % intervals
  double median_min_distance = 0, worst_min_distance = 0;          ///< of min |d| over runs (m)
  double median_peak_v_classical = 0, max_peak_v_classical = 0;    ///< of peak |v_classical| over runs
  /// Mean over runs of min(min |d| / radius, 1) for runs that never cross (0 for a crossing run): the smooth
  /// part of the search's surrogate (how far the avoiding runs stay away).
  double clearance = 0;
  bool reused = false;         ///< every block came from the cache
};

/// The rates of one controller's records (every record's controller is that controller).
ProbeRates probe_rates(const std::vector<RunRecord>& records, double radius, const std::string& cell);

struct ProbeOptions {
  int threads = 0;
  std::filesystem::path dir;  ///< the campaign's output directory (probes/ lives here); empty: in memory
  bool compute = true;        ///< false (merge): every probe's blocks must be cached already
};

/// The checks of DIR/probes before any output is touched: probes/, probes/<hash>/ and their blocks/ are
/// directories (not links: nothing is written outside -o), every entry of a probe's blocks/ a regular file.
void check_probe_dirs(const std::filesystem::path& dir);

/// The campaign `base` with `cfg` as its only controller (no grids, no pose check, no cloud).
Campaign probe_campaign(const Campaign& base, const servo::ControllerConfig& cfg);
/// Runs (or reloads) the probe; its directory is probes/<16 hex digits of FNV-1a of the probe campaign's
/// fingerprint (campaign_fingerprint: starts, settings, the controller named "probe")>/.
ProbeRates run_probe(const Campaign& base, const servo::ControllerConfig& cfg, const ProbeOptions& o);

}  // namespace vsing::validate
