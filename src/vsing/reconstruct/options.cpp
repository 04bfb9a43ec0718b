// Reconstruction options: their check and the parser of the scenario's `reconstruct` section, by their schema.
#include "vsing/reconstruct/options.h"

#include "vsing/config/schema_yaml.h"
#include "vsing/io/input_error.h"

namespace vsing::reconstruct {

void ReconstructOptions::check() const {
  config::check_bounds(*this);
  if (!(box.h_max > box.h_min)) throw InputError("", 0, "h_max", "must exceed h_min");
}

const char* box_frame_name(BoxFrame f) { return f == BoxFrame::World ? "world" : "plane"; }

std::optional<BoxFrame> parse_box_frame(const std::string& name) {
  if (name == "plane") return BoxFrame::Plane;
  if (name == "world") return BoxFrame::World;
  return std::nullopt;
}

config::Choices<BoxFrame> box_frame_choices() {
  return {{BoxFrame::Plane, BoxFrame::World}, [](BoxFrame f) { return std::string(box_frame_name(f)); },
          [](const std::string& name) {
            if (auto f = parse_box_frame(name)) return *f;
            throw Error("expected 'plane' or 'world', found '" + name + "'");
          }};
}

ReconstructOptions ReconstructSection::stage_defaults() {
  ReconstructOptions o;
  o.box.cells = 32;
  return o;
}

ReconstructSection parse_reconstruct_section(const YamlSection& s) {
  ReconstructSection rs;
  config::read_yaml(s, rs);  // the keys, types, bounds and choices of the schema, at their lines
  s.check([&] { rs.options.check(); });  // h_max > h_min
  return rs;
}

}  // namespace vsing::reconstruct
