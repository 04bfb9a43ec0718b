// Tests of vsing/io/input_file: only regular files are read; FIFOs, devices and directories are refused
// with a message naming what the path is (a FIFO would otherwise block the reader for ever).
#include "vsing/io/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "support/run_command.h"
#include "vsing/io/input_error.h"

using namespace vsing;

namespace {
std::string error_of(const std::filesystem::path& p) {
  try {
    read_input_file(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(InputFile, ReadsARegularFileWhole) {
  test::TempDir d;
  const std::string bytes("a,b\n1,2\n\0x", 10);
  test::write_text(d / "f.csv", bytes);
  EXPECT_EQ(read_input_file(d / "f.csv"), bytes);
  EXPECT_EQ(check_regular_input(d / "f.csv"), 10u);
}

TEST(InputFile, RefusesWhatIsNotARegularFile) {
  test::TempDir d;
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  std::filesystem::create_directory(d / "dir");
  EXPECT_NE(error_of(d / "fifo").find("is a FIFO (named pipe), expected a regular file"), std::string::npos);
  EXPECT_NE(error_of(d / "dir").find("dir: is a directory, expected a regular file"), std::string::npos);
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: is a character device, expected a regular file"), std::string::npos);
  EXPECT_NE(error_of(d / "missing").find("missing: no such file"), std::string::npos);
}

TEST(InputFile, RefusesAFileAboveTheSizeLimitWithBothSizes) {
  test::TempDir d;
  test::write_text(d / "big", std::string(100, 'x'));
  try {
    read_input_file(d / "big", 64);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the file has 100 bytes, expected at most 64"), std::string::npos) << e.what();
  }
}
