// The JSON of the reconstruction results (report.json) checked key by key against hand-made typed results
// whose distances and comparisons a reader can work out: a unit cylinder along z, samples on and off it.
#include "vsing/reconstruct/reconstruct_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

using namespace vsing;
using namespace vsing::reconstruct;

namespace {

Cylinder unit_z() {
  Cylinder c;
  c.center = Vec3(0, 0, 0);
  c.axis = Vec3::UnitZ();
  c.radius = 1.0;
  return c;
}

// Box of 5 × 5 × 3 nodes, step 0.5 (centre (1, 1, 0.5)); samples at ρ = 1 (two) and ρ = 1.1 (one).
Reconstruction made_up() {
  Reconstruction r;
  r.box.origin = Vec3(0, 0, 0);
  r.box.step = Vec3(0.5, 0.5, 0.5);
  r.box.n = Eigen::Vector3i(5, 5, 3);
  r.samples.points = {Vec3(1, 0, 0), Vec3(0, 1, 0.5), Vec3(1.1, 0, 1)};
  r.samples.method = "zero_crossing_brent";
  r.samples.edges = 42;
  r.input = "points";
  r.field = "g";
  r.object_points = {Vec3(1, 0, 0), Vec3(-0.5, 0.8, 0), Vec3(-0.5, -0.8, 0)};
  r.cgal.method = "cgal_efficient_ransac";
  r.cgal.found = false;
  r.cgal.note = "no cylinder";
  r.cgal.shapes = 0;
  r.pcl.method = "pcl_sac_cylinder";
  r.pcl.found = true;
  r.pcl.cylinder = unit_z();
  r.pcl.cylinder.radius = 1.1;  // 10 % too large
  r.pcl.inliers = 1;
  r.pcl.rms = 0.01;
  r.polished.method = "nlopt_polish";
  r.polished.found = true;
  r.polished.cylinder = unit_z();
  r.polished.evaluations = 17;
  r.analytic = unit_z();
  r.seconds_total = 0.25;
  return r;
}

}  // namespace

TEST(ReconstructJson, CylinderAndComparisonKeys) {
  const nlohmann::json c = to_json(unit_z());
  EXPECT_EQ(c["axis_point"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(c["axis_direction"], nlohmann::json({0.0, 0.0, 1.0}));
  EXPECT_DOUBLE_EQ(c["radius"].get<double>(), 1.0);
  CylinderComparison k;
  k.axis_angle_deg = 1.5, k.axis_offset = 0.25, k.radius_abs = 0.1, k.radius_rel = 0.05;
  const nlohmann::json j = to_json(k);
  EXPECT_EQ(j.size(), 4u);
  EXPECT_DOUBLE_EQ(j["axis_angle_deg"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["axis_offset"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["radius_error_abs"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["radius_error_rel"].get<double>(), 0.05);
}

TEST(ReconstructJson, ReportFromTypedResult) {
  const Reconstruction r = made_up();
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["input"], "points");
  EXPECT_EQ(j["field"], "g");
  EXPECT_EQ(j["object_points"].size(), 3u);
  // Box centre = origin + ½ extent = (1, 1, 0.5); threshold = ¼ of the smallest step = 0.125.
  EXPECT_EQ(j["box"]["centre"], nlohmann::json({1.0, 1.0, 0.5}));
  EXPECT_EQ(j["box"]["nodes"], nlohmann::json({5, 5, 3}));
  EXPECT_DOUBLE_EQ(j["inlier_threshold"].get<double>(), 0.125);
  EXPECT_EQ(j["samples"]["count"], 3u);
  EXPECT_EQ(j["samples"]["edges_examined"], 42u);
  EXPECT_EQ(j["samples"]["method"], "zero_crossing_brent");
  // CGAL found nothing: only its method, note, time and shapes; no cylinder.
  const auto& cg = j["fits"]["cgal"];
  EXPECT_FALSE(cg["found"].get<bool>());
  EXPECT_EQ(cg["note"], "no cylinder");
  EXPECT_EQ(cg["cylinders_detected"], 0);
  EXPECT_FALSE(cg.contains("cylinder"));
  // PCL (R = 1.1): sample distances −0.1, −0.1, 0, all within 0.125; its own count (1) is kept apart.
  const auto& pc = j["fits"]["pcl"];
  EXPECT_EQ(pc["inliers"], 3u);
  EXPECT_NEAR(pc["rms_all_samples"].get<double>(), std::sqrt((0.01 + 0.01 + 0) / 3.0), 1e-12);
  EXPECT_NEAR(pc["vs_analytic"]["radius_error_rel"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(pc["inliers_own"], 1u);
  // The polished fit is the analytic cylinder: zero errors, and it is the result.
  const auto& po = j["fits"]["polished"];
  EXPECT_EQ(po["evaluations"], 17);
  EXPECT_DOUBLE_EQ(po["vs_analytic"]["axis_angle_deg"].get<double>(), 0.0);
  EXPECT_EQ(j["result"]["fit"], "nlopt_polish");
  EXPECT_DOUBLE_EQ(j["result"]["vs_analytic"]["radius_error_abs"].get<double>(), 0.0);
  EXPECT_EQ(j["result"], result_json(r));
  // Agreement: only pairs where both were found.
  EXPECT_TRUE(j["agreement"].contains("pcl_vs_polished"));
  EXPECT_FALSE(j["agreement"].contains("cgal_vs_pcl"));
  EXPECT_NEAR(j["agreement"]["pcl_vs_polished"]["radius_error_abs"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(j["analytic"]["rms_all_samples"].get<double>(), std::sqrt(0.01 / 3.0), 1e-12);
  EXPECT_EQ(j["analytic"]["inliers"], 3u);
  EXPECT_DOUBLE_EQ(j["seconds"]["total"].get<double>(), 0.25);
  // The typed accessors the CLI prints from agree with the JSON.
  ASSERT_TRUE(r.best_vs_analytic().has_value());
  EXPECT_DOUBLE_EQ(r.inlier_threshold(), 0.125);
}

TEST(ReconstructJson, NothingFoundIsFitNone) {
  Reconstruction r = made_up();
  r.pcl.found = r.polished.found = false;
  EXPECT_EQ(result_json(r), nlohmann::json({{"fit", "none"}}));
  EXPECT_FALSE(r.best_vs_analytic().has_value());
}

TEST(ReconstructJson, IsolatedReport) {
  IsolatedReport rep;
  rep.points = 4;
  rep.nodes = 1000;
  rep.grid_min_ratio = 2.5e-4;
  rep.grid_argmin = Vec3(0.1, 0.2, 0.3);
  SingularCandidate a;
  a.position = Vec3(1, 2, 3), a.ratio = 1e-9, a.sigma_min = 1e-8, a.singular = true;
  SingularCandidate b;
  b.ratio = 1e-3;
  rep.minima = {a, b};
  const nlohmann::json j = to_json(rep);
  EXPECT_FALSE(j["cylinder_expected"].get<bool>());
  EXPECT_EQ(j["points"], 4u);
  EXPECT_EQ(j["nodes"], 1000u);
  EXPECT_EQ(j["singular_positions"], 1u);
  EXPECT_EQ(j["local_minima"].size(), 2u);
  EXPECT_EQ(j["local_minima"][0]["position"], nlohmann::json({1.0, 2.0, 3.0}));
  EXPECT_TRUE(j["local_minima"][0]["singular"].get<bool>());
  EXPECT_DOUBLE_EQ(j["local_minima"][1]["sigma_min_over_sigma_max"].get<double>(), 1e-3);
  EXPECT_EQ(j["verdict"], "isolated singular positions found");
  rep.minima = {b};
  EXPECT_EQ(to_json(rep)["verdict"], "no singular position in the box");
}
