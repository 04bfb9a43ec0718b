// Tests of vsing/io/checksum: FNV-1a 64 against the published test vectors.
#include "vsing/io/checksum.h"

#include <gtest/gtest.h>

using namespace vsing;

// Expected values: the FNV reference test suite (Fowler, Noll, Vo; "FNV-1a 64 bit" column of
// http://www.isthe.com/chongo/src/fnv/test_fnv.c): "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c,
// "foobar" -> 85944171f73967e8.
TEST(Checksum, Fnv1a64MatchesThePublishedVectors) {
  EXPECT_EQ(hex64(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex64(fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(hex64(fnv1a64("foobar")), "85944171f73967e8");
  // Continued over pieces = over the whole; one flipped bit changes it.
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
  EXPECT_NE(fnv1a64(std::string("foobas")), fnv1a64("foobar"));
  EXPECT_EQ(fnv1a64(std::string_view("\0\0", 2)) != fnv1a64(std::string_view("\0", 1)), true);
}
