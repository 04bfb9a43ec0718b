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
