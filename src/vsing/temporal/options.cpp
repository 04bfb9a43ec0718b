// Temporal options: their checks and the parser of the scenario's `temporal` section.
#include "vsing/temporal/options.h"

#include <cctype>
#include <climits>
#include <cmath>
#include <set>

#include "vsing/core/noise_range.h"
#include "vsing/core/format_number.h"
#include "vsing/io/input_error.h"
#include "vsing/config/yaml_section.h"

namespace vsing::temporal {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& message) { throw InputError("", 0, field, message); }

// An integer key narrowed to int; the range that matters is check()'s.
int int_key(const YamlSection& s, const std::string& key, int fallback) {
  const long v = s.integer(key, fallback);
  if (v > INT_MAX || v < INT_MIN) s.fail(key, "expected an integer <= " + std::to_string(INT_MAX));
  return static_cast<int>(v);
}

// What is wrong with a trajectory's name ("" when nothing): it names an output directory.
std::string name_problem(const std::string& n, std::set<std::string>& seen) {
  bool ok = !n.empty() && n != "." && n != "..";
  for (char c : n) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!ok) return "expected letters, digits, '_', '-' or '.', found '" + n + "'";
  if (!seen.insert(n).second) return "'" + n + "' names two trajectories, expected unique names";
  return "";
}

}  // namespace

void TemporalOptions::check() const {
  // The same wording as YamlSection::positive, so YAML and flags are refused alike.
  if (!(prior.q_trans > 0) || !std::isfinite(prior.q_trans))
    bad("process_noise", "expected a number > 0, found " + format_number(prior.q_trans));
  if (!(prior.q_rot > 0) || !std::isfinite(prior.q_rot))
    bad("process_noise_rot", "expected a number > 0, found " + format_number(prior.q_rot));
  if (window < 1) bad("window", "expected an integer >= 1");
  if (monte_carlo < 0) bad("monte_carlo", "expected an integer >= 0");
}

std::vector<NamedTrajectory> TemporalSection::default_trajectories() {
  TrajectorySpec around;
  around.kind = TrajectorySpec::Kind::Circle;
  return {{"crossing", TrajectorySpec{}}, {"around", around}};
}

void TemporalSection::check() const {
  options.check();
  if (sigma && !noise_sigma_ok(*sigma)) bad("sigma", std::string(kNoiseSigmaExpected) + ", found " + format_number(*sigma));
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
  s.allow_only({"prior", "process_noise", "process_noise_rot", "sigma", "window", "monte_carlo", "seed", "trajectories"});
  TemporalSection ts;
  TemporalOptions& opt = ts.options;
  try {
    opt.prior.kind = parse_motion_prior(s.string("prior", to_string(opt.prior.kind)));
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    s.fail("prior", e.what());
  }
  // positive() refuses in check()'s words, at the key's line.
  opt.prior.q_trans = s.positive("process_noise", opt.prior.q_trans);
  opt.prior.q_rot = s.positive("process_noise_rot", opt.prior.q_trans);
  if (s.has("sigma")) ts.sigma = s.positive("sigma", 1.0);
  opt.window = int_key(s, "window", opt.window);
  opt.monte_carlo = int_key(s, "monte_carlo", opt.monte_carlo);
  const long seed = s.integer("seed", static_cast<long>(opt.seed));
  if (seed < 0) s.fail("seed", "expected an integer >= 0");
  opt.seed = static_cast<std::uint64_t>(seed);
  s.check([&] { opt.check(); });
  if (auto list = s.optional_child("trajectories")) {
    std::set<std::string> names;
    for (const auto& t : list->items()) {
      t.allow_only({"name", "kind", "n", "duration", "height", "offset", "half_length", "radius", "turns"});
      NamedTrajectory nt;
      nt.name = t.string("name", "trajectory" + std::to_string(ts.trajectories.size() + 1));
      if (const std::string m = name_problem(nt.name, names); !m.empty()) t.fail("name", m);
      TrajectorySpec& sp = nt.spec;
      const std::string kind = t.string("kind", "line");
      if (kind == "line") sp.kind = TrajectorySpec::Kind::Line;
      else if (kind == "circle") sp.kind = TrajectorySpec::Kind::Circle;
      else t.fail("kind", "expected line or circle, found '" + kind + "'");
      sp.n = int_key(t, "n", sp.n);
      sp.duration = t.positive("duration", sp.duration);
      sp.height = t.number("height", sp.height);
      sp.offset = t.number("offset", sp.offset);
      sp.half_length = t.positive("half_length", sp.half_length);
      sp.radius = t.positive("radius", sp.radius);
      sp.turns = t.positive("turns", sp.turns);
      t.check([&] { sp.check(); });
      ts.trajectories.push_back(nt);
    }
  }
  return ts;
}

}  // namespace vsing::temporal
