// End-to-end tests of `vsing p3p`: the solutions of a pose's image (each checked here against the points'
// distances, independently of vsing), the danger cylinder's double root as JSON, and bad inputs (message,
// non-zero exit, no output left).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"
#include "vsing/io/csv.h"

using namespace vsing;
using test::run_vsing;

namespace {
const std::string kPts = "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n";
// Camera at (0.02, -0.03, 0.5) looking down −z: w_R_c = diag(1, −1, −1), the quaternion (0, 1, 0, 0).
const std::string kPoses = "id,cx,cy,cz,qw,qx,qy,qz\na,0.3,0.2,0.6,1,0,0,0\nb,0.02,-0.03,0.5,0,1,0,0\n";
}  // namespace

TEST(CliP3P, SolutionsOfAPosesImageReproduceTheDistances) {
  test::TempDir d;
  test::write_text(d / "p.csv", kPts);
  test::write_text(d / "q.csv", kPoses);
  const auto r = run_vsing("p3p --points " + (d / "p.csv").string() + " --pose " + (d / "q.csv").string() +
                           " --row 2 -o " + (d / "s.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(certified)"), std::string::npos) << r.err;
  const CsvTable t = CsvTable::read(d / "s.csv");
  ASSERT_GE(t.rows(), 2u);  // a quartic's real roots come in even numbers; the true pose is one
  ASSERT_LE(t.rows(), 4u);
  // The image of pose b, by hand: c_p = w_R_cᵀ (w_p − c) with w_R_c = diag(1, −1, −1).
  const double P[3][3] = {{0.1, 0, 0}, {-0.05, 0.08, 0}, {-0.07, -0.06, 0}};
  double m[3][3];
  for (int i = 0; i < 3; ++i) {
    const double X = P[i][0] - 0.02, Y = -(P[i][1] + 0.03), Z = -(P[i][2] - 0.5);
    m[i][0] = X / Z;
    m[i][1] = Y / Z;
    m[i][2] = 1;
  }
  int at_truth = 0;
  for (std::size_t k = 0; k < t.rows(); ++k) {
    double lam[3];
    for (int i = 0; i < 3; ++i) lam[i] = t.number(k, t.require("depth" + std::to_string(i + 1)));
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        double got = 0, want = 0;
        for (int c = 0; c < 3; ++c) {
          got += std::pow(lam[i] * m[i][c] - lam[j] * m[j][c], 2);
          want += std::pow(P[i][c] - P[j][c], 2);
        }
        EXPECT_NEAR(std::sqrt(got), std::sqrt(want), 1e-12) << k;
      }
    const bool positive = lam[0] > 0 && lam[1] > 0 && lam[2] > 0;
    EXPECT_EQ(t.cell(k, t.require("positive")), positive ? "1" : "0");
    if (t.number(k, t.require("distance_to_pose")) < 1e-9) {
      ++at_truth;
      EXPECT_TRUE(positive);
      EXPECT_NEAR(lam[0], 0.5, 1e-12);  // every point at depth 0.5 (they lie on z = 0)
    }
  }
  EXPECT_EQ(at_truth, 1);
}

TEST(CliP3P, ADangerCylinderImageHasADoubleRootInTheJson) {
  // Camera at the origin on the circumcylinder of points on the circle (x − 5)² + y² = 25 at Z = 4 (see
  // tests/core/test_p3p.cpp): one solution of multiplicity 2 (Zhang & Hu 2006).
  test::TempDir d;
  test::write_text(d / "p.csv", "X,Y,Z\n8,4,4\n2,4,4\n9,-3,4\n");
  test::write_text(d / "i.csv", "x,y\n2,1\n0.5,1\n2.25,-0.75\n");
  const auto r = run_vsing("p3p --points " + (d / "p.csv").string() + " --image " + (d / "i.csv").string() + " -o " +
                           (d / "s.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::slurp(d / "s.json"));
  EXPECT_TRUE(j["certified"].get<bool>());
  EXPECT_FALSE(j["degenerate"].get<bool>());
  int doubles = 0;
  for (const auto& s : j["solutions"]) {
    if (s["multiplicity"].get<int>() != 2) continue;
    ++doubles;
    const auto& pose = s["pose"];  // the identity pose: centre 0, quaternion (1, 0, 0, 0)
    EXPECT_NEAR(pose[0].get<double>(), 0, 1e-9);
    EXPECT_NEAR(pose[3].get<double>(), 1, 1e-9);
    EXPECT_NEAR(s["depths"][0].get<double>(), 4, 1e-9);
  }
  EXPECT_EQ(doubles, 1);
}

TEST(CliP3P, BadInputsGiveAClearMessageAndNoOutput) {
  struct Case {
    std::string name, points, image, args, expect;
  };
  const std::vector<Case> cases = {
      {"two image rows", kPts, "x,y\n0,0\n1,0\n", "", "i.csv: expected 3 image points"},
      {"coincident image points", kPts, "x,y\n0,0\n0.1,0.2\n0,0\n", "", "image points 1 and 3 coincide"},
      {"non-numeric image", kPts, "x,y\n0,0\n0.1,zero\n0.2,0\n", "", "i.csv:3: 'y': expected a number"},
      {"collinear points", "X,Y,Z\n0,0,0\n1,1,1\n2,2,2\n", "x,y\n0,0\n0.1,0.2\n0.3,0\n", "",
       "the three object points are collinear"},
      {"four points", "X,Y,Z\n0,0,0\n1,0,0\n0,1,0\n0,0,1\n", "x,y\n0,0\n0.1,0.2\n0.3,0\n", "", "expected 3 points, found 4"},
      {"both inputs", kPts, "x,y\n0,0\n0.1,0.2\n0.3,0\n", " --pose q.csv", "expected exactly one of --pose"},
      {"wrong extension", kPts, "x,y\n0,0\n0.1,0.2\n0.3,0\n", " -o s.txt", "expected a file ending in .csv or .json"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    test::TempDir d;
    test::write_text(d / "p.csv", c.points);
    test::write_text(d / "i.csv", c.image);
    test::write_text(d / "q.csv", kPoses);
    std::string args = "p3p --points " + (d / "p.csv").string() + " --image " + (d / "i.csv").string();
    std::string extra = c.args;
    for (const char* f : {"q.csv", "s.txt"}) {
      const auto at = extra.find(f);
      if (at != std::string::npos) extra.replace(at, std::string(f).size(), (d / f).string());
    }
    if (extra.find(" -o ") == std::string::npos) extra += " -o " + (d / "s.csv").string();
    const auto r = run_vsing(args + extra);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(d / "s.csv"));
    EXPECT_FALSE(std::filesystem::exists(d / "s.txt"));
  }
  // A pose row out of range.
  test::TempDir d;
  test::write_text(d / "p.csv", kPts);
  test::write_text(d / "q.csv", kPoses);
  const auto r = run_vsing("p3p --points " + (d / "p.csv").string() + " --pose " + (d / "q.csv").string() +
                           " --row 3 -o " + (d / "s.csv").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'--row': found 3, expected a pose row in [1, 2]"), std::string::npos) << r.err;
}
