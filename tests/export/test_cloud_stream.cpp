// Tests of vsing/export/cloud_stream: a cloud streamed in blocks gives the bytes of the whole-cloud writers
// of point_cloud.h (PCD through PCL, PLY, CSV), reloads with its fields, and is never left half-written.
#include "vsing/export/cloud_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "support/run_command.h"
#include "vsing/core/types.h"
#include "vsing/export/point_cloud.h"

using namespace vsing;
namespace fs = std::filesystem;

namespace {
// Seven points with two fields, one of them NaN at point 3 (a sample with no value).
PointCloud sample_cloud() {
  PointCloud c;
  c.field_names = {"sigma_min", "trace_F"};
  for (int i = 0; i < 7; ++i) {
    const double v[2] = {1e-3 * i + 1e-9, i == 3 ? std::nan("") : 10.0 / (i + 1)};
    c.add(Vec3(0.1 * i, -0.2 * i, 0.5 + 1e-7 * i), v);
  }
  return c;
}

// The cloud's records, x y z then the fields, point-major (the layout the stream takes).
std::vector<float> records(const PointCloud& c) {
  std::vector<float> r;
  for (std::size_t i = 0; i < c.size(); ++i) {
    r.insert(r.end(), c.xyz.begin() + static_cast<long>(3 * i), c.xyz.begin() + static_cast<long>(3 * i + 3));
    for (std::size_t f = 0; f < c.field_count(); ++f) r.push_back(c.field(i, f));
  }
  return r;
}
}  // namespace

TEST(CloudStream, BlocksGiveTheBytesOfTheWholeCloudWriters) {
  test::TempDir d;
  const PointCloud c = sample_cloud();
  const std::vector<float> r = records(c);
  {
    CloudStreamWriter w(d / "s", c.size(), c.field_names, CloudFormats{});
    w.write(r.data(), 3);       // blocks of 3, 0 and 4 points: the split must not show in the bytes
    w.write(r.data() + 15, 0);
    w.write(r.data() + 15, 4);
    EXPECT_EQ(w.commit(), (std::vector<std::string>{"pcd", "ply", "csv"}));
  }
  // The expected bytes come from the whole-cloud writers: PCL's PCDWriter (an independent implementation of
  // the format), write_ply and write_cloud_csv. PCL 1.13's binary writer leaves zero padding after the
  // points (readers stop at POINTS): apart from it, the same bytes.
  write_pcd(d / "w.pcd", c);
  write_ply(d / "w.ply", c);
  write_cloud_csv(d / "w.csv", c);
  const std::string pcl_bytes = test::slurp(d / "w.pcd"), ours = test::slurp(d / "s.pcd");
  ASSERT_GE(pcl_bytes.size(), ours.size());
  EXPECT_TRUE(pcl_bytes.compare(0, ours.size(), ours) == 0);
  EXPECT_EQ(pcl_bytes.find_first_not_of('\0', ours.size()), std::string::npos);
  EXPECT_TRUE(test::slurp(d / "w.ply") == test::slurp(d / "s.ply"));
  EXPECT_TRUE(test::slurp(d / "w.csv") == test::slurp(d / "s.csv"));
  // The header is the binary one: 7 points, 5 floats each after it (7·5·4 = 140 bytes).
  EXPECT_EQ(ours.size(), pcd_header(7, c.field_names).size() + 140u);
  EXPECT_EQ(test::slurp(d / "s.ply").size(), ply_header(7, c.field_names).size() + 140u);
}

TEST(CloudStream, StreamedFilesReloadWithTheirFields) {
  test::TempDir d;
  const PointCloud c = sample_cloud();
  const std::vector<float> r = records(c);
  CloudStreamWriter w(d / "s", c.size(), c.field_names, CloudFormats{});
  w.write(r.data(), c.size());
  w.commit();
  for (const PointCloud& back : {read_pcd(d / "s.pcd"), read_ply(d / "s.ply")}) {
    ASSERT_EQ(back.size(), 7u);
    EXPECT_EQ(back.field_names, c.field_names);
    EXPECT_EQ(back.xyz, c.xyz);                          // floats stored as they are: exact
    EXPECT_FLOAT_EQ(back.field(6, 1), 10.0f / 7.0f);     // trace_F of point 6 = 10 / 7
    EXPECT_TRUE(std::isnan(back.field(3, 1)));
  }
  // CSV: 9 significant digits (a float reads back exactly). Expected: point 2 as numpy.float32 printed with
  // "%.9g" (x 0.2, y -0.4, z 0.5 + 2e-7, sigma_min 2e-3 + 1e-9, trace_F 10 / 3).
  const std::string csv = test::slurp(d / "s.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x,y,z,sigma_min,trace_F");
  EXPECT_NE(csv.find("\n0.200000003,-0.400000006,0.500000179,0.00200000103,3.33333325\n"), std::string::npos)
      << csv;
}

TEST(CloudStream, OnlyTheSelectedFormatsAreWritten) {
  test::TempDir d;
  const PointCloud c = sample_cloud();
  const std::vector<float> r = records(c);
  CloudStreamWriter w(d / "s", c.size(), c.field_names, CloudFormats{false, true, false});
  w.write(r.data(), c.size());
  EXPECT_EQ(w.commit(), std::vector<std::string>{"ply"});
  EXPECT_FALSE(fs::exists(d / "s.pcd"));
  EXPECT_TRUE(fs::exists(d / "s.ply"));
  EXPECT_FALSE(fs::exists(d / "s.csv"));
}

TEST(CloudStream, ACountOtherThanTheHeadersIsRefusedWithNothingWritten) {
  test::TempDir d;
  const PointCloud c = sample_cloud();
  const std::vector<float> r = records(c);
  {
    CloudStreamWriter w(d / "s", c.size(), c.field_names, CloudFormats{});
    w.write(r.data(), c.size() - 1);  // one point short of the 7 the headers announce
    try {
      w.commit();
      FAIL() << "a short stream was committed";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "point cloud stream: 6 points written, the header announced 7");
    }
  }
  {
    CloudStreamWriter w(d / "t", 2, c.field_names, CloudFormats{});  // dropped without commit()
    w.write(r.data(), 2);
  }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d.path)) ++files, ADD_FAILURE() << "left behind: " << e.path();
  EXPECT_EQ(files, 0u);
}
