// Campaign grids: axes, cells, grid.csv and the frontier.
#include "vsing/validate/grid.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "vsing/io/csv.h"
#include "vsing/config/schema.h"
#include "vsing/servo/controller.h"
#include "vsing/validate/aggregate.h"
#include "vsing/validate/campaign.h"

namespace vsing::validate {

namespace {

struct KeyInfo {
  std::string path;
  AxisKind kind;
  std::vector<std::string> choices;  ///< categorical: the canonical values
};

// The controller's schema (servo::ControllerConfig::schema) is the list: every numeric or categorical key is an
// axis. Canonical order: the categorical keys first (their values name a cell), then the numeric ones, each in
// the schema's order.
const std::vector<KeyInfo>& key_table() {
  static const std::vector<KeyInfo> t = [] {
    std::vector<KeyInfo> categorical, numeric;
    for (const auto& f : config::fields_of<servo::ControllerConfig>()) {
      if (f.kind == config::FieldKind::Choice) categorical.push_back({f.path, AxisKind::Categorical, f.choices});
      if (f.kind == config::FieldKind::Number || f.kind == config::FieldKind::Integer)
        numeric.push_back({f.path, AxisKind::Numeric, {}});
    }
    categorical.insert(categorical.end(), numeric.begin(), numeric.end());
    return categorical;
  }();
  return t;
}

int key_rank(const std::string& path) {
  const auto& t = key_table();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i].path == path) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> split_path(const std::string& p) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : p) {
    if (ch == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

// The canonical spelling of a categorical value (old spellings accepted), or "" when unknown.
std::string canonical_value(const std::string& path, const std::string& v) {
  return config::canonical_choice<servo::ControllerConfig>(path, v).value_or("");
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string short_number(double v, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

// Labels of numeric values for names: the fewest significant digits (>= 4) that tell every value apart.
std::vector<std::string> number_labels(const std::vector<double>& v) {
  for (int prec = 4; prec <= 17; ++prec) {
    std::vector<std::string> l;
    for (double x : v) l.push_back(short_number(x, prec));
    if (std::set<std::string>(l.begin(), l.end()).size() == l.size()) return l;
  }
  std::vector<std::string> l;
  for (double x : v) l.push_back(format_double(x));
  return l;
}

// The key's section must exist in the controller: a grid varies a task or constraint, it does not add one.
void require_section(const YamlSection& grid, const std::string& path, const YamlSection& base) {
  const auto parts = split_path(path);
  YAML::Node sec = YAML::Clone(base.node());  // operator[] on a non-const node may insert: work on a copy
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!sec.IsMap() || !sec[parts[i]] || !sec[parts[i]].IsMap())
      grid.fail(path, "the controller has no '" + join(std::vector<std::string>(parts.begin(), parts.begin() + static_cast<long>(i) + 1), ".") +
                          "' section to vary");
    sec.reset(sec[parts[i]]);  // reset, not '=': assigning a Node overwrites the node it refers to
  }
}

GridAxis parse_axis(const YamlSection& grid, const std::string& path, const YamlSection& base) {
  const int rank = key_rank(path);
  if (rank < 0)
    grid.fail(path, "unknown grid key '" + path + "': expected one of " + join(grid_keys(), ", "));
  const KeyInfo& info = key_table()[static_cast<std::size_t>(rank)];
  require_section(grid, path, base);
  GridAxis ax;
  ax.path = path;
  ax.kind = info.kind;
  const YamlSection v = grid.child(path);
  if (info.kind == AxisKind::Categorical) {
    std::vector<std::string> raw;
    if (v.is_scalar()) {
      if (v.as_string() == "all") raw = info.choices;
      else raw.push_back(v.as_string());
    } else if (v.is_sequence()) {
      for (const auto& it : v.items()) raw.push_back(it.as_string());
    } else {
      v.fail("expected a list of values or 'all' (one of " + join(info.choices, ", ") + ")");
    }
    if (raw.empty()) v.fail("empty axis: expected at least one value (" + join(info.choices, ", ") + ")");
    for (const auto& r : raw) {
      const std::string c = canonical_value(path, r);
      if (c.empty()) v.fail("unknown value '" + r + "': expected one of " + join(info.choices, ", ") + " (or 'all')");
      if (std::find(ax.labels.begin(), ax.labels.end(), c) != ax.labels.end()) v.fail("value '" + r + "' twice");
      ax.labels.push_back(c);
    }
    return ax;
  }
  if (v.is_map()) {
    v.allow_only({"log", "linear", "n"});
    const bool lg = v.has("log");
    if (lg == v.has("linear")) v.fail("expected exactly one of log: [lo, hi] or linear: [lo, hi] (with n)");
    const std::string kind = lg ? "log" : "linear";
    const auto r = v.numbers(kind);
    if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1])) v.fail(kind, "expected a range [lo, hi] of finite numbers");
    if (lg && !(r[0] > 0 && r[1] > 0)) v.fail(kind, "a log axis needs bounds > 0, found [" + short_number(r[0], 6) + ", " + short_number(r[1], 6) + "]");
    if (!(r[0] <= r[1])) v.fail(kind, "expected lo <= hi");
    const long n = v.integer("n");
    if (n < 1 || n > 10000) v.fail("n", "expected an integer in [1, 10000]");
    if (n > 1 && r[0] == r[1]) v.fail(kind, "lo == hi with n > 1: every value would be the same");
    for (long i = 0; i < n; ++i) {
      double x;
      if (n == 1) x = r[0];
      else if (i == n - 1) x = r[1];  // the endpoint exactly, not lo·(hi/lo)^1 with rounding
      else if (lg) x = r[0] * std::pow(r[1] / r[0], static_cast<double>(i) / static_cast<double>(n - 1));
      else x = r[0] + (r[1] - r[0]) * static_cast<double>(i) / static_cast<double>(n - 1);
      ax.numbers.push_back(x);
    }
  } else if (v.is_sequence()) {
    for (const auto& it : v.items()) {
      const double x = it.as_number();
      if (!std::isfinite(x)) it.fail("expected a finite number");
      ax.numbers.push_back(x);
    }
    if (ax.numbers.empty()) v.fail("empty axis: expected at least one value");
  } else {
    ax.numbers.push_back(v.as_number());
  }
  for (std::size_t i = 0; i < ax.numbers.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (ax.numbers[i] == ax.numbers[j]) v.fail("value " + short_number(ax.numbers[i], 17) + " twice");
  ax.labels = number_labels(ax.numbers);
  return ax;
}
}  // namespace

void require_key_section(const YamlSection& where, const std::string& field, const std::string& path, const YamlSection& base) {
  const auto parts = split_path(path);
  YAML::Node sec = YAML::Clone(base.node());
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!sec.IsMap() || !sec[parts[i]] || !sec[parts[i]].IsMap())
      where.fail(field, "the controller '" + base.path() + "' has no '" +
                            join(std::vector<std::string>(parts.begin(), parts.begin() + static_cast<long>(i) + 1), ".") + "' section to vary");
    sec.reset(sec[parts[i]]);
  }
}

std::vector<std::string> grid_keys() {
  std::vector<std::string> k;
  for (const auto& e : key_table()) k.push_back(e.path);
  return k;
}

bool is_numeric_grid_key(const std::string& path) {
  const int r = key_rank(path);
  return r >= 0 && key_table()[static_cast<std::size_t>(r)].kind == AxisKind::Numeric;
}

std::vector<int> ControllerGrid::cell_index(long k) const {
  std::vector<int> idx(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    idx[a] = static_cast<int>(k % axes[a].size());
    k /= axes[a].size();
  }
  return idx;
}

std::vector<GridAxis> parse_grid_axes(const YamlSection& grid, const YamlSection& base) {
  if (!grid.is_map()) grid.fail("expected a map of axes (dotted controller key: values)");
  std::vector<GridAxis> axes;
  for (const auto& kv : grid.node()) axes.push_back(parse_axis(grid, kv.first.as<std::string>(), base));
  if (axes.empty()) grid.fail("expected at least one axis");
  return axes;
}

std::vector<GridAxis> variant_axes() {
  std::vector<GridAxis> out;
  for (const auto& e : key_table())
    if (e.path == "active_vision.metric" || e.path == "active_vision.derivative" || e.path == "active_vision.normalization")
      out.push_back({e.path, AxisKind::Categorical, {}, e.choices});
  return out;
}

void canonicalize_axes(std::vector<GridAxis>& axes, const YamlSection& where) {
  std::stable_sort(axes.begin(), axes.end(),
                   [](const GridAxis& a, const GridAxis& b) { return key_rank(a.path) < key_rank(b.path); });
  for (std::size_t i = 1; i < axes.size(); ++i)
    if (axes[i].path == axes[i - 1].path)
      where.fail("grid", "the key '" + axes[i].path + "' is varied twice (variants: true already varies the metric, "
                         "derivative and normalization)");
}

std::string cell_name(const std::string& base, const std::vector<GridAxis>& axes, const std::vector<int>& idx) {
  std::vector<std::string> parts;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].size() < 2) continue;
    const std::string& l = axes[a].labels[static_cast<std::size_t>(idx[a])];
    parts.push_back(axes[a].kind == AxisKind::Categorical ? l : axes[a].path + "=" + l);
  }
  return parts.empty() ? base : base + ":" + join(parts, "/");
}

YamlSection cell_controller_section(const YamlSection& base, const std::vector<GridAxis>& axes, const std::vector<int>& idx) {
  YAML::Node root = YAML::Clone(base.node());
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const auto parts = split_path(axes[a].path);
    YAML::Node n;
    n.reset(root);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) n.reset(n[parts[i]]);  // reset: '=' would overwrite
    const auto k = static_cast<std::size_t>(idx[a]);
    // Numbers with 17 significant digits: they read back as the same double.
    n[parts.back()] = axes[a].kind == AxisKind::Numeric ? format_double(axes[a].numbers[k]) : axes[a].labels[k];
  }
  return YamlSection(root, base.file(), base.path());
}

namespace {
std::vector<std::string> axis_union(const std::vector<ControllerGrid>& grids) {
  std::vector<std::string> u;
  for (const auto& g : grids)
    for (const auto& a : g.axes)
      if (std::find(u.begin(), u.end(), a.path) == u.end()) u.push_back(a.path);
  std::stable_sort(u.begin(), u.end(), [](const std::string& a, const std::string& b) { return key_rank(a) < key_rank(b); });
  return u;
}
std::string axis_value(const ControllerGrid& g, const std::vector<int>& idx, const std::string& path) {
  for (std::size_t a = 0; a < g.axes.size(); ++a) {
    if (g.axes[a].path != path) continue;
    const auto k = static_cast<std::size_t>(idx[a]);
    return g.axes[a].kind == AxisKind::Numeric ? format_double(g.axes[a].numbers[k]) : g.axes[a].labels[k];
  }
  return "";
}
}  // namespace

std::string grid_csv(const std::vector<ControllerGrid>& grids, const std::vector<ControllerStats>& stats) {
  const auto cols = axis_union(grids);
  std::ostringstream os;
  os << "grid,cell";
  for (const auto& c : cols) os << ',' << c;
  os << ",runs,success,success_lo,success_hi,avoidance,avoidance_lo,avoidance_hi,other_solution,other_solution_lo,"
        "other_solution_hi,not_converged,not_converged_lo,not_converged_hi,median_peak_v_classical,"
        "p95_peak_v_classical,median_convergence_time\n";
  auto d = [](double v) { return format_double(v); };
  for (const auto& g : grids) {
    for (long k = 0; k < g.cells; ++k) {
      const auto idx = g.cell_index(k);
      const ControllerStats& s = stats.at(static_cast<std::size_t>(g.first + k));
      os << g.name << ',' << s.name;
      for (const auto& c : cols) os << ',' << axis_value(g, idx, c);
      os << ',' << s.runs << ',' << d(s.success.value) << ',' << d(s.success.lo) << ',' << d(s.success.hi) << ','
         << d(s.avoidance.value) << ',' << d(s.avoidance.lo) << ',' << d(s.avoidance.hi) << ','
         << d(s.other_solution_ci.value) << ',' << d(s.other_solution_ci.lo) << ',' << d(s.other_solution_ci.hi) << ','
         << d(s.not_converged_ci.value) << ',' << d(s.not_converged_ci.lo) << ',' << d(s.not_converged_ci.hi) << ','
         << d(s.median_peak_v_classical.value) << ',' << d(s.p95_peak_v_classical.value) << ','
         << d(s.median_time_to_converge) << "\n";
    }
  }
  return os.str();
}

std::vector<FrontierRow> frontier(const std::vector<ControllerGrid>& grids, const std::vector<ControllerStats>& stats,
                                  const FrontierSpec& spec) {
  std::vector<FrontierRow> out;
  for (const auto& g : grids) {
    int fa = -1;
    for (std::size_t a = 0; a < g.axes.size(); ++a)
      if (g.axes[a].path == spec.axis) fa = static_cast<int>(a);
    if (fa < 0) continue;
    // Combinations in order of first appearance (row-major: the grid's own order).
    std::vector<std::string> combos;
    std::map<std::string, std::vector<long>> members;
    for (long k = 0; k < g.cells; ++k) {
      const auto idx = g.cell_index(k);
      std::vector<std::string> cv;
      for (std::size_t a = 0; a < g.axes.size(); ++a)
        if (g.axes[a].kind == AxisKind::Categorical) cv.push_back(g.axes[a].labels[static_cast<std::size_t>(idx[a])]);
      const std::string key = cv.empty() ? "all" : join(cv, "/");
      if (!members.count(key)) combos.push_back(key);
      members[key].push_back(k);
    }
    for (const auto& key : combos) {
      FrontierRow row;
      row.grid = g.name;
      row.combination = key;
      long pick = -1;
      for (long k : members[key]) {
        const ControllerStats& s = stats.at(static_cast<std::size_t>(g.first + k));
        const double x = g.axes[static_cast<std::size_t>(fa)].numbers[static_cast<std::size_t>(g.cell_index(k)[static_cast<std::size_t>(fa)])];
        const bool ok = s.avoidance.value >= spec.min_avoidance && s.success.value >= spec.min_success;
        if (!ok) continue;
        if (pick < 0) {
          pick = k;
          row.value = x;
          continue;
        }
        const ControllerStats& p = stats.at(static_cast<std::size_t>(g.first + pick));
        if (x < row.value || (x == row.value && (s.success.value > p.success.value ||
                                                 (s.success.value == p.success.value && s.avoidance.value > p.avoidance.value)))) {
          pick = k;
          row.value = x;
        }
      }
      row.found = pick >= 0;
      if (!row.found) {
        double best = -1;
        for (long k : members[key]) {
          const ControllerStats& s = stats.at(static_cast<std::size_t>(g.first + k));
          const double score = std::min(s.avoidance.value, s.success.value);
          const ControllerStats* p = pick >= 0 ? &stats.at(static_cast<std::size_t>(g.first + pick)) : nullptr;
          if (pick < 0 || score > best ||
              (score == best && (s.avoidance.value > p->avoidance.value ||
                                 (s.avoidance.value == p->avoidance.value && s.success.value > p->success.value)))) {
            pick = k;
            best = score;
          }
        }
        row.value = g.axes[static_cast<std::size_t>(fa)].numbers[static_cast<std::size_t>(g.cell_index(pick)[static_cast<std::size_t>(fa)])];
      }
      const ControllerStats& s = stats.at(static_cast<std::size_t>(g.first + pick));
      row.cell = s.name;
      row.success = s.success.value;
      row.avoidance = s.avoidance.value;
      const auto idx = g.cell_index(pick);
      for (std::size_t a = 0; a < g.axes.size(); ++a)
        if (g.axes[a].kind == AxisKind::Numeric && static_cast<int>(a) != fa && g.axes[a].size() > 1)
          row.other.emplace_back(g.axes[a].path, g.axes[a].labels[static_cast<std::size_t>(idx[a])]);
      out.push_back(row);
    }
  }
  return out;
}

namespace {
std::string others_text(const FrontierRow& r) {
  std::vector<std::string> p;
  for (const auto& [k, v] : r.other) p.push_back(k + "=" + v);
  return join(p, " ");
}
}  // namespace

std::string frontier_csv(const std::vector<FrontierRow>& rows, const FrontierSpec& spec) {
  std::ostringstream os;
  os << "grid,combination,status," << spec.axis << ",cell,success,avoidance,other_axes\n";
  for (const auto& r : rows)
    os << r.grid << ',' << r.combination << ',' << (r.found ? "found" : "none in the grid") << ','
       << (r.found ? format_double(r.value) : "") << ',' << r.cell << ',' << format_double(r.success) << ','
       << format_double(r.avoidance) << ',' << others_text(r) << "\n";
  return os.str();
}

std::string frontier_markdown(const std::vector<FrontierRow>& rows, const FrontierSpec& spec) {
  std::ostringstream os;
  os << "| grid | categorical values | smallest " << spec.axis << " with avoidance >= " << percent_text(spec.min_avoidance)
     << " and success >= " << percent_text(spec.min_success) << " | success | avoidance | cell |\n|---|---|---|---:|---:|---|\n";
  for (const auto& r : rows) {
    std::ostringstream v;
    v.precision(4);
    v << r.value;
    const std::string o = others_text(r);
    os << "| " << r.grid << " | " << r.combination << " | "
       << (r.found ? v.str() + (o.empty() ? "" : " (" + o + ")") : "none in the grid (best: " + spec.axis + "=" + v.str() + (o.empty() ? "" : " " + o) + ")")
       << " | " << percent_text(r.success) << " | " << percent_text(r.avoidance) << " | " << r.cell << " |\n";
  }
  return os.str();
}

}  // namespace vsing::validate

namespace vsing::validate {

namespace {
// The value of a dotted key in a controller mapping, when written there as a number.
std::optional<double> mapping_number(const YamlSection& base, const std::string& path) {
  const auto parts = split_path(path);
  YAML::Node n = YAML::Clone(base.node());
  for (const auto& p : parts) {
    if (!n.IsMap() || !n[p]) return std::nullopt;
    n.reset(n[p]);
  }
  if (!n.IsScalar()) return std::nullopt;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

SearchConstraint parse_constraint(const YamlSection& item, const std::vector<SearchDim>& space, const YamlSection& base) {
  SearchConstraint k;
  k.text = item.as_string();
  std::string t;
  for (char ch : k.text)
    if (!std::isspace(static_cast<unsigned char>(ch))) t += ch;
  std::size_t at = std::string::npos, len = 1;
  for (const char* op : {">=", "<=", ">", "<"}) {
    at = t.find(op);
    if (at != std::string::npos) {
      len = std::string(op).size();
      k.greater = op[0] == '>';
      k.strict = len == 1;
      break;
    }
  }
  if (at == std::string::npos || at == 0 || at + len >= t.size())
    item.fail("expected 'a > b' (or <, >=, <=) with a controller key or a number on each side, found '" + k.text + "'");
  const std::string sides[2] = {t.substr(0, at), t.substr(at + len)};
  for (int i = 0; i < 2; ++i) {
    const std::string& sd = sides[i];
    std::string& key = i == 0 ? k.lhs : k.rhs;
    double& val = i == 0 ? k.lhs_value : k.rhs_value;
    char* end = nullptr;
    const double x = std::strtod(sd.c_str(), &end);
    if (end && *end == '\0' && std::isfinite(x)) {
      val = x;
      continue;
    }
    if (!is_numeric_grid_key(sd))
      item.fail("'" + sd + "' is neither a number nor a numeric controller key (" + join(grid_keys(), ", ") + ")");
    key = sd;
    bool in_space = false;
    for (const auto& d : space) in_space = in_space || d.path == sd;
    if (!in_space) {
      const auto v = mapping_number(base, sd);
      if (!v) item.fail("'" + sd + "' is not in the search space and the controller does not set it to a number");
      val = *v;
    }
  }
  if (k.lhs.empty() && k.rhs.empty()) item.fail("a constraint between two numbers constrains nothing: '" + k.text + "'");
  return k;
}
}  // namespace

SearchSpec parse_search_spec(const YamlSection& s, const YamlSection& base, const std::string& name) {
  if (!s.is_map()) s.fail("expected a map (space, constraints, objective, subject_to, budget, seed, algorithms)");
  s.allow_only({"space", "constraints", "objective", "subject_to", "budget", "seed", "global", "local", "global_fraction"});
  SearchSpec sp;
  sp.name = name;
  sp.base = base;
  const YamlSection space = s.child("space");
  if (!space.is_map() || space.node().size() == 0) space.fail("expected a map of controller keys to {log: [lo, hi]} or {linear: [lo, hi]}");
  for (const auto& kv : space.node()) {
    const std::string path = kv.first.as<std::string>();
    if (!is_numeric_grid_key(path)) {
      std::vector<std::string> numeric;
      for (const auto& k : grid_keys())
        if (is_numeric_grid_key(k)) numeric.push_back(k);
      space.fail(path, "unknown or non-numeric key '" + path + "': expected one of " + join(numeric, ", "));
    }
    require_section(space, path, base);
    const YamlSection d = space.child(path);
    if (!d.is_map()) d.fail("expected {log: [lo, hi]} or {linear: [lo, hi]}");
    d.allow_only({"log", "linear"});
    SearchDim dim;
    dim.path = path;
    dim.log = d.has("log");
    if (dim.log == d.has("linear")) d.fail("expected exactly one of log: [lo, hi] or linear: [lo, hi]");
    const std::string kind = dim.log ? "log" : "linear";
    const auto r = d.numbers(kind);
    if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1])) d.fail(kind, "expected a range [lo, hi] of finite numbers");
    if (dim.log && !(r[0] > 0)) d.fail(kind, "a log range needs lo > 0");
    if (!(r[0] < r[1])) d.fail(kind, "expected lo < hi");
    dim.lo = r[0];
    dim.hi = r[1];
    for (const auto& o : sp.space)
      if (o.path == path) space.fail(path, "the key '" + path + "' twice");
    sp.space.push_back(dim);
  }
  if (auto cs = s.optional_child("constraints")) {
    if (!cs->is_sequence()) cs->fail("expected a list of strings such as \"visual.weight > active_vision.weight\"");
    for (const auto& it : cs->items()) sp.constraints.push_back(parse_constraint(it, sp.space, base));
  }
  sp.objective = s.string("objective", sp.objective);
  if (sp.objective != "avoidance" && sp.objective != "success") s.fail("objective", "expected avoidance or success, found '" + sp.objective + "'");
  if (auto st = s.optional_child("subject_to")) {
    st->allow_only({"success", "avoidance"});
    sp.min_success = st->number("success", 0.0);
    sp.min_avoidance = st->number("avoidance", 0.0);
    if (!(sp.min_success >= 0 && sp.min_success <= 1)) st->fail("success", "expected a rate in [0, 1]");
    if (!(sp.min_avoidance >= 0 && sp.min_avoidance <= 1)) st->fail("avoidance", "expected a rate in [0, 1]");
  }
  const long budget = s.integer("budget", sp.budget);
  if (budget < 1 || budget > 100000) s.fail("budget", "expected an integer in [1, 100000] (campaign evaluations)");
  sp.budget = static_cast<int>(budget);
  const long seed = s.integer("seed", 1);
  if (seed < 0 || seed > 4294967295L) s.fail("seed", "expected an integer in [0, 2^32 - 1]");
  sp.seed = static_cast<std::uint64_t>(seed);
  const std::vector<std::string> globals = {"GN_DIRECT_L", "GN_DIRECT", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH"};
  const std::vector<std::string> locals = {"LN_COBYLA", "LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX", "none"};
  sp.global = s.string("global", sp.global);
  if (std::find(globals.begin(), globals.end(), sp.global) == globals.end())
    s.fail("global", "expected one of " + join(globals, ", ") + ", found '" + sp.global + "'");
  sp.local = s.string("local", sp.local);
  if (std::find(locals.begin(), locals.end(), sp.local) == locals.end())
    s.fail("local", "expected one of " + join(locals, ", ") + ", found '" + sp.local + "'");
  sp.global_fraction = s.number("global_fraction", sp.global_fraction);
  if (!(sp.global_fraction > 0 && sp.global_fraction <= 1)) s.fail("global_fraction", "expected a fraction in (0, 1]");
  return sp;
}

}  // namespace vsing::validate
