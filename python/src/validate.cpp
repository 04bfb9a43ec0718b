// Bindings of vsing/validate: a scenario's campaign run in memory (no blocks persisted), its per-run records
// as the columns of runs.csv (numpy arrays made from the records by their schema) and its aggregate as
// aggregate.json.
#include <cstdlib>
#include <sstream>

#include "common.h"
#include "schema_py.h"
#include "vsing/validate/aggregate.h"
#include "vsing/validate/outputs.h"
#include "vsing/validate/outputs_json.h"
#include "vsing/validate/engine.h"
#include "vsing/validate/grid.h"
#include "vsing/validate/pose_check.h"
#include "vsing/validate/campaign.h"

namespace vsing::py {
namespace {

using namespace vsing::validate;

// The columns of the records CSV, typed: int64 when every cell is an integer, float64 when every cell is a
// number, else str. Going through records_csv keeps the names and values of runs.csv whatever it holds.
py::dict columns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream h(line);
    std::string c;
    while (std::getline(h, c, ',')) names.push_back(c);
  }
  std::vector<std::vector<std::string>> cells(names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream r(line);
    std::string c;
    for (std::size_t i = 0; i < names.size() && std::getline(r, c, ','); ++i) cells[i].push_back(c);
  }
  py::dict d;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& col = cells[i];
    bool numeric = true, integer = true;
    std::vector<double> v(col.size());
    for (std::size_t k = 0; k < col.size() && numeric; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(col[k].c_str(), &end);
      numeric = !col[k].empty() && end && *end == '\0';
      integer = integer && col[k].find_first_not_of("-0123456789") == std::string::npos;
    }
    if (numeric && integer) {
      py::array_t<long long> a(static_cast<py::ssize_t>(col.size()));
      for (std::size_t k = 0; k < col.size(); ++k) a.mutable_at(k) = std::atoll(col[k].c_str());
      d[py::str(names[i])] = a;
    } else if (numeric) {
      py::array_t<double> a(static_cast<py::ssize_t>(col.size()));
      for (std::size_t k = 0; k < col.size(); ++k) a.mutable_at(k) = v[k];
      d[py::str(names[i])] = a;
    } else {
      py::list l;
      for (const auto& c : col) l.append(c);
      d[py::str(names[i])] = py::module_::import("numpy").attr("array")(l);
    }
  }
  return d;
}

py::dict run_validate(const std::shared_ptr<Scenario>& sc, const py::object& threads_obj, const py::object& pose_check_obj) {
  const int threads = threads_arg(threads_obj);
  const bool pose_check = bool_arg(pose_check_obj, "pose_check");
  Campaign c = parse_campaign(*sc);
  if (c.count == 0) throw InputError(sc->file.string(), 0, "validate", "the scenario has no 'validate:' section");
  if (!pose_check) c.pose_check.enabled = false;  // as `vsing validate --no-pose-check`
  check_pose_check_memory(c);                     // before the campaign runs, as `vsing validate`
  EngineOptions o;
  o.threads = threads;
  o.progress = false;
  EngineResult r;
  std::string grid;
  std::vector<ControllerStats> stats;
  std::vector<PoseCheckPoint> pc;
  nlohmann::json front, search;
  std::string search_trace;
  interruptible([&] {
    r = run_campaign(c, o);
    stats = aggregate(c, r.records, threads);
    // What `vsing validate` writes besides runs.csv and aggregate.json (validate/outputs.cpp): the pose check
    // (pose_check.csv, pose_check.json) and, for campaign grids, grid.csv and frontier.json.
    if (c.pose_check.enabled) {
      pc = run_pose_check(c, threads);
    }
    if (!c.grids.empty()) {
      grid = grid_csv(c.grids, stats);
      front = frontier_json(frontier(c.grids, stats, c.frontier), c.frontier);
    }
    // Frontier bisections and searches, in memory (no probe cache), as frontier.json / search.json.
    ProbeOptions po;
    po.threads = threads;
    const Explorations ex = explore(c, po);
    if (c.frontier.bisect) front = bisect_json(ex.frontier, c.frontier);
    if (!c.searches.empty()) {
      search = search_json(c.searches, ex.searches);
      search_trace = search_csv(c.searches, ex.searches);
    }
  });
  py::dict d;
  // The records straight from the typed runs, by RunRecord's schema (runs.csv's columns, no CSV in between).
  d["records"] = columns_of(r.records, [&c](const std::string& key, const RunRecord& rec) { return record_column(c, rec, key); });
  d["aggregate"] = from_json(aggregate_json(c, stats));
  d["pose_check"] = c.pose_check.enabled ? py::object(columns_of(pc, [&c](const std::string& key, const PoseCheckPoint& p) {
                                              return pose_check_column(c, p, key);
                                            }))
                                          : py::object(py::none());
  d["pose_check_summary"] = c.pose_check.enabled ? from_json(to_json(pose_check_summary(pc))) : py::object(py::none());
  d["grid"] = grid.empty() ? py::object(py::none()) : py::object(columns(grid));
  d["frontier"] = grid.empty() ? py::object(py::none()) : from_json(front);
  d["search"] = search.is_null() ? py::object(py::none()) : from_json(search);
  d["search_trace"] = search_trace.empty() ? py::object(py::none()) : py::object(columns(search_trace));
  d["runs"] = static_cast<long>(r.records.size());
  d["total_steps"] = r.total_steps;
  return d;
}

}  // namespace

void bind_validate(py::module_& m) {
  m.def("validate", &run_validate, py::arg("scenario"), py::arg("threads") = 0, py::arg("pose_check") = true,
        "The scenario's campaign, in memory (records, aggregate, pose check, grid, frontier (bisected with "
        "frontier: {search: bisect}), and the searches with their evaluation trace).");
}

}  // namespace vsing::py
