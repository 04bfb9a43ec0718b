// Pose sets and the `sweep:` section: grid geometry, and field-level errors for bad input.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vsing::map
