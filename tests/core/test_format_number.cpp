// format_number: the shortest text that reads back as the same double.
#include "vsing/core/format_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace vsing {
namespace {

TEST(FormatNumber, ShortestTextsOfHandPickedValues) {
  // Expected texts by hand: the fewest significant digits that still identify the double.
  EXPECT_EQ(format_number(-15.0), "-15");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.5), "2.5");
  EXPECT_EQ(format_number(1e300), "1e+300");
  EXPECT_EQ(format_number(-1e-300), "-1e-300");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");  // 16 digits: 17 would not be the shortest
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  // The largest double: 17 significant digits and an exponent, not std::to_string's 309 digits.
  EXPECT_EQ(format_number(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
}

TEST(FormatNumber, RoundTripsEveryDouble) {
  // strtod (an independent parser) reads each text back to the same bits, over random bit patterns.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string s = format_number(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    EXPECT_LE(s.size(), 24u) << s;  // sign, 17 digits, point, e, sign, 3 digits
  }
}

}  // namespace
}  // namespace vsing
