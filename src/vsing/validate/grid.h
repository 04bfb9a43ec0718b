// Parameter grids of a campaign (a controller's `grid:` axes over dotted controller keys): the axes, the
// Cartesian product of cells (each cell one controller of the campaign, run on the same starts), the table of
// per-cell rates (grid.csv) and the frontier (smallest w_F that avoids the cylinder and still succeeds).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/schema.h"
#include "vsing/config/yaml_section.h"

namespace vsing::validate {

struct ControllerStats;

enum class AxisKind { Numeric, Categorical };

/// One axis: a controller key by its dotted path (e.g. "active_vision.weight") and its values.
struct GridAxis {
  std::string path;
  AxisKind kind = AxisKind::Numeric;
  std::vector<double> numbers;      ///< numeric axes
  std::vector<std::string> labels;  ///< every axis: the values as written into the controller (canonical spelling)
  int size() const { return static_cast<int>(labels.size()); }
};

/// A controller with a grid: its axes (in canonical key order, categorical first) and the campaign
/// controllers its cells became, `first` .. `first + cells - 1`, in row-major order of the axes.
struct ControllerGrid {
  std::string name;  ///< the base controller's name
  std::vector<GridAxis> axes;
  int first = 0;
  long cells = 0;
  std::optional<YamlSection> base;  ///< the controller mapping the cells vary (a frontier bisection writes into it)
  /// Axis value indices of cell k (0 ≤ k < cells).
  std::vector<int> cell_index(long k) const;
};

/// The frontier question: along `axis`, the smallest value whose cell reaches both rates.
/// search: grid reads it off the grid's cells; search: bisect probes the axis on a log scale over [lo, hi]
/// (bisect_frontier.h), per combination of the other axes, until the transition is within resolution_decades.
struct FrontierSpec {
  std::string axis = "active_vision.weight";
  double min_avoidance = 0.95;
  double min_success = 0.95;
  bool bisect = false;
  double lo = 1e-9, hi = 1.0;       ///< bisect: the range of the axis (both > 0)
  double resolution_decades = 0.1;  ///< bisect: the bracket's width at most, in decades
  int scan = 0;                     ///< bisect: log-spaced probes before bisecting (ends included); 0: one per decade + 1
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.text("axis", o.axis, "a numeric grid key");
    v.number("min_avoidance", o.min_avoidance, config::in_range(0, 1), "", "the avoidance rate a cell must reach");
    v.number("min_success", o.min_success, config::in_range(0, 1), "", "the success rate a cell must reach");
    v.custom("search", "grid or bisect", "read off the grid's cells, or bisect the axis on a log scale (default: grid)");
    v.custom("range", "[lo, hi]", "bisect: the axis's range, 0 < lo < hi (default: [1e-9, 1])");
    v.number("resolution_decades", o.resolution_decades, config::in_range(0.001, 10), "decades", "bisect: the bracket's width at most");
    v.custom("scan", "integer", "bisect: log-spaced probes before bisecting, 0 or in [2, 1000] (0: one per decade + 1)");
  }
};

/// A search over a controller's numeric parameters (a controller entry's `search:`; run by search.h).
struct SearchDim {
  std::string path;   ///< a numeric grid key
  bool log = true;    ///< searched in log10 of the value
  double lo = 0, hi = 0;
};
/// "a > b" (or <, >=, <=): each side a numeric grid key or a number; a key outside the space takes the base
/// controller's value.
struct SearchConstraint {
  std::string text, lhs, rhs;  ///< lhs / rhs: a key, or "" when the side is a number
  double lhs_value = 0, rhs_value = 0;
  bool greater = true, strict = true;  ///< lhs > rhs (greater, strict), lhs >= rhs, lhs < rhs, lhs <= rhs
};
struct SearchSpec {
  std::string name;                 ///< the controller entry's name
  std::optional<YamlSection> base;  ///< its controller mapping
  std::vector<SearchDim> space;
  std::vector<SearchConstraint> constraints;
  std::string objective = "avoidance";   ///< avoidance or success: the rate to maximize
  double min_success = 0, min_avoidance = 0;  ///< subject_to
  int budget = 200;                 ///< campaign evaluations at most (the global phase's share first)
  std::uint64_t seed = 1;           ///< nlopt_srand (the stochastic algorithms)
  std::string global = "GN_DIRECT_L", local = "LN_COBYLA";  ///< NLopt algorithms; local "none": global only
  double global_fraction = 0.6;     ///< of the budget
};

/// Reads a controller entry's `search:` map (`base`: its controller mapping). InputError at the key: unknown
/// keys, a key that is not numeric, a range that is not [lo, hi] with lo < hi (> 0 for log), a constraint that is
/// not "side op side" with a known key or number, an unknown NLopt algorithm, budget outside [1, 100000].
SearchSpec parse_search_spec(const YamlSection& s, const YamlSection& base, const std::string& name);

/// InputError at where.path when the controller mapping `base` lacks the section of the dotted key (a grid,
/// a frontier or a search varies a task or constraint, it does not add one).
void require_key_section(const YamlSection& where, const std::string& field, const std::string& path, const YamlSection& base);

/// The dotted keys a grid may vary, numeric and categorical, in canonical order.
std::vector<std::string> grid_keys();
bool is_numeric_grid_key(const std::string& path);

/// Reads the `grid:` map of one controller entry. `base` is the controller mapping it varies (the axes'
/// sections must exist in it); `extra` holds axes added by `variants: true` (categorical, already resolved).
/// InputError at the axis (file, line, field): unknown key, unknown categorical value, empty axis, a log
/// axis with a bound <= 0, a value that does not parse, duplicate values.
std::vector<GridAxis> parse_grid_axes(const YamlSection& grid, const YamlSection& base);
/// The three categorical axes of `variants: true` (every metric × derivative × normalization).
std::vector<GridAxis> variant_axes();
/// Sorts axes into canonical key order; InputError (at `where`) when a key appears twice.
void canonicalize_axes(std::vector<GridAxis>& axes, const YamlSection& where);

/// The cell's name: base, then ':' and the values of the axes with more than one value ('/'-separated;
/// categorical values alone, numeric ones as path=value). A grid of one cell keeps the base name.
std::string cell_name(const std::string& base, const std::vector<GridAxis>& axes, const std::vector<int>& idx);
/// The base controller mapping with the cell's values written at their dotted paths (a deep copy), with
/// the base's file and path (errors in it point at the base controller).
YamlSection cell_controller_section(const YamlSection& base, const std::vector<GridAxis>& axes, const std::vector<int>& idx);

/// grid.csv: one row per cell: grid, cell, one column per axis (the union over grids, empty where a grid
/// lacks it), the rates with their 95 % intervals, peak |v_classical| median/p95, median convergence time.
std::string grid_csv(const std::vector<ControllerGrid>& grids, const std::vector<ControllerStats>& stats);

struct FrontierRow {
  std::string grid, combination;  ///< combination: the categorical values joined by '/' ("all" when none)
  bool found = false;             ///< a cell reaches both rates
  double value = 0;               ///< the smallest axis value that does (found), else the best cell's value
  std::string cell;               ///< that cell (found), else the best cell of the combination
  double success = 0, avoidance = 0;
  std::vector<std::pair<std::string, std::string>> other;  ///< the cell's other numeric axis values
};

/// Per grid that has `spec.axis`, per categorical combination: the smallest axis value among cells with
/// avoidance >= min_avoidance and success >= min_success (ties at that value: the higher success, then
/// avoidance, then the first cell); when none: "none in the grid" and the best cell, by the higher of
/// min(avoidance, success), then avoidance, then success.
std::vector<FrontierRow> frontier(const std::vector<ControllerGrid>& grids, const std::vector<ControllerStats>& stats,
                                  const FrontierSpec& spec);
std::string frontier_csv(const std::vector<FrontierRow>& rows, const FrontierSpec& spec);
std::string frontier_markdown(const std::vector<FrontierRow>& rows, const FrontierSpec& spec);

}  // namespace vsing::validate
