// The temporal section's parser and the check() of TemporalOptions, TrajectorySpec and TemporalSection:
// parsed values, defaults, and each bad field's exact "file:line: 'field': message".
#include "vsing/temporal/options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "vsing/config/schema.h"
#include "vsing/config/yaml_section.h"

using namespace vsing;
using namespace vsing::temporal;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A scenario with the section on line 2, its keys from line 3 on.
TemporalSection parse(const std::string& body) {
  const YamlSection root = YamlSection::parse("name: s\ntemporal:\n" + body, "s.yaml");
  return parse_temporal_section(root.child("temporal"));
}
std::string parse_error(const std::string& body) {
  return error_of([&] { parse(body); });
}

}  // namespace

TEST(TemporalOptions, ParsesEveryKey) {
  const TemporalSection ts = parse(
      "  prior: constant_velocity\n  process_noise: 1.0e-3\n  process_noise_rot: 2.0e-3\n  sigma: 1.25e-3\n"
      "  window: 4\n  monte_carlo: 5\n  seed: 9\n  trajectories:\n"
      "    - {name: crossing, kind: line, n: 30, duration: 1.5, height: 0.25, offset: -0.5, half_length: 3}\n"
      "    - {kind: circle, radius: 2.5, turns: 0.5}\n");
  EXPECT_EQ(ts.options.prior.kind, MotionPrior::ConstantVelocity);
  EXPECT_DOUBLE_EQ(ts.options.prior.q_trans, 1e-3);
  EXPECT_DOUBLE_EQ(ts.options.prior.q_rot, 2e-3);
  ASSERT_TRUE(ts.sigma.has_value());
  EXPECT_DOUBLE_EQ(*ts.sigma, 1.25e-3);
  EXPECT_EQ(ts.options.window, 4);
  EXPECT_EQ(ts.options.monte_carlo, 5);
  EXPECT_EQ(ts.options.seed, 9u);
  ASSERT_EQ(ts.trajectories.size(), 2u);
  const TrajectorySpec& a = ts.trajectories[0].spec;
  EXPECT_EQ(ts.trajectories[0].name, "crossing");
  EXPECT_EQ(a.kind, TrajectorySpec::Kind::Line);
  EXPECT_EQ(a.n, 30);
  EXPECT_DOUBLE_EQ(a.duration, 1.5);
  EXPECT_DOUBLE_EQ(a.height, 0.25);
  EXPECT_DOUBLE_EQ(a.offset, -0.5);
  EXPECT_DOUBLE_EQ(a.half_length, 3.0);
  const TrajectorySpec& b = ts.trajectories[1].spec;
  EXPECT_EQ(ts.trajectories[1].name, "trajectory2");  // unnamed: numbered from 1 in list order
  EXPECT_EQ(b.kind, TrajectorySpec::Kind::Circle);
  EXPECT_DOUBLE_EQ(b.radius, 2.5);
  EXPECT_DOUBLE_EQ(b.turns, 0.5);
  EXPECT_EQ(b.n, TrajectorySpec{}.n);
  EXPECT_NO_THROW(ts.check());
}

TEST(TemporalOptions, Defaults) {
  const TemporalSection ts = parse_temporal_section(YamlSection::parse("process_noise: 3.0e-4", "cli"));
  EXPECT_EQ(ts.options.prior.kind, MotionPrior::RandomWalk);
  EXPECT_DOUBLE_EQ(ts.options.prior.q_rot, 3e-4);  // process_noise_rot defaults to process_noise
  EXPECT_EQ(ts.options.window, 10);
  EXPECT_EQ(ts.options.monte_carlo, 0);
  EXPECT_EQ(ts.options.seed, 1u);
  EXPECT_FALSE(ts.sigma.has_value());
  EXPECT_TRUE(ts.trajectories.empty());
  const auto d = TemporalSection::default_trajectories();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "crossing");
  EXPECT_EQ(d[0].spec.kind, TrajectorySpec::Kind::Line);
  EXPECT_EQ(d[1].name, "around");
  EXPECT_EQ(d[1].spec.kind, TrajectorySpec::Kind::Circle);
}

TEST(TemporalOptions, SectionErrorsNameFileLineAndField) {
  EXPECT_EQ(parse_error("  prior: brownian\n"),
            "s.yaml:3: 'temporal.prior': unknown motion prior 'brownian': expected random_walk or constant_velocity");
  EXPECT_EQ(parse_error("  process_noise: 0\n"), "s.yaml:3: 'temporal.process_noise': expected a number > 0, found 0");
  EXPECT_EQ(parse_error("  process_noise_rot: -1\n"),
            "s.yaml:3: 'temporal.process_noise_rot': expected a number > 0, found -1");
  EXPECT_EQ(parse_error("  sigma: 0\n"), "s.yaml:3: 'temporal.sigma': expected a number in [1e-20, 1e+20], found 0");
  EXPECT_EQ(parse_error("  prior: random_walk\n  window: 0\n"), "s.yaml:4: 'temporal.window': expected an integer in [1, 2147483647], found 0");
  EXPECT_EQ(parse_error("  window: 3000000000\n"), "s.yaml:3: 'temporal.window': expected an integer in [1, 2147483647], found 3000000000");
  EXPECT_EQ(parse_error("  monte_carlo: -2\n"), "s.yaml:3: 'temporal.monte_carlo': expected an integer in [0, 2147483647], found -2");
  EXPECT_EQ(parse_error("  seed: -1\n"), "s.yaml:3: 'temporal.seed': expected an integer >= 0, found -1");
  EXPECT_EQ(parse_error("  windw: 3\n"),
            "s.yaml:3: 'temporal.windw': unknown field (allowed here: prior, process_noise, process_noise_rot, window, "
            "monte_carlo, seed, sigma, trajectories)");
  const std::string head = "  trajectories:\n    - {name: a}\n";  // item [1] on line 5
  EXPECT_EQ(parse_error(head + "    - {kind: spiral}\n"),
            "s.yaml:5: 'temporal.trajectories[1].kind': expected line or circle, found 'spiral'");
  EXPECT_EQ(parse_error(head + "    - {n: 1}\n"), "s.yaml:5: 'temporal.trajectories[1].n': expected an integer in [2, 10000000], found 1");
  EXPECT_EQ(parse_error(head + "    - {n: 2000000000}\n"),
            "s.yaml:5: 'temporal.trajectories[1].n': expected an integer in [2, 10000000], found 2000000000");
  EXPECT_EQ(parse_error(head + "    - {duration: -4}\n"),
            "s.yaml:5: 'temporal.trajectories[1].duration': expected a number > 0, found -4");
  EXPECT_EQ(parse_error(head + "    - {turns: 0}\n"),
            "s.yaml:5: 'temporal.trajectories[1].turns': expected a number > 0, found 0");
  EXPECT_EQ(parse_error(head + "    - {name: a}\n"),
            "s.yaml:5: 'temporal.trajectories[1].name': 'a' names two trajectories, expected unique names");
  EXPECT_EQ(parse_error(head + "    - {name: ../x}\n"),
            "s.yaml:5: 'temporal.trajectories[1].name': expected letters, digits, '_', '-' or '.', found '../x'");
  EXPECT_EQ(parse_error(head + "    - {radius: 1, radus: 2}\n"),
            "s.yaml:5: 'temporal.trajectories[1].radus': unknown field (allowed here: name, kind, n, duration, height, "
            "offset, half_length, radius, turns)");
}

TEST(TemporalOptions, CheckNamesTheOption) {
  TemporalOptions o;
  EXPECT_EQ(error_of([&] { o.check(); }), "no error");
  o.prior.q_rot = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { o.check(); }), "<input>: 'process_noise_rot': expected a number > 0, found inf");
  o = TemporalOptions{};
  o.window = 0;
  EXPECT_EQ(error_of([&] { o.check(); }), "<input>: 'window': expected an integer in [1, 2147483647], found 0");
  TrajectorySpec sp;
  EXPECT_EQ(error_of([&] { sp.check(); }), "no error");
  sp.half_length = 0;
  EXPECT_EQ(error_of([&] { sp.check(); }), "<input>: 'half_length': expected a number > 0, found 0");
  sp = TrajectorySpec{};
  sp.offset = std::nan("");
  EXPECT_EQ(error_of([&] { sp.check(); }), "<input>: 'offset': expected a finite number, found nan");
  // A section assembled in code (as the Python package does) is checked with the list index in the path.
  TemporalSection ts;
  ts.trajectories = TemporalSection::default_trajectories();
  EXPECT_EQ(error_of([&] { ts.check(); }), "no error");
  ts.trajectories[1].spec.n = 1;
  EXPECT_EQ(error_of([&] { ts.check(); }), "<input>: 'trajectories[1].n': expected an integer in [2, 10000000], found 1");
  ts.trajectories[1] = ts.trajectories[0];
  EXPECT_EQ(error_of([&] { ts.check(); }),
            "<input>: 'trajectories[1].name': 'crossing' names two trajectories, expected unique names");
  ts.trajectories.clear();
  ts.sigma = -1.0;
  EXPECT_EQ(error_of([&] { ts.check(); }), "<input>: 'sigma': expected a number in [1e-20, 1e+20], found -1");
}

// The section's schema against docs/scenario.md's hand-written table before it was generated (the
// independent reference): prior random_walk or constant_velocity (random_walk), process_noise > 0 (1e-4),
// process_noise_rot (process_noise's value), window >= 1 (10), monte_carlo >= 0 (0), seed >= 0 (1), sigma
// (none: the scenario's noise) within the noise range [1e-20, 1e20].
TEST(TemporalOptions, SchemaDefaultsAndBoundsAreTheDocumentedOnes) {
  const auto f = config::fields_of<TemporalSection>();
  std::vector<std::string> keys, defaults;
  for (const auto& x : f) keys.push_back(x.path), defaults.push_back(x.default_text);
  EXPECT_EQ(keys, (std::vector<std::string>{"prior", "process_noise", "process_noise_rot", "window", "monte_carlo", "seed", "sigma",
                                            "trajectories"}));
  EXPECT_EQ(defaults, (std::vector<std::string>{"random_walk", "1e-04", "1e-04", "10", "0", "1", "none", ""}));
  EXPECT_EQ(f[0].choices, (std::vector<std::string>{"random_walk", "constant_velocity"}));
  EXPECT_EQ(f[1].allowed, "> 0");
  EXPECT_EQ(f[2].allowed, "> 0");
  EXPECT_TRUE(f[3].bounds.contains(1));
  EXPECT_FALSE(f[3].bounds.contains(0));
  EXPECT_TRUE(f[4].bounds.contains(0));
  EXPECT_FALSE(f[4].bounds.contains(-1));
  EXPECT_EQ(f[5].allowed, ">= 0");
  EXPECT_TRUE(f[6].optional);
  EXPECT_TRUE(f[6].bounds.contains(1e-20) && f[6].bounds.contains(1e20));
  EXPECT_FALSE(f[6].bounds.contains(0.99e-20) || f[6].bounds.contains(1.01e20));
  EXPECT_EQ(f[7].kind, config::FieldKind::Custom);
}

// A trajectory's schema against the prose docs/scenario.md had before its table was generated: kind line
// (or circle), n >= 2 poses (400), duration 4, height 0.5, offset 0.5, half_length 2, radius 1.5, turns 1;
// duration, half_length, radius, turns > 0 (n at most 1e7, TrajectorySpec::check's limit).
TEST(TemporalOptions, TrajectorySchemaDefaultsAndBoundsAreTheDocumentedOnes) {
  const auto f = config::fields_of<NamedTrajectory>();
  std::vector<std::string> keys, defaults, allowed;
  for (const auto& x : f) keys.push_back(x.path), defaults.push_back(x.default_text), allowed.push_back(x.allowed);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "kind", "n", "duration", "height", "offset", "half_length", "radius", "turns"}));
  EXPECT_EQ(defaults, (std::vector<std::string>{"", "line", "400", "4", "0.5", "0.5", "2", "1.5", "1"}));
  EXPECT_EQ(allowed, (std::vector<std::string>{"", "line, circle", "in [2, 10000000]", "> 0", "", "", "> 0", "> 0", "> 0"}));
}
