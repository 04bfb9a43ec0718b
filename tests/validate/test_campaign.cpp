// Tests of vsing/validate/campaign: the validate section (defaults, every region kind, bad specs with
// their field), deterministic counter-based starts, and the counter RNG's moments.
#include "vsing/validate/campaign.h"
#include "vsing/config/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vsing;
using namespace vsing::validate;

namespace {
const char* kPoints = "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n";
const char* kControllers =
    "  controllers:\n"
    "    - name: classical\n      controller: {kind: classical}\n"
    "    - name: eq7\n      controller: {visual: {weight: 1.0, gain: 1.0}}\n";

Campaign parse(const std::string& validate_body, bool with_controllers = true) {
  const std::string y = std::string(kPoints) + "validate:\n" + validate_body + (with_controllers ? kControllers : "");
  return parse_campaign(parse_scenario(y, "camp.yaml"));
}
std::string error_of(const std::string& validate_body, bool with_controllers = true) {
  try {
    parse(validate_body, with_controllers);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
const std::string kShell =
    "  seed: 3\n  count: 50\n  region: {kind: shell, distance: [0.02, 0.2], height: [0.3, 0.6], azimuth_deg: [0, 360]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n";
}  // namespace

TEST(ValidateCampaign, CounterRngMoments) {
  // Uniform [0,1): mean 1/2, variance 1/12; normal: mean 0, variance 1. 200k draws: standard errors
  // 6.5e-4 (uniform mean) and 2.2e-3 (normal mean): tolerances are ~5 standard errors.
  const int N = 200000;
  double su = 0, su2 = 0, sg = 0, sg2 = 0;
  for (int k = 0; k < N; ++k) {
    const double u = uniform01(9, 4, 2, static_cast<std::uint64_t>(k));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    su2 += u * u;
    const double g = gaussian(9, 4, 3, static_cast<std::uint64_t>(k));
    sg += g;
    sg2 += g * g;
  }
  EXPECT_NEAR(su / N, 0.5, 3e-3);
  EXPECT_NEAR(su2 / N - (su / N) * (su / N), 1.0 / 12, 1e-3);
  EXPECT_NEAR(sg / N, 0.0, 1e-2);
  EXPECT_NEAR(sg2 / N, 1.0, 1.5e-2);
  // Counters are pure: the same key gives the same number, a different key another one.
  EXPECT_EQ(uniform01(1, 2, 3, 4), uniform01(1, 2, 3, 4));
  EXPECT_NE(uniform01(1, 2, 3, 4), uniform01(1, 2, 3, 5));
}

TEST(ValidateCampaign, ShellStartsLieInTheShellAndLookAtTheCentroid) {
  const Campaign c = parse(kShell);
  ASSERT_EQ(c.count, 50);
  ASSERT_EQ(c.controllers.size(), 2u);
  EXPECT_EQ(c.runs(), 100);
  const Vec3 centroid = (c.sim.points[0] + c.sim.points[1] + c.sim.points[2]) / 3.0;
  for (long i = 0; i < c.count; ++i) {
    const Pose T = start_pose(c, i);
    ASSERT_EQ(c.singular.kind, SingularLocus::Kind::Cylinder);
    const Cylinder& cy = c.singular.cylinder;
    const double d = cy.signed_distance(T.w_c);
    const double h = (T.w_c - cy.center).dot(cy.axis.normalized());
    EXPECT_GE(d, 0.02 - 1e-12);
    EXPECT_LE(d, 0.2 + 1e-12);
    EXPECT_GE(std::abs(h), 0.3 - 1e-12);  // the axis may point either way; the scene is above z = 0
    EXPECT_LE(std::abs(h), 0.6 + 1e-12);
    // No jitter: the optical axis points exactly at the centroid.
    EXPECT_NEAR((T.w_R_c.col(2) - (centroid - T.w_c).normalized()).norm(), 0.0, 1e-12);
    // Pure function of (campaign, i): recomputed alone, in another order, it is the same pose.
    const Pose again = start_pose(c, i);
    EXPECT_EQ(again.w_c, T.w_c);
  }
  // A different seed moves the starts.
  const Campaign c2 = parse("  seed: 4\n" + kShell.substr(kShell.find("  count")));
  EXPECT_GT((start_pose(c2, 0).w_c - start_pose(c, 0).w_c).norm(), 1e-6);
}

TEST(ValidateCampaign, BoxListAndJitter) {
  const Campaign b = parse("  count: 30\n  region: {kind: box, min: [0.2, -0.1, 0.4], max: [0.4, 0.1, 0.6]}\n"
                           "  orientation: {look_at: centroid, jitter_deg: 3}\n  desired: {centre: [-0.28, -0.04, 0.5]}\n");
  const Vec3 centroid = (b.sim.points[0] + b.sim.points[1] + b.sim.points[2]) / 3.0;
  double max_angle = 0;
  for (long i = 0; i < b.count; ++i) {
    const Pose T = start_pose(b, i);
    EXPECT_TRUE((T.w_c.array() >= Vec3(0.2, -0.1, 0.4).array()).all() && (T.w_c.array() <= Vec3(0.4, 0.1, 0.6).array()).all());
    const double cosang = T.w_R_c.col(2).dot((centroid - T.w_c).normalized());
    max_angle = std::max(max_angle, std::acos(std::min(1.0, cosang)) * 180 / M_PI);
  }
  // Jitter σ = 3° per axis: the optical axis moves (> 0.5° for some start) but stays within ~5σ·√2.
  EXPECT_GT(max_angle, 0.5);
  EXPECT_LT(max_angle, 21.0);
  const Campaign l = parse("  region:\n    kind: list\n    poses:\n      - {centre: [0.3, 0.0, 0.5]}\n"
                           "      - {centre: [0.0, 0.3, 0.5], look_at: circumcentre}\n"
                           "  desired: {centre: [-0.28, -0.04, 0.5]}\n");
  EXPECT_EQ(l.count, 2);
  EXPECT_NEAR((start_pose(l, 1).w_c - Vec3(0.0, 0.3, 0.5)).norm(), 0.0, 1e-15);
}

TEST(ValidateCampaign, VariantsExpandToTwentyControllers) {
  const std::string y = std::string(kPoints) + "validate:\n" + kShell +
                        "  controllers:\n    - name: av\n      variants: true\n      controller:\n"
                        "        active_vision: {weight: 0.01, metric: trace}\n        position: {goal: desired}\n";
  const Campaign c = parse_campaign(parse_scenario(y, "v.yaml"));
  ASSERT_EQ(c.controllers.size(), 20u);  // 5 metrics x 2 derivatives x 2 normalizations (servo/config.h)
  EXPECT_EQ(c.controllers[0].name.rfind("av:", 0), 0u);
}

TEST(ValidateCampaign, NoSectionMeansNoCampaign) {
  EXPECT_EQ(parse_campaign(parse_scenario(kPoints, "n.yaml")).count, 0);
}

TEST(ValidateCampaign, BadSpecsAreRejectedWithTheirField) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos ? ::testing::AssertionSuccess()
                                               : ::testing::AssertionFailure() << "'" << part << "' not in: " << msg;
  };
  const std::string des = "  desired: {centre: [-0.28, -0.04, 0.5]}\n";
  std::string m = error_of(kShell + "  colour: red\n");
  EXPECT_TRUE(has(m, "camp.yaml")) << m;
  EXPECT_TRUE(has(m, "colour"));
  m = error_of("  count: 5\n  region: {kind: shell, distance: [0.2, 0.02], height: [0.3, 0.6]}\n" + des);
  EXPECT_TRUE(has(m, "validate.region.distance"));
  EXPECT_TRUE(has(m, "lo <= hi"));
  m = error_of("  count: 5\n  region: {kind: sphere}\n" + des);
  EXPECT_TRUE(has(m, "box, shell or list"));
  m = error_of("  count: 0\n  region: {kind: box, min: [0.2, 0, 0.4], max: [0.3, 0.1, 0.5]}\n" + des);
  EXPECT_TRUE(has(m, "validate.count"));
  m = error_of("  count: 5\n  region: {kind: box, min: [0.2, 0, 0.4], max: [0.1, 0.1, 0.5]}\n" + des);
  EXPECT_TRUE(has(m, "max >= min"));
  m = error_of(kShell, false);
  EXPECT_TRUE(has(m, "controllers"));
  m = error_of(kShell + "  controllers: []\n", false);
  EXPECT_TRUE(has(m, "at least one controller"));
  m = error_of(kShell + "  controllers:\n    - {name: a, controller: {kind: classical}}\n    - {name: a, controller: {}}\n", false);
  EXPECT_TRUE(has(m, "duplicate controller name 'a'"));
  m = error_of(kShell + "  controllers:\n    - {name: a, controller: {kind: fancy}}\n", false);
  EXPECT_TRUE(has(m, "kind"));
  m = error_of(kShell + "  pose_check: {controllers: [nobody]}\n");
  EXPECT_TRUE(has(m, "no controller named 'nobody'"));
  // Starts below the points' plane looking at them from behind: look_at still puts them in front, but a
  // desired pose behind the points is refused.
  m = error_of("  count: 5\n  region: {kind: box, min: [0.2, 0, 0.4], max: [0.3, 0.1, 0.5]}\n"
               "  desired: {centre: [0.0, 0.0, 0.5], look_at: [0.0, 0.0, 1.0]}\n");
  EXPECT_TRUE(has(m, "behind the camera"));
  m = error_of("  region:\n    kind: list\n    poses: [{centre: [0.3, 0, 0.5]}]\n  count: 3\n" + des);
  EXPECT_TRUE(has(m, "as many starts as poses"));
  m = error_of("  count: 5\n  region: {kind: shell, distance: [-0.5, 0.1], height: [0.3, 0.6]}\n" + des);
  EXPECT_TRUE(has(m, "-radius"));
}

// The persisted blocks' fingerprint is what makes the runs: a setting that only reads them (bootstrap, the
// pose check, the frontier) may change between a run and its resume; one that makes them (dt, the seed) may not.
TEST(Campaign, FingerprintHoldsWhatMakesTheRunsOnly) {
  const std::string base = kShell + "  dt: 0.02\n  duration: 1.0\n";
  const std::string f = campaign_fingerprint(parse(base));
  EXPECT_EQ(campaign_fingerprint(parse(base + "  bootstrap: 10\n")), f);
  EXPECT_EQ(campaign_fingerprint(parse(base + "  pose_check: {samples: 50, stride: 5}\n")), f);
  EXPECT_EQ(campaign_fingerprint(parse(base + "  frontier: {min_success: 0.5}\n")), f);
  EXPECT_NE(campaign_fingerprint(parse(kShell + "  dt: 0.01\n  duration: 1.0\n")), f);
  EXPECT_NE(campaign_fingerprint(parse(base + "  block_size: 8\n")), f);
  std::string other_seed = base;
  other_seed.replace(other_seed.find("seed: 3"), 7, "seed: 4");
  EXPECT_NE(campaign_fingerprint(parse(other_seed)), f);
}

// Issue 33: the camera and noise.sigma (S) make the runs (field-of-view events, the weighted task) but were
// not in the fingerprint, so blocks and probes of another camera or sigma were reused. Every scenario key
// outside the validate section that the campaign reads is checked here.
TEST(Campaign, FingerprintHoldsTheCameraTheNoiseAndThePoints) {
  auto with = [](const std::string& head) {
    const std::string y = head + "validate:\n" + kShell + "  dt: 0.02\n  duration: 1.0\n" + kControllers;
    return campaign_fingerprint(parse_campaign(parse_scenario(y, "camp.yaml")));
  };
  const std::string cam = "camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n";
  const std::string f = with(std::string(kPoints) + "noise: {sigma: 1.0}\n" + cam);
  EXPECT_EQ(with(std::string(kPoints) + "noise: {sigma: 1.0}\n" + cam), f);  // deterministic
  EXPECT_NE(with(std::string(kPoints) + "noise: {sigma: 0.5}\n" + cam), f);
  EXPECT_NE(with(std::string(kPoints) + "noise: {sigma: 1.0}\n" +
                 "camera: {fx: 801, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n"), f);
  EXPECT_NE(with(std::string(kPoints) + "noise: {sigma: 1.0}\n" +
                 "camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 641, height: 480}\n"), f);
  EXPECT_NE(with(std::string(kPoints) + "noise: {sigma: 1.0}\n"), f);  // no camera at all
  EXPECT_NE(with("name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.061, 0.0]\n"
                 "noise: {sigma: 1.0}\n" + cam), f);
}

namespace {
// IJCV 2021 scene 1 (data/scenarios/four_points.yaml): two real singular centres, C = (1.009595331,
// -0.082319529, 2.504038525) as published by Pascual-Escudero et al. (oKermorgant/singularity_4points) and its
// mirror 2O - C = (-0.009595331, -0.117680471, 0.395961475); both outside the points' hull (admissible).
const char* kFourPoints =
    "name: t4\npoints:\n  - [0.0, 0.0, 0.0]\n  - [1.0, 0.0, 0.0]\n  - [0.6, 0.4, 0.0]\n  - [0.3, 0.9, 0.3]\n";
Campaign parse4(const std::string& validate_body) {
  const std::string y = std::string(kFourPoints) + "validate:\n" + validate_body + kControllers;
  return parse_campaign(parse_scenario(y, "camp4.yaml"));
}
std::string error4(const std::string& points, const std::string& validate_body) {
  try {
    parse_campaign(parse_scenario(points + "validate:\n" + validate_body + kControllers, "camp4.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(ValidateCampaign, FourPointShellStartsAroundTheAdmissibleCentres) {
  const Campaign c = parse4("  seed: 5\n  count: 40\n  region: {kind: shell, distance: [0.05, 0.3]}\n"
                            "  desired: {centre: [0.2, 0.9, 2.0]}\n  near_miss_radius: 0.02\n");
  ASSERT_EQ(c.singular.kind, SingularLocus::Kind::Points);
  ASSERT_EQ(c.shell_centres.size(), 2u);
  const Vec3 C(1.009595331, -0.082319529, 2.504038525), M(-0.009595331, -0.117680471, 0.395961475);
  // The published centre and its mirror, to the 9 decimals published.
  EXPECT_LT(std::min((c.shell_centres[0] - C).norm(), (c.shell_centres[1] - C).norm()), 1e-8);
  EXPECT_LT(std::min((c.shell_centres[0] - M).norm(), (c.shell_centres[1] - M).norm()), 1e-8);
  EXPECT_EQ(c.sim.near_miss_radius, 0.02);
  ASSERT_TRUE(c.sim.singular.has_value());
  int around[2] = {0, 0};
  for (long i = 0; i < c.count; ++i) {
    const Pose T = start_pose(c, i);
    // Start i is drawn around centre i mod 2, at a distance in [0.05, 0.3].
    const double d = (T.w_c - c.shell_centres[static_cast<std::size_t>(i % 2)]).norm();
    EXPECT_GE(d, 0.05 - 1e-12) << i;
    EXPECT_LE(d, 0.3 + 1e-12) << i;
    ++around[i % 2];
    // The start's distance to the set is to the nearest centre: at most d.
    EXPECT_LE(c.singular.distance(T.w_c), d + 1e-15);
  }
  EXPECT_EQ(around[0], 20);
}

TEST(ValidateCampaign, FourPointBadShellsAndEmptySetsAreRefused) {
  const std::string base = "  count: 4\n  desired: {centre: [0.2, 0.9, 2.0]}\n";
  EXPECT_NE(error4(kFourPoints, base + "  region: {kind: shell, distance: [0.05, 0.3], height: [0, 1]}\n")
                .find("'validate.region.height'"), std::string::npos);
  EXPECT_NE(error4(kFourPoints, base + "  region: {kind: shell, distance: [-0.1, 0.3]}\n").find("is >= 0"),
            std::string::npos);
  EXPECT_NE(error4(kFourPoints, base + "  region: {kind: shell, distance: [0.05, 0.3]}\n  near_miss_radius: 0\n")
                .find("near_miss_radius"), std::string::npos);
  // Five generic points: no real singular centre (certified): nothing to avoid.
  const std::string five = std::string(kFourPoints) + "  - [0.2, 0.7, 0.8]\n";
  EXPECT_NE(error4(five, base + "  region: {kind: box, min: [0, 0, 1], max: [1, 1, 2]}\n").find("no real singular centre"),
            std::string::npos);
}
