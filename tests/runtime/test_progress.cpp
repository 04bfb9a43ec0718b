// Tests of vsing/runtime/progress: silent in CI and in pipes (ctest runs with stderr not a terminal).
#include "vsing/runtime/progress.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace vsing;

TEST(Progress, DisabledWhenCiIsSet) {
  ::setenv("CI", "true", 1);
  EXPECT_FALSE(progress_enabled());
  ::unsetenv("CI");
  ::setenv("VSING_NO_PROGRESS", "1", 1);
  EXPECT_FALSE(progress_enabled());
  ::unsetenv("VSING_NO_PROGRESS");
}

TEST(Progress, CountsFromManyCallsWithoutOutputWhenDisabled) {
  testing::internal::CaptureStderr();
  {
    Progress p("x", 1000, false);
    for (int i = 0; i < 1000; ++i) p.add();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}
