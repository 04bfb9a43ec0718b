// Searches over a controller's numeric parameters (a controller entry's `search:`, grid.h's SearchSpec): NLopt's
// derivative-free global algorithm, then a local one from the best point, over the space's coordinates (log10 of
// the value for log dimensions). Every evaluation is a probe on the campaign's paired starts (probe.h: cached).
// Constraints are inequalities in those coordinates: a point that violates one is never run (the optimizer gets
// a penalty that grows with the violation; COBYLA also gets them as inequality constraints). The optimizer sees
// a smooth surrogate of the objective rate; the report gives the true rates with their intervals.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "vsing/validate/probe.h"

namespace vsing::validate {

struct SearchSpec;  // grid.h

struct SearchEval {
  int index = 0;               ///< 0-based, in order of evaluation
  std::string phase;           ///< "global" or "local"
  std::vector<double> values;  ///< one per space dimension (the parameter, not its log)
  ProbeRates rates;
  double surrogate = 0;        ///< what the optimizer maximized
  bool meets = false;          ///< the subject_to rates are met
};

struct SearchResult {
  std::string name;
  std::vector<SearchEval> trace;
  int best = -1;               ///< index into trace: among points meeting subject_to, the highest objective rate (then
                               ///< the other rate, then the surrogate, then the first); none meet: the highest surrogate
  bool best_meets = false;
  long optimizer_calls = 0;    ///< calls of the objective by NLopt (infeasible points and repeats included)
  long infeasible = 0;         ///< calls at points violating a constraint (not run)
  std::string global_status, local_status;  ///< NLopt's return codes, as text
};

/// Surrogate of a probe (larger is better): the objective rate + 0.1·(the other rate's clearance term: mean of
/// min(min |d| / r, 1) over avoiding runs) − 5·(shortfall of each subject_to rate).
double search_surrogate(const SearchSpec& s, const ProbeRates& r);

/// Whether every constraint holds at `values` (the space's parameters; other keys from the spec).
bool search_feasible(const SearchSpec& s, const std::vector<double>& values);

/// The search with a given evaluator (the tests pass synthetic ones); deterministic for a seed.
SearchResult run_search(const SearchSpec& s, const std::function<ProbeRates(const std::vector<double>&)>& eval);

/// The search on the campaign's starts: every point a probe of the entry's controller with the values written in.
SearchResult run_search(const Campaign& c, const SearchSpec& s, const ProbeOptions& o);

/// search.csv (every search's trace: search, index, phase, the space's keys, rates with intervals, min |d|,
/// peak |v_classical|, surrogate, meets) and search.md.
std::string search_csv(const std::vector<SearchSpec>& specs, const std::vector<SearchResult>& results);
std::string search_markdown(const std::vector<SearchSpec>& specs, const std::vector<SearchResult>& results);

}  // namespace vsing::validate
