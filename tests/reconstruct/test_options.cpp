// The reconstruct section's parser and ReconstructOptions::check(): parsed values, defaults, and each
// bad field's exact "file:line: 'field': message".
#include "vsing/reconstruct/options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "vsing/config/schema.h"
#include "vsing/config/yaml_section.h"

using namespace vsing;
using namespace vsing::reconstruct;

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
ReconstructSection parse(const std::string& body) {
  const YamlSection root = YamlSection::parse("name: s\nreconstruct:\n" + body, "s.yaml");
  return parse_reconstruct_section(root.child("reconstruct"));
}
std::string parse_error(const std::string& body) {
  return error_of([&] { parse(body); });
}

}  // namespace

TEST(ReconstructOptions, ParsesEveryKey) {
  const ReconstructSection rs = parse(
      "  cells: 16\n  half_width: 1.5\n  h_min: 0.1\n  h_max: 3\n  box_frame: world\n  cgal: false\n"
      "  pcl: no\n  seed: 7\n  plots: false\n");
  const ReconstructOptions& o = rs.options;
  EXPECT_EQ(o.box.cells, 16);
  EXPECT_DOUBLE_EQ(o.box.half_width, 1.5);
  EXPECT_DOUBLE_EQ(o.box.h_min, 0.1);
  EXPECT_DOUBLE_EQ(o.box.h_max, 3.0);
  EXPECT_EQ(o.box.frame, BoxFrame::World);
  EXPECT_FALSE(o.cgal);
  EXPECT_FALSE(o.pcl);
  EXPECT_EQ(o.seed, 7u);
  EXPECT_FALSE(rs.plots);
}

TEST(ReconstructOptions, DefaultsAreTheStagesAndTheStructs) {
  // An empty mapping: ReconstructOptions' defaults (signed_field.h, options.h) with the stage's 32 cells.
  const YamlSection s = YamlSection::parse("{}", "s.yaml");
  const ReconstructSection rs = parse_reconstruct_section(s);
  const ReconstructOptions d;
  EXPECT_EQ(rs.options.box.cells, 32);
  EXPECT_EQ(d.box.cells, 48);  // the `vsing cylinder` default stays the struct's
  EXPECT_DOUBLE_EQ(rs.options.box.half_width, d.box.half_width);
  EXPECT_DOUBLE_EQ(rs.options.box.h_min, 0.2);
  EXPECT_DOUBLE_EQ(rs.options.box.h_max, 2.0);
  EXPECT_EQ(rs.options.box.frame, BoxFrame::Plane);
  EXPECT_TRUE(rs.options.cgal && rs.options.pcl && rs.plots);
  EXPECT_EQ(rs.options.seed, 1u);
  EXPECT_EQ(ReconstructSection{}.options.box.cells, 32);
  EXPECT_NO_THROW(d.check());
  EXPECT_NO_THROW(rs.options.check());
}

TEST(ReconstructOptions, SectionErrorsNameFileLineAndField) {
  EXPECT_EQ(parse_error("  cells: 3\n"), "s.yaml:3: 'reconstruct.cells': expected an integer in [4, 2000], found 3");
  EXPECT_EQ(parse_error("  h_min: 0\n  cells: 2001\n"), "s.yaml:4: 'reconstruct.cells': expected an integer in [4, 2000], found 2001");
  EXPECT_EQ(parse_error("  cells: 4.5\n"), "s.yaml:3: 'reconstruct.cells': expected an integer, found 4.5");
  EXPECT_EQ(parse_error("  half_width: -1\n"), "s.yaml:3: 'reconstruct.half_width': expected a number > 0, found -1");
  EXPECT_EQ(parse_error("  h_min: 1\n  h_max: 0.5\n"), "s.yaml:4: 'reconstruct.h_max': must exceed h_min");
  // h_max absent (2): the error sits at the section's first key, the line YamlSection gives a mapping.
  EXPECT_EQ(parse_error("  h_min: 2\n"), "s.yaml:3: 'reconstruct.h_max': must exceed h_min");
  EXPECT_EQ(parse_error("  box_frame: camera\n"), "s.yaml:3: 'reconstruct.box_frame': expected 'plane' or 'world', found 'camera'");
  EXPECT_EQ(parse_error("  cgal: maybe\n"), "s.yaml:3: 'reconstruct.cgal': expected true or false, found 'maybe'");
  EXPECT_EQ(parse_error("  seed: -1\n"), "s.yaml:3: 'reconstruct.seed': expected an integer in [0, 4294967295], found -1");
  EXPECT_EQ(parse_error("  cells: 8\n  cels: 8\n"),
            "s.yaml:4: 'reconstruct.cels': unknown field (allowed here: cells, half_width, h_min, h_max, box_frame, "
            "cgal, pcl, seed, plots)");
}

TEST(ReconstructOptions, CheckNamesTheOption) {
  auto bad = [](const std::function<void(ReconstructOptions&)>& change) {
    ReconstructOptions o;
    change(o);
    return error_of([&] { o.check(); });
  };
  EXPECT_EQ(bad([](auto& o) { o.box.cells = 3; }), "<input>: 'cells': expected an integer in [4, 2000], found 3");
  EXPECT_EQ(bad([](auto& o) { o.box.cells = 2000; }), "no error");
  EXPECT_EQ(bad([](auto& o) { o.box.half_width = 0; }), "<input>: 'half_width': expected a number > 0, found 0");
  EXPECT_EQ(bad([](auto& o) { o.box.h_max = o.box.h_min; }), "<input>: 'h_max': must exceed h_min");
  EXPECT_EQ(bad([](auto& o) { o.box.h_min = std::nan(""); }), "<input>: 'h_min': expected a finite number, found nan");
  EXPECT_EQ(bad([](auto& o) { o.epsilon_steps = -0.5; }), "<input>: 'epsilon_steps': expected a number > 0, found -0.5");
  EXPECT_EQ(bad([](auto& o) { o.max_ransac_samples = 0; }), "<input>: 'max_ransac_samples': expected an integer >= 1, found 0");
  EXPECT_EQ(bad([](auto& o) { o.sigma_threshold = -1; }), "<input>: 'sigma_threshold': expected a number >= 0, found -1");
}

TEST(ReconstructOptions, BoxFrameNames) {
  EXPECT_EQ(parse_box_frame("plane"), BoxFrame::Plane);
  EXPECT_EQ(parse_box_frame("world"), BoxFrame::World);
  EXPECT_FALSE(parse_box_frame("Plane").has_value());
  EXPECT_STREQ(box_frame_name(BoxFrame::World), "world");
  EXPECT_STREQ(box_frame_name(BoxFrame::Plane), "plane");
}

// The section's schema against docs/scenario.md's hand-written table before it was generated (the
// independent reference): cells 4 … 2000 (32 in `vsing run`, 48 for `vsing cylinder`), half_width 2,
// h_min 0.2, h_max 2, box_frame plane, cgal and pcl true, seed 0 … 4294967295 (1), plots true.
TEST(ReconstructOptions, SchemaDefaultsAndBoundsAreTheDocumentedOnes) {
  const auto f = config::fields_of<ReconstructSection>();
  std::vector<std::string> keys, defaults, allowed;
  for (const auto& x : f) keys.push_back(x.path), defaults.push_back(x.default_text), allowed.push_back(x.allowed);
  EXPECT_EQ(keys, (std::vector<std::string>{"cells", "half_width", "h_min", "h_max", "box_frame", "cgal", "pcl", "seed", "plots"}));
  EXPECT_EQ(defaults, (std::vector<std::string>{"32", "2", "0.2", "2", "plane", "true", "true", "1", "true"}));
  EXPECT_EQ(allowed, (std::vector<std::string>{"in [4, 2000]", "> 0", "", "", "plane, world", "", "", "in [0, 4294967295]", ""}));
  EXPECT_EQ(config::find_field<ReconstructOptions>("cells")->default_text, "48");
  // The options the section does not set: positive step multiples, at least one RANSAC sample.
  EXPECT_EQ(config::find_field<ReconstructOptions>("epsilon_steps")->allowed, "> 0");
  EXPECT_EQ(config::find_field<ReconstructOptions>("max_ransac_samples")->allowed, ">= 1");
  EXPECT_EQ(config::find_field<ReconstructOptions>("sigma_threshold")->allowed, ">= 0");
  EXPECT_FALSE(config::find_field<ReconstructSection>("epsilon_steps"));
}
