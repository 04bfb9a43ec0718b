// The options of the temporal analysis and the scenario's `temporal` section (prior, noise, window, Monte
// Carlo, generated trajectories): plain structs, check() naming the bad field, and the section's one parser.
#pragma once

#include <climits>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/noise_range.h"
#include "vsing/temporal/batch_information.h"
#include "vsing/temporal/trajectory.h"

namespace vsing {
class YamlSection;  // vsing/config/yaml_section.h: only the parser needs it, not this header's users
}

namespace vsing::temporal {

struct TemporalOptions {
  PriorOptions prior;
  int window = 10;          ///< steps of the finite-memory causal tracker
  int monte_carlo = 0;      ///< smoother runs for the empirical check (0: none)
  std::uint64_t seed = 1;

  template <class Self, class V>
  static void schema(Self& o, V& v) {
    PriorOptions::schema(o.prior, v);
    v.integer("window", o.window, config::in_range(1, INT_MAX), "steps", "steps of the finite-memory causal tracker");
    v.integer("monte_carlo", o.monte_carlo, config::in_range(0, INT_MAX), "",
              "Gauss–Newton smoother runs per trajectory, the empirical check (0: none)");
    v.integer("seed", o.seed, config::at_least(0), "", "seed of the Monte Carlo runs (run i uses seed + i)");
  }

  /// Throws InputError("", 0, field, message) for the first option outside its schema's bounds, `field`
  /// being its scenario key: process_noise, process_noise_rot (finite, > 0), window (>= 1), monte_carlo (>= 0).
  void check() const;
};

/// A generated trajectory of the section, under its name (the output sub-directory).
struct NamedTrajectory {
  std::string name;
  TrajectorySpec spec;

  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.custom("name", "text",
             "letters, digits, `_`, `-`, `.`, unique: it names the output directory (default `trajectory1`, … by position)");
    TrajectorySpec::schema(o.spec, v);
  }
};

/// The `temporal` section: the analysis options, the image noise of this stage, the trajectories.
struct TemporalSection {
  TemporalOptions options;
  std::optional<double> sigma;                ///< σ overriding the scenario's noise, normalized units
  std::vector<NamedTrajectory> trajectories;  ///< empty: the stage runs default_trajectories()

  template <class Self, class V>
  static void schema(Self& o, V& v) {
    TemporalOptions::schema(o.options, v);
    v.number("sigma", o.sigma, config::in_range(kMinNoiseSigma, kMaxNoiseSigma), "normalized",
             "image noise of this stage, overriding the scenario's `noise` (default: the scenario's)");
    v.custom("trajectories", "list of mappings",
             "generated trajectories, below (default: `crossing`, a default line, and `around`, a default circle)");
  }

  /// The stage's trajectories when the section lists none: "crossing" (a default line, crossing the
  /// cylinder twice) and "around" (a default circle outside it).
  static std::vector<NamedTrajectory> default_trajectories();
  /// The schema's bounds (options, sigma), and every trajectory (field "trajectories[i].KEY"): a name of letters,
  /// digits, '_', '-', '.' (not "." or ".."), unique, and TrajectorySpec::check().
  void check() const;
};

/// Parses a `temporal` section (keys prior, process_noise, process_noise_rot, sigma, window, monte_carlo,
/// seed, trajectories; all optional; process_noise_rot defaults to process_noise). Throws InputError with
/// the file, the line and the dotted path of the bad field (`s.yaml:5: 'temporal.window': expected an
/// integer >= 1`), an unknown key included. A section built from text works too:
/// YamlSection::parse("window: 4", "cli").
TemporalSection parse_temporal_section(const YamlSection& section);

}  // namespace vsing::temporal
