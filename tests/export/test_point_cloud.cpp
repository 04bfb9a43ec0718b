// Tests of vsing/export/point_cloud: PCD (reloaded through PCL), PLY (header and values) and CSV round trips.
#include "vsing/export/point_cloud.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/run_command.h"
#include "vsing/io/input_error.h"

using namespace vsing;

namespace {
PointCloud sample_cloud() {
  PointCloud c;
  c.field_names = {"sigma_min", "trace_F"};
  for (int i = 0; i < 5; ++i) {
    const double v[2] = {1e-3 * i, i == 3 ? std::nan("") : 10.0 + i};
    c.add(Vec3(0.1 * i, -0.2 * i, 0.5), v);
  }
  return c;
}
}  // namespace

TEST(PointCloud, PcdRoundTripThroughPcl) {
  test::TempDir d;
  const PointCloud c = sample_cloud();
  for (bool binary : {true, false}) {
    write_pcd(d / "a.pcd", c, binary);
    const PointCloud r = read_pcd(d / "a.pcd");
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r.field_names, c.field_names);
    EXPECT_FLOAT_EQ(r.xyz[3 * 4 + 1], -0.8f);
    EXPECT_FLOAT_EQ(r.field(2, 0), 2e-3f);
    EXPECT_TRUE(std::isnan(r.field(3, 1)));
  }
  EXPECT_NE(test::slurp(d / "a.pcd").find("FIELDS x y z sigma_min trace_F"), std::string::npos);
}

TEST(PointCloud, PlyHasScalarPropertiesAndRoundTrips) {
  test::TempDir d;
  const PointCloud c = sample_cloud();
  for (bool binary : {true, false}) {
    write_ply(d / "a.ply", c, binary);
    const std::string text = test::slurp(d / "a.ply");
    EXPECT_NE(text.find("element vertex 5\n"), std::string::npos);
    EXPECT_NE(text.find("property float scalar_sigma_min\nproperty float scalar_trace_F\nend_header\n"), std::string::npos);
    const PointCloud r = read_ply(d / "a.ply");
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r.field_names, c.field_names);
    EXPECT_FLOAT_EQ(r.field(4, 1), 14.0f);
    EXPECT_FLOAT_EQ(r.xyz[3 * 2], 0.2f);
  }
  // Binary size: header + 5 vertices × 5 floats × 4 bytes.
  write_ply(d / "b.ply", c, true);
  const std::string t = test::slurp(d / "b.ply");
  EXPECT_EQ(t.size() - (t.find("end_header\n") + 11), 5u * 5u * 4u);
}

TEST(PointCloud, CsvHasAHeaderAndOneRowPerPoint) {
  test::TempDir d;
  write_cloud_csv(d / "a.csv", sample_cloud());
  const std::string t = test::slurp(d / "a.csv");
  EXPECT_EQ(t.substr(0, t.find('\n')), "x,y,z,sigma_min,trace_F");
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 6);
  EXPECT_NE(t.find("nan"), std::string::npos);
}

TEST(PointCloud, MissingFilesAreInputErrors) {
  EXPECT_THROW(read_pcd("/nonexistent/x.pcd"), InputError);
  EXPECT_THROW(read_ply("/nonexistent/x.ply"), InputError);
}
