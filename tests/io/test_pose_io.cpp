// Tests of vsing/io/pose_io: every pose list format read and written, one hand-computed pose per format,
// round trips, the θu conversion near π, and the file:line:field errors.
#include "vsing/io/pose_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/run_command.h"
#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"
#include "support/test_paths.h"

using namespace vsing;

namespace {

// The pose every format below writes by hand: camera centre c = (1, 2, 3), w_R_c = R_z(+90°), so the
// camera x axis is the world y axis and the camera y axis is −x_w:
//   w_R_c = [0 −1 0; 1 0 0; 0 0 1], quaternion (qw, qx, qy, qz) = (√½, 0, 0, √½).
// ViSP files hold c_T_o = w_T_c⁻¹: c_R_o = w_R_cᵀ = [0 1 0; −1 0 0; 0 0 1] (θu = (0, 0, −π/2)) and
// c_t_o = −c_R_o c = −(2, −1, 3) = (−2, 1, −3), the world origin seen from the camera.
const Vec3 kCentre(1, 2, 3);
Mat3 hand_rotation() {
  Mat3 R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return R;
}

void expect_hand_pose(const Pose& p, double tol) {
  EXPECT_LT((p.w_c - kCentre).norm(), tol) << p.w_c.transpose();
  EXPECT_LT((p.w_R_c - hand_rotation()).cwiseAbs().maxCoeff(), tol) << p.w_R_c;
  // The world origin in the camera frame is ViSP's c_t_o.
  EXPECT_LT((p.to_camera(Vec3::Zero()) - Vec3(-2, 1, -3)).norm(), tol);
}

InputError read_error(const std::filesystem::path& f, std::optional<PoseFormat> fmt = std::nullopt) {
  try {
    read_pose_list(f, fmt);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << f;
  return InputError("", 0, "", "");
}

std::vector<PoseRecord> random_poses(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<PoseRecord> out;
  for (int k = 0; k < n; ++k) {
    Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    out.push_back({"p" + std::to_string(k), Pose(q.toRotationMatrix(), Vec3(g(rng), g(rng), g(rng)) * 3.0)});
  }
  return out;
}

const PoseFormat kAll[] = {PoseFormat::Csv, PoseFormat::Tum, PoseFormat::Kitti, PoseFormat::VispMatrix,
                           PoseFormat::VispPoseVector};

}  // namespace

TEST(PoseIo, HandComputedPoseInEveryFormat) {
  test::TempDir d;
  const std::string s = "0.70710678118654757";  // √½ to 17 digits
  test::write_text(d / "a.csv", "id,cx,cy,cz,qw,qx,qy,qz\nhand,1,2,3," + s + ",0,0," + s + "\n");
  test::write_text(d / "a.tum", "# t tx ty tz qx qy qz qw\n0.5 1 2 3 0 0 " + s + " " + s + "\n");
  test::write_text(d / "a.kitti", "0 -1 0 1 1 0 0 2 0 0 1 3\n");
  test::write_text(d / "a.vpm", "0  1  0  -2\n-1  0  0  1\n0  0  1  -3\n0  0  0  1\n");
  test::write_text(d / "a.vpp", "-2 1 -3 0 0 -1.5707963267948966\n");
  for (const char* f : {"a.csv", "a.tum", "a.kitti", "a.vpm", "a.vpp"}) {
    SCOPED_TRACE(f);
    const PoseList l = read_pose_list(d / f);
    ASSERT_EQ(l.poses.size(), 1u);
    // 1e-15: the quaternion and θu forms carry one rounding of √½ and π/2.
    expect_hand_pose(l.poses[0].w_T_c, 1e-15);
  }
  const PoseList csv = read_pose_list(d / "a.csv");
  EXPECT_TRUE(csv.has_id);
  EXPECT_EQ(csv.poses[0].id, "hand");
  const PoseList tum = read_pose_list(d / "a.tum");
  ASSERT_EQ(tum.t.size(), 1u);
  EXPECT_EQ(tum.t[0], 0.5);
}

TEST(PoseIo, ReadsWhatViSPSaveWrites) {
  // vpHomogeneousMatrix::save and vpPoseVector::save print through vpArray2D's operator<<: 10 significant
  // digits, two spaces between columns, one row per line, no newline after the last row (so a file of
  // several saves needs one written in between). A pose vector is a 6×1 array: six lines of one number.
  // Here c_T_o is a rotation of 45° about x_c with c_t_o = (0.1, −0.2, 0.5), as ViSP would print it.
  test::TempDir d;
  test::write_text(d / "m.vpm",
                   "1  0  0  0.1\n0  0.7071067812  -0.7071067812  -0.2\n0  0.7071067812  0.7071067812  0.5\n0  0  0  1\n"
                   "1  0  0  0.1\n0  0.7071067812  -0.7071067812  -0.2\n0  0.7071067812  0.7071067812  0.5\n0  0  0  1");
  test::write_text(d / "v.vpp", "0.1\n-0.2\n0.5\n0.7853981634\n0\n0");
  const PoseList m = read_pose_list(d / "m.vpm"), v = read_pose_list(d / "v.vpp");
  ASSERT_EQ(m.poses.size(), 2u);
  ASSERT_EQ(v.poses.size(), 1u);
  const Mat3 c_R_o = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()).toRotationMatrix();
  for (const Pose& p : {m.poses[0].w_T_c, m.poses[1].w_T_c, v.poses[0].w_T_c}) {
    // Re-orthonormalized: an exact rotation although the file holds 10 digits.
    EXPECT_LT((p.w_R_c.transpose() * p.w_R_c - Mat3::Identity()).norm(), 1e-15);
    // Within the file's rounding (5e-11 per entry) of the exact pose.
    EXPECT_LT((p.w_R_c - c_R_o.transpose()).norm(), 1e-10);
    EXPECT_LT((p.to_camera(Vec3::Zero()) - Vec3(0.1, -0.2, 0.5)).norm(), 1e-10);
  }
}

TEST(PoseIo, RoundTripEveryFormat) {
  test::TempDir d;
  PoseList in;
  in.poses = random_poses(50, 7);
  in.has_id = true;
  for (int k = 0; k < 50; ++k) in.t.push_back(0.01 * k + 1e-7);
  for (PoseFormat f : kAll) {
    SCOPED_TRACE(pose_format_name(f));
    const auto file = d / (std::string("p.") + pose_format_name(f));
    write_pose_list(file, in, f);
    const PoseList back = read_pose_list(file, f);
    ASSERT_EQ(back.poses.size(), in.poses.size());
    for (std::size_t k = 0; k < in.poses.size(); ++k) {
      const Pose& a = in.poses[k].w_T_c;
      const Pose& b = back.poses[k].w_T_c;
      // 17 significant digits, then at most a quaternion / θu / inverse recomputed: a few ulps of the
      // centre (|c| ≲ 10) and of the unit rotation entries.
      EXPECT_LT((a.w_R_c - b.w_R_c).cwiseAbs().maxCoeff(), 1e-14) << k;
      EXPECT_LT((a.w_c - b.w_c).cwiseAbs().maxCoeff(), 1e-13) << k;
    }
    if (f == PoseFormat::Csv) {
      EXPECT_TRUE(back.has_id);
      EXPECT_EQ(back.poses[49].id, "p49");
    }
    if (f == PoseFormat::Tum) {
      EXPECT_EQ(back.t, in.t);  // times survive exactly (17 digits)
    }
  }
}

TEST(PoseIo, FormatByExtensionOrName) {
  EXPECT_EQ(detect_pose_format("a/b.csv"), PoseFormat::Csv);
  EXPECT_EQ(detect_pose_format("b.tum"), PoseFormat::Tum);
  EXPECT_EQ(detect_pose_format("b.kitti"), PoseFormat::Kitti);
  EXPECT_EQ(detect_pose_format("b.vpm"), PoseFormat::VispMatrix);
  EXPECT_EQ(detect_pose_format("b.vpp"), PoseFormat::VispPoseVector);
  for (PoseFormat f : kAll) EXPECT_EQ(parse_pose_format(pose_format_name(f)), f);
  EXPECT_FALSE(parse_pose_format("TUM").has_value());

  test::TempDir d;
  // Any other extension: a CSV header decides; otherwise the user is asked for the format.
  test::write_text(d / "poses.txt", "# comment\ncx,cy,cz,qw,qx,qy,qz\n0,0,1,1,0,0,0\n");
  EXPECT_EQ(detect_pose_format(d / "poses.txt"), PoseFormat::Csv);
  test::write_text(d / "traj.txt", "0 1 2 3 0 0 0 1\n");
  const InputError e = read_error(d / "traj.txt");
  EXPECT_NE(e.message().find("cannot tell the pose format"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("--pose-format"), std::string::npos) << e.what();
  // ... and given explicitly, the same file reads.
  EXPECT_EQ(read_pose_list(d / "traj.txt", PoseFormat::Tum).poses.size(), 1u);
  EXPECT_EQ(resolve_pose_format("tum", d / "traj.txt", "command line", "--pose-format"), PoseFormat::Tum);
  EXPECT_EQ(resolve_pose_format("auto", d / "poses.txt", "command line", "--pose-format"), PoseFormat::Csv);
  try {
    resolve_pose_format("evo", d / "traj.txt", "command line", "--pose-format");
    FAIL();
  } catch (const InputError& x) {
    EXPECT_EQ(std::string(x.what()),
              "command line: '--pose-format': expected one of auto, csv, tum, kitti, visp-matrix, visp-pose, found 'evo'");
  }
  // Writing needs a known extension or a format.
  PoseList one;
  one.poses = random_poses(1, 1);
  EXPECT_THROW(write_pose_list(d / "out.txt", one), InputError);
  EXPECT_FALSE(std::filesystem::exists(d / "out.txt"));
}

TEST(PoseIo, ThetaUNearPi) {
  const Vec3 u = Vec3(1, 2, 2) / 3.0;
  for (double theta : {0.0, 1e-12, 1e-5, 0.5, 3.0, M_PI - 1e-6, M_PI - 1e-9}) {
    SCOPED_TRACE(theta);
    const Mat3 R = rotation_from_theta_u(theta * u);
    // Against Eigen's AngleAxis, an independent Rodrigues implementation.
    EXPECT_LT((R - Eigen::AngleAxisd(theta, u).toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((theta_u_from_rotation(R) - theta * u).norm(), 1e-14);
  }
  // Exactly π: u and −u are the same rotation; either is right, and θ must come back as π.
  const Mat3 Rpi = rotation_from_theta_u(M_PI * u);
  const Vec3 back = theta_u_from_rotation(Rpi);
  EXPECT_NEAR(back.norm(), M_PI, 1e-14);
  EXPECT_LT(std::min((back - M_PI * u).norm(), (back + M_PI * u).norm()), 1e-14);
  EXPECT_LT((rotation_from_theta_u(back) - Rpi).cwiseAbs().maxCoeff(), 1e-15);
  // Past π (a file may hold θ = π + δ after rounding): the same rotation as 2π − θ about −u.
  const Vec3 past = theta_u_from_rotation(rotation_from_theta_u((M_PI + 1e-7) * u));
  EXPECT_LT((past + (M_PI - 1e-7) * u).norm(), 1e-14);

  // A vpPoseVector file with θ = π − 1e-9 reads back to the rotation it names.
  test::TempDir d;
  PoseList l;
  l.poses.push_back({"", Pose(rotation_from_theta_u((M_PI - 1e-9) * u), Vec3(0.1, 0.2, 0.3)).inverse()});
  write_pose_list(d / "pi.vpp", l);
  const PoseList r = read_pose_list(d / "pi.vpp");
  EXPECT_LT((r.poses[0].w_T_c.w_R_c - l.poses[0].w_T_c.w_R_c).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PoseIo, LineAndFieldErrors) {
  test::TempDir d;
  struct Case {
    const char* file;
    const char* text;
    int line;
    const char* field;
    const char* message;
  };
  const Case cases[] = {
      {"count.tum", "0 0 0 1 0 0 0 1\n\n1 0 0 1 0 0 1\n", 3, "", "expected 8 numbers 't tx ty tz qx qy qz qw' (TUM), found 7"},
      {"word.tum", "0 0 0 1 zero 0 0 1\n", 1, "qx", "expected a number, found 'zero'"},
      {"inf.tum", "0 0 0 inf 0 0 0 1\n", 1, "tz", "expected a finite number, found 'inf'"},
      {"norm.tum", "0 0 0 1 0 0 0 1\n1 0 0 1 0 0 0 1.01\n", 2, "qw", "has norm 1.0"},
      {"count.kitti", "1 0 0 0 0 1 0 0 0 0 1\n", 1, "", "expected 12 numbers"},
      {"scaled.kitti", "1 0 0 0 0 1 0 0 0 0 1 0\n1.01 0 0 0 0 1 0 0 0 0 1 0\n", 2, "m00", "is not orthonormal"},
      {"mirror.kitti", "-1 0 0 0 0 1 0 0 0 0 1 0\n", 1, "m00", "determinant −1 (a reflection)"},
      {"word.kitti", "1 0 0 0 0 1 0 x 0 0 1 0\n", 1, "m13", "expected a number, found 'x'"},
      {"bottom.vpm", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 2\n", 4, "m33", "expected the bottom row 0 0 0 1"},
      {"short.vpm", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\n1 0 0 0\n0 1 0\n", 7, "m13", "found 7 of the 16 numbers"},
      // Two saves without a newline in between run "1" and the next matrix's first entry together.
      {"joined.vpm", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 11 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1", 4, "m33",
       "found '11' (a file of several save() calls needs a newline after each)"},
      {"shear.vpm", "1 0.1 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", 1, "m00", "is not orthonormal"},
      {"short.vpp", "0 0 1 0 0 0\n0 0 1\n0\n", 3, "tuy", "found 4 of the 6 numbers"},
      {"nan.vpp", "0 0 1 0 nan 0\n", 1, "tuy", "expected a finite number, found 'nan'"},
      {"empty.tum", "# only a comment\n", 0, "", "no poses"},
      {"empty.csv", "cx,cy,cz,qw,qx,qy,qz\n", 0, "", "no poses"},
      {"column.csv", "cx,cy,cz,qw,qx,qy\n0,0,1,1,0,0\n", 1, "qz", "missing column"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    test::write_text(d / c.file, c.text);
    const InputError e = read_error(d / c.file);
    EXPECT_EQ(e.file(), (d / c.file).string());
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.field(), c.field);
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
  EXPECT_NE(read_error(d / "missing.tum").message().find("no such file"), std::string::npos);
}

// The commands that take a pose list: the golden poses (data/golden/core_golden_poses.csv, reference values
// from an independent numpy implementation, data/golden/README.md) written in every format and read back by
// `vsing eval --pose-format` and `vsing sweep --poses --pose-format` give the golden numbers.
TEST(PoseIoCli, EvalAndSweepReadEveryFormat) {
  const std::string data = VSING_TEST_DATA_DIR;
  const std::string points = data + "/golden/core_golden_points.csv";
  const CsvTable ref = CsvTable::read(data + "/golden/core_golden.csv");
  PoseList golden = read_pose_list(data + "/golden/core_golden_poses.csv");
  test::TempDir d;
  for (PoseFormat f : kAll) {
    SCOPED_TRACE(pose_format_name(f));
    // An extension that says nothing, so that --pose-format decides.
    const auto poses = d / (std::string("poses-") + pose_format_name(f) + ".txt");
    write_pose_list(poses, golden, f);
    const auto out = d / (std::string("eval-") + pose_format_name(f) + ".csv");
    const auto r = test::run_vsing("eval --points '" + points + "' --poses '" + poses.string() + "' --pose-format " +
                                   pose_format_name(f) + " -o '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const CsvTable got = CsvTable::read(out);
    ASSERT_EQ(got.rows(), ref.rows());
    for (std::size_t i = 0; i < got.rows(); ++i) {
      ASSERT_EQ(got.cell(i, got.require("valid")), ref.cell(i, ref.require("valid")));
      if (ref.cell(i, ref.require("valid")) == "0") continue;
      for (const char* col : {"trace_F", "sigma_1"}) {
        // 1e-12 relative: the golden file's own tolerance (tests/apps/test_cli_eval.cpp); the formats add a
        // few ulps to the pose.
        const double v = ref.number(i, ref.require(col));
        EXPECT_NEAR(got.number(i, got.require(col)), v, 1e-12 * std::abs(v)) << col << " row " << i;
      }
    }
    if (f != PoseFormat::Kitti) continue;
    const auto dir = d / "sweep-kitti";
    const auto s = test::run_vsing("sweep --points '" + points + "' --poses '" + poses.string() +
                                   "' --pose-format kitti --formats csv --no-figures -o '" + dir.string() + "'");
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const CsvTable map = CsvTable::read(dir / "slice.csv");
    ASSERT_EQ(map.rows(), golden.poses.size());
    for (std::size_t i = 0; i < map.rows(); ++i)
      for (int k = 0; k < 3; ++k) {
        // The map CSV holds float32 values with 9 significant digits.
        const double c = golden.poses[i].w_T_c.w_c(k);
        EXPECT_NEAR(map.number(i, k), c, 1e-7 * std::max(1.0, std::abs(c))) << i;
      }
  }
  // A bad name is reported as the option's, with exit status 1 and no output.
  const auto bad = test::run_vsing("eval --points '" + points + "' --poses '" + (d / "poses-tum.txt").string() +
                                   "' --pose-format evo -o '" + (d / "bad.csv").string() + "'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("'--pose-format': expected one of auto, csv, tum"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(d / "bad.csv"));
  // Without --pose-format a .txt that is not a CSV is refused with the list of formats.
  const auto amb = test::run_vsing("sweep --points '" + points + "' --poses '" + (d / "poses-tum.txt").string() +
                                   "' --formats csv --no-figures -o '" + (d / "amb").string() + "'");
  EXPECT_EQ(amb.exit_code, 1);
  EXPECT_NE(amb.err.find("cannot tell the pose format"), std::string::npos) << amb.err;
}

TEST(PoseIo, LinesOfEveryPoseAndTheCsvTimeColumn) {
  // Each pose's first line, counted by hand in the texts below (comments and blank lines count).
  test::TempDir d;
  test::write_text(d / "a.csv", "# c\nt,cx,cy,cz,qw,qx,qy,qz\n0.5,0,0,1,1,0,0,0\n\n1.5,0,0,2,1,0,0,0\n");
  test::write_text(d / "a.tum", "# t tx ty tz qx qy qz qw\n0 0 0 1 0 0 0 1\n# gap\n1 0 0 2 0 0 0 1\n");
  test::write_text(d / "a.kitti", "1 0 0 0 0 1 0 0 0 0 1 1\n\n1 0 0 0 0 1 0 0 0 0 1 2\n");
  test::write_text(d / "a.vpm", "1 0 0 0\n0 1 0 0\n0 0 1 1\n0 0 0 1\n\n1 0 0 0\n0 1 0 0\n0 0 1 2\n0 0 0 1\n");
  test::write_text(d / "a.vpp", "0\n0\n1\n0\n0\n0\n0 0 2 0 0 0\n");
  const std::vector<std::pair<const char*, std::vector<int>>> expected = {
      {"a.csv", {3, 5}}, {"a.tum", {2, 4}}, {"a.kitti", {1, 3}}, {"a.vpm", {1, 6}}, {"a.vpp", {1, 7}}};
  for (const auto& [f, lines] : expected) {
    SCOPED_TRACE(f);
    EXPECT_EQ(read_pose_list(d / f).lines, lines);
  }
  const PoseList csv = read_pose_list(d / "a.csv");
  EXPECT_EQ(csv.t, (std::vector<double>{0.5, 1.5}));
  EXPECT_TRUE(read_pose_list(d / "a.kitti").t.empty());
  test::write_text(d / "b.csv", "t,cx,cy,cz,qw,qx,qy,qz\nsoon,0,0,1,1,0,0,0\n");
  EXPECT_NE(std::string(read_error(d / "b.csv").what()).find("b.csv:2: 't'"), std::string::npos);
}

TEST(PoseIo, DetectionFallsBackToAGivenFormat) {
  test::TempDir d;
  test::write_text(d / "traj.txt", "0 1 2 3 0 0 0 1\n");
  test::write_text(d / "poses.txt", "cx,cy,cz,qw,qx,qy,qz\n0,0,1,1,0,0,0\n");
  EXPECT_EQ(detect_pose_format(d / "traj.txt", PoseFormat::Tum), PoseFormat::Tum);
  EXPECT_EQ(detect_pose_format(d / "poses.txt", PoseFormat::Tum), PoseFormat::Csv);  // the header still wins
  EXPECT_EQ(detect_pose_format(d / "x.kitti", PoseFormat::Tum), PoseFormat::Kitti);  // and the extension
}
