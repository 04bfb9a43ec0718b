// The quick map from a typed request: the same spec as the `sweep:` section it stands for, and every bad
// request an InputError whose field is the request's own member (the command line and Python name it
// after that member: tests/apps/test_cli_quick_map.cpp, tests/python/test_sweep.py).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "map_test_util.h"
#include "vsing/map/map_spec_json.h"
#include "vsing/map/quick_map.h"

#include <nlohmann/json.hpp>

namespace vsing::map {
namespace {

using test::map_scenario;
using test::maps_of;

const Scenario& scene() {
  static const Scenario sc = map_scenario("  maps: []\n");
  return sc;
}

// The request's error (field, message); ("", "") when it is accepted.
std::pair<std::string, std::string> error_of(const QuickMapRequest& q) {
  try {
    (void)quick_map(q, scene());
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "") << e.what();
    EXPECT_EQ(e.line(), 0) << e.what();
    return {e.field(), e.message()};
  }
  return {"", ""};
}

QuickMapRequest plane() {
  QuickMapRequest q;
  q.slice = "z=0.5";
  q.extent = {-0.3, 0.3, -0.2, 0.2};
  q.resolution = {7, 5};
  return q;
}

// The spec of a request equals the spec of the section written by hand (its JSON holds every member that
// determines the samples: grid, orientation, fields, threshold, fov, chunk size).
void expect_same_spec(const QuickMapRequest& q, const std::string& section_map) {
  const auto want = maps_of(map_scenario("  maps:\n    - " + section_map + "\n"));
  ASSERT_EQ(want.size(), 1u);
  EXPECT_EQ(to_json(quick_map(q, scene())).dump(), to_json(want[0]).dump()) << section_map;
}

TEST(QuickMap, EachKindIsTheSectionItStandsFor) {
  expect_same_spec(plane(), "{name: slice, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5]}");
  QuickMapRequest x = plane();
  x.slice = "x=0.25";
  expect_same_spec(x, "{name: slice, type: plane, origin: [0.25, 0, 0], u_axis: [0, 1, 0], v_axis: [0, 0, 1], "
                      "extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5]}");
  QuickMapRequest y = plane();
  y.slice = "y=-0.1";
  expect_same_spec(y, "{name: slice, type: plane, origin: [0, -0.1, 0], u_axis: [1, 0, 0], v_axis: [0, 0, 1], "
                      "extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5]}");
  QuickMapRequest v = plane();
  v.slice = "vertical";
  v.azimuth_deg = 30;
  v.name = "v";
  expect_same_spec(v, "{name: v, type: vertical, azimuth_deg: 30, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5]}");
  QuickMapRequest b;
  b.slice = "box";
  b.extent = {0, 1, 0, 2, 0.3, 3};
  b.resolution = {2, 3, 4};
  b.fields = {"sigma_min", "valid"};
  expect_same_spec(b, "{name: slice, type: box, extent: [0, 1, 0, 2, 0.3, 3], resolution: [2, 3, 4], fields: [sigma_min, valid]}");
  QuickMapRequest c;
  c.slice = "cylindrical";
  c.r = {0.05, 0.15};
  c.z = {0.3, 0.4};
  c.theta_deg = {0, 90};
  c.resolution = {3};
  c.singular_threshold = 0.01;
  expect_same_spec(c, "{name: slice, type: cylindrical, r: [0.05, 0.15], z: [0.3, 0.4], theta_deg: [0, 90], resolution: 3, "
                      "singular_threshold: 0.01}");
}

TEST(QuickMap, OrientationsAreThePolicies) {
  QuickMapRequest q = plane();
  q.look_at = std::string("0.01,0.02,0.03");
  q.roll_deg = 15;
  expect_same_spec(q, "{name: slice, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5], "
                      "orientation: {policy: look_at, target: [0.01, 0.02, 0.03], roll_deg: 15}}");
  q.look_at = std::vector<double>{0.01, 0.02, 0.03};  // the same target as a point
  expect_same_spec(q, "{name: slice, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5], "
                      "orientation: {policy: look_at, target: [0.01, 0.02, 0.03], roll_deg: 15}}");
  q.look_at = std::string("circumcentre");
  q.cone = {4, 12.5};
  q.seed = 9;
  expect_same_spec(q, "{name: slice, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5], "
                      "orientation: {policy: cone, target: circumcentre, roll_deg: 15, count: 4, half_angle_deg: 12.5, seed: 9}}");
  QuickMapRequest f = plane();
  const double h = std::sqrt(0.5);
  f.fixed = {h, h, 0, 0};
  f.look_at = std::string("centroid");  // fixed wins, as --fixed does over --look-at
  expect_same_spec(f, "{name: slice, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5], "
                      "orientation: {policy: fixed, quaternion: [0.70710678118654757, 0.70710678118654757, 0, 0]}}");
}

TEST(QuickMap, APoseListKeepsItsFileOrientationsUnlessToldWhereToLook) {
  const auto dir = std::filesystem::temp_directory_path() / "vsing_test_quick_map";
  std::filesystem::create_directories(dir);
  const auto file = dir / "poses.csv";
  std::ofstream(file) << "cx,cy,cz,qw,qx,qy,qz\n0.01,0.02,0.5,0,1,0,0\n0.03,-0.02,0.6,0,1,0,0\n";
  QuickMapRequest q;
  q.poses = file.string();
  const MapSpec s = quick_map(q, scene());
  EXPECT_EQ(s.grid.kind, GridKind::List);
  EXPECT_EQ(s.grid.size(), 2u);
  EXPECT_EQ(s.orientation.kind, OrientationKind::File);
  q.look_at = std::string("centroid");
  EXPECT_EQ(quick_map(q, scene()).orientation.kind, OrientationKind::LookAt);
  // An error inside the file keeps the file and its line.
  std::ofstream(file) << "cx,cy,cz,qw,qx,qy,qz\n0.01,0.02,0.5,0,1,0,0\n0.03,x,0.6,0,1,0,0\n";
  try {
    (void)quick_map(q, scene());
    ADD_FAILURE() << "a bad pose file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string()) << e.what();
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(QuickMap, ErrorsNameTheRequestsMembers) {
  // Expected (member, message): the messages of this library (quick_map.cpp) and of the section's parser
  // (map_spec.cpp), the member the one the caller gave.
  using E = std::pair<std::string, std::string>;
  QuickMapRequest q = plane();
  q.slice = "w=1";
  EXPECT_EQ(error_of(q), E("slice", "expected x=VALUE, y=VALUE, z=VALUE, vertical, box or cylindrical, found 'w=1'"));
  q = plane();
  q.extent = {0, 1};
  EXPECT_EQ(error_of(q), E("extent", "expected 4 numbers (u_lo, u_hi, v_lo, v_hi), found 2: [0, 1]"));
  q = plane();
  q.extent = {0.3, -0.3, -0.2, 0.2};
  EXPECT_EQ(error_of(q), E("extent", "inverted range [0.3, -0.3]: expected lo < hi"));
  q = plane();
  q.cone = {2.5, 10};
  EXPECT_EQ(error_of(q), E("cone", "expected K, the orientations per centre, a whole number, found 2.5"));
  q.cone = {0, 10};
  EXPECT_EQ(error_of(q), E("cone", "expected an integer in [1, 100000], found 0"));
  q = plane();
  q.fixed = {2, 0, 0, 0};
  EXPECT_EQ(error_of(q).first, "fixed");
  q = plane();
  q.look_at = std::vector<double>{0, 0};
  EXPECT_EQ(error_of(q).first, "look_at");
  q.look_at = std::string("nowhere");
  EXPECT_EQ(error_of(q), E("look_at", "expected 'centroid', 'circumcentre' or a point [x, y, z], found 'nowhere'"));
  q = plane();
  q.roll_deg = std::nan("");
  EXPECT_EQ(error_of(q).first, "roll_deg");
  q = plane();
  q.singular_threshold = 0;
  EXPECT_EQ(error_of(q), E("singular_threshold", "expected a number in (0, 1], found 0"));
  q = plane();
  q.fields = {"sigma_7"};
  EXPECT_EQ(error_of(q).first, "fields");
  q = plane();
  q.resolution = {0};
  EXPECT_EQ(error_of(q), E("resolution", "expected integer resolutions in [1, 1e9], found 0"));
  q = plane();
  q.name = std::string("a/b");
  EXPECT_EQ(error_of(q), E("name", "expected letters, digits, '_' or '-', found 'a/b'"));
  q = plane();
  q.fov = true;  // the scenario has no camera
  EXPECT_EQ(error_of(q).first, "fov");
  q = QuickMapRequest();
  q.slice = "cylindrical";
  q.z = {0, 1};
  EXPECT_EQ(error_of(q), E("r", "expected 2 numbers (lo, hi: radii about the cylinder's axis), found none"));
  q = QuickMapRequest();
  EXPECT_EQ(error_of(q), E("slice", "expected x=VALUE, y=VALUE, z=VALUE, vertical, box or cylindrical (or a pose file, poses)"));
  q = plane();
  q.poses = "p.csv";
  EXPECT_EQ(error_of(q).first, "slice");
}

}  // namespace
}  // namespace vsing::map
