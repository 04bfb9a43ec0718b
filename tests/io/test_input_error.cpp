// Tests of vsing/io/input_error: the "FILE:LINE: 'FIELD': MESSAGE" text with its parts omitted when unknown,
// the accessors, and what the command line makes of it (one line on stderr, exit 1).
#include "vsing/io/input_error.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/run_command.h"

using vsing::InputError;

namespace {

TEST(InputError, NamesFileLineFieldAndMessage) {
  const InputError e("poses.csv", 7, "qw", "found 'x', expected a number");
  EXPECT_STREQ(e.what(), "poses.csv:7: 'qw': found 'x', expected a number");
  EXPECT_EQ(e.file(), "poses.csv");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.field(), "qw");
  EXPECT_EQ(e.message(), "found 'x', expected a number");
}

TEST(InputError, OmitsTheUnknownParts) {
  // line <= 0: no line number; empty field: no field; empty file: "<input>" (a string parsed from memory).
  EXPECT_STREQ(InputError("s.yaml", 0, "validate.count", "expected >= 1").what(), "s.yaml: 'validate.count': expected >= 1");
  EXPECT_STREQ(InputError("s.yaml", 3, "", "bad indentation").what(), "s.yaml:3: bad indentation");
  EXPECT_STREQ(InputError("", 2, "X", "empty cell").what(), "<input>:2: 'X': empty cell");
  EXPECT_STREQ(InputError("", 0, "", "nothing").what(), "<input>: nothing");
  EXPECT_STREQ(InputError("a.csv", -1, "", "m").what(), "a.csv: m");
  // The accessors keep what was given, not the formatted text.
  const InputError e("", 0, "", "nothing");
  EXPECT_EQ(e.file(), "");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.field(), "");
}

TEST(InputError, IsAVsingErrorSoCallersCatchOneBase) {
  try {
    throw InputError("f", 1, "c", "m");
  } catch (const vsing::Error& e) {
    EXPECT_STREQ(e.what(), "f:1: 'c': m");
    return;
  }
  FAIL() << "InputError not caught as vsing::Error";
}

// The exit-code contract: a user error is one line "vsing: error: <where>: <what>, expected <what>", exit 1,
// and the InputError text is that line after the prefix.
TEST(InputError, TheCommandLinePrintsItAsOneLineAndExitsWithOne) {
  vsing::test::TempDir t;
  vsing::test::write_text(t / "P.csv", "X,Y,Z\n0.1,0,0\n-0.05,oops,0\n-0.07,-0.06,0\n");
  vsing::test::write_text(t / "poses.csv", "cx,cy,cz,qw,qx,qy,qz\n0,0,0.5,0,1,0,0\n");
  const auto r = vsing::test::run_vsing("eval --points '" + (t / "P.csv").string() + "' --poses '" +
                                        (t / "poses.csv").string() + "' -o '" + (t / "e.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string prefix = "vsing: error: " + (t / "P.csv").string() + ":3: 'Y': ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  EXPECT_NE(r.err.find("expected"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(t / "e.csv"));
}

}  // namespace
