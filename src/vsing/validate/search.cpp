// Parameter searches with NLopt on the campaign's starts.
#include "vsing/validate/search.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "vsing/io/csv.h"
#include "vsing/validate/campaign.h"

namespace vsing::validate {

namespace {

constexpr double kStrictMargin = 1e-6;  // strict inequalities hold by 1e-6 (decades, or absolute on a linear side)


// The side's value at the space's parameters.
double side_value(const SearchSpec& s, const std::string& key, double fixed, const std::vector<double>& values) {
  if (key.empty()) return fixed;
  for (std::size_t i = 0; i < s.space.size(); ++i)
    if (s.space[i].path == key) return values[i];
  return fixed;
}

// fc <= 0 when the constraint holds: log10(small) - log10(large) (+ margin when strict) when both sides are
// positive (linear in the log coordinates), else small - large (+ margin).
double constraint_value(const SearchSpec& s, const SearchConstraint& k, const std::vector<double>& values) {
  double a = side_value(s, k.lhs, k.lhs_value, values), b = side_value(s, k.rhs, k.rhs_value, values);
  if (!k.greater) std::swap(a, b);  // now: a > b (or a >= b) is asked for
  const double m = k.strict ? kStrictMargin : 0.0;
  if (a > 0 && b > 0) return std::log10(b) - std::log10(a) + m;
  return b - a + m;
}

std::vector<double> to_values(const SearchSpec& s, const double* x) {
  std::vector<double> v(s.space.size());
  for (std::size_t i = 0; i < s.space.size(); ++i) {
    v[i] = s.space[i].log ? std::pow(10.0, x[i]) : x[i];
    v[i] = std::min(s.space[i].hi, std::max(s.space[i].lo, v[i]));  // 10^(log10 hi) may round above hi
  }
  return v;
}

struct Run {
  const SearchSpec* spec;
  const std::function<ProbeRates(const std::vector<double>&)>* eval;
  SearchResult* res;
  std::map<std::vector<double>, int> seen;
  int budget_end = 0;  // stop the phase when the trace reaches this many evaluations
  std::string phase;
  nlopt_opt opt = nullptr;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  Run& r = *static_cast<Run*>(data);
  const SearchSpec& s = *r.spec;
  ++r.res->optimizer_calls;
  std::vector<double> values = to_values(s, x);
  (void)n;
  double viol = 0;
  for (const auto& k : s.constraints) viol += std::max(0.0, constraint_value(s, k, values));
  if (viol > 0) {
    ++r.res->infeasible;
    return 10.0 + 10.0 * viol;  // never run: worse than any surrogate (which is >= -10)
  }
  const auto it = r.seen.find(values);
  if (it != r.seen.end()) return -r.res->trace[static_cast<std::size_t>(it->second)].surrogate;
  if (static_cast<int>(r.res->trace.size()) >= r.budget_end) {
    nlopt_force_stop(r.opt);
    return 10.0;
  }
  SearchEval e;
  e.index = static_cast<int>(r.res->trace.size());
  e.phase = r.phase;
  e.values = values;
  e.rates = (*r.eval)(values);
  e.surrogate = search_surrogate(s, e.rates);
  e.meets = e.rates.success.value >= s.min_success && e.rates.avoidance.value >= s.min_avoidance;
  r.seen[values] = e.index;
  r.res->trace.push_back(e);
  if (static_cast<int>(r.res->trace.size()) >= r.budget_end) nlopt_force_stop(r.opt);
  return -e.surrogate;
}

struct ConstraintData {
  const SearchSpec* spec;
  const SearchConstraint* k;
};
double constraint_cb(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;
  const auto& d = *static_cast<ConstraintData*>(data);
  return constraint_value(*d.spec, *d.k, to_values(*d.spec, x));
}

std::string result_text(nlopt_result r) {
  const char* s = nlopt_result_to_string(r);
  return s ? s : std::to_string(static_cast<int>(r));
}

nlopt_algorithm algorithm(const std::string& name) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(a) < 0) throw Error("unknown NLopt algorithm '" + name + "'");
  return a;
}

bool takes_constraints(nlopt_algorithm a) { return a == NLOPT_LN_COBYLA || a == NLOPT_GN_ISRES; }

// Returns the index of the better evaluation for the report.
bool better(const SearchSpec& s, const SearchEval& a, const SearchEval& b) {
  if (a.meets != b.meets) return a.meets;
  if (!a.meets) return a.surrogate > b.surrogate;
  const bool av = s.objective == "avoidance";
  const double oa = av ? a.rates.avoidance.value : a.rates.success.value, ob = av ? b.rates.avoidance.value : b.rates.success.value;
  if (oa != ob) return oa > ob;
  const double pa = av ? a.rates.success.value : a.rates.avoidance.value, pb = av ? b.rates.success.value : b.rates.avoidance.value;
  if (pa != pb) return pa > pb;
  return a.surrogate > b.surrogate;
}
}  // namespace

double search_surrogate(const SearchSpec& s, const ProbeRates& r) {
  const double obj = s.objective == "avoidance" ? r.avoidance.value : r.success.value;
  return obj + 0.1 * r.clearance - 5.0 * std::max(0.0, s.min_success - r.success.value) -
         5.0 * std::max(0.0, s.min_avoidance - r.avoidance.value);
}

bool search_feasible(const SearchSpec& s, const std::vector<double>& values) {
  for (const auto& k : s.constraints) {
    double a = side_value(s, k.lhs, k.lhs_value, values), b = side_value(s, k.rhs, k.rhs_value, values);
    if (!k.greater) std::swap(a, b);
    if (k.strict ? !(a > b) : !(a >= b)) return false;
  }
  return true;
}

SearchResult run_search(const SearchSpec& s, const std::function<ProbeRates(const std::vector<double>&)>& eval) {
  SearchResult res;
  res.name = s.name;
  const unsigned n = static_cast<unsigned>(s.space.size());
  std::vector<double> lb(n), ub(n), x(n);
  for (unsigned i = 0; i < n; ++i) {
    lb[i] = s.space[i].log ? std::log10(s.space[i].lo) : s.space[i].lo;
    ub[i] = s.space[i].log ? std::log10(s.space[i].hi) : s.space[i].hi;
    x[i] = 0.5 * (lb[i] + ub[i]);
  }
  Run run;
  run.spec = &s;
  run.eval = &eval;
  run.res = &res;
  std::vector<ConstraintData> cdata;
  for (const auto& k : s.constraints) cdata.push_back({&s, &k});
  const long max_calls = 200L * s.budget + 1000;  // infeasible calls and repeats do not count towards the budget
  auto phase = [&](const std::string& name, nlopt_algorithm a, int end, std::vector<double>& x0) {
    run.phase = name;
    run.budget_end = end;
    nlopt_srand(static_cast<unsigned long>(s.seed));
    nlopt_opt opt = nlopt_create(a, n);
    run.opt = opt;
    nlopt_set_lower_bounds(opt, lb.data());
    nlopt_set_upper_bounds(opt, ub.data());
    nlopt_set_min_objective(opt, objective, &run);
    nlopt_set_maxeval(opt, static_cast<int>(std::min<long>(max_calls, 2000000000L)));
    if (takes_constraints(a))
      for (auto& d : cdata) nlopt_add_inequality_constraint(opt, constraint_cb, &d, 0.0);
    if (name == "local") {
      std::vector<double> step(n);
      for (unsigned i = 0; i < n; ++i) step[i] = 0.05 * (ub[i] - lb[i]);
      nlopt_set_initial_step(opt, step.data());
      nlopt_set_xtol_abs1(opt, 1e-3);
    }
    double f = 0;
    const nlopt_result r = nlopt_optimize(opt, x0.data(), &f);
    nlopt_destroy(opt);
    run.opt = nullptr;
    return result_text(r);
  };
  const int global_end = std::max(1, std::min(s.budget, static_cast<int>(std::lround(s.global_fraction * s.budget))));
  res.global_status = phase("global", algorithm(s.global), global_end, x);
  if (s.local != "none" && static_cast<int>(res.trace.size()) < s.budget) {
    int b = -1;
    for (std::size_t i = 0; i < res.trace.size(); ++i)
      if (b < 0 || better(s, res.trace[i], res.trace[static_cast<std::size_t>(b)])) b = static_cast<int>(i);
    if (b >= 0) {
      std::vector<double> x0(n);
      for (unsigned i = 0; i < n; ++i) {
        const double v = res.trace[static_cast<std::size_t>(b)].values[i];
        x0[i] = std::min(ub[i], std::max(lb[i], s.space[i].log ? std::log10(v) : v));
      }
      res.local_status = phase("local", algorithm(s.local), s.budget, x0);
    } else {
      res.local_status = "skipped: no feasible point evaluated";
    }
  }
  for (std::size_t i = 0; i < res.trace.size(); ++i)
    if (res.best < 0 || better(s, res.trace[i], res.trace[static_cast<std::size_t>(res.best)])) res.best = static_cast<int>(i);
  res.best_meets = res.best >= 0 && res.trace[static_cast<std::size_t>(res.best)].meets;
  return res;
}

SearchResult run_search(const Campaign& c, const SearchSpec& s, const ProbeOptions& o) {
  if (!c.make_controller) throw Error("run_search: the campaign was not parsed from a scenario (no controller parser)");
  auto eval = [&](const std::vector<double>& values) {
    std::vector<GridAxis> axes;
    std::string name = s.name + ":";
    for (std::size_t i = 0; i < s.space.size(); ++i) {
      GridAxis a;
      a.path = s.space[i].path;
      a.numbers = {values[i]};
      a.labels = {format_double(values[i])};
      axes.push_back(a);
      name += (i ? "/" : "") + a.path + "=" + number_text4(values[i]);
    }
    servo::ControllerConfig cfg = c.make_controller(cell_controller_section(*s.base, axes, std::vector<int>(axes.size(), 0)));
    cfg.name = name;
    cfg.check();
    return run_probe(c, cfg, o);
  };
  return run_search(s, eval);
}

std::string search_csv(const std::vector<SearchSpec>& specs, const std::vector<SearchResult>& results) {
  std::vector<std::string> keys;
  for (const auto& s : specs)
    for (const auto& d : s.space)
      if (std::find(keys.begin(), keys.end(), d.path) == keys.end()) keys.push_back(d.path);
  std::ostringstream os;
  os << "search,index,phase";
  for (const auto& k : keys) os << ',' << k;
  os << ",runs,success,success_lo,success_hi,avoidance,avoidance_lo,avoidance_hi,median_min_distance,"
        "worst_min_distance,median_peak_v_classical,max_peak_v_classical,clearance,surrogate,meets,best\n";
  auto d = [](double v) { return format_double(v); };
  for (std::size_t i = 0; i < specs.size() && i < results.size(); ++i) {
    const auto& s = specs[i];
    for (const auto& e : results[i].trace) {
      os << s.name << ',' << e.index << ',' << e.phase;
      for (const auto& k : keys) {
        os << ',';
        for (std::size_t j = 0; j < s.space.size(); ++j)
          if (s.space[j].path == k) os << d(e.values[j]);
      }
      const auto& r = e.rates;
      os << ',' << r.runs << ',' << d(r.success.value) << ',' << d(r.success.lo) << ',' << d(r.success.hi) << ','
         << d(r.avoidance.value) << ',' << d(r.avoidance.lo) << ',' << d(r.avoidance.hi) << ','
         << d(r.median_min_distance) << ',' << d(r.worst_min_distance) << ',' << d(r.median_peak_v_classical) << ','
         << d(r.max_peak_v_classical) << ',' << d(r.clearance) << ',' << d(e.surrogate) << ',' << int(e.meets) << ','
         << int(e.index == results[i].best) << "\n";
    }
  }
  return os.str();
}

std::string search_markdown(const std::vector<SearchSpec>& specs, const std::vector<SearchResult>& results) {
  std::ostringstream os;
  os << "| search | region | evaluations | best setting | success | avoidance | median min d | median / max peak "
        "v_classical | meets subject_to |\n|---|---|---:|---|---|---|---:|---|---|\n";
  for (std::size_t i = 0; i < specs.size() && i < results.size(); ++i) {
    const auto& s = specs[i];
    const auto& r = results[i];
    std::string region;
    for (const auto& d : s.space) region += (region.empty() ? "" : ", ") + d.path + (d.log ? " log [" : " [") + number_text4(d.lo) + ", " + number_text4(d.hi) + "]";
    for (const auto& k : s.constraints) region += "; " + k.text;
    std::string best = "(none)", su, av, dm, pv;
    if (r.best >= 0) {
      const auto& e = r.trace[static_cast<std::size_t>(r.best)];
      best.clear();
      for (std::size_t j = 0; j < s.space.size(); ++j) best += (j ? ", " : "") + s.space[j].path + " = " + number_text4(e.values[j]);
      su = rate_ci_text(e.rates.success);
      av = rate_ci_text(e.rates.avoidance);
      dm = number_text4(e.rates.median_min_distance);
      pv = number_text4(e.rates.median_peak_v_classical) + " / " + number_text4(e.rates.max_peak_v_classical);
    }
    os << "| " << s.name << " | " << region << " | " << r.trace.size() << " of " << s.budget << " | " << best << " | " << su
       << " | " << av << " | " << dm << " | " << pv << " | " << (r.best_meets ? "yes" : "no") << " |\n";
  }
  os << "\nObjective: the " << (specs.empty() ? std::string("avoidance") : specs.front().objective)
     << " rate subject to the subject_to rates; rates with Wilson 95 % intervals over the campaign's starts. "
        "The optimizer maximized a surrogate (rate + 0.1 clearance - 5 shortfall); search.csv has every evaluation.\n";
  return os.str();
}

}  // namespace vsing::validate
