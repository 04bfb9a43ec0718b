// Tests of vsing/map/compare: the per-value tolerance |ref − test| <= atol + rtol |ref| and its excess ratio,
// NaN/inf/text cells, column selection, structural mismatches, the worst-first list, reading CSV and PCD, the
// directory form, and `vsing compare` on two `vsing eval` CSVs.
#include "vsing/map/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/run_command.h"
#include "vsing/export/point_cloud.h"
#include "vsing/io/input_error.h"

using namespace vsing;
using namespace vsing::map;

namespace {

namespace fs = std::filesystem;
using vsing::test::TempDir;
using vsing::test::write_text;

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

Table table(std::vector<std::string> columns, std::vector<std::vector<double>> rows, const std::string& source) {
  Table t;
  t.source = source;
  t.columns = std::move(columns);
  t.rows = std::move(rows);
  t.text.assign(t.rows.size(), std::vector<std::string>(t.columns.size()));
  return t;
}

// 2 rows × 2 columns; test differs from ref by 0.5 at (0, b) and by 1e-3 at (1, a).
// Hand computation with rtol 0.1, atol 0.01: tol(0,b) = 0.01 + 0.1·2 = 0.21, excess 0.5 / 0.21 = 2.38095...;
// tol(1,a) = 0.01 + 0.1·|−3| = 0.31, excess 1e-3 / 0.31 = 0.0032258...; (0,a) and (1,b) equal: excess 0.
TEST(MapCompare, ExcessIsTheDifferenceOverTheTolerance) {
  const Table ref = table({"a", "b"}, {{1, 2}, {-3, 4}}, "ref"), test = table({"a", "b"}, {{1, 2.5}, {-3.001, 4}}, "test");
  const CompareResult r = compare_tables(ref, test, 0.1, 0.01);
  EXPECT_EQ(r.rows, 2u);
  EXPECT_EQ(r.values, 4u);
  EXPECT_EQ(r.beyond, 1u);
  EXPECT_FALSE(r.ok());
  EXPECT_NEAR(r.worst_excess, 0.5 / 0.21, 1e-12);
  ASSERT_EQ(r.worst.size(), 2u);  // only the non-zero excesses, most excessive first
  EXPECT_EQ(r.worst[0].row, 0u);
  EXPECT_EQ(r.worst[0].column, "b");
  EXPECT_EQ(r.worst[0].ref, 2);
  EXPECT_EQ(r.worst[0].test, 2.5);
  EXPECT_EQ(r.worst[1].row, 1u);
  EXPECT_EQ(r.worst[1].column, "a");
  EXPECT_NEAR(r.worst[1].excess, 1e-3 / 0.31, 1e-12);
  // A wider tolerance passes: rtol 0.3 → tol(0,b) = 0.61 > 0.5.
  EXPECT_TRUE(compare_tables(ref, test, 0.3, 0.01).ok());
  // Exact comparison (rtol = atol = 0): any difference is an infinite excess, equal values pass.
  const CompareResult exact = compare_tables(ref, test, 0, 0);
  EXPECT_EQ(exact.beyond, 2u);
  EXPECT_TRUE(std::isinf(exact.worst_excess));
  EXPECT_TRUE(compare_tables(ref, ref, 0, 0).ok());
}

TEST(MapCompare, NanMatchesNanAndInfinitiesMustMatchExactly) {
  const Table ref = table({"v"}, {{kNan}, {kInf}, {-kInf}, {kNan}, {kInf}}, "ref");
  const Table test = table({"v"}, {{kNan}, {kInf}, {-kInf}, {1.0}, {1e308}}, "test");
  const CompareResult r = compare_tables(ref, test, 1, 1);  // a huge tolerance does not excuse NaN vs number
  EXPECT_EQ(r.values, 5u);
  EXPECT_EQ(r.beyond, 2u);  // rows 3 and 4
  ASSERT_EQ(r.worst.size(), 2u);
  EXPECT_EQ(r.worst[0].row, 3u);  // equal excesses (+inf) keep row order
  EXPECT_EQ(r.worst[1].row, 4u);
  EXPECT_TRUE(std::isinf(r.worst[0].excess));
}

TEST(MapCompare, TextCellsMustBeEqual) {
  Table ref = table({"id", "v"}, {{kNan, 1}, {kNan, 2}}, "ref"), test = ref;
  ref.text = {{"a", ""}, {"b", ""}};
  test.text = {{"a", ""}, {"c", ""}};
  const CompareResult r = compare_tables(ref, test, 0, 0);
  EXPECT_EQ(r.beyond, 1u);
  ASSERT_EQ(r.worst.size(), 1u);
  EXPECT_EQ(r.worst[0].row, 1u);
  EXPECT_EQ(r.worst[0].column, "id");
}

TEST(MapCompare, ColumnsRestrictTheComparisonAndAnUnknownOneIsAnError) {
  const Table ref = table({"a", "b", "c"}, {{1, 2, 3}}, "ref"), test = table({"a", "b", "c"}, {{1, 9, 3}}, "test");
  EXPECT_FALSE(compare_tables(ref, test, 0, 0).ok());
  const CompareResult r = compare_tables(ref, test, 0, 0, {"a", "c"});
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.values, 2u);
  try {
    compare_tables(ref, test, 0, 0, {"a", "sigma_min"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "ref");
    EXPECT_EQ(e.field(), "sigma_min");
    EXPECT_NE(e.message().find("no such column"), std::string::npos) << e.what();
  }
}

TEST(MapCompare, DifferentColumnsOrRowCountsAreStructural) {
  const Table ref = table({"a", "b"}, {{1, 2}}, "r.csv");
  const CompareResult cols = compare_tables(ref, table({"b", "a"}, {{2, 1}}, "t.csv"), 0, 0);
  EXPECT_FALSE(cols.ok());
  EXPECT_NE(cols.structural.find("the columns differ"), std::string::npos) << cols.structural;
  EXPECT_NE(cols.structural.find("r.csv: a,b"), std::string::npos) << cols.structural;
  EXPECT_NE(cols.structural.find("t.csv: b,a"), std::string::npos) << cols.structural;
  const CompareResult rows = compare_tables(ref, table({"a", "b"}, {{1, 2}, {3, 4}}, "t.csv"), 0, 0);
  EXPECT_EQ(rows.structural, "the row counts differ: 1 in r.csv, 2 in t.csv");
  EXPECT_EQ(rows.values, 0u);
}

TEST(MapCompare, KeepsOnlyTheWorstMismatches) {
  // 10 rows, row i off by i (atol 1, rtol 0): excess i; keep 3 → rows 9, 8, 7.
  std::vector<std::vector<double>> a, b;
  for (int i = 0; i < 10; ++i) a.push_back({0.0}), b.push_back({double(i)});
  const CompareResult r = compare_tables(table({"v"}, a, "r"), table({"v"}, b, "t"), 0, 1, {}, 3);
  EXPECT_EQ(r.beyond, 8u);  // excess 2..9 > 1; row 1 (excess exactly 1) passes
  ASSERT_EQ(r.worst.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r.worst[k].row, std::size_t(9 - k));
    EXPECT_DOUBLE_EQ(r.worst[k].excess, 9.0 - k);
  }
}

TEST(MapCompare, ReadsCsvTextCellsAndPcdFields) {
  TempDir t;
  write_text(t / "a.csv", "id,x,y\np1,0.5,nan\np2,-1e-3,\n");
  const Table c = read_table(t / "a.csv");
  ASSERT_EQ(c.columns, (std::vector<std::string>{"id", "x", "y"}));
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.text[0][0], "p1");
  EXPECT_EQ(c.rows[0][1], 0.5);
  EXPECT_TRUE(std::isnan(c.rows[0][2]));  // strtod reads "nan" as a number
  EXPECT_EQ(c.text[0][2], "");
  EXPECT_EQ(c.rows[1][1], -1e-3);
  EXPECT_EQ(c.text[1][2], " ");  // an empty cell is text, so that it only matches another empty cell

  PointCloud pc;
  pc.xyz = {0.f, 1.f, 2.f, 3.f, 4.f, 5.f};
  pc.field_names = {"sigma_min"};
  pc.fields = {0.25f, 0.5f};
  write_pcd(t / "m.pcd", pc);
  const Table p = read_table(t / "m.pcd");
  ASSERT_EQ(p.columns, (std::vector<std::string>{"x", "y", "z", "sigma_min"}));
  ASSERT_EQ(p.rows.size(), 2u);
  EXPECT_EQ(p.rows[1], (std::vector<double>{3, 4, 5, 0.5}));  // exact in float32

  EXPECT_THROW(read_table(t / "none.csv"), InputError);
  write_text(t / "m.txt", "x\n1\n");
  try {
    read_table(t / "m.txt");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a .csv, .pcd or .ply file"), std::string::npos) << e.what();
  }
}

TEST(MapCompare, DirectoriesCompareEveryCsvAndPcdByName) {
  TempDir t;
  fs::create_directories(t / "ref");
  fs::create_directories(t / "test");
  write_text(t / "ref" / "a.csv", "v\n1\n2\n");
  write_text(t / "test" / "a.csv", "v\n1\n2.5\n");
  write_text(t / "ref" / "b.csv", "v\n7\n");  // missing from test
  write_text(t / "ref" / "notes.txt", "ignored\n");
  const auto rs = compare_paths(t / "ref", t / "test", 0, 0.1);
  ASSERT_EQ(rs.size(), 2u);  // sorted by name: a.csv, b.csv
  EXPECT_EQ(rs[0].beyond, 1u);
  EXPECT_NEAR(rs[0].worst_excess, 0.5 / 0.1, 1e-12);
  EXPECT_NE(rs[1].structural.find("missing in"), std::string::npos) << rs[1].structural;
  write_text(t / "file.csv", "v\n1\n");
  EXPECT_THROW(compare_paths(t / "ref", t / "file.csv", 0, 0), InputError);  // a directory against a file
  fs::create_directories(t / "empty");
  EXPECT_THROW(compare_paths(t / "empty", t / "test", 0, 0), InputError);
}

// End to end on two `vsing eval` CSVs (moved from the map command-line tests).
TEST(MapCompare, CommandTakesEvalCsvs) {
  using vsing::test::run_vsing;
  auto q = [](const fs::path& p) { return "'" + p.string() + "'"; };
  TempDir t;
  const fs::path P = t / "P.csv";
  write_text(P, "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  write_text(t / "poses.csv", "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,0.5,0,1,0,0\nb,0.02,0.01,0.6,0,1,0,0\n");
  ASSERT_EQ(run_vsing("eval --points " + q(P) + " --poses " + q(t / "poses.csv") + " -o " + q(t / "e1.csv")).exit_code, 0);
  ASSERT_EQ(run_vsing("eval --points " + q(P) + " --poses " + q(t / "poses.csv") + " --sigma 2 -o " + q(t / "e2.csv")).exit_code, 0);
  EXPECT_EQ(run_vsing("compare " + q(t / "e1.csv") + " " + q(t / "e1.csv")).exit_code, 0);
  // σ = 2 scales F by 1/4: the σ's of L agree, trace_F does not.
  EXPECT_EQ(run_vsing("compare " + q(t / "e1.csv") + " " + q(t / "e2.csv") + " --fields sigma_1,sigma_6,rank").exit_code, 0);
  const auto d = run_vsing("compare " + q(t / "e1.csv") + " " + q(t / "e2.csv"));
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_NE(d.out.find("trace_F"), std::string::npos) << d.out;
}

}  // namespace
