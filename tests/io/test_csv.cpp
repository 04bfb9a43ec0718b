// Tests of vsing/io/csv: strict parsing with file/line/column errors, 17-digit formatting.
#include "vsing/io/csv.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vsing;

TEST(Csv, ParsesHeaderRowsCommentsAndBlankLines) {
  const CsvTable t = CsvTable::parse("# comment\nX, Y,Z\n\n1,2,3\n 4 ,5,6\r\n", "t.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.header()[1], "Y");
  EXPECT_EQ(t.line_of(1), 5);
  EXPECT_DOUBLE_EQ(t.number(1, 0), 4.0);
  EXPECT_EQ(t.find("W"), -1);
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  const CsvTable t = CsvTable::parse("X,Y,Z\n1,2,3\n1,abc,3\n1,inf,3\n", "pts.csv");
  try {
    t.number(1, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "pts.csv:3: 'Y': expected a number, found 'abc'");
    EXPECT_EQ(e.line(), 3);
  }
  try {
    t.number(2, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pts.csv:4: 'Y': expected a finite number"), std::string::npos);
  }
  try {
    t.require("W");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'W': missing column"), std::string::npos);
  }
  EXPECT_THROW(CsvTable::parse("X,Y,Z\n1,2\n", "a.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("", "empty.csv"), InputError);
  EXPECT_THROW(CsvTable::read("/nonexistent/file.csv"), InputError);
}

TEST(Csv, FormatsWith17SignificantDigits) {
  EXPECT_EQ(format_double(0.1), "0.10000000000000001");
  EXPECT_EQ(format_double(std::nan("")), "nan");
  EXPECT_EQ(format_double(-INFINITY), "-inf");
  EXPECT_EQ(std::stod(format_double(M_PI)), M_PI);  // round trip
}

namespace {
std::string parse_error(const std::string& text) {
  try {
    CsvTable::parse(text, "n.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Files as spreadsheets and editors write them, and files that are not CSV at all: each gets its message.
TEST(Csv, NastyInputsGetTheirMessages) {
  // A UTF-8 byte-order mark is stripped: the first column is 'X', not "\xEF\xBB\xBFX".
  const CsvTable bom = CsvTable::parse("\xEF\xBB\xBFX,Y,Z\r\n1,2,3\r\n", "bom.csv");
  EXPECT_EQ(bom.require("X"), 0);
  EXPECT_DOUBLE_EQ(bom.number(0, 2), 3.0);  // CRLF: the '\r' is not part of the cell
  EXPECT_EQ(parse_error(""), "n.csv: the file is empty: expected a header row");
  EXPECT_EQ(parse_error("\xEF\xBB\xBF"), "n.csv: the file is empty: expected a header row");
  EXPECT_EQ(parse_error(std::string("X,Y,Z\n1,\0,3\n", 12)), "n.csv:2: NUL byte at offset 8, expected a text (CSV) file");
  EXPECT_EQ(parse_error("X,Y,X\n1,2,3\n"), "n.csv:1: 'X': the column appears twice in the header, expected each name once");
  EXPECT_EQ(parse_error("X,,Z\n"), "n.csv:1: empty column name in the header");
  // Header only: a table with no rows (the readers of points and poses say what they miss).
  EXPECT_EQ(CsvTable::parse("X,Y,Z\n", "h.csv").rows(), 0u);
  // A very long line is one row like any other.
  const std::string longcell(1 << 20, '7');
  const CsvTable big = CsvTable::parse("X\n" + longcell + "\n", "l.csv");
  EXPECT_EQ(big.cell(0, 0).size(), longcell.size());
  // Reordered columns are found by name.
  const CsvTable r = CsvTable::parse("Z,X,Y\n3,1,2\n", "r.csv");
  EXPECT_DOUBLE_EQ(r.number(0, r.require("X")), 1.0);
}

TEST(Csv, ExtremeNumbers) {
  const CsvTable t = CsvTable::parse("a\nnan\n-inf\n1e400\n1e308\n4e-320\n0x10\n", "x.csv");
  for (std::size_t row : {0u, 1u, 2u}) EXPECT_THROW(t.number(row, 0), InputError) << row;  // 1e400 overflows to inf
  EXPECT_EQ(t.number(3, 0), 1e308);
  EXPECT_EQ(t.number(4, 0), 4e-320);  // a denormal is a finite number
  EXPECT_EQ(t.number(5, 0), 16.0);    // strtod's hex form
}
