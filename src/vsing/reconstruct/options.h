// The options of a cylinder reconstruction and the scenario's `reconstruct` section: one struct with its
// schema (config/schema.h: keys, defaults, bounds, docs), one check() that names the bad field, and the one
// parser of the section (the CLI only calls these).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "vsing/config/schema.h"
#include "vsing/reconstruct/signed_field.h"

namespace vsing {
class YamlSection;  // vsing/config/yaml_section.h: only the parser needs it, not this header's users
}

namespace vsing::reconstruct {

/// The box frame's name in scenarios and on the command line: plane or world.
const char* box_frame_name(BoxFrame f);
/// "plane" or "world"; nullopt for anything else.
std::optional<BoxFrame> parse_box_frame(const std::string& name);
/// The frame's choices in the schema: the names above, vsing::Error "expected 'plane' or 'world', found '…'".
config::Choices<BoxFrame> box_frame_choices();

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

  /// The options a scenario's `reconstruct` section sets (and `vsing cylinder`'s flags): the box (flat, as
  /// the section writes it), the fits, the seed.
  template <class Self, class V>
  static void scenario_schema(Self& o, V& v) {
    v.integer("cells", o.box.cells, config::in_range(4, 2000), "",
              "grid cells along the longest side of the automatic box (memory grows as cells³)");
    v.number("half_width", o.box.half_width, config::greater_than(0), "circumradii",
             "in-plane half-width of the box around the circumcentre");
    v.number("h_min", o.box.h_min, config::any_number(), "circumradii", "lowest height above the points' plane");
    v.number("h_max", o.box.h_max, config::any_number(), "circumradii", "highest height above the points' plane (> h_min)");
    v.choice("box_frame", o.box.frame, box_frame_choices(),
             "plane: box axes = the triangle's e1, e2, n; world: an axis-aligned box around the same region");
    v.flag("cgal", o.cgal, "run CGAL's Efficient_RANSAC cylinder fit");
    v.flag("pcl", o.pcl, "run PCL's SAC segmentation cylinder fit");
    v.integer("seed", o.seed, config::in_range(0, 4294967295.0), "", "seed of CGAL's RANSAC");
  }
  /// Every option: the scenario's, then the fits' tuning (set from code and Python only).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    scenario_schema(o, v);
    v.number("epsilon_steps", o.epsilon_steps, config::greater_than(0), "grid steps", "RANSAC inlier threshold (smallest step)");
    v.number("cluster_steps", o.cluster_steps, config::greater_than(0), "grid steps", "CGAL's cluster_epsilon");
    v.number("polish_steps", o.polish_steps, config::greater_than(0), "grid steps",
             "the polish uses the samples within this of the RANSAC guess");
    v.integer("max_ransac_samples", o.max_ransac_samples, config::at_least(1), "",
              "the RANSACs see a deterministic stride subsample of this size");
    v.number("valley_zero_tol", o.valley_zero_tol, config::at_least(0), "", "sigma_min valleys: tolerance of a zero");
    v.number("sigma_threshold", o.sigma_threshold, config::at_least(0), "",
             "scattered sigma_min samples: the threshold (0: the 2 % quantile)");
    v.text("field", o.field, "the samples' field to use (empty: g, signed_field, det_signed, det_identity, det_L, else sigma_min)");
  }

  /// Throws InputError("", 0, field, message) for the first bad option, `field` being its key in the schema
  /// (cells, half_width, h_min, h_max, ..., epsilon_steps, ...): the schema's bounds (numbers finite), then
  /// h_max > h_min. The section parser re-throws it at the key's line; the CLI under its flag.
  void check() const;
};

/// The `reconstruct` section: the options of the `cylinder` stage of `vsing run` and whether it draws.
struct ReconstructSection {
  /// ReconstructOptions' defaults with a 32-cell box (a fraction of a second), the stage's default.
  static ReconstructOptions stage_defaults();
  ReconstructOptions options = stage_defaults();
  bool plots = true;

  template <class Self, class V>
  static void schema(Self& o, V& v) {
    ReconstructOptions::scenario_schema(o.options, v);
    v.flag("plots", o.plots, "draw the PNGs");
  }
};

/// Parses a `reconstruct` section (keys cells, half_width, h_min, h_max, box_frame, cgal, pcl, seed,
/// plots; all optional). Throws InputError with the file, the line and the dotted path of the bad field
/// (`s.yaml:7: 'reconstruct.cells': expected an integer in [4, 2000]`), an unknown key included. A
/// section built from text works too: YamlSection::parse("cells: 16", "cli").
ReconstructSection parse_reconstruct_section(const YamlSection& section);

}  // namespace vsing::reconstruct
