// The JSON of a map spec (spec.json's `map`, the manifest's `maps`) checked against the typed spec parsed
// from a scenario: grid axes and ranges, the orientation policy in radians, the fields; and its round trip
// through text, which resume and merge rely on (they compare spec.json read back with the spec's JSON).
#include "vsing/map/map_spec_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "map_test_util.h"

namespace vsing::map {
namespace {

const char* kMaps =
    "  maps:\n"
    "    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.2, 0.2], resolution: [7, 5], chunk_size: 10,"
    " fields: [det_F, sigma_6]}\n"
    "    - {name: k, type: box, extent: [-0.2, 0.2, -0.2, 0.2, 0.3, 0.5], resolution: [5, 4, 3],"
    " orientation: {policy: cone, count: 4, half_angle_deg: 10, seed: 3}}\n";

TEST(MapSpecJson, PlaneGridKeysAndValues) {
  const auto maps = test::maps_of(test::map_scenario(kMaps));
  const MapSpec& h = maps[0];
  const nlohmann::json j = to_json(h);
  EXPECT_EQ(j["name"], "h");
  EXPECT_EQ(j["chunk_size"], 10u);
  EXPECT_EQ(j["fov"], false);
  EXPECT_DOUBLE_EQ(j["singular_threshold"].get<double>(), h.singular_threshold);
  EXPECT_EQ(j["fields"], nlohmann::json({"sigma_min", "det_F"}));  // the alias sigma_6 resolved, in output order
  const auto& g = j["grid"];
  EXPECT_EQ(g["shape"], "horizontal");
  EXPECT_EQ(g["samples"], 35u);  // 7 × 5
  EXPECT_EQ(g["origin"], nlohmann::json({0.0, 0.0, 0.5}));
  EXPECT_EQ(g["u"], nlohmann::json({{"lo", -0.3}, {"hi", 0.3}, {"n", 7}}));
  EXPECT_EQ(g["v"], nlohmann::json({{"lo", -0.2}, {"hi", 0.2}, {"n", 5}}));
  EXPECT_FALSE(g.contains("x"));
  EXPECT_EQ(j["orientation"]["policy"], "look_at");
  EXPECT_DOUBLE_EQ(j["orientation"]["roll_rad"].get<double>(), 0.0);
  const Vec3 t = h.orientation.target;
  EXPECT_EQ(j["orientation"]["target"], nlohmann::json({t.x(), t.y(), t.z()}));
}

TEST(MapSpecJson, BoxAndConeKeysAndValues) {
  const auto maps = test::maps_of(test::map_scenario(kMaps));
  const nlohmann::json j = to_json(maps[1]);
  EXPECT_EQ(j["grid"]["shape"], "box");
  EXPECT_EQ(j["grid"]["samples"], 60u);
  EXPECT_EQ(j["grid"]["z"], nlohmann::json({{"lo", 0.3}, {"hi", 0.5}, {"n", 3}}));
  EXPECT_EQ(j["orientation"]["policy"], "cone");
  EXPECT_EQ(j["orientation"]["count"], 4);
  EXPECT_EQ(j["orientation"]["seed"], 3u);
  EXPECT_NEAR(j["orientation"]["half_angle_rad"].get<double>(), 10 * M_PI / 180, 1e-15);
  EXPECT_EQ(j["fields"], nlohmann::json(maps[1].fields));
}

TEST(MapSpecJson, RoundTripThroughText) {
  for (const MapSpec& m : test::maps_of(test::map_scenario(kMaps))) {
    const nlohmann::json j = to_json(m);
    EXPECT_EQ(nlohmann::json::parse(j.dump()), j) << m.name;
  }
}

}  // namespace
}  // namespace vsing::map
