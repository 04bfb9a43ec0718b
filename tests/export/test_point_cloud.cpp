// Tests of vsing/export/point_cloud: PCD (reloaded through PCL), PLY (header and values) and CSV round trips.
#include "vsing/export/point_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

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

namespace {
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
const std::string kPcdHead =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
}  // namespace

// Text, random bytes and lying headers: a message each, never a crash (PCL trusts WIDTH/POINTS).
TEST(PointCloud, PcdReaderRefusesWhatIsNotAPcdFile) {
  test::TempDir d;
  auto pcd = [&](const std::string& bytes) {
    test::write_text(d / "x.pcd", bytes);
    return error_of([&] { read_pcd(d / "x.pcd"); });
  };
  EXPECT_NE(pcd("hello world\nthis is text\n").find("unknown header line 'hello'"), std::string::npos);
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 2654435761u) >> 13);
  EXPECT_NE(pcd(junk), "");
  EXPECT_NE(pcd("").find("no DATA line"), std::string::npos);
  // Two points of 12 bytes announced, 12 bytes present.
  EXPECT_NE(pcd(kPcdHead + std::string(12, '\0')).find("2 points of 12 bytes need 24 bytes of data, the file has 12"),
            std::string::npos);
  std::string wide = kPcdHead;
  wide.replace(wide.find("WIDTH 2"), 7, "WIDTH 4294967295");
  EXPECT_NE(pcd(wide + std::string(24, '\0')).find("differs from POINTS = 2"), std::string::npos);
  std::string neg = kPcdHead;
  neg.replace(neg.find("POINTS 2"), 8, "POINTS -1");
  EXPECT_NE(pcd(neg).find("'POINTS': expected an integer in [0, 2^40], found '-1'"), std::string::npos);
  std::string dbl = kPcdHead;
  dbl.replace(dbl.find("TYPE F F F"), 10, "TYPE F F U");
  EXPECT_NE(pcd(dbl + std::string(24, '\0')).find("'TYPE': expected F for every field"), std::string::npos);
  // The well-formed file of the same header reads back.
  EXPECT_EQ(pcd(kPcdHead + std::string(24, '\0')), "");
  std::filesystem::create_directory(d / "dir.pcd");
  EXPECT_NE(error_of([&] { read_pcd(d / "dir.pcd"); }).find("is a directory"), std::string::npos);
}

// Headers and data PCL 1.13's reader would crash on (a null pointer, std::out_of_range) or misread (header
// lines after DATA, cells it reads as 0): each gets a message naming its line and field. The messages are the
// ones pcd.cpp writes; the byte counts follow from 1 point of 3 FLOAT32 fields = 12 bytes.
TEST(PointCloud, PcdReaderRefusesWhatPclWouldMisread) {
  test::TempDir d;
  auto pcd = [&](const std::string& bytes) {
    test::write_text(d / "x.pcd", bytes);
    return error_of([&] { read_pcd(d / "x.pcd"); });
  };
  const std::string head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n";  // 7 lines
  auto le32 = [](std::uint32_t v) {
    std::string b(4, '\0');
    for (int i = 0; i < 4; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    return b;
  };
  // binary_compressed: compressed size, uncompressed size, then LZF. One literal run of 12 bytes is the
  // control byte 11 and the bytes: 13 compressed bytes for the point (1, 2, 3).
  std::string floats(12, '\0');
  const float xyz[3] = {1.0f, 2.0f, 3.0f};
  std::memcpy(floats.data(), xyz, 12);
  const std::string lzf = std::string(1, '\x0b') + floats;
  const std::string z = head + "DATA binary_compressed\n";
  EXPECT_EQ(pcd(z + le32(13) + le32(12) + lzf), "");
  const PointCloud r = read_pcd(d / "x.pcd");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FLOAT_EQ(r.xyz[2], 3.0f);
  // Sizes of 0 bytes: PCL followed a null pointer here.
  EXPECT_NE(pcd(z + std::string(8, '\0')).find("x.pcd:8: 'DATA': the compressed data unpacks to 0 bytes, expected 1 points × 12 bytes = 12"),
            std::string::npos);
  EXPECT_NE(pcd(z + le32(0) + le32(12)).find("0 compressed bytes cannot unpack to 12"), std::string::npos);
  EXPECT_NE(pcd(z + le32(14) + le32(12) + lzf).find("the compressed data has 14 bytes, the file has 13 after the sizes"),
            std::string::npos);
  // A DATA line PCL splits into one word (it splits at spaces, tabs and CRs only): PCL threw std::out_of_range.
  EXPECT_NE(pcd(head + "DATA\vascii\n1 2 3\n").find("x.pcd:8: byte 0x0b at column 5 of the header, expected printable ASCII"),
            std::string::npos);
  // PCL reads on past DATA: a second DATA line turned checked ASCII into compressed data.
  EXPECT_NE(pcd(head + "DATA ascii\nDATA binary_compressed\n" + std::string(8, '\0')).find("x.pcd:9: 'DATA': a header line after DATA"),
            std::string::npos);
  // One line per key, in the format's order (PCL sizes its buffer when it reads POINTS).
  EXPECT_NE(pcd("POINTS 1\n" + head + "DATA ascii\n1 2 3\n").find("x.pcd:1: 'POINTS': expected FIELDS before POINTS"), std::string::npos);
  std::string swapped = head;
  swapped.replace(swapped.find("WIDTH 1\nHEIGHT 1"), 16, "HEIGHT 1\nWIDTH 1");
  EXPECT_NE(pcd(swapped + "DATA ascii\n1 2 3\n").find("x.pcd:6: 'WIDTH': WIDTH after HEIGHT, expected the PCD v0.7 order"),
            std::string::npos);
  EXPECT_NE(pcd("FIELDS x y z\n" + head + "DATA ascii\n1 2 3\n").find("x.pcd:2: 'FIELDS': a second FIELDS line"), std::string::npos);
  EXPECT_NE(pcd("FIELDS x y z x\nSIZE 4 4 4 4\n").find("'FIELDS': 'x' appears twice"), std::string::npos);
  EXPECT_NE(pcd("FIELDS x y\n").find("'FIELDS': no field 'z', expected fields x, y and z"), std::string::npos);
  EXPECT_NE(pcd("FIELDS x y z\r\n\r\nSIZE 4 4 4\n").find("x.pcd:2: a line of only white space in the header"), std::string::npos);
  std::string vp = head;
  vp.insert(vp.find("POINTS"), "VIEWPOINT 0 0 0\n");
  EXPECT_NE(pcd(vp + "DATA ascii\n1 2 3\n").find("x.pcd:7: 'VIEWPOINT': expected 7 numbers (tx ty tz qw qx qy qz), found 3"),
            std::string::npos);
  // ASCII rows: PCL read a short row, "inf" or "foo" as zeros.
  const std::string a = head + "DATA ascii\n";
  EXPECT_EQ(pcd(a + "1 2 nan\n"), "");
  EXPECT_NE(pcd(a + "1 2\n\n").find("x.pcd:9: 2 values, expected 3 (one per name of FIELDS)"), std::string::npos);
  EXPECT_NE(pcd(a + "1 inf 3\n").find("x.pcd:9: 'y': expected a number within the float range or nan, found 'inf'"),
            std::string::npos);
  EXPECT_NE(pcd(a + "1 2 1e39\n").find("found '1e39'"), std::string::npos);
  EXPECT_NE(pcd(a + "1 2 3\n4 5 6\n").find("x.pcd:10: 'POINTS': more rows than POINTS = 1"), std::string::npos);
  std::string two = a;
  two.replace(two.find("WIDTH 1"), 7, "WIDTH 2").replace(two.find("POINTS 1"), 8, "POINTS 2");
  EXPECT_NE(pcd(two + "1 2 3\n#####\n").find("x.pcd:10: 1 values, expected 3"), std::string::npos);
  EXPECT_NE(pcd(two + "1 2 3 4 5 6\n").find("x.pcd:9: 6 values, expected 3"), std::string::npos);
  EXPECT_EQ(pcd(two + "1 2 3        \n4 5 6\r\n"), "");
}

TEST(PointCloud, PlyReaderChecksTheVertexCountAgainstTheFile) {
  test::TempDir d;
  auto ply = [&](const std::string& bytes) {
    test::write_text(d / "x.ply", bytes);
    return error_of([&] { read_ply(d / "x.ply"); });
  };
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n";
  EXPECT_NE(ply(head + std::string(12, '\0')).find("1000000000000 vertices of 3 properties need 12000000000000 bytes"),
            std::string::npos);
  EXPECT_NE(ply("ply\nformat ascii 1.0\nelement vertex -1\n").find("expected a vertex count in [0, 2^40], found '-1'"),
            std::string::npos);
  EXPECT_NE(ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n").find("no end_header"), std::string::npos);
  EXPECT_NE(ply("solid cube\n").find("not a PLY file"), std::string::npos);
  // CRLF headers read; "nan" values are accepted as the writer writes them.
  EXPECT_EQ(ply("ply\r\nformat ascii 1.0\r\nelement vertex 1\r\nproperty float x\r\nproperty float y\r\n"
                "property float z\r\nend_header\r\n1 2 nan\r\n"),
            "");
}
