// End to end: `vsing singular-set` on a points CSV (the IJCV 2021 scene 1), a random study (same bytes with 1
// and 2 threads), and bad input (one message per mistake, nothing written).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace vsing::test {
namespace {

nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(slurp(p)); }

TEST(CmdSingularSet, PublishedSceneOne) {
  TempDir tmp;
  write_text(tmp / "p.csv", "X,Y,Z\n0,0,0\n1,0,0\n0.6,0.4,0\n0.3,0.9,0.3\n");
  const auto r = run_vsing("singular-set --points '" + (tmp / "p.csv").string() + "' -o '" + (tmp / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"centres.csv", "centres.ply", "singular_set.json", "manifest.json"})
    EXPECT_TRUE(std::filesystem::exists(tmp / "out" / f)) << f;
  const auto j = read_json(tmp / "out" / "singular_set.json");
  EXPECT_TRUE(j["certified"].get<bool>());
  ASSERT_EQ(j["count"].get<int>(), 2);  // sympy Gröbner reference, data/singular_set/ijcv_reference_centres.csv
  // Published centre (Pascual-Escudero et al., IJCV 2021, config.yaml scene 1), 10 digits.
  const auto& c = j["centres"][1]["position"];
  EXPECT_NEAR(c[0].get<double>(), 1.009595331, 1e-8);
  EXPECT_NEAR(c[1].get<double>(), -0.08231952894, 1e-8);
  EXPECT_NEAR(c[2].get<double>(), 2.504038525, 1e-8);
  EXPECT_LE(j["largest_sigma_min"].get<double>(), 1e-10);
  const std::string csv = slurp(tmp / "out" / "centres.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + 2 centres
  EXPECT_NE(r.out.find("2 real singular centre(s)"), std::string::npos) << r.out;
}

// Issue 30: six points written to 6 decimals near the horopter through the mirror centre C of scene 1
// (two points of the horopter of L's kernel at C added to scene 1, built as in test_near_singular.cpp):
// exactly, no centre (certified); near, the centre at C with σ_min/σ_max ~1e-8 (an independent SVD at C gives
// 1.9e-8 for these points: tests/singular/test_near_singular.cpp). The visibility counts and the cone at C.
TEST(CmdSingularSet, RoundedPointsNearAHoropterReportANearCentre) {
  TempDir tmp;
  write_text(tmp / "h.csv", "X,Y,Z\n0,0,0\n1,0,0\n0.6,0.4,0\n0.3,0.9,0.3\n1.005084,-0.006314,-0.001671\n"
                            "0.585464,0.556386,0.260497\n");
  const auto r = run_vsing("singular-set --points '" + (tmp / "h.csv").string() + "' -o '" + (tmp / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(tmp / "out" / "singular_set.json");
  EXPECT_EQ(j["count"].get<int>(), 0);
  EXPECT_EQ(j["kind"], "none");
  EXPECT_TRUE(j["certified"].get<bool>());
  ASSERT_EQ(j["near"]["count"].get<int>(), 1);
  const auto& c = j["near"]["centres"][0];
  const double C[3] = {-0.009595330574, -0.117680471060, 0.395961474528};  // scene 1's mirror centre
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c["position"][k].get<double>(), C[k], 1e-5) << k;
  EXPECT_LT(c["sigma_ratio"].get<double>(), 1e-7);
  EXPECT_GT(c["sigma_ratio"].get<double>(), 1e-10);
  EXPECT_NEAR(c["cone_half_angle_deg"].get<double>(), 39.75, 0.05);  // the four base points' cone at C: 39.66
  EXPECT_NE(r.out.find("near-singular (sigma ratio < 1e-05): 1 centre(s)"), std::string::npos) << r.out;
  // --near-tau 0 skips the search.
  const auto r0 = run_vsing("singular-set --points '" + (tmp / "h.csv").string() + "' --near-tau 0 -o '" + (tmp / "o0").string() + "'");
  ASSERT_EQ(r0.exit_code, 0) << r0.err;
  EXPECT_FALSE(read_json(tmp / "o0" / "singular_set.json").contains("near"));
}

// The bundled scene's visibility: two admissible centres needing 13.9° and 39.7° cones; the scenario's camera
// (640 × 480, f = 800: inscribed cone atan(240 / 800) = 16.7°) sees the points whole from one of them.
TEST(CmdSingularSet, VisibilityCountsWithTheScenarioCamera) {
  TempDir tmp;
  const auto r = run_vsing("singular-set four_points -o '" + (tmp / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto v = read_json(tmp / "out" / "singular_set.json")["visibility"];
  EXPECT_EQ(v["admissible"].get<int>(), 2);
  EXPECT_EQ(v["within_30deg"].get<int>(), 1);
  EXPECT_EQ(v["within_60deg"].get<int>(), 2);
  EXPECT_EQ(v["camera_sees_all"].get<int>(), 1);
  EXPECT_NEAR(v["camera_inscribed_half_angle_deg"].get<double>(), std::atan(0.3) * 180 / M_PI, 1e-12);
}

TEST(CmdSingularSet, NearCollinearTripleIsCertifiedOnlyWhereItIsRight) {
  // Issue 33: "certified" with both centres ~120 m off and residual 119.7 in centres.csv. Now the certified
  // centres carry a proven error bound and are re-checked on every cylinder. Reference: sympy Gröbner basis,
  // data/singular_set/near_collinear_reference.csv.
  TempDir tmp;
  write_text(tmp / "c.csv", "X,Y,Z\n0,0,0\n1,0,0\n2,0,1e-7\n0.3,0.9,0.3\n");
  const auto r = run_vsing("singular-set --points '" + (tmp / "c.csv").string() + "' -o '" + (tmp / "S").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(tmp / "S" / "singular_set.json");
  ASSERT_TRUE(j["certified"].get<bool>()) << j["certificate"];
  ASSERT_EQ(j["count"].get<int>(), 2);
  const auto& c = j["centres"][0];
  EXPECT_NEAR(c["position"][0].get<double>(), 0.3000000314500007, 1e-12);
  EXPECT_NEAR(c["position"][1].get<double>(), 1.0000000148333328, 1e-12);
  EXPECT_NEAR(c["position"][2].get<double>(), -1.0500000628999905e-08, 1e-12);
  for (const auto& k : j["centres"]) {
    EXPECT_TRUE(k["certified"].get<bool>());
    EXPECT_LE(k["residual"].get<double>(), k["error_bound"].get<double>() * (1 + 1e-9));
  }
  const std::string csv = slurp(tmp / "S" / "centres.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "x,y,z,sigma_min,sigma_ratio,admissible,pair,mirror_x,mirror_y,mirror_z,residual,coincides_with_point,"
            "certified,error_bound");
  EXPECT_NE(r.out.find("exact interval enclosure"), std::string::npos) << r.out;
}

TEST(CmdSingularSet, BundledFourPointScenario) {
  // data/scenarios/four_points.yaml holds scene 1 of the IJCV 2021 paper: the published centre is returned.
  TempDir tmp;
  const auto r = run_vsing("singular-set '" + std::string(VSING_TEST_DATA_DIR) + "/scenarios/four_points.yaml' -o '" +
                           (tmp / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(tmp / "out" / "singular_set.json");
  ASSERT_EQ(j["count"].get<int>(), 2);
  EXPECT_NEAR(j["centres"][1]["position"][2].get<double>(), 2.504038525, 1e-8);  // config.yaml, 10 digits
  EXPECT_EQ(j["centres"][1]["pair"].get<int>(), 0);
}

TEST(CmdSingularSet, RandomStudyIsDeterministicAcrossThreads) {
  TempDir tmp;
  const auto a = run_vsing("singular-set --random 40 --seed 3 --threads 1 -o '" + (tmp / "a").string() + "'");
  const auto b = run_vsing("singular-set --random 40 --seed 3 --threads 2 --distribution uniform -o '" + (tmp / "b").string() + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(slurp(tmp / "a" / "objects.csv"), slurp(tmp / "b" / "objects.csv"));
  EXPECT_EQ(slurp(tmp / "a" / "study.json"), slurp(tmp / "b" / "study.json"));
  const auto j = read_json(tmp / "a" / "study.json");
  int total = 0;
  for (auto& [k, v] : j["centres_histogram"].items()) {
    const int n = std::stoi(k);
    EXPECT_TRUE(n == 2 || n == 4 || n == 6) << k;  // IJCV 2021: 2 to 6 real centres
    total += v.get<int>();
  }
  EXPECT_EQ(total, 40);
  EXPECT_EQ(j["certified"].get<int>(), 40);
}

TEST(CmdSingularSet, APointsRunAfterAStudyLeavesNoStudyFilesBehind) {
  // Issue 33: --random then --points into one directory left objects.csv / study.json beside the new centres
  // (and no lock was taken). The directory is claimed: the previous run's listed outputs are retired.
  TempDir tmp;
  write_text(tmp / "p.csv", "X,Y,Z\n0,0,0\n1,0,0\n0.6,0.4,0\n0.3,0.9,0.3\n");
  const std::string out = (tmp / "D").string();
  ASSERT_EQ(run_vsing("singular-set --random 3 -o '" + out + "'").exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(tmp / "D" / "objects.csv"));
  const auto r = run_vsing("singular-set --points '" + (tmp / "p.csv").string() + "' -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "D" / "objects.csv"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "D" / "study.json"));
  EXPECT_TRUE(std::filesystem::exists(tmp / "D" / "centres.csv"));
}

TEST(CmdSingularSet, BadInputIsNamedAndWritesNothing) {
  TempDir tmp;
  write_text(tmp / "col.csv", "X,Y,Z\n0,0,0\n1,0,0\n2,0,0\n0,1,1\n");
  write_text(tmp / "bad.csv", "X,Y,Z\n0,0,0\n1,x,0\n0,1,0\n");
  const std::string out = (tmp / "out").string();
  auto r = run_vsing("singular-set --points '" + (tmp / "col.csv").string() + "' -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("points 1, 2, 3 are collinear"), std::string::npos) << r.err;
  r = run_vsing("singular-set --points '" + (tmp / "bad.csv").string() + "' -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(":3"), std::string::npos) << r.err;  // the line of the bad cell
  r = run_vsing("singular-set -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("expected exactly one of SCENARIO, --points"), std::string::npos) << r.err;
  r = run_vsing("singular-set --random 5 --distribution cauchy -o '" + out + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--distribution"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace vsing::test
