// Temporal options: their checks and the parser of the scenario's `temporal` section.
#include "vsing/temporal/options.h"

#include <cctype>
#include <climits>
#include <cmath>
#include <set>

#include "vsing/config/schema_yaml.h"
#include "vsing/io/input_error.h"

namespace vsing::temporal {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& message) { throw InputError("", 0, field, message); }

// What is wrong with a trajectory's name ("" when nothing): it names an output directory.
std::string name_problem(const std::string& n, std::set<std::string>& seen) {
  bool ok = !n.empty() && n != "." && n != "..";
  for (char c : n) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!ok) return "expected letters, digits, '_', '-' or '.', found '" + n + "'";
  if (!seen.insert(n).second) return "'" + n + "' names two trajectories, expected unique names";
  return "";
}

}  // namespace

void TemporalOptions::check() const { config::check_bounds(*this); }

std::vector<NamedTrajectory> TemporalSection::default_trajectories() {
  TrajectorySpec around;
  around.kind = TrajectorySpec::Kind::Circle;
  return {{"crossing", TrajectorySpec{}}, {"around", around}};
}

void TemporalSection::check() const {
  config::check_bounds(*this);  // options and sigma
  std::set<std::string> names;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const std::string at = "trajectories[" + std::to_string(i) + "].";
    const NamedTrajectory& t = trajectories[i];
    if (const std::string m = name_problem(t.name, names); !m.empty()) bad(at + "name", m);
    try {
      t.spec.check();
    } catch (const InputError& e) {
      bad(at + e.field(), e.message());
    }
  }
}

TemporalSection parse_temporal_section(const YamlSection& s) {
  TemporalSection ts;
  TemporalOptions& opt = ts.options;
  // The schema's keys, types and bounds at their lines (check_bounds' words: flags and arguments alike).
  config::read_yaml(s, ts);
  if (!s.has("process_noise_rot")) opt.prior.q_rot = opt.prior.q_trans;  // the rotation's default: the translation's
  if (auto list = s.optional_child("trajectories")) {
    std::set<std::string> names;
    for (const auto& t : list->items()) {
      NamedTrajectory nt;
      config::read_yaml(t, nt);  // the keys, kind, bounds (TrajectorySpec's schema)
      nt.name = t.string("name", "trajectory" + std::to_string(ts.trajectories.size() + 1));
      if (const std::string m = name_problem(nt.name, names); !m.empty()) t.fail("name", m);
      ts.trajectories.push_back(nt);
    }
  }
  return ts;
}

}  // namespace vsing::temporal
