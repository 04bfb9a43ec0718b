// Tests of vsing/runtime/thread_count: requests above the machine's hardware threads are lowered, with a note.
#include "vsing/runtime/thread_count.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace vsing;

TEST(ThreadCount, ClampsToTheHardwareWithANote) {
  const int hw = hardware_threads();
  ASSERT_GE(hw, 1);
  std::ostringstream note;
  EXPECT_EQ(clamp_threads(65537, &note), hw);
  EXPECT_EQ(note.str(), "vsing: --threads 65537 is more than this machine's " + std::to_string(hw) +
                            " hardware threads: using " + std::to_string(hw) + "\n");
  std::ostringstream quiet;
  EXPECT_EQ(clamp_threads(hw, &quiet), hw);
  EXPECT_EQ(clamp_threads(1, &quiet), 1);
  EXPECT_EQ(clamp_threads(0, &quiet), 0);  // "all cores" stays the library's choice
  EXPECT_EQ(clamp_threads(-3, &quiet), 0);
  EXPECT_EQ(quiet.str(), "");
}
