// vsing's servo against the independent reference implementation (tests/reference/servo_reference.py,
// numpy, written from the paper's eqs. 1-19; its goldens data/golden/servo_*.csv[.gz] come from
// tests/reference/make_servo_golden.py, see data/golden/README.md): every step of the paper's experiments, of
// the 20 active-vision variants and of the adaptive weight, and the outcomes of each whole run.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "vsing/io/csv.h"
#include "vsing/servo/config.h"
#include "vsing/servo/simulate.h"
#include "vsing/config/scenario.h"
#include "support/test_paths.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
const std::string kGolden = std::string(VSING_TEST_DATA_DIR) + "/golden/";

std::string gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  std::string out;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  if (n < 0) throw std::runtime_error("cannot decompress " + path);
  return out;
}

const ServoPlan& paper_plan() {
  static const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/paper_servo.yaml");
  static const ServoPlan plan = parse_servo_plan(sc);
  return plan;
}

const Experiment& experiment(const std::string& name) {
  for (const auto& ex : paper_plan().experiments)
    if (ex.name == name) return ex;
  throw std::runtime_error("no experiment " + name);
}

/// Rows of one golden table, by trajectory name (in file order).
std::map<std::string, std::vector<std::size_t>> rows_by_trajectory(const CsvTable& t) {
  std::map<std::string, std::vector<std::size_t>> out;
  const int c = t.require("trajectory");
  for (std::size_t r = 0; r < t.rows(); ++r) out[t.cell(r, static_cast<std::size_t>(c))].push_back(r);
  return out;
}

double num_or_nan(const CsvTable& t, std::size_t r, const char* col) {
  const std::string& s = t.cell(r, static_cast<std::size_t>(t.require(col)));
  return s.empty() ? std::nan("") : t.number(r, t.require(col));
}

struct Deviation {
  double pose = 0, rotation = 0, v = 0, v_classical_rel = 0, sigma_min = 0, distance = 0, metric_rel = 0;
  std::size_t steps = 0;
};

// Tolerances (issue 21): centre <= 1e-9 m and v <= 1e-9 per component and step; the rotation to 1e-9 rad.
// The logged references: v_classical and m are written with 9 significant digits in the golden, compared to
// 1e-7 relative (m: |dm| <= 1e-7 (|m| + 1e-7)); sigma_min and d with 12, compared to 1e-9 absolute.
Deviation compare_steps(const SimResult& res, const CsvTable& g, const std::vector<std::size_t>& rows) {
  Deviation d;
  const auto& steps = res.trajectory.steps;
  EXPECT_GE(rows.size(), std::min<std::size_t>(steps.size(), 1001));
  const std::size_t n = std::min(rows.size(), steps.size());
  EXPECT_EQ(rows.size(), std::min<std::size_t>(steps.size(), rows.size())) << "the golden run is longer than vsing's";
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t r = rows[k];
    const StepRecord& s = steps[k];
    if (static_cast<std::size_t>(g.number(r, g.require("step"))) != k) {
      ADD_FAILURE() << "golden row " << r << " is not step " << k;
      return d;
    }
    const Vec3 c(g.number(r, g.require("cx")), g.number(r, g.require("cy")), g.number(r, g.require("cz")));
    const Eigen::Quaterniond q(g.number(r, g.require("qw")), g.number(r, g.require("qx")),
                               g.number(r, g.require("qy")), g.number(r, g.require("qz")));
    const Mat3 R = q.normalized().toRotationMatrix();
    const Eigen::AngleAxisd rel(Mat3(R.transpose() * s.w_T_c.w_R_c));
    Vec6 v, vc;
    const char* vcols[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    const char* vccols[] = {"vc_x", "vc_y", "vc_z", "vc_wx", "vc_wy", "vc_wz"};
    for (int i = 0; i < 6; ++i) {
      v[i] = g.number(r, g.require(vcols[i]));
      vc[i] = g.number(r, g.require(vccols[i]));
    }
    d.pose = std::max(d.pose, (s.w_T_c.w_c - c).cwiseAbs().maxCoeff());
    d.rotation = std::max(d.rotation, std::abs(rel.angle()));
    d.v = std::max(d.v, (s.v - v).cwiseAbs().maxCoeff());
    d.v_classical_rel = std::max(d.v_classical_rel, (s.v_classical - vc).norm() / std::max(1.0, vc.norm()));
    d.sigma_min = std::max(d.sigma_min, std::abs(s.sigma_min - g.number(r, g.require("sigma_min"))));
    d.distance = std::max(d.distance, std::abs(s.cyl_distance - g.number(r, g.require("cyl_distance"))));
    const double m = num_or_nan(g, r, "av_metric");
    // vsing takes m from the eigenvalues of the formed F (absolute rounding ~ eps ||F|| ~ 1e-14), the reference
    // from the SVD of S^1/2 L: next to the cylinder lambda_min ~ 1e-9 differs by ~1e-7 relative, 1e-15 absolute.
    if (std::isfinite(m))
      d.metric_rel = std::max(d.metric_rel, std::abs(s.av_metric - m) / (std::abs(m) + 1e-7));
  }
  d.steps = n;
  EXPECT_LE(d.pose, 1e-9);
  EXPECT_LE(d.rotation, 1e-9);
  EXPECT_LE(d.v, 1e-9);
  EXPECT_LE(d.v_classical_rel, 1e-7);
  EXPECT_LE(d.sigma_min, 1e-9);
  EXPECT_LE(d.distance, 1e-9);
  EXPECT_LE(d.metric_rel, 1e-7);
  return d;
}

void report(const std::string& name, const Deviation& d) {
  std::printf("reference %-40s steps %5zu  max |dc| %.2e m  max angle %.2e rad  max |dv| %.2e  "
              "v_classical %.1e rel  sigma_min %.1e  d %.1e  m %.1e rel\n",
              name.c_str(), d.steps, d.pose, d.rotation, d.v, d.v_classical_rel, d.sigma_min, d.distance,
              d.metric_rel);
}

/// The golden outcome row of a trajectory.
std::size_t outcome_row(const CsvTable& t, const std::string& name) {
  const int c = t.require("trajectory");
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.cell(r, static_cast<std::size_t>(c)) == name) return r;
  throw std::runtime_error("no outcome row " + name);
}

void compare_outcome(const Summary& s, const CsvTable& t, const std::string& name) {
  SCOPED_TRACE(name);
  const std::size_t r = outcome_row(t, name);
  EXPECT_EQ(s.steps, static_cast<int>(t.number(r, t.require("steps"))));
  EXPECT_EQ(s.converged, t.number(r, t.require("converged")) != 0);
  EXPECT_EQ(s.crossings, static_cast<int>(t.number(r, t.require("crossings"))));
  EXPECT_NEAR(s.min_abs_distance, t.number(r, t.require("min_abs_distance")), 1e-9);
  const double smin = t.number(r, t.require("min_sigma_min"));
  EXPECT_NEAR(s.min_sigma_min, smin, 1e-8 * smin);
  EXPECT_NEAR(s.peak_v, t.number(r, t.require("peak_v")), 1e-9 * std::max(1.0, s.peak_v));
  const double pvc = t.number(r, t.require("peak_v_classical"));
  EXPECT_NEAR(s.peak_v_classical, pvc, 1e-8 * pvc);
  const Vec3 c(t.number(r, t.require("final_cx")), t.number(r, t.require("final_cy")), t.number(r, t.require("final_cz")));
  EXPECT_LE((s.final_pose.w_c - c).cwiseAbs().maxCoeff(), 1e-9);
  // The P3P solutions of the desired image (the reference: Grunert's quartic) and which one the run ended at.
  EXPECT_EQ(s.p3p_solutions, static_cast<int>(t.number(r, t.require("p3p_solutions"))));
  EXPECT_EQ(s.at_desired_pose, t.number(r, t.require("at_desired_pose")) != 0);
}

const CsvTable& outcomes() {
  static const CsvTable t = CsvTable::read(kGolden + "servo_outcomes.csv");
  return t;
}

ServoPlan plan_of(const std::string& scenario) {
  return parse_servo_plan(load_scenario(scenario));
}
}  // namespace

// Eqs. (7) and (19) of the paper's Sec. V (Figs. 1-8) and the adaptive weight of its discussion, every step.
TEST(ReferenceServo, PaperExperimentsMatchTheIndependentReferenceEveryStep) {
  const CsvTable g = CsvTable::parse(gunzip(kGolden + "servo_paper.csv.gz"), "servo_paper.csv.gz");
  const auto by = rows_by_trajectory(g);
  const char* names[] = {"eq7", "eq19_no_av", "eq19", "eq19_adaptive", "eq19_adaptive_trace"};
  for (const char* name : names) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(by.count(name)) << "no golden trajectory " << name;
    const Experiment& ex = experiment(name);
    const SimResult res = simulate(ex.sim, ex.w_T_start);
    report(name, compare_steps(res, g, by.at(name)));
    compare_outcome(res.summary, outcomes(), name);
  }
}

// The 20 metric x derivative x normalization variants of eq19 (src/vsing/servo/config.cpp's
// active_vision_variants), every step.
TEST(ReferenceServo, AllTwentyActiveVisionVariantsMatchTheReferenceEveryStep) {
  const CsvTable g = CsvTable::parse(gunzip(kGolden + "servo_variants.csv.gz"), "servo_variants.csv.gz");
  const auto by = rows_by_trajectory(g);
  const Experiment& ex = experiment("eq19");
  const auto variants = active_vision_variants(ex.sim.controller);
  ASSERT_EQ(variants.size(), 20u);
  ASSERT_EQ(by.size(), 20u);
  for (const ControllerConfig& c : variants) {
    const std::string name = "eq19:" + c.name;
    SCOPED_TRACE(name);
    // The golden names say the scenario's spelling of the derivative and normalization (paper = depth_held /
    // proportional); vsing's to_string gives the same names.
    ASSERT_TRUE(by.count(name)) << "no golden trajectory " << name;
    SimConfig sim = ex.sim;
    sim.controller = c;
    const SimResult res = simulate(sim, ex.w_T_start);
    report(name, compare_steps(res, g, by.at(name)));
    compare_outcome(res.summary, outcomes(), name);
  }
}

// Anisotropic per-point noise (S of eq. 12 not a multiple of I: F = L^T S L in every metric, its gradient
// and the adaptive weight on lambda_min(F)), five active-vision tasks (tests/reference/reference_servo_noise.yaml).
TEST(ReferenceServo, AnisotropicNoiseRunsMatchTheReferenceEveryStep) {
  const ServoPlan plan = plan_of(std::string(VSING_TESTS_DIR) + "/reference/reference_servo_noise.yaml");
  const CsvTable g = CsvTable::parse(gunzip(kGolden + "servo_noise_paper.csv.gz"), "servo_noise_paper.csv.gz");
  const CsvTable oc = CsvTable::read(kGolden + "servo_noise_outcomes.csv");
  const auto by = rows_by_trajectory(g);
  ASSERT_EQ(plan.experiments.size(), 5u);
  for (const Experiment& ex : plan.experiments) {
    SCOPED_TRACE(ex.name);
    ASSERT_TRUE(by.count(ex.name)) << "no golden trajectory " << ex.name;
    EXPECT_NE(ex.sim.s[0], ex.sim.s[1]);  // the scenario's S really is anisotropic
    const SimResult res = simulate(ex.sim, ex.w_T_start);
    report("noise:" + ex.name, compare_steps(res, g, by.at(ex.name)));
    compare_outcome(res.summary, oc, ex.name);
  }
}
