// The JSON of a sweep: a hand-made MapSummary written key by key (NaN ranges as null, no minimum as null),
// the scene's numbers, and a real map's <name>.summary.json read back: its keys are the typed summary's plus
// the spec's grid and orientation and the scene.
#include "vsing/map/sweep_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "map_test_util.h"
#include "support/run_command.h"
#include "vsing/map/map_spec_json.h"

namespace vsing::map {
namespace {

TEST(SweepJson, SummaryKeysAndValues) {
  MapSummary s;
  s.map = "m";
  s.samples = 10, s.valid = 8, s.singular = 2;
  s.singular_threshold = 1e-3;
  s.fields = {"sigma_min", "det_F"};
  s.ranges = {{0.5, 2.0}, {std::nan(""), std::nan("")}};
  s.outputs = {"m.pcd", "m.csv"};
  nlohmann::json j = to_json(s);
  EXPECT_EQ(j["map"], "m");
  EXPECT_EQ(j["samples"], 10u);
  EXPECT_EQ(j["valid"], 8u);
  EXPECT_EQ(j["singular"], 2u);
  EXPECT_DOUBLE_EQ(j["singular_threshold"].get<double>(), 1e-3);
  EXPECT_TRUE(j["min_sigma_min"].is_null());
  EXPECT_EQ(j["ranges"]["sigma_min"], nlohmann::json({0.5, 2.0}));
  EXPECT_TRUE(j["ranges"]["det_F"][0].is_null() && j["ranges"]["det_F"][1].is_null());
  EXPECT_EQ(j["fields"], nlohmann::json({"sigma_min", "det_F"}));
  EXPECT_EQ(j["outputs"], nlohmann::json({"m.pcd", "m.csv"}));
  EXPECT_EQ(j.size(), 9u);
  s.min_sigma_min = SigmaMinimum{1e-6, 7, Vec3(0.1, 0.2, 0.3)};
  j = to_json(s);
  EXPECT_DOUBLE_EQ(j["min_sigma_min"]["value"].get<double>(), 1e-6);
  EXPECT_EQ(j["min_sigma_min"]["index"], 7u);
  EXPECT_EQ(j["min_sigma_min"]["position"], nlohmann::json({0.1, 0.2, 0.3}));
}

TEST(SweepJson, SceneNumbers) {
  const Scenario sc = test::map_scenario("  maps:\n    - {type: horizontal, height: 0.5, extent: [-1, 1, -1, 1]}\n");
  const EvalContext ctx = make_eval_context(sc);
  const nlohmann::json j = scene_json(ctx, std::nullopt);
  EXPECT_EQ(j["points"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["points"][1][1].get<double>(), 0.08);
  EXPECT_EQ(j["information_diagonal"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["cylinder"]["radius"].get<double>(), ctx.cylinder()->radius);
  EXPECT_FALSE(j.contains("camera"));
  Intrinsics cam;
  cam.fx = 500;
  EXPECT_DOUBLE_EQ(scene_json(ctx, cam)["camera"]["fx"].get<double>(), 500.0);
}

TEST(SweepJson, SummaryFileIsTheTypedSummaryPlusProvenance) {
  const Scenario sc = test::map_scenario(
      "  maps:\n    - {name: s, type: horizontal, height: 0.4, extent: [-0.2, 0.2, -0.2, 0.2], resolution: [9, 7], chunk_size: 20,"
      " fields: [sigma_min, det_F]}\n");
  const auto maps = test::maps_of(sc);
  test::TempDir d;
  SweepOptions o;
  o.progress = false;
  const MapRun r = run_map(maps[0], make_eval_context(sc), sc.camera, d.path, o);
  ASSERT_TRUE(r.complete);
  EXPECT_TRUE(r.summary.planar);
  EXPECT_EQ(r.summary.samples, 63u);
  EXPECT_EQ(r.summary.fields, maps[0].fields);
  ASSERT_EQ(r.summary.ranges.size(), 2u);
  EXPECT_LE(r.summary.ranges[0].first, r.summary.ranges[0].second);
  ASSERT_TRUE(r.summary.min_sigma_min.has_value());
  // The smallest σ_min among valid samples lies within the field's range over all samples.
  EXPECT_GE(r.summary.min_sigma_min->value, r.summary.ranges[0].first);
  EXPECT_LE(r.summary.min_sigma_min->value, r.summary.ranges[0].second);
  nlohmann::json file = nlohmann::json::parse(test::slurp(d.path / "s.summary.json"));
  const nlohmann::json spec = to_json(maps[0]);
  EXPECT_EQ(file["grid"], spec["grid"]);
  EXPECT_EQ(file["orientation"], spec["orientation"]);
  EXPECT_EQ(file["scene"], scene_json(make_eval_context(sc), sc.camera));
  file.erase("grid"), file.erase("orientation"), file.erase("scene");
  EXPECT_EQ(file, to_json(r.summary));
}

}  // namespace
}  // namespace vsing::map
