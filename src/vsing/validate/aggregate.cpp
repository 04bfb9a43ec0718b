// Aggregate statistics with a seeded bootstrap.
#include "vsing/validate/aggregate.h"
#include "vsing/validate/campaign.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace vsing::validate {

namespace {
double quantile_sorted(const std::vector<double>& v, double q) {
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}
}  // namespace

Estimate wilson_interval(long k, long n, double z) {
  Estimate e;
  if (n <= 0) return e;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / denom;
  e.value = p;
  e.lo = k <= 0 ? 0.0 : std::max(0.0, centre - half);  // exact ends (centre - half rounds to ~1e-18 at k = 0)
  e.hi = k >= n ? 1.0 : std::min(1.0, centre + half);
  return e;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return quantile_sorted(v, q);
}

namespace {
using Stat = std::function<double(const std::vector<double>&)>;

// Percentile bootstrap: resample indices with counter-based draws (seed, stream, b, k). The statistics
// take a sorted sample: x is sorted once and each resample is rebuilt sorted from its index counts (O(n)).
Estimate bootstrap(std::vector<double> x, const Stat& stat, int resamples, std::uint64_t seed, std::uint64_t stream) {
  Estimate e;
  if (x.empty()) return e;
  std::sort(x.begin(), x.end());
  e.value = e.lo = e.hi = stat(x);
  if (resamples <= 0) return e;
  std::vector<double> reps(static_cast<std::size_t>(resamples)), y;
  y.reserve(x.size());
  std::vector<std::uint32_t> counts(x.size());
  for (int b = 0; b < resamples; ++b) {
    std::fill(counts.begin(), counts.end(), 0u);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double u = uniform01(seed, stream, static_cast<std::uint64_t>(b), k);
      ++counts[std::min(x.size() - 1, static_cast<std::size_t>(u * static_cast<double>(x.size())))];
    }
    y.clear();
    for (std::size_t k = 0; k < x.size(); ++k) y.insert(y.end(), counts[k], x[k]);
    reps[static_cast<std::size_t>(b)] = stat(y);
  }
  e.lo = quantile(reps, 0.025);
  e.hi = quantile(reps, 0.975);
  return e;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}


std::string fmt(double v, int prec = 3) {
  std::ostringstream os;
  os.precision(prec);
  os << v;
  return os.str();
}
std::string fmt_est(const Estimate& e, bool percent = false) {
  if (percent) return fmt(100 * e.value, 3) + "% [" + fmt(100 * e.lo, 3) + ", " + fmt(100 * e.hi, 3) + "]";
  return fmt(e.value) + " [" + fmt(e.lo) + ", " + fmt(e.hi) + "]";
}

std::uint64_t name_hash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}
}  // namespace

std::vector<ControllerStats> aggregate(const Campaign& c, const std::vector<RunRecord>& records, int threads) {
  std::vector<ControllerStats> out(c.controllers.size());
  // Records of each controller, in record order.
  std::vector<std::vector<const RunRecord*>> by(c.controllers.size());
  for (const auto& r : records)
    if (r.controller >= 0 && r.controller < static_cast<int>(by.size())) by[static_cast<std::size_t>(r.controller)].push_back(&r);
  const Stat med = [](const std::vector<double>& v) { return quantile_sorted(v, 0.5); };
  const Stat p95 = [](const std::vector<double>& v) { return quantile_sorted(v, 0.95); };
  const Stat avg = [](const std::vector<double>& v) { return mean(v); };
  auto one = [&](std::size_t k) {
    ControllerStats s;
    s.name = c.controllers[k].name;
    std::vector<double> succ, avoid, other, notconv, pvc, pv, dmin, smin, tconv;
    for (const RunRecord* rp : by[k]) {
      const RunRecord& r = *rp;
      ++s.runs;
      other.push_back(r.outcome == Outcome::OtherSolution);
      notconv.push_back(r.outcome == Outcome::NotConverged || r.outcome == Outcome::BehindCamera);
      succ.push_back(r.outcome == Outcome::Desired);
      avoid.push_back(r.crossings == 0);
      s.converged += r.converged;
      s.other_solution += r.outcome == Outcome::OtherSolution;
      s.not_converged += r.outcome == Outcome::NotConverged;
      s.behind_camera += r.outcome == Outcome::BehindCamera;
      s.left_fov += r.fov_exits > 0;
      pvc.push_back(r.peak_v_classical);
      pv.push_back(r.peak_v);
      dmin.push_back(r.min_abs_distance);
      smin.push_back(r.min_sigma_min);
      if (r.converged) tconv.push_back(r.convergence_time);
    }
    if (s.runs > 0) {
      const double n = static_cast<double>(s.runs);
      s.converged /= n;
      s.other_solution /= n;
      s.not_converged /= n;
      s.behind_camera /= n;
      s.left_fov /= n;
      const std::uint64_t base = name_hash(s.name);
      const int B = c.bootstrap;
      s.success = bootstrap(succ, avg, B, c.seed, base + 1);
      s.avoidance = bootstrap(avoid, avg, B, c.seed, base + 2);
      s.median_peak_v_classical = bootstrap(pvc, med, B, c.seed, base + 3);
      s.p95_peak_v_classical = bootstrap(pvc, p95, B, c.seed, base + 4);
      s.median_peak_v = bootstrap(pv, med, B, c.seed, base + 5);
      s.p95_peak_v = bootstrap(pv, p95, B, c.seed, base + 6);
      // Minima: the 95th percentile of "how close" is the 5th percentile of the minimum distance.
      s.median_min_distance = bootstrap(dmin, med, B, c.seed, base + 7);
      s.p95_min_distance = bootstrap(dmin, [](const std::vector<double>& v) { return quantile_sorted(v, 0.05); }, B, c.seed, base + 8);
      s.median_min_sigma = bootstrap(smin, med, B, c.seed, base + 9);
      s.p95_min_sigma = bootstrap(smin, [](const std::vector<double>& v) { return quantile_sorted(v, 0.05); }, B, c.seed, base + 10);
      s.other_solution_ci = bootstrap(other, avg, B, c.seed, base + 11);
      s.not_converged_ci = bootstrap(notconv, avg, B, c.seed, base + 12);
      if (!tconv.empty()) s.median_time_to_converge = quantile(tconv, 0.5);
    }
    out[k] = s;
  };
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), c.controllers.size(), [&](std::size_t k) { one(k); });
  });
  return out;
}

std::string aggregate_markdown(const std::vector<ControllerStats>& stats) {
  std::ostringstream os;
  os << "| controller | runs | success (desired pose) | avoidance (no crossing; n >= 4: no near miss) | other solution (converged elsewhere) | not converged | "
        "median peak v_classical | p95 peak v_classical | median peak v | p95 peak v | median min d | p05 min d | "
        "median min sigma | p05 min sigma |\n";
  os << "|---|---:|---|---|---:|---:|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : stats) {
    os << "| " << s.name << " | " << s.runs << " | " << fmt_est(s.success, true) << " | " << fmt_est(s.avoidance, true)
       << " | " << fmt(100 * s.other_solution) << "% | " << fmt(100 * (s.not_converged + s.behind_camera)) << "% | "
       << fmt_est(s.median_peak_v_classical) << " | " << fmt_est(s.p95_peak_v_classical) << " | "
       << fmt_est(s.median_peak_v) << " | " << fmt_est(s.p95_peak_v) << " | " << fmt_est(s.median_min_distance)
       << " | " << fmt_est(s.p95_min_distance) << " | " << fmt_est(s.median_min_sigma) << " | "
       << fmt_est(s.p95_min_sigma) << " |\n";
  }
  os << "\nBrackets: percentile-bootstrap 95 % confidence intervals (seeded). p05 of a minimum = the 95th percentile "
        "of how close the runs came.\n";
  return os.str();
}

std::string percent_text(double fraction) {
  char b[64];
  std::snprintf(b, sizeof b, "%.3g%%", 100 * fraction);
  return b;
}

std::string rate_ci_text(const Estimate& e) {
  return percent_text(e.value) + " [" + percent_text(e.lo) + ", " + percent_text(e.hi) + "]";
}

std::string number_text4(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace vsing::validate
