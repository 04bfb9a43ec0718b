// The aggregate table of a campaign: per controller, success and avoidance rates and the median and 95th
// percentile of the peaks and minima, each with a seeded percentile-bootstrap 95 % confidence interval.
#pragma once

#include <string>
#include <vector>

#include "vsing/validate/engine.h"

namespace vsing::validate {

/// A statistic and its bootstrap 95 % interval (lo = hi = value when there are no resamples).
struct Estimate {
  double value = 0, lo = 0, hi = 0;
};

/// The texts of a rate in the Markdown tables (frontier.md, search.md, grid tables): "12.5%" (the fraction
/// × 100, 3 significant digits), "96% [90.2%, 98.4%]" (with its 95 % interval), and a number to 4 significant
/// digits ("%.4g").
std::string percent_text(double fraction);
std::string rate_ci_text(const Estimate& e);
std::string number_text4(double v);

struct ControllerStats {
  std::string name;
  long runs = 0;
  Estimate success;        ///< fraction converged to the desired pose
  Estimate avoidance;      ///< fraction with no cylinder crossing
  double converged = 0, other_solution = 0, not_converged = 0, behind_camera = 0, left_fov = 0;
  Estimate other_solution_ci;  ///< other_solution with its interval
  Estimate not_converged_ci;   ///< not converged or a point behind the camera, with its interval
  Estimate median_peak_v_classical, p95_peak_v_classical, median_peak_v, p95_peak_v;
  Estimate median_min_distance, p95_min_distance, median_min_sigma, p95_min_sigma;
  double median_time_to_converge = -1;  ///< over converged runs (-1: none)
};

/// Wilson score interval of a binomial rate k / n (z = 1.96: 95 %); value = k / n. n = 0: all zero. Used for
/// the rates of frontier probes and search evaluations, where a rate at 0 or 1 still gets a width.
Estimate wilson_interval(long k, long n, double z = 1.959963984540054);

/// Linear-interpolation quantile (type 7) of `v` (sorted or not), q in [0, 1]. Precondition: v non-empty.
double quantile(std::vector<double> v, double q);

/// Per controller, in campaign order; `bootstrap` resamples drawn from (seed, hash of the controller's name)
/// counters, so a controller's intervals do not depend on its position (grid cells in any order agree).
/// Controllers are aggregated in parallel (`threads`, 0: all cores); the result does not depend on it.
std::vector<ControllerStats> aggregate(const Campaign& c, const std::vector<RunRecord>& records, int threads = 0);

std::string aggregate_markdown(const std::vector<ControllerStats>& stats);

}  // namespace vsing::validate
