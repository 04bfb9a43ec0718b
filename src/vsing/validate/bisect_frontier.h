// The frontier found, not read off a grid (`frontier: {search: bisect, ...}`): per combination of a grid's
// other axes, the axis (e.g. w_F) is probed on a log scale over [lo, hi], a scan first (one probe per decade by
// default) and then bisection between the lowest passing probe and the failing probe below it, until the
// transition is bracketed within resolution_decades. Every probe is a campaign cell on the same paired starts
// (probe.h: cached, resumable; shards split the combinations). When the rates fail again above the lowest
// passing probes (success lost at large w_F), that upper transition is bisected too.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "vsing/validate/probe.h"

namespace vsing::validate {

struct FrontierSpec;  // grid.h

struct BisectProbe {
  double value = 0;
  ProbeRates rates;
  bool pass = false;  ///< avoidance >= min_avoidance and success >= min_success
};

enum class BisectStatus {
  Bracketed,    ///< a failing probe at `below`, the lowest passing one at `above`, within the resolution
  AtLowerEnd,   ///< the range's lower end already passes (the frontier is at or below lo)
  NoneInRange,  ///< no probe passes; `above` is the best probe (highest min(avoidance, success))
};
std::string to_string(BisectStatus s);

struct BisectResult {
  BisectStatus status = BisectStatus::NoneInRange;
  std::vector<BisectProbe> probes;  ///< sorted by value (each value once)
  int below = -1, above = -1;       ///< indices into probes (below = -1 unless Bracketed)
  /// When probes above the lowest passing run fail again (e.g. success lost at large w_F), the upper end of
  /// that passing run, bisected to the same resolution: the last passing probe and the failing one above it.
  int upper_pass = -1, upper_fail = -1;
  std::string pattern;              ///< 'P' / 'F' per probe, by value
  bool pass_monotone = true;        ///< pattern is F...FP...P
  bool avoidance_monotone = true;   ///< avoidance never falls as the value grows
  bool monotone() const { return pass_monotone && avoidance_monotone; }
  int evaluations = 0;              ///< probes evaluated (= probes.size())
};

/// The search on one axis; `rates(value)` evaluates a probe (any pure function: the tests give synthetic ones).
BisectResult bisect_axis(const std::function<ProbeRates(double)>& rates, const FrontierSpec& spec);

/// The scan's values: `spec.scan` (0: ceil(decades) + 1, at least 2) log-spaced values over [lo, hi], ends exact.
std::vector<double> scan_values(const FrontierSpec& spec);

struct BisectRow {
  std::string grid, combination;  ///< combination: the categorical values joined by '/' ("all" when none)
  std::vector<std::pair<std::string, std::string>> other;  ///< the other numeric axes' values of the combination
  BisectResult result;
};

/// Per grid of the campaign, per combination of its axes other than spec.axis (row-major order), the bisection
/// with probes run by run_probe. With shards > 1 only the combinations k with k % shards == shard are computed
/// (the others are left out of the result); a merge (o.compute = false) replays every bisection from the cache.
std::vector<BisectRow> bisect_frontiers(const Campaign& c, const ProbeOptions& o, int shard = 0, int shards = 1);

/// frontier.csv / frontier.md of a bisection (the JSON: outputs_json.h).
std::string bisect_csv(const std::vector<BisectRow>& rows, const FrontierSpec& spec);
std::string bisect_markdown(const std::vector<BisectRow>& rows, const FrontierSpec& spec);

}  // namespace vsing::validate
