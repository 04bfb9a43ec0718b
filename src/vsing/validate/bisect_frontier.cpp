// Frontier bisection on a log scale, per combination of a grid's other axes.
#include "vsing/validate/bisect_frontier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "vsing/io/csv.h"
#include "vsing/validate/campaign.h"

namespace vsing::validate {

std::string to_string(BisectStatus s) {
  switch (s) {
    case BisectStatus::Bracketed: return "bracketed";
    case BisectStatus::AtLowerEnd: return "at_lower_end";
    case BisectStatus::NoneInRange: return "none_in_range";
  }
  return "?";
}

std::vector<double> scan_values(const FrontierSpec& spec) {
  const double decades = std::log10(spec.hi / spec.lo);
  const int n = spec.scan > 0 ? spec.scan : std::max(2, static_cast<int>(std::ceil(decades - 1e-9)) + 1);
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    if (i == 0) v.push_back(spec.lo);
    else if (i == n - 1) v.push_back(spec.hi);
    else v.push_back(spec.lo * std::pow(10.0, decades * i / (n - 1)));
  }
  return v;
}

BisectResult bisect_axis(const std::function<ProbeRates(double)>& rates, const FrontierSpec& spec) {
  BisectResult res;
  auto passes = [&](const ProbeRates& r) {
    return r.avoidance.value >= spec.min_avoidance && r.success.value >= spec.min_success;
  };
  auto probe = [&](double x) {
    for (const auto& p : res.probes)
      if (p.value == x) return;
    BisectProbe p;
    p.value = x;
    p.rates = rates(x);
    p.pass = passes(p.rates);
    res.probes.push_back(p);
    std::sort(res.probes.begin(), res.probes.end(), [](const BisectProbe& a, const BisectProbe& b) { return a.value < b.value; });
  };
  for (double x : scan_values(spec)) probe(x);
  auto first_pass = [&] {
    for (std::size_t i = 0; i < res.probes.size(); ++i)
      if (res.probes[i].pass) return static_cast<int>(i);
    return -1;
  };
  int k = first_pass();
  if (k > 0) {
    // Bisect between the failing probe below the lowest passing one and that one (log midpoints).
    double a = res.probes[static_cast<std::size_t>(k - 1)].value, b = res.probes[static_cast<std::size_t>(k)].value;
    while (std::log10(b / a) > spec.resolution_decades * (1 + 1e-12)) {
      const double m = std::sqrt(a) * std::sqrt(b);  // no overflow for large values
      if (!(m > a && m < b)) break;                  // no double strictly between: the bracket is as fine as it gets
      probe(m);
      const auto it = std::find_if(res.probes.begin(), res.probes.end(), [m](const BisectProbe& p) { return p.value == m; });
      if (it->pass) b = m;
      else a = m;
    }
    k = first_pass();
  }
  // The upper end of the lowest passing run, when a probe above it fails again.
  auto upper = [&]() -> int {
    if (k < 0) return -1;
    for (std::size_t i = static_cast<std::size_t>(k); i < res.probes.size(); ++i)
      if (!res.probes[i].pass) return static_cast<int>(i);
    return -1;
  };
  if (int j = upper(); j > 0) {
    double a = res.probes[static_cast<std::size_t>(j - 1)].value, b = res.probes[static_cast<std::size_t>(j)].value;
    while (std::log10(b / a) > spec.resolution_decades * (1 + 1e-12)) {
      const double m = std::sqrt(a) * std::sqrt(b);
      if (!(m > a && m < b)) break;
      probe(m);
      const auto it = std::find_if(res.probes.begin(), res.probes.end(), [m](const BisectProbe& p) { return p.value == m; });
      if (it->pass) a = m;
      else b = m;
    }
    k = first_pass();
    j = upper();
    res.upper_fail = j;
    res.upper_pass = j - 1;
  }
  // The bracket from the final probes (the lowest passing probe and its lower neighbour).
  if (k < 0) {
    res.status = BisectStatus::NoneInRange;
    double best = -1;
    for (std::size_t i = 0; i < res.probes.size(); ++i) {
      const auto& r = res.probes[i].rates;
      const double sc = std::min(r.avoidance.value, r.success.value);
      if (sc > best) {  // ties: the lowest value
        best = sc;
        res.above = static_cast<int>(i);
      }
    }
  } else if (k == 0) {
    res.status = BisectStatus::AtLowerEnd;
    res.above = 0;
  } else {
    res.status = BisectStatus::Bracketed;
    res.below = k - 1;
    res.above = k;
  }
  bool seen_pass = false;
  for (std::size_t i = 0; i < res.probes.size(); ++i) {
    const auto& p = res.probes[i];
    res.pattern += p.pass ? 'P' : 'F';
    if (seen_pass && !p.pass) res.pass_monotone = false;
    seen_pass = seen_pass || p.pass;
    if (i > 0 && p.rates.avoidance.value < res.probes[i - 1].rates.avoidance.value) res.avoidance_monotone = false;
  }
  res.evaluations = static_cast<int>(res.probes.size());
  return res;
}

namespace {
std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}
}  // namespace

std::vector<BisectRow> bisect_frontiers(const Campaign& c, const ProbeOptions& o, int shard, int shards) {
  std::vector<BisectRow> out;
  if (!c.frontier.bisect) return out;
  if (!c.make_controller) throw Error("bisect_frontiers: the campaign was not parsed from a scenario (no controller parser)");
  long combo = 0;
  for (const auto& g : c.grids) {
    // The other axes, and their combinations in row-major order.
    std::vector<GridAxis> others;
    for (const auto& a : g.axes)
      if (a.path != c.frontier.axis) others.push_back(a);
    long n = 1;
    for (const auto& a : others) n *= a.size();
    for (long k = 0; k < n; ++k, ++combo) {
      std::vector<int> idx(others.size());
      long r = k;
      for (std::size_t a = others.size(); a-- > 0;) {
        idx[a] = static_cast<int>(r % others[a].size());
        r /= others[a].size();
      }
      if (combo % shards != shard) continue;
      BisectRow row;
      row.grid = g.name;
      std::vector<std::string> cats;
      for (std::size_t a = 0; a < others.size(); ++a) {
        const auto i = static_cast<std::size_t>(idx[a]);
        if (others[a].kind == AxisKind::Categorical) cats.push_back(others[a].labels[i]);
        else if (others[a].size() > 1) row.other.emplace_back(others[a].path, others[a].labels[i]);
      }
      row.combination = cats.empty() ? "all" : join(cats, "/");
      const std::string base_name = cell_name(g.name, others, idx);
      auto rates = [&](double x) {
        std::vector<GridAxis> axes = others;
        GridAxis ax;
        ax.path = c.frontier.axis;
        ax.numbers = {x};
        ax.labels = {format_double(x)};
        axes.push_back(ax);
        std::vector<int> id = idx;
        id.push_back(0);
        servo::ControllerConfig cfg = c.make_controller(cell_controller_section(*g.base, axes, id));
        cfg.name = base_name + (base_name.find(':') == std::string::npos ? ":" : "/") + c.frontier.axis + "=" + number_text4(x);
        cfg.check();
        return run_probe(c, cfg, o);
      };
      row.result = bisect_axis(rates, c.frontier);
      out.push_back(std::move(row));
    }
  }
  return out;
}

namespace {
const char* status_text(BisectStatus s) {
  switch (s) {
    case BisectStatus::Bracketed: return "bracketed";
    case BisectStatus::AtLowerEnd: return "passes at the range's lower end";
    case BisectStatus::NoneInRange: return "none in the range";
  }
  return "?";
}
std::string others_text(const BisectRow& r) {
  std::vector<std::string> p;
  for (const auto& [k, v] : r.other) p.push_back(k + "=" + v);
  return join(p, " ");
}
}  // namespace

std::string bisect_csv(const std::vector<BisectRow>& rows, const FrontierSpec& spec) {
  std::ostringstream os;
  os << "grid,combination,other_axes,status,below,above,probes,monotone,pattern,below_success,below_success_lo,"
        "below_success_hi,below_avoidance,below_avoidance_lo,below_avoidance_hi,above_success,above_success_lo,"
        "above_success_hi,above_avoidance,above_avoidance_lo,above_avoidance_hi,above_median_min_distance,"
        "above_median_peak_v_classical,above_cell,upper_pass,upper_fail,upper_fail_success,upper_fail_avoidance\n";
  (void)spec;
  auto d = [](double v) { return format_double(v); };
  auto rates = [&](std::ostream& s, const BisectProbe* p) {
    if (!p) {
      s << ",,,,,";
      return;
    }
    const auto& r = p->rates;
    s << d(r.success.value) << ',' << d(r.success.lo) << ',' << d(r.success.hi) << ',' << d(r.avoidance.value) << ','
      << d(r.avoidance.lo) << ',' << d(r.avoidance.hi);
  };
  for (const auto& row : rows) {
    const auto& b = row.result;
    const BisectProbe* lo = b.below >= 0 ? &b.probes[static_cast<std::size_t>(b.below)] : nullptr;
    const BisectProbe* hi = b.above >= 0 ? &b.probes[static_cast<std::size_t>(b.above)] : nullptr;
    os << row.grid << ',' << row.combination << ',' << others_text(row) << ',' << to_string(b.status) << ','
       << (lo ? d(lo->value) : "") << ',' << (hi ? d(hi->value) : "") << ',' << b.evaluations << ','
       << int(b.monotone()) << ',' << b.pattern << ',';
    rates(os, lo);
    os << ',';
    rates(os, hi);
    os << ',' << (hi ? d(hi->rates.median_min_distance) : "") << ',' << (hi ? d(hi->rates.median_peak_v_classical) : "")
       << ',' << (hi ? hi->rates.cell : "");
    const BisectProbe* up = b.upper_pass >= 0 ? &b.probes[static_cast<std::size_t>(b.upper_pass)] : nullptr;
    const BisectProbe* uf = b.upper_fail >= 0 ? &b.probes[static_cast<std::size_t>(b.upper_fail)] : nullptr;
    os << ',' << (up ? d(up->value) : "") << ',' << (uf ? d(uf->value) : "") << ','
       << (uf ? d(uf->rates.success.value) : "") << ',' << (uf ? d(uf->rates.avoidance.value) : "") << "\n";
  }
  return os.str();
}

std::string bisect_markdown(const std::vector<BisectRow>& rows, const FrontierSpec& spec) {
  std::ostringstream os;
  os << "Bisection of " << spec.axis << " on a log scale over [" << number_text4(spec.lo) << ", " << number_text4(spec.hi)
     << "] to " << number_text4(spec.resolution_decades) << " decade: the transition to avoidance >= " << percent_text(spec.min_avoidance)
     << " and success >= " << percent_text(spec.min_success) << ". Rates with Wilson 95 % intervals.\n\n";
  os << "| grid | combination | status | bracket (fails, passes) | rates below (success, avoidance) | rates above "
        "(success, avoidance) | fails again above (passes, fails) | probes | monotone |\n|---|---|---|---|---|---|---|---:|---|\n";
  std::vector<const BisectRow*> odd;
  for (const auto& row : rows) {
    const auto& b = row.result;
    const BisectProbe* lo = b.below >= 0 ? &b.probes[static_cast<std::size_t>(b.below)] : nullptr;
    const BisectProbe* hi = b.above >= 0 ? &b.probes[static_cast<std::size_t>(b.above)] : nullptr;
    std::string bracket;
    if (b.status == BisectStatus::Bracketed) bracket = "(" + number_text4(lo->value) + ", " + number_text4(hi->value) + "]";
    else if (b.status == BisectStatus::AtLowerEnd) bracket = "<= " + number_text4(hi->value);
    else bracket = "none (best probe " + number_text4(hi->value) + ")";
    const std::string o = others_text(row);
    os << "| " << row.grid << " | " << row.combination << (o.empty() ? "" : " " + o) << " | " << status_text(b.status)
       << " | " << bracket << " | "
       << (lo ? rate_ci_text(lo->rates.success) + ", " + rate_ci_text(lo->rates.avoidance) : "") << " | "
       << (hi ? rate_ci_text(hi->rates.success) + ", " + rate_ci_text(hi->rates.avoidance) : "") << " | "
       << (b.upper_fail >= 0 ? "[" + number_text4(b.probes[static_cast<std::size_t>(b.upper_pass)].value) + ", " +
                                   number_text4(b.probes[static_cast<std::size_t>(b.upper_fail)].value) + ") at " +
                                   percent_text(b.probes[static_cast<std::size_t>(b.upper_fail)].rates.success.value) + " success, " +
                                   percent_text(b.probes[static_cast<std::size_t>(b.upper_fail)].rates.avoidance.value) + " avoidance"
                             : std::string("—"))
       << " | " << b.evaluations << " | "
       << (b.monotone() ? "yes" : "no (" + b.pattern + ")") << " |\n";
    if (!b.monotone()) odd.push_back(&row);
  }
  if (!odd.empty()) {
    os << "\nNot monotone in " << spec.axis << " (pass pattern by value, P = passes; or the avoidance rate falls as "
       << spec.axis << " grows): every probe\n";
    for (const BisectRow* r : odd) {
      const std::string o = others_text(*r);
      os << "\n- " << r->grid << " " << r->combination << (o.empty() ? "" : " " + o) << ":";
      for (const auto& p : r->result.probes)
        os << " " << number_text4(p.value) << " (" << percent_text(p.rates.success.value) << ", " << percent_text(p.rates.avoidance.value) << ", "
           << (p.pass ? "P" : "F") << ");";
      os << "\n";
    }
  }
  return os.str();
}

}  // namespace vsing::validate
