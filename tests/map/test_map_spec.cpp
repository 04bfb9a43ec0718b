// Pose sets and the `sweep:` section: grid geometry, and field-level errors for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "map_test_util.h"

namespace vsing::map {
namespace {

using test::map_scenario;
using test::maps_of;

std::string error_of(const std::string& sweep_yaml) {
  try {
    maps_of(map_scenario(sweep_yaml));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MapSpec, GridsPlaceTheirSamplesWhereTheySay) {
  const auto maps = maps_of(map_scenario(
      "  maps:\n"
      "    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5]}\n"
      "    - {name: v, type: vertical, extent: [-0.2, 0.2, 0.1, 0.5], resolution: [5, 3]}\n"
      "    - {name: b, type: box, extent: [0, 1, 0, 2, 0, 3], resolution: [2, 3, 4]}\n"
      "    - {name: c, type: cylindrical, r: [0.05, 0.15], theta_deg: [0, 90], z: 0.4, resolution: [3, 2, 1]}\n"));
  ASSERT_EQ(maps.size(), 4u);
  const auto& h = maps[0].grid;
  EXPECT_EQ(h.size(), 35u);
  // first axis fastest: index 8 = (u index 1, v index 1) → (-0.2, -0.1, 0.5)
  EXPECT_TRUE(h.position(8).isApprox(Vec3(-0.2, -0.1, 0.5), 1e-15));
  const Cylinder cyl = singularity_cylinder(map_scenario("  maps: []\n").points);
  // vertical: u = 0 column is the cylinder's axis; its u = ±r nodes (none here) would be on the cylinder
  const auto& v = maps[1].grid;
  EXPECT_NEAR(cyl.axis_distance(v.position(2)), 0.0, 1e-15);            // u index 2 → u = 0
  EXPECT_NEAR(cyl.axis_distance(v.position(0)), 0.2, 1e-15);            // u = −0.2
  EXPECT_NEAR(std::abs((v.position(10) - cyl.center).dot(cyl.axis)), 0.5, 1e-15);  // v index 2 → height 0.5
  EXPECT_TRUE(maps[2].grid.position(23).isApprox(Vec3(1, 2, 3)));
  const auto& c = maps[3].grid;
  EXPECT_EQ(c.size(), 6u);
  for (std::uint64_t i = 0; i < 6; ++i) EXPECT_NEAR(cyl.axis_distance(c.position(i)), 0.05 + 0.05 * (i % 3), 1e-15);
  EXPECT_NEAR(c.position(5).z(), 0.4, 1e-15);
}

TEST(MapSpec, BadInputGetsAFieldLevelMessage) {
  const std::string h = "  maps:\n    - {name: h, type: horizontal, height: 0.5, ";
  EXPECT_NE(error_of(h + "extent: [0.3, -0.3, -0.3, 0.3]}\n").find("inverted range"), std::string::npos);
  EXPECT_NE(error_of(h + "extent: [0.3, 0.3, -0.3, 0.3]}\n").find("empty range"), std::string::npos);
  EXPECT_NE(error_of(h + "extent: [-0.3, 0.3, -0.3, 0.3], resolution: 0}\n").find("resolution"), std::string::npos);
  const std::string unk = error_of(h + "extent: [-0.3, 0.3, -0.3, 0.3], fields: [sigma_min, bogus]}\n");
  EXPECT_NE(unk.find("unknown metric 'bogus'"), std::string::npos) << unk;
  EXPECT_NE(unk.find("test.yaml"), std::string::npos) << unk;  // file named
  EXPECT_NE(error_of(h + "extent: [-0.3, 0.3]}\n").find("expected 4 numbers"), std::string::npos);
  EXPECT_NE(error_of("  maps:\n    - {name: x, type: sphere}\n").find("expected horizontal"), std::string::npos);
  EXPECT_NE(error_of(h + "extent: [-0.3, 0.3, -0.3, 0.3], colour: red}\n").find("colour"), std::string::npos);
  EXPECT_NE(error_of(h + "extent: [-0.3, 0.3, -0.3, 0.3], fov: true}\n").find("camera"), std::string::npos);
  EXPECT_NE(error_of(h + "extent: [-0.3, 0.3, -0.3, 0.3], orientation: {policy: cone, half_angle_deg: 95}}\n").find("half_angle_deg"),
            std::string::npos);
}

// One name per quantity: σ_min and σ_max of L are sigma_min and sigma_max in a plain map as in a cone map's aggregates
// (sigma_min_min, ...) and in the servo's and singular set's outputs; sigma_6 and sigma_1 (the spectrum's
// indices, as `vsing eval` numbers them) resolve to them; a name that is not a field is refused with the list,
// and the hint is true for the map: "aggregated over orientations" only in a cone map.
TEST(MapSpec, FieldNamesHaveOneNameAndTrueHints) {
  const std::string h = "  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], ";
  auto fields = [&](const std::string& f) { return maps_of(map_scenario(h + "fields: [" + f + "]}\n"))[0].fields; };
  EXPECT_EQ(fields("sigma_min"), std::vector<std::string>({"sigma_min"}));
  EXPECT_EQ(fields("sigma_6"), std::vector<std::string>({"sigma_min"}));
  EXPECT_EQ(fields("sigma_1, sigma_min"), std::vector<std::string>({"sigma_max", "sigma_min"}));
  const auto all = maps_of(map_scenario(h + "}\n"))[0].fields;
  EXPECT_EQ(std::count(all.begin(), all.end(), "sigma_min"), 1);
  EXPECT_EQ(std::count(all.begin(), all.end(), "sigma_6"), 0);
  const std::string plain = error_of(h + "fields: [lambda_min]}\n");
  EXPECT_NE(plain.find("unknown metric 'lambda_min' (did you mean lambda_min_F?); available: "), std::string::npos) << plain;
  EXPECT_EQ(plain.find("aggregated"), std::string::npos) << plain;
  EXPECT_NE(plain.find("sigma_min, rank"), std::string::npos) << plain;  // the list of fields
  const std::string cone = error_of(h + "orientation: {policy: cone, count: 2, half_angle_deg: 5}, fields: [lambda_min]}\n");
  EXPECT_NE(cone.find("(this map has it aggregated over orientations: lambda_min_F_min, lambda_min_F_max, lambda_min_F_mean)"),
            std::string::npos) << cone;
}

// Sizes a user controls, with their products checked for overflow: 4194304³ wraps 2⁶⁴ (to 0), and
// 769546 × 494770 × 48448661 wraps to exactly 4; both were once accepted as tiny maps.
TEST(MapSpec, SampleCountsAreOverflowCheckedAndBounded) {
  const std::string b = "  maps:\n    - {name: b, type: box, extent: [-1, 1, -1, 1, 0.1, 1], ";
  const std::string wrap = error_of(b + "resolution: 4194304}\n");
  EXPECT_NE(wrap.find("the map has 4194304 × 4194304 × 4194304 = more than 2^64 (overflow) samples, expected at most 1e12"),
            std::string::npos) << wrap;
  EXPECT_NE(wrap.find("test.yaml:"), std::string::npos) << wrap;
  const std::string four = error_of(b + "resolution: [769546, 494770, 48448661]}\n");
  EXPECT_NE(four.find("769546 × 494770 × 48448661 = more than 2^64 (overflow)"), std::string::npos) << four;
  const std::string big = error_of(b + "resolution: [100000, 100000, 1001]}\n");
  EXPECT_NE(big.find("= 10010000000000 samples, expected at most 1e12: split the extent"), std::string::npos) << big;
  EXPECT_EQ(error_of(b + "resolution: [10000, 10000, 10000]}\n"), "");  // exactly 1e12 is allowed
  EXPECT_EQ(checked_sample_count(maps_of(map_scenario(b + "resolution: [2, 3, 5]}\n"))[0].grid, "", 0, ""), 30u);
}

TEST(MapSpec, ScalesNamesAndAngleSpansAreChecked) {
  const std::string h = "  maps:\n    - {type: horizontal, height: 0.5, ";
  const std::string huge = error_of(h + "extent: [-1e308, 1e308, -0.3, 0.3]}\n");
  EXPECT_NE(huge.find("out of the supported scale: expected bounds within ±1e12"), std::string::npos) << huge;
  EXPECT_NE(error_of("  maps:\n    - {type: horizontal, height: 1e300, extent: [-1, 1, -1, 1]}\n").find("'sweep.maps[0].height': out of the supported scale"),
            std::string::npos);
  EXPECT_NE(error_of(h + "name: \"\", extent: [-1, 1, -1, 1]}\n").find("expected a non-empty name"), std::string::npos);
  const std::string th = error_of("  maps:\n    - {type: cylindrical, r: [0, 0.1], z: [0.1, 0.5], theta_deg: [0, 720]}\n");
  EXPECT_NE(th.find("'sweep.maps[0].theta_deg': expected a span of at most 360 degrees"), std::string::npos) << th;
}

// A spec built in code (a library or Python user) gets the parser's checks from check(), naming the
// member by its scenario key; every parsed spec passes it.
TEST(MapSpec, CheckNamesTheBadMember) {
  const auto field_of = [](const MapSpec& m) -> std::string {
    try {
      m.check();
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  const std::vector<MapSpec> parsed = maps_of(map_scenario(
      "  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: [5, 5]}\n"
      "    - {name: c, type: box, extent: [-1, 1, -1, 1, 0.2, 1], resolution: 3,"
      " orientation: {policy: cone, count: 3, half_angle_deg: 5}}\n"));
  for (const MapSpec& m : parsed) EXPECT_EQ(field_of(m), "") << m.name;
  MapSpec m = parsed[0];
  m.name = "a b";
  EXPECT_EQ(field_of(m), "name");
  m = parsed[0], m.grid.a.hi = -1;  // inverted u range
  EXPECT_EQ(field_of(m), "u");
  m = parsed[0], m.grid.b.n = 0;
  EXPECT_EQ(field_of(m), "v");
  m = parsed[0], m.grid.e_v = m.grid.e_u;
  EXPECT_EQ(field_of(m), "v_axis");
  m = parsed[0], m.grid.a.n = m.grid.b.n = 2000000;  // 4e12 samples > kMaxSamples (1e12)
  EXPECT_EQ(field_of(m), "resolution");
  m = parsed[0], m.chunk_size = 0;
  EXPECT_EQ(field_of(m), "chunk_size");
  m = parsed[0], m.singular_threshold = 0;
  EXPECT_EQ(field_of(m), "singular_threshold");
  m = parsed[0], m.fields.clear();
  EXPECT_EQ(field_of(m), "fields");
  m = parsed[1], m.orientation.count = 0;
  EXPECT_EQ(field_of(m), "orientation.count");
  m = parsed[1], m.orientation.half_angle = M_PI / 2;
  EXPECT_EQ(field_of(m), "orientation.half_angle_deg");
  m = parsed[0], m.orientation.kind = OrientationKind::Fixed, m.orientation.w_R_c = 2 * Mat3::Identity();
  EXPECT_EQ(field_of(m), "orientation.quaternion");
}

// The schema of the sweep section, of a map and of its orientation against what docs/scenario.md's
// hand-written tables said before they were generated from it (the independent reference): `sweep`
// singular_threshold 1e-3 in (0, 1], fov false, chunk_size 16384 in 1 … 4194304; a cone's count 8 in
// 1 … 100000, seed 1.
TEST(MapSpec, SchemaDefaultsAndBoundsAreTheDocumentedOnes) {
  const auto f = config::fields_of<SweepDefaults>();
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].path, "singular_threshold");
  EXPECT_EQ(f[0].default_text, "0.001");
  EXPECT_EQ(f[0].allowed, "in (0, 1]");
  EXPECT_FALSE(f[0].bounds.contains(0));
  EXPECT_TRUE(f[0].bounds.contains(1));
  EXPECT_FALSE(f[0].bounds.contains(1 + 1e-12));
  EXPECT_EQ(f[1].path, "fov");
  EXPECT_EQ(f[1].default_text, "false");
  EXPECT_EQ(f[2].path, "chunk_size");
  EXPECT_EQ(f[2].default_text, "16384");
  EXPECT_EQ(f[2].allowed, "in [1, 4194304]");
  EXPECT_EQ(f[3].path, "maps");
  EXPECT_EQ(f[3].kind, config::FieldKind::Custom);
  const auto count = config::find_field<MapSpec>("orientation.count");
  ASSERT_TRUE(count);
  EXPECT_EQ(count->default_text, "8");
  EXPECT_EQ(count->allowed, "in [1, 100000]");
  EXPECT_EQ(config::find_field<MapSpec>("orientation.seed")->default_text, "1");
  const auto policy = config::find_field<MapSpec>("orientation.policy");
  ASSERT_TRUE(policy);
  EXPECT_EQ(policy->default_text, "look_at");
  EXPECT_EQ(policy->allowed, "look_at, fixed, cone, file");
  // A map's keys: the common ones, the three it shares with the section, every grid type's.
  EXPECT_EQ(config::keys_of<MapSpec>(),
            (std::vector<std::string>{"name", "type", "orientation", "fields", "singular_threshold", "fov", "chunk_size", "height",
                                      "azimuth_deg", "origin", "u_axis", "v_axis", "extent", "resolution", "r", "theta_deg", "z",
                                      "poses_file", "pose_format"}));
  // The struct's 10° default is the scenario's half_angle_deg default (10 · π/180 rad).
  EXPECT_DOUBLE_EQ(OrientationPolicy{}.half_angle, 10 * M_PI / 180);
}

// The section's values are every map's defaults; a map's own key overrides; bounds are the schema's, at
// the key's line, for the section and for a map.
TEST(MapSpec, SectionDefaultsAreInheritedAndCheckedAtTheirKey) {
  const auto maps = maps_of(map_scenario(
      "  singular_threshold: 0.01\n  chunk_size: 50\n  maps:\n"
      "    - {name: a, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: 3}\n"
      "    - {name: b, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: 3, singular_threshold: 0.5,"
      " chunk_size: 7}\n"));
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].singular_threshold, 0.01);
  EXPECT_EQ(maps[0].chunk_size, 50u);
  EXPECT_EQ(maps[1].singular_threshold, 0.5);
  EXPECT_EQ(maps[1].chunk_size, 7u);
  EXPECT_FALSE(maps[1].fov);
  const std::string h = "  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], ";
  EXPECT_NE(error_of("  singular_threshold: 2\n" + h + "resolution: 3}\n").find("'sweep.singular_threshold': expected a number in (0, 1], found 2"),
            std::string::npos);
  EXPECT_NE(error_of(h + "chunk_size: 0}\n").find("'sweep.maps[0].chunk_size': expected an integer in [1, 4194304], found 0"),
            std::string::npos);
  EXPECT_NE(error_of(h + "orientation: {policy: cone, count: 0}}\n").find("'sweep.maps[0].orientation.count': expected an integer in [1, 100000], found 0"),
            std::string::npos);
  EXPECT_NE(error_of(h + "orientation: {policy: sideways}}\n").find("expected look_at, fixed, cone or file, found 'sideways'"),
            std::string::npos);
  // A key of another grid type is refused, naming this type's keys.
  EXPECT_NE(error_of(h + "r: [0, 1]}\n").find("'sweep.maps[0].r': unknown field"), std::string::npos);
  EXPECT_NE(error_of("  maps:\n    - {name: x, type: box, extent: [0, 1, 0, 1, 0, 1], orientation: {policy: fixed, roll_deg: 3}}\n")
                .find("roll_deg"),
            std::string::npos);
}

// A look-at map's target is read by the scenario's one look-target parser (parse_look_target, as `look_at`
// of eval poses and campaigns): the same spellings and the same messages. Expected values: the centroid of
// kTablePoints is their mean, (-0.02/3, 0.02/3, 0); the circumcentre is singularity_cylinder's centre.
TEST(MapSpec, TheTargetIsTheScenariosLookTarget) {
  const auto target_of = [](const std::string& t) {
    return maps_of(map_scenario("  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], "
                                "orientation: {policy: look_at, target: " + t + "}}\n"))[0].orientation.target;
  };
  EXPECT_TRUE(target_of("centroid").isApprox(Vec3(-0.02 / 3, 0.02 / 3, 0), 1e-15));
  const Scenario sc = map_scenario("  maps: []\n");
  EXPECT_TRUE(target_of("circumcentre").isApprox(singularity_cylinder(sc.points).center, 1e-15));
  EXPECT_TRUE(target_of("circumcenter").isApprox(singularity_cylinder(sc.points).center, 1e-15));
  EXPECT_TRUE(target_of("[0.1, 0.2, 0.3]").isApprox(Vec3(0.1, 0.2, 0.3), 1e-15));
  const std::string bad = error_of("  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], "
                                   "orientation: {policy: look_at, target: middle}}\n");
  EXPECT_NE(bad.find("orientation.target"), std::string::npos) << bad;
  EXPECT_NE(bad.find("expected 'centroid', 'circumcentre' or a point [x, y, z], found 'middle'"), std::string::npos) << bad;
  // Four points have no circumcentre: the parser's own message.
  std::string four;
  try {
    const Scenario sc4 = parse_scenario(std::string("name: t\n") + test::kTablePoints + "  - [0.0, 0.0, 0.05]\n" +
                                            "sweep:\n  maps:\n    - {name: h, type: horizontal, height: 0.5, extent: "
                                            "[-0.3, 0.3, -0.3, 0.3], orientation: {policy: look_at, target: circumcentre}}\n",
                                        "test.yaml");
    maps_of(sc4);
  } catch (const InputError& e) {
    four = e.what();
  }
  EXPECT_NE(four.find("'circumcentre' needs exactly three points"), std::string::npos) << four;
}

}  // namespace
}  // namespace vsing::map
