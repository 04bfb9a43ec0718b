// Tests of vsing/servo/output_json: the experiment's summary.json keys and values from a typed report built by
// hand, with and without the active-vision variants table and its counts.
#include "vsing/servo/output_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <limits>

using namespace vsing;
using namespace vsing::servo;

namespace {
ExperimentReport report() {
  ExperimentReport r;
  r.experiment = "eq19";
  r.description = "full law";
  r.controller.name = "eq19";
  r.sim.dt = 0.02;
  r.sim.duration = 3.5;
  r.sim.convergence_threshold = 1e-4;
  r.sim.noise.image_sigma = 1e-3;
  r.sim.noise.depth_bias = 0.1;
  r.sim.noise.depth_sigma = 0.05;
  r.sim.noise.seed = 77;
  r.summary.singular_kind = SingularLocus::Kind::Cylinder;  // a three-point experiment
  r.summary.min_singular_distance = 0;  // it crossed
  r.summary.converged = true;
  r.summary.steps = 175;
  r.summary.crossings = 2;
  r.summary.crossing_times = {0.5, 1.25};
  r.summary.peak_v_classical = 98.5;
  r.events = {{0.5, EventKind::CylinderCrossing, "d: + to -"}, {3.0, EventKind::Converged, ""}};
  return r;
}

VariantRow row(const std::string& name, int crossings, bool at_desired) {
  VariantRow v;
  v.variant = name;
  v.summary.singular_kind = SingularLocus::Kind::Cylinder;
  v.summary.crossings = crossings;
  v.summary.converged = at_desired;
  v.summary.at_desired_pose = at_desired;
  return v;
}
}  // namespace

TEST(ServoOutputJson, ExperimentJsonKeysAndValuesWithoutVariants) {
  const ExperimentReport r = report();
  const nlohmann::json j = experiment_json(r);
  EXPECT_EQ(j["experiment"], "eq19");
  EXPECT_EQ(j["description"], "full law");
  EXPECT_EQ(j["controller"], controller_json(r.controller));
  EXPECT_EQ(j["controller"]["name"], "eq19");
  EXPECT_DOUBLE_EQ(j["sim"]["dt"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(j["sim"]["duration"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(j["sim"]["convergence_threshold"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(j["sim"]["noise"]["image_sigma"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(j["sim"]["noise"]["depth_bias"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["sim"]["noise"]["depth_sigma"].get<double>(), 0.05);
  EXPECT_EQ(j["sim"]["noise"]["seed"], 77u);
  EXPECT_EQ(j["summary"], summary_json(r.summary));
  EXPECT_EQ(j["summary"]["steps"], 175);
  EXPECT_EQ(j["summary"]["crossings"], 2);
  EXPECT_DOUBLE_EQ(j["summary"]["crossing_times"][1].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(j["summary"]["peak_v_classical"].get<double>(), 98.5);
  EXPECT_EQ(j["summary"]["singular_kind"], "cylinder");
  EXPECT_EQ(j["summary"]["avoids_cylinder"], false);
  EXPECT_EQ(j["summary"]["avoids_singular_set"], false);  // the cylinder's verdict: two crossings
  EXPECT_EQ(j["summary"]["min_singular_distance"], 0.0);
  ASSERT_EQ(j["events"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["events"][0]["t"].get<double>(), 0.5);
  EXPECT_EQ(j["events"][0]["kind"], "cylinder_crossing");
  EXPECT_EQ(j["events"][0]["detail"], "d: + to -");
  EXPECT_EQ(j["events"][1]["kind"], "converged");
  // Without a variants table its three keys are absent, not empty.
  EXPECT_FALSE(j.contains("variants"));
  EXPECT_FALSE(j.contains("variants_avoiding"));
  EXPECT_FALSE(j.contains("variants_succeeding"));
}

TEST(ServoOutputJson, VariantsTableAndCounts) {
  ExperimentReport r = report();
  // Avoids and reaches the desired pose (success); avoids but ends elsewhere; crosses once: 2 avoid, 1 succeeds.
  r.variants = std::vector<VariantRow>{row("trace/full/log_rate", 0, true), row("det/full/log_rate", 0, false),
                                       row("logdet/depth_held/proportional", 1, true)};
  (*r.variants)[0].spec.metric.kind = MetricKind::Trace;
  EXPECT_EQ(r.variants_avoiding(), 2);
  EXPECT_EQ(r.variants_succeeding(), 1);
  const nlohmann::json j = experiment_json(r);
  ASSERT_EQ(j["variants"].size(), 3u);
  EXPECT_EQ(j["variants_avoiding"], 2);
  EXPECT_EQ(j["variants_succeeding"], 1);
  EXPECT_EQ(j["variants"][0]["variant"], "trace/full/log_rate");
  EXPECT_EQ(j["variants"][0]["metric"], to_string(MetricKind::Trace));
  EXPECT_EQ(j["variants"][0]["success"], true);
  EXPECT_EQ(j["variants"][1]["avoids_cylinder"], true);
  EXPECT_EQ(j["variants"][1]["success"], false);
  EXPECT_EQ(j["variants"][2]["crossings"], 1);
  EXPECT_EQ(j["variants"][2]["avoids_cylinder"], false);
  EXPECT_EQ(j["variants"][2]["at_desired_pose"], true);
}

TEST(ServoOutputJson, IsolatedCentresHaveTheirVerdictAndNullCylinderKeys) {
  ExperimentReport r = report();
  Summary& s = r.summary;
  s.singular_kind = SingularLocus::Kind::Points;
  s.crossings = 0, s.crossing_times.clear();
  s.min_abs_distance = std::numeric_limits<double>::quiet_NaN();
  s.min_singular_distance = 0.004, s.near_miss_radius = 0.01, s.near_misses = 1;
  s.at_desired_pose = true;
  const nlohmann::json j = summary_json(s);
  for (const char* k : {"crossings", "crossing_times", "min_abs_distance", "avoids_cylinder"})
    EXPECT_TRUE(j[k].is_null()) << k;
  EXPECT_EQ(j["singular_kind"], "points");
  EXPECT_DOUBLE_EQ(j["min_singular_distance"].get<double>(), 0.004);
  EXPECT_EQ(j["near_misses"], 1);
  EXPECT_EQ(j["avoids_singular_set"], false);  // within ε
  EXPECT_EQ(j["success"], false);
  s.near_misses = 0, s.min_singular_distance = 0.02;
  EXPECT_EQ(summary_json(s)["success"], true);
}
