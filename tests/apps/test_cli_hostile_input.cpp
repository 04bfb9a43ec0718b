// End-to-end tests of issue 22's classes of numbers and messages: what a hostile user's input gives the
// vsing binary. Each case asserts the exit code, the one-line message (file, line, field, expected) and that
// nothing was written, or, where the input is valid, the numbers of the outputs.
//   H2 a 200 000-column CSV header: linear parsing, and an error line clipped to a sane length;
//   W1 a ViSP θu vector whose norm overflows; W2 a finite pose whose camera coordinates overflow;
//   W3 --sigma / noise.sigma outside [1e-20, 1e20]; W6 a visual gain of 1e300, image noise of 1e300;
//   W7 singular_threshold outside (0, 1]; W9 a 16-point servo; W10 one- and two-point scenes;
//   I1 pose_check.samples beyond memory; messages: unknown command, number formatting, cone field names,
//   PCL's console noise, compare of incomparable inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace fs = std::filesystem;
using vsing::test::run_vsing;
using vsing::test::slurp;
using vsing::test::TempDir;
using vsing::test::write_text;

namespace {

const std::string kPts = "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n";
const std::string kPoints3 = "points:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Exit 1 and one line "vsing: error: ..." holding `part`.
void expect_one_error_line(const vsing::test::CommandResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("vsing: error: ", 0), 0u) << r.err.substr(0, 2000);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err.substr(0, 2000);
}

// A servo scenario: the paper's start and desired poses, one experiment with `controller` (and `extra` keys
// of the section), 0.5 s at dt = 0.01.
std::string servo_yaml(const std::string& points, const std::string& controller, const std::string& extra = "") {
  return "name: s\n" + points +
         "servo:\n  dt: 0.01\n  duration: 0.5\n  convergence_threshold: 1.0e-4\n" + extra +
         "  start: {centre: [0.30, 0.04, 0.50], look_at: centroid}\n"
         "  desired: {centre: [-0.28, -0.04, 0.50], look_at: centroid}\n"
         "  experiments:\n    - name: x\n      controller: " + controller + "\n";
}

}  // namespace

// H2. Before: the pairwise duplicate check took 25 s (quiet machine; 61 s of CPU under load) on this header,
// then the "missing column" message quoted all 1.3 MB of it. Now: one pass over a hash set, and the header is
// quoted up to 200 bytes, "… (200000 columns)".
TEST(CliHostileInput, AWideCsvHeaderGivesAShortMessage) {
  TempDir d;
  std::string header, row;
  for (int i = 0; i < 200000; ++i) header += (i ? ",c" : "c") + std::to_string(i), row += (i ? ",0" : "0");
  write_text(d / "P.csv", kPts);
  write_text(d / "wide.csv", header + "\n" + row + "\n");
  const auto r = run_vsing("eval --points " + q(d / "P.csv") + " --poses " + q(d / "wide.csv") + " -o " + q(d / "o.csv"));
  expect_one_error_line(r, "wide.csv:1: 'cx': missing column (the header has: c0,c1,c2,");
  EXPECT_NE(r.err.find("\u2026 (200000 columns)"), std::string::npos) << r.err.substr(0, 600);
  EXPECT_LT(r.err.size(), 600u);  // the 200-byte excerpt, the path and the sentence
  EXPECT_FALSE(fs::exists(d / "o.csv"));
  // A duplicate at the far end is still found (the linear check sees every name) and named.
  write_text(d / "dup.csv", header + ",c199998\n" + row + ",0\n");
  const auto r2 = run_vsing("eval --points " + q(d / "P.csv") + " --poses " + q(d / "dup.csv") + " -o " + q(d / "o.csv"));
  expect_one_error_line(r2, "dup.csv:1: 'c199998': the column appears twice in the header");
}

// Any message is clipped: a 100 kB cell quoted by "expected a number, found '…'" stays under 2.5 kB.
TEST(CliHostileInput, AHugeCellIsQuotedClipped) {
  TempDir d;
  write_text(d / "P.csv", "X,Y,Z\n" + std::string(100000, '7') + "x,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  write_text(d / "Q.csv", "cx,cy,cz,qw,qx,qy,qz\n0,0,0.5,0,1,0,0\n");
  const auto r = run_vsing("eval --points " + q(d / "P.csv") + " --poses " + q(d / "Q.csv") + " -o " + q(d / "o.csv"));
  expect_one_error_line(r, "P.csv:2: 'X': expected a number, found '7777");
  EXPECT_NE(r.err.find("\u2026"), std::string::npos);
  EXPECT_LT(r.err.size(), 2500u);
}

// W1. Before: ‖θu‖ = 1.4e200 made Rodrigues' formula overflow; eval wrote a NaN row labelled behind_camera
// and sweep --poses NaN centres, exit 0. Now: refused at its line and field.
TEST(CliHostileInput, AThetaUVectorBeyondItsRangeIsRefused) {
  TempDir d;
  write_text(d / "P.csv", kPts);
  write_text(d / "p.vpp", "0 0 0.5 0 3.1 0\n0 0 0.5 1e200 1e200 0\n");
  const auto r = run_vsing("eval --points " + q(d / "P.csv") + " --poses " + q(d / "p.vpp") + " -o " + q(d / "o.csv"));
  // ‖(1e200, 1e200, 0)‖ = √2·1e200 ≈ 1.41421356237309505e+200 (stableNorm scales first: no overflow, within an
  // ulp of it, printed 1.414213562373095e+200).
  expect_one_error_line(r, "p.vpp:2: 'tux': the rotation vector θu has norm 1.41421356237309");
  EXPECT_NE(r.err.find("e+200 rad, expected at most 1e+06 rad"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o.csv"));
  const auto s = run_vsing("sweep --points " + q(d / "P.csv") + " --poses " + q(d / "p.vpp") + " -o " + q(d / "m"));
  expect_one_error_line(s, "p.vpp:2: 'tux'");
  EXPECT_FALSE(fs::exists(d / "m" / "slice.csv"));
}

// W2. A finite pose (centre 1.7e308 on each axis) whose camera frame z = d·(p − c) overflows to −inf.
// Before: counted and labelled "behind the camera". Now: reason non_finite, counted apart.
TEST(CliHostileInput, AnOverflowingPoseIsNonFiniteNotBehindTheCamera) {
  TempDir d;
  write_text(d / "P.csv", kPts);
  // w_R_c turning z onto d = (1, 1, 1)/√3: the angle acos(1/√3) about (−1, 1, 0)/√2.
  const double th = std::acos(1 / std::sqrt(3.0)), s = std::sin(th / 2) / std::sqrt(2.0), c = std::cos(th / 2);
  char row[256];
  std::snprintf(row, sizeof row, "far,1.7e308,1.7e308,1.7e308,%.17g,%.17g,%.17g,0\nnear,0,0,0.5,0,1,0,0\n", c, -s, s);
  write_text(d / "Q.csv", std::string("id,cx,cy,cz,qw,qx,qy,qz\n") + row);
  const auto r = run_vsing("eval --points " + q(d / "P.csv") + " --poses " + q(d / "Q.csv") + " -o " + q(d / "o.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(1 whose numbers are not finite: valid = 0, reason non_finite)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("behind the camera"), std::string::npos) << r.err;
  const std::string out = slurp(d / "o.csv");
  EXPECT_NE(out.find(",0,non_finite\n"), std::string::npos) << out;
  EXPECT_NE(out.find(",1,\n"), std::string::npos) << out;  // the near pose: valid, empty reason
}

// W3. Before: --sigma 1e-300 made S = 1/σ² infinite and every uncertainty of temporal.csv inf, exit 0.
// Now: every σ is checked against [1e-20, 1e20] (vsing/core/noise_range.h), on the command line and in a scenario.
TEST(CliHostileInput, ASigmaThatOverflowsFIsRefused) {
  TempDir d;
  write_text(d / "P.csv", kPts);
  write_text(d / "t.tum", "0 0 0 0.5 1 0 0 0\n1 0.01 0 0.5 1 0 0 0\n");
  const auto r = run_vsing("temporal --points " + q(d / "P.csv") + " --trajectory " + q(d / "t.tum") + " --sigma 1e-300 -o " + q(d / "t"));
  expect_one_error_line(r, "--sigma: found '1e-300', expected a number in [1e-20, 1e+20]");
  EXPECT_FALSE(fs::exists(d / "t"));
  const auto e = run_vsing("eval --points " + q(d / "P.csv") + " --poses " + q(d / "t.tum") + " --sigma 1e21 -o " + q(d / "o.csv"));
  expect_one_error_line(e, "--sigma: found '1e21'");
  write_text(d / "s.yaml", "name: s\n" + kPoints3 + "noise:\n  sigma: 1.0e-300\n");
  const auto s = run_vsing("sweep " + q(d / "s.yaml") + " -o " + q(d / "m"));
  expect_one_error_line(s, "s.yaml:7: 'noise.sigma': expected a number in [1e-20, 1e20]");
  EXPECT_NE(s.err.find("found 1e-300"), std::string::npos) << s.err;
}

// W6. Before: visual.gain 1e300 gave v ~ 1e300 (|v| = inf) with nonfinite: false; image_sigma 1e300 gave
// v = 0 at every step and no event. Now: the gain's overflow is a `nonfinite` event, the noise is refused.
TEST(CliHostileInput, AnOverflowingServoIsReportedAndAbsurdNoiseRefused) {
  TempDir d;
  write_text(d / "g.yaml", servo_yaml(kPoints3, "{visual: {weight: 1.0, gain: 1.0e300}}"));
  const auto r = run_vsing("servo " + q(d / "g.yaml") + " -o " + q(d / "g") + " --no-variants --no-clouds --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "g" / "x" / "summary.json"));
  EXPECT_TRUE(j["summary"]["nonfinite"].get<bool>()) << j["summary"].dump();
  bool event = false;
  for (const auto& e : j["events"]) event = event || e["kind"] == "nonfinite";
  EXPECT_TRUE(event) << j["events"].dump();
  write_text(d / "n.yaml", servo_yaml(kPoints3, "{visual: {weight: 1.0, gain: 1.0}}", "  noise: {image_sigma: 1.0e300}\n"));
  const auto n = run_vsing("servo " + q(d / "n.yaml") + " -o " + q(d / "n") + " --no-variants --no-clouds --no-figures");
  expect_one_error_line(n, "n.yaml:10: 'servo.noise.image_sigma': expected a number in [0, 1], found 1e+300");
  EXPECT_FALSE(fs::exists(d / "n" / "x"));
}

// W7. Before: singular_threshold: 2 in a scenario marked all 25 samples singular, exit 0 (the flag was
// refused). Now: one check in the library, at the key's line, for the section, the map and the flag.
TEST(CliHostileInput, ASingularThresholdAboveOneIsRefusedEverywhere) {
  TempDir d;
  write_text(d / "P.csv", kPts);
  const std::string map = "  maps:\n    - {name: m, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: 5}\n";
  write_text(d / "a.yaml", "name: a\n" + kPoints3 + "sweep:\n  singular_threshold: 2\n" + map);
  const auto a = run_vsing("sweep " + q(d / "a.yaml") + " -o " + q(d / "a"));
  expect_one_error_line(a, "a.yaml:7: 'sweep.singular_threshold': expected a number in (0, 1], found 2");
  EXPECT_FALSE(fs::exists(d / "a" / "m.csv"));
  write_text(d / "b.yaml", "name: b\n" + kPoints3 +
                               "sweep:\n  maps:\n    - {name: m, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], "
                               "resolution: 5, singular_threshold: 1.5}\n");
  expect_one_error_line(run_vsing("sweep " + q(d / "b.yaml") + " -o " + q(d / "b")), "'sweep.maps[0].singular_threshold'");
  const auto c = run_vsing("sweep --points " + q(d / "P.csv") + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 --singular-threshold 2 -o " + q(d / "c"));
  expect_one_error_line(c, "'--singular-threshold': expected a number in (0, 1]");
  const auto z = run_vsing("sweep --points " + q(d / "P.csv") + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 --singular-threshold 0 -o " + q(d / "z"));
  expect_one_error_line(z, "'--singular-threshold'");
}

// W9. Before: a 16-point servo (no cylinder) reported min_abs_distance 0 and avoids_cylinder true. Now the
// cylinder's numbers are null, and the singular set's verdict is its own: 16 coplanar, non-concyclic points
// have no singular centre (certified: singular/singular_set), so the path avoids it, at no distance.
TEST(CliHostileInput, AServoWithoutACylinderReportsItsNumbersAsNull) {
  TempDir d;
  std::string pts = "points:\n";
  for (int k = 0; k < 16; ++k) {
    char b[96];
    std::snprintf(b, sizeof b, "  - [%.6f, %.6f, 0.0]\n", 0.1 * std::cos(2 * M_PI * k / 16) * (1 + 0.3 * (k % 3)),
                  0.1 * std::sin(2 * M_PI * k / 16));
    pts += b;
  }
  write_text(d / "s.yaml", servo_yaml(pts, "{visual: {weight: 1.0, gain: 1.0}}"));
  const auto r = run_vsing("servo " + q(d / "s.yaml") + " -o " + q(d / "o") + " --no-variants --no-clouds --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(d / "o" / "x" / "summary.json"))["summary"];
  for (const char* k : {"crossings", "crossing_times", "min_abs_distance", "avoids_cylinder", "min_singular_distance"})
    EXPECT_TRUE(s[k].is_null()) << k << " = " << s[k].dump();
  EXPECT_EQ(s["singular_kind"], "none");
  EXPECT_EQ(s["avoids_singular_set"], true);
  EXPECT_TRUE(s["success"].is_boolean());
  EXPECT_GT(s["steps"].get<int>(), 0);  // it ran: 0.5 s at dt = 0.01
  EXPECT_NE(r.out.find("no singular centre"), std::string::npos) << r.out;
}

// W10. Before: eval and sweep accepted one or two points (rank <= 2n < 6 at every pose: every sample
// "singular"), cylinder refused them. Now every command refuses them with the same message.
TEST(CliHostileInput, FewerThanThreePointsAreRefusedEverywhere) {
  TempDir d;
  write_text(d / "two.csv", "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n");
  write_text(d / "one.csv", "X,Y,Z\n0.1,0,0\n");
  write_text(d / "Q.csv", "cx,cy,cz,qw,qx,qy,qz\n0,0,0.5,0,1,0,0\n");
  const auto e = run_vsing("eval --points " + q(d / "two.csv") + " --poses " + q(d / "Q.csv") + " -o " + q(d / "o.csv"));
  expect_one_error_line(e, "two.csv: 'points': 2 object points, expected at least 3 (with n points L has 2n rows: rank <= 4 < 6 at every pose)");
  EXPECT_FALSE(fs::exists(d / "o.csv"));
  const auto s = run_vsing("sweep --points " + q(d / "one.csv") + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 -o " + q(d / "m"));
  expect_one_error_line(s, "1 object point, expected at least 3");
  const auto c = run_vsing("cylinder --points " + q(d / "two.csv") + " -o " + q(d / "c"));
  expect_one_error_line(c, "2 object points, expected at least 3");
  write_text(d / "s.yaml", "name: s\npoints:\n  - [0.1, 0, 0]\n  - [0, 0.1, 0]\n");
  expect_one_error_line(run_vsing("sweep " + q(d / "s.yaml") + " -o " + q(d / "m2")), "s.yaml:3: 'points': 2 object points");
}

// I1. Before: pose_check samples 1e9 wrote blocks/ and then died out of memory (exit 3). Now: refused at its
// line before anything is written (1e9 tracked poses per checked run exceed any machine's memory).
TEST(CliHostileInput, APoseCheckBeyondMemoryIsRefusedBeforeAnyWrite) {
  TempDir d;
  write_text(d / "v.yaml", "name: v\n" + kPoints3 +
                               "validate:\n  seed: 2\n  count: 2\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
                               "  desired: {centre: [-0.28, -0.04, 0.5]}\n  duration: 0.2\n  block_size: 4\n"
                               "  pose_check:\n    runs: 1\n    samples: 1000000000\n"
                               "  controllers:\n    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}}}\n");
  const auto r = run_vsing("validate " + q(d / "v.yaml") + " -o " + q(d / "o") + " --no-figures");
  expect_one_error_line(r, "v.yaml:15: 'validate.pose_check.samples': needs about ");
  EXPECT_NE(r.err.find("expected samples <= "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o"));
  // --no-pose-check skips the check, as it skips the pose check.
  const auto n = run_vsing("validate " + q(d / "v.yaml") + " -o " + q(d / "n") + " --no-figures --no-pose-check");
  EXPECT_EQ(n.exit_code, 0) << n.err;
}

// Messages.
TEST(CliHostileInput, AnUnknownCommandIsNamedAndTheCommandsListed) {
  const auto r = run_vsing("frobnicate --x 1");
  expect_one_error_line(r, "unknown command 'frobnicate', expected one of: ");
  for (const char* c : {"run", "eval", "sweep", "merge", "compare", "cylinder", "servo", "temporal", "validate"})
    EXPECT_NE(r.err.find(c), std::string::npos) << c << ": " << r.err;
  EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos);
}

TEST(CliHostileInput, NumbersInMessagesAreShortestRoundTrip) {
  // Before: "found -15.000000", and 309 digits for 1e300. Now the shortest text that reads back the same.
  TempDir d;
  write_text(d / "a.yaml", "name: a\n" + kPoints3 + "noise: {sigma_px: -15}\ncamera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n");
  const auto a = run_vsing("sweep " + q(d / "a.yaml") + " -o " + q(d / "a"));
  expect_one_error_line(a, "expected a number > 0, found -15");
  EXPECT_EQ(a.err.find("-15.0"), std::string::npos) << a.err;
  write_text(d / "b.yaml", servo_yaml(kPoints3, "{visual: {weight: 1.0, gain: 1.0}}", "  noise: {image_sigma: 1.0e300}\n"));
  const auto b = run_vsing("servo " + q(d / "b.yaml") + " -o " + q(d / "b"));
  expect_one_error_line(b, "found 1e+300");
  EXPECT_LT(b.err.size(), 300u) << b.err;
}

TEST(CliHostileInput, ConeFieldsAreSuggestedUnderTheNameGiven) {
  // Before: "--fields sigma_min" with --cone said "unknown metric 'sigma_6'" (the alias of a plain map).
  TempDir d;
  write_text(d / "P.csv", kPts);
  const auto r = run_vsing("sweep --points " + q(d / "P.csv") + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 "
                           "--cone 10,5 --fields sigma_min -o " + q(d / "m"));
  expect_one_error_line(r, "'--fields': unknown metric 'sigma_min' (this map has it aggregated over orientations: "
                           "sigma_min_min, sigma_min_max, sigma_min_mean)");
  EXPECT_EQ(r.err.find("sigma_6"), std::string::npos) << r.err;
  // The alias still works where it applies.
  const auto ok = run_vsing("sweep --points " + q(d / "P.csv") + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 "
                            "--fields sigma_min --formats csv -o " + q(d / "p"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CliHostileInput, PclIsQuietOnDegenerateSamples) {
  // 400 samples on two coincident positions: PCL's cylinder model rejects almost every draw ("The two sample
  // points are (almost) identical!", 2034 lines before). Now its console is silenced around the fit.
  TempDir d;
  std::string csv = "x,y,z,sigma_min\n";
  for (int i = 0; i < 400; ++i) csv += (i % 2 ? "0.1" : "0") + std::string(",0,0.5,") + ((i / 2) % 2 ? "1e-05" : "0.5") + "\n";
  write_text(d / "dup.csv", csv);
  const auto r = run_vsing("cylinder --samples " + q(d / "dup.csv") + " -o " + q(d / "c"));
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
  EXPECT_EQ(r.err.find("isSampleGood"), std::string::npos) << r.err.substr(0, 2000);
  EXPECT_EQ(r.err.find("[pcl::"), std::string::npos) << r.err.substr(0, 2000);
  EXPECT_LT(std::count(r.err.begin(), r.err.end(), '\n'), 10) << r.err.substr(0, 2000);
}

TEST(CliHostileInput, IncomparableInputsAreAnInputError) {
  // Before: "cannot compare: ..." on stdout, then "vsing compare: DIFFERENT beyond tolerance". Now one error line.
  TempDir d;
  write_text(d / "r.csv", "a,b\n1,2\n");
  write_text(d / "t.csv", "b,a\n1,2\n");
  write_text(d / "u.csv", "a,b\n1,2\n3,4\n");
  const auto r = run_vsing("compare " + q(d / "r.csv") + " " + q(d / "t.csv"));
  expect_one_error_line(r, "cannot compare with " + (d / "r.csv").string() + ": the columns differ: ");
  EXPECT_EQ(r.out.find("DIFFERENT"), std::string::npos) << r.out;
  const auto u = run_vsing("compare " + q(d / "r.csv") + " " + q(d / "u.csv"));
  expect_one_error_line(u, "the row counts differ: 1 in " + (d / "r.csv").string());
  // Comparable inputs that differ still say DIFFERENT (exit 1), as before.
  write_text(d / "v.csv", "a,b\n1,3\n");
  const auto v = run_vsing("compare " + q(d / "r.csv") + " " + q(d / "v.csv"));
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_NE(v.out.find("DIFFERENT"), std::string::npos) << v.out;
}
