// installed_dir: a path relative to the running program's directory, or empty when there is none. The
// expected values come from the test program's own location, read with readlink(2) rather than through
// std::filesystem. That an installed vsing finds /usr/share/vsing this way is checked on the unpacked
// Debian package (tests/package/check_deb.py).
#include "vsing/runtime/install_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <string>

namespace {

std::filesystem::path exe_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  EXPECT_GT(n, 0);
  return std::filesystem::path(std::string(buf, static_cast<std::size_t>(n))).parent_path();
}

TEST(InstallDir, ResolvesAgainstTheProgramsDirectory) {
  EXPECT_EQ(vsing::installed_dir("."), exe_dir());
  EXPECT_EQ(vsing::installed_dir(".."), exe_dir().parent_path());
  EXPECT_EQ(vsing::installed_dir("../" + exe_dir().filename().string() + "/."), exe_dir());  // normalized
}

TEST(InstallDir, EmptyWhenTheDirectoryDoesNotExist) {
  // The test binary lives in the build tree (build/<preset>/tests/io/): nothing is installed beside it.
  EXPECT_TRUE(vsing::installed_dir("../share/vsing/data").empty());
  EXPECT_TRUE(vsing::installed_dir("no-such-directory-beside-the-test").empty());
}

TEST(InstallDir, AFileIsNotADirectory) {
  EXPECT_TRUE(vsing::installed_dir("test_install_dir").empty());  // this test's own binary: a file
}

}  // namespace
