// The options of a cylinder reconstruction and the scenario's `reconstruct` section: one struct, one
// check() that names the bad field, and the one parser of the section (the CLI only calls these).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "vsing/reconstruct/signed_field.h"

namespace vsing {
class YamlSection;  // vsing/config/yaml_section.h: only the parser needs it, not this header's users
}

namespace vsing::reconstruct {

struct ReconstructOptions {
  AutoBoxOptions box;             ///< the sweep when samples are made on the fly
  double epsilon_steps = 0.25;    ///< RANSAC inlier threshold, in grid steps (smallest step)
  double cluster_steps = 3.0;     ///< CGAL cluster_epsilon, in grid steps
  double polish_steps = 1.0;      ///< polish uses samples within this many steps of the RANSAC guess
  std::size_t max_ransac_samples = 4000;  ///< RANSACs see a deterministic stride subsample of this size
  unsigned seed = 1;
  bool cgal = true, pcl = true;
  double valley_zero_tol = 0.1;   ///< sigma_min_valleys
  double sigma_threshold = 0;     ///< scattered σ_min clouds: threshold (0: the 2 % quantile)
  std::string field;              ///< cloud field to use ("" = automatic)

  /// Throws InputError("", 0, field, message) for the first bad option, `field` being its scenario key
  /// (cells, half_width, h_min, h_max) or member name (epsilon_steps, ...): cells in [4, 2000], half_width
  /// > 0, h_max > h_min, finite heights, the step multiples > 0, max_ransac_samples >= 10, valley_zero_tol
  /// and sigma_threshold >= 0. The section parser re-throws it at the key's line; the CLI under its flag.
  void check() const;
};

/// The box frame's name in scenarios and on the command line: plane or world.
const char* box_frame_name(BoxFrame f);
/// "plane" or "world"; nullopt for anything else.
std::optional<BoxFrame> parse_box_frame(const std::string& name);

/// The `reconstruct` section: the options of the `cylinder` stage of `vsing run` and whether it draws.
struct ReconstructSection {
  /// ReconstructOptions' defaults with a 32-cell box (a fraction of a second), the stage's default.
  static ReconstructOptions stage_defaults();
  ReconstructOptions options = stage_defaults();
  bool plots = true;
};

/// Parses a `reconstruct` section (keys cells, half_width, h_min, h_max, box_frame, cgal, pcl, seed,
/// plots; all optional). Throws InputError with the file, the line and the dotted path of the bad field
/// (`s.yaml:7: 'reconstruct.cells': expected an integer in [4, 2000]`), an unknown key included. A
/// section built from text works too: YamlSection::parse("cells: 16", "cli").
ReconstructSection parse_reconstruct_section(const YamlSection& section);

}  // namespace vsing::reconstruct
