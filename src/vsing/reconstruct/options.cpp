// Reconstruction options: their checks and the parser of the scenario's `reconstruct` section.
#include "vsing/reconstruct/options.h"

#include <cmath>
#include <limits>

#include "vsing/core/format_number.h"
#include "vsing/io/input_error.h"
#include "vsing/config/yaml_section.h"

namespace vsing::reconstruct {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& message) { throw InputError("", 0, field, message); }

// The same wording as YamlSection::positive, so a value is refused in the same words from YAML and flags.
void require_positive(double v, const std::string& field) {
  if (!(v > 0) || !std::isfinite(v)) bad(field, "expected a number > 0, found " + format_number(v));
}
void require_nonnegative(double v, const std::string& field) {
  if (!(v >= 0) || !std::isfinite(v)) bad(field, "expected a number >= 0, found " + format_number(v));
}
void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) bad(field, "expected a finite number, found " + format_number(v));
}

}  // namespace

void ReconstructOptions::check() const {
  if (box.cells < 4 || box.cells > 2000) bad("cells", "expected an integer in [4, 2000]");
  require_positive(box.half_width, "half_width");
  require_finite(box.h_min, "h_min");
  require_finite(box.h_max, "h_max");
  if (!(box.h_max > box.h_min)) bad("h_max", "must exceed h_min");
  require_positive(epsilon_steps, "epsilon_steps");
  require_positive(cluster_steps, "cluster_steps");
  require_positive(polish_steps, "polish_steps");
  if (max_ransac_samples < 1) bad("max_ransac_samples", "expected an integer >= 1");
  require_nonnegative(valley_zero_tol, "valley_zero_tol");
  require_nonnegative(sigma_threshold, "sigma_threshold");
}

const char* box_frame_name(BoxFrame f) { return f == BoxFrame::World ? "world" : "plane"; }

std::optional<BoxFrame> parse_box_frame(const std::string& name) {
  if (name == "plane") return BoxFrame::Plane;
  if (name == "world") return BoxFrame::World;
  return std::nullopt;
}

ReconstructOptions ReconstructSection::stage_defaults() {
  ReconstructOptions o;
  o.box.cells = 32;
  return o;
}

ReconstructSection parse_reconstruct_section(const YamlSection& s) {
  s.allow_only({"cells", "half_width", "h_min", "h_max", "box_frame", "cgal", "pcl", "seed", "plots"});
  ReconstructSection rs;
  ReconstructOptions& o = rs.options;
  // Integers are range-checked here before they are narrowed; everything else by check().
  const long cells = s.integer("cells", o.box.cells);
  if (cells < 4 || cells > 2000) s.fail("cells", "expected an integer in [4, 2000]");
  o.box.cells = static_cast<int>(cells);
  // positive() checks the sign as check() does, in the same words, at the key's line.
  o.box.half_width = s.positive("half_width", o.box.half_width);
  o.box.h_min = s.number("h_min", o.box.h_min);
  o.box.h_max = s.number("h_max", o.box.h_max);
  const std::string frame = s.string("box_frame", box_frame_name(o.box.frame));
  if (auto f = parse_box_frame(frame)) o.box.frame = *f;
  else s.fail("box_frame", "expected 'plane' or 'world', found '" + frame + "'");
  o.cgal = s.boolean("cgal", o.cgal);
  o.pcl = s.boolean("pcl", o.pcl);
  const long seed = s.integer("seed", o.seed);
  if (seed < 0 || seed > static_cast<long>(std::numeric_limits<unsigned>::max()))
    s.fail("seed", "expected an integer in [0, " + std::to_string(std::numeric_limits<unsigned>::max()) + "]");
  o.seed = static_cast<unsigned>(seed);
  rs.plots = s.boolean("plots", rs.plots);
  s.check([&] { o.check(); });
  return rs;
}

}  // namespace vsing::reconstruct
