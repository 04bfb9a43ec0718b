// Tests of vsing/servo/options_check: each bad value is refused with a message naming its field and the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "vsing/core/types.h"
#include "vsing/servo/options_check.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
/// The message of the vsing::Error `f` throws, or "" when it throws none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ServoOptionsCheck, EachBadValueIsNamedWithItsField) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {-1e-300, -2.0, inf, -inf, nan}) {
    const std::string m = error_of([&] { require_nonneg(bad, "servo.visual.gain"); });
    EXPECT_EQ(m.rfind("servo.visual.gain must be a finite number >= 0, found ", 0), 0u) << bad << ": " << m;
  }
  for (double bad : {0.0, -0.0, -3.0, inf, nan}) {
    const std::string m = error_of([&] { require_pos(bad, "sim.dt"); });
    EXPECT_EQ(m.rfind("sim.dt must be a finite number > 0, found ", 0), 0u) << bad << ": " << m;
  }
  // The value found is in the message (std::to_string: six decimals).
  EXPECT_EQ(error_of([] { require_pos(-3.0, "sim.dt"); }), "sim.dt must be a finite number > 0, found -3");
}

TEST(ServoOptionsCheck, BoundaryValuesPass) {
  // 0 is the boundary of require_nonneg (allowed) and the smallest subnormal the one of require_pos.
  EXPECT_EQ(error_of([] { require_nonneg(0.0, "w"); }), "");
  EXPECT_EQ(error_of([] { require_nonneg(1e300, "w"); }), "");
  EXPECT_EQ(error_of([] { require_pos(std::numeric_limits<double>::denorm_min(), "w"); }), "");
  EXPECT_EQ(error_of([] { require_pos(std::numeric_limits<double>::max(), "w"); }), "");
}
