// Tests of vsing/config/scenario: the bundled default scenario, the schema's field-level errors.
#include "vsing/config/scenario.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

using namespace vsing;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
const std::string kPts = "points: [[0.1, 0, 0], [-0.05, 0.08, 0], [-0.07, -0.06, 0]]\n";
}  // namespace

TEST(Scenario, DefaultScenarioLoads) {
  const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/default.yaml");
  EXPECT_EQ(sc.name, "default");
  ASSERT_EQ(sc.points.size(), 3u);
  // 4 named poses + a probe of 7 distances × 3 azimuths.
  EXPECT_EQ(sc.eval_poses.size(), 25u);
  EXPECT_TRUE(sc.camera.has_value());
  EXPECT_NEAR(sc.noise.sigma_x[0], 1.0, 0);
  // Probe poses sit at their stated distance from the analytic cylinder.
  const Cylinder cyl = sc.cylinder();
  int probes = 0;
  for (const auto& p : sc.eval_poses) {
    if (p.name == "probe_az0_d0.001") {
      EXPECT_NEAR(cyl.signed_distance(p.w_T_c.w_c), 1e-3, 1e-15);
      ++probes;
    }
  }
  EXPECT_EQ(probes, 1);
}

TEST(Scenario, ResolvedYamlReloadsToTheSamePoses) {
  const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/default.yaml");
  const Scenario again = parse_scenario(sc.resolved_yaml(), "resolved.yaml");
  ASSERT_EQ(again.eval_poses.size(), sc.eval_poses.size());
  for (std::size_t i = 0; i < sc.eval_poses.size(); ++i) {
    EXPECT_LT((again.eval_poses[i].w_T_c.w_R_c - sc.eval_poses[i].w_T_c.w_R_c).norm(), 1e-14);
    EXPECT_EQ(again.eval_poses[i].name, sc.eval_poses[i].name);
  }
}

TEST(Scenario, FieldLevelErrors) {
  EXPECT_EQ(error_of(kPts + "colour: red\n"),
            "s.yaml:2: 'colour': unknown field (allowed here: name, description, points, points_file, noise, camera, "
            "eval, sweep, reconstruct, servo, validate, temporal, run)");
  EXPECT_NE(error_of("points: [[0,0,0], [1,1,1], [2,2,2]]\n").find("collinear"), std::string::npos);
  EXPECT_NE(error_of("points: [[0,0,0], [1,1,1], [1,1,1]]\n").find("coincide"), std::string::npos);
  EXPECT_NE(error_of(kPts + "noise: {sigma: -1}\n").find("'noise.sigma': expected a number in [1e-20, 1e20]"), std::string::npos);
  EXPECT_NE(error_of(kPts + "noise: {sigma_px: 1}\n").find("needs the camera intrinsics"), std::string::npos);
  EXPECT_NE(error_of(kPts + "eval:\n  poses:\n    - {centre: [0, 0, 1], look_at: [0, 0, 1]}\n").find("coincides"),
            std::string::npos);
  EXPECT_NE(error_of(kPts + "eval:\n  poses:\n    - {centre: [0, 0, 1], quaternion: [1, 0, 0, 0.1]}\n")
                .find("s.yaml:4: 'eval.poses[0].quaternion': expected a unit quaternion"),
            std::string::npos);
  EXPECT_NE(error_of(kPts + "eval: {poses: [{centre: [0, 0]}]}\n").find("'eval.poses[0].centre': expected a list of 3"),
            std::string::npos);
  EXPECT_NE(error_of("name: x\n").find("give exactly one of 'points' or 'points_file'"), std::string::npos);
}

TEST(Scenario, PixelNoiseUsesTheFocalLength) {
  const Scenario sc = parse_scenario(kPts + "camera: {fx: 500, fy: 250}\nnoise: {sigma_px: 2}\n", "s.yaml");
  EXPECT_DOUBLE_EQ(sc.noise.sigma_x[0], 2.0 / 500);
  EXPECT_DOUBLE_EQ(sc.noise.sigma_y[2], 2.0 / 250);
}

// Scenes at the edges of the supported scale: accepted within it (metres from nanometres to a million
// kilometres), named as out-of-range scale beyond it (not "two points coincide" from an overflow).
TEST(Scenario, PointScalesAreCheckedAndNamed) {
  EXPECT_EQ(error_of("points: [[1e-9, 0, 0], [-0.5e-9, 0.8e-9, 0], [-0.7e-9, -0.6e-9, 0]]\n"), "");
  EXPECT_EQ(error_of("points: [[1e9, 0, 0], [-0.5e9, 0.8e9, 0], [-0.7e9, -0.6e9, 0]]\n"), "");
  EXPECT_EQ(error_of("points: [[1e308, 0, 0], [-1e308, 1e308, 0], [0, -1e308, 0]]\n"),
            "s.yaml:1: 'points': point 1 has coordinate X = 1e+308, out of the supported scale: expected |value| <= 1e12 "
            "(rescale the scene)");
  EXPECT_NE(error_of("points: [[1e-20, 0, 0], [0, 1e-20, 0], [0, 0, 1e-20]]\n").find("out of the supported scale: expected an extent >= 1e-12"),
            std::string::npos);
  EXPECT_NE(error_of("points: [[4e-320, 0, 0], [0, 4e-320, 0], [0, 0, 0]]\n").find("out of the supported scale"), std::string::npos);
}

TEST(Scenario, EmptyNameAndMissingOrNonRegularPointFilesAreRefused) {
  EXPECT_NE(error_of("name: \"\"\n" + kPts).find("'name': expected a non-empty name"), std::string::npos);
  EXPECT_NE(error_of("name: ..\n" + kPts).find("'name': expected a non-empty name"), std::string::npos);
  EXPECT_NE(error_of("points_file: /tmp\n").find("/tmp: is a directory, expected a regular file"), std::string::npos);
  EXPECT_NE(error_of("points_file: /dev/zero\n").find("/dev/zero: is a character device"), std::string::npos);
}

TEST(Scenario, ProbeCountsAreBounded) {
  const std::string probe = kPts + "eval:\n  cylinder_probe: {height: 0.4, distances: [0, 0.01], azimuths: ";
  EXPECT_NE(error_of(probe + "1000000000000}\n").find("'eval.cylinder_probe.azimuths': expected an integer in [1, 100000]"),
            std::string::npos);
  const std::string many = kPts + "eval:\n  cylinder_probe: {height: 0.4, distances: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10], azimuths: 100000}\n";
  EXPECT_NE(error_of(many).find("100000 azimuths × 11 distances make more than 1e6 probe poses"), std::string::npos);
  EXPECT_EQ(error_of(probe + "4}\n"), "");
}

// Bundled scenarios by name (resolve_scenario, bundled_scenarios) over a data directory made here: a bare
// name reads <data>/scenarios/<name>.yaml, an existing file comes first, a path is left to load_scenario, and
// an unknown name is refused with the names that exist.
TEST(Scenario, BundledScenariosByName) {
  namespace fs = std::filesystem;
  const fs::path data = fs::temp_directory_path() / ("vsing_bundled_" + std::to_string(::getpid()));
  fs::remove_all(data);
  fs::create_directories(data / "scenarios");
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  write(data / "scenarios" / "beta.yaml", "name: beta\ndescription: the second one\n" + kPts);
  write(data / "scenarios" / "alpha.yaml", "name: alpha\n" + kPts);
  write(data / "scenarios" / "broken.yaml", "name: [unclosed\n");
  write(data / "scenarios" / "notes.txt", "not a scenario\n");
  const auto all = bundled_scenarios(data);
  ASSERT_EQ(all.size(), 3u);  // the .txt is not one
  EXPECT_EQ(all[0].name, "alpha");
  EXPECT_EQ(all[0].description, "");
  EXPECT_EQ(all[1].name, "beta");
  EXPECT_EQ(all[1].description, "the second one");
  EXPECT_EQ(all[2].name, "broken");
  EXPECT_NE(all[2].description.find("does not parse"), std::string::npos) << all[2].description;

  EXPECT_EQ(resolve_scenario("beta", "SCENARIO", data), data / "scenarios" / "beta.yaml");
  EXPECT_EQ(load_scenario(resolve_scenario("beta", "SCENARIO", data)).description, "the second one");
  // An existing file is taken as given, even without a separator (here: a relative path that exists).
  const fs::path here = fs::current_path();
  fs::current_path(data / "scenarios");
  EXPECT_EQ(resolve_scenario("notes.txt", "SCENARIO", data), fs::path("notes.txt"));
  fs::current_path(here);
  // A path (a separator, a YAML extension) is not a name: load_scenario reports the missing file.
  EXPECT_EQ(resolve_scenario("beta.yaml", "SCENARIO", data), fs::path("beta.yaml"));
  EXPECT_EQ(resolve_scenario("sub/beta", "SCENARIO", data), fs::path("sub/beta"));
  try {
    resolve_scenario("gamma", "SCENARIO", data);
    ADD_FAILURE() << "an unknown name was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'SCENARIO'"), std::string::npos) << m;
    EXPECT_NE(m.find("no file 'gamma' and no bundled scenario of that name in " + (data / "scenarios").string()),
              std::string::npos) << m;
    EXPECT_NE(m.find("one of: alpha, beta, broken"), std::string::npos) << m;
  }
  fs::remove_all(data);
}

// The bundled data directory of the build: every scenario there parses and has a description (what
// `vsing scenarios` prints), and the names resolve to their files.
TEST(Scenario, EveryBundledScenarioHasADescription) {
  const auto all = bundled_scenarios(VSING_TEST_DATA_DIR);
  ASSERT_GE(all.size(), 7u);
  for (const auto& b : all) {
    SCOPED_TRACE(b.name);
    EXPECT_EQ(resolve_scenario(b.name, "SCENARIO", VSING_TEST_DATA_DIR), b.file);
    const Scenario sc = load_scenario(b.file);
    EXPECT_EQ(sc.description, b.description);
    EXPECT_FALSE(b.description.empty()) << b.file;
  }
}
