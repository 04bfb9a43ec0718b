// Tests of vsing/runtime/output_lock: one holder per directory, released when the holder goes.
#include "vsing/runtime/output_lock.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <optional>

#include "support/run_command.h"
#include "vsing/core/types.h"

using namespace vsing;

namespace {
// Tries the lock from a child process (flock locks belong to open file descriptions: a second open in the
// same process would conflict with itself, but the real second writer is another process).
bool child_can_lock(const std::filesystem::path& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      OutputLock l(dir);
      ::_exit(0);
    } catch (const Error&) {
      ::_exit(1);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
}  // namespace

TEST(OutputLock, ASecondWriterIsRefusedUntilTheFirstReleases) {
  test::TempDir d;
  const auto dir = d / "out";
  {
    std::optional<OutputLock> held;
    held.emplace(dir);
    EXPECT_TRUE(std::filesystem::exists(dir / OutputLock::kFileName));
    EXPECT_FALSE(child_can_lock(dir));
    held.reset();
    EXPECT_TRUE(child_can_lock(dir));
  }
}

// The lock file is opened with O_NOFOLLOW and must be a regular file: a link planted at its name (dangling
// or not) is refused and its target is neither created nor touched; a FIFO there neither blocks nor locks.
TEST(OutputLock, RefusesALinkOrASpecialFileAtTheLocksName) {
  test::TempDir d;
  std::filesystem::create_directories(d / "out");
  std::filesystem::create_symlink(d / "elsewhere" , d / "out" / OutputLock::kFileName);  // dangling
  try {
    OutputLock l(d / "out");
    ADD_FAILURE() << "a dangling link was followed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(d / "elsewhere"));
  test::write_text(d / "target", "keep\n");
  std::filesystem::remove(d / "out" / OutputLock::kFileName);
  std::filesystem::create_symlink(d / "target", d / "out" / OutputLock::kFileName);
  EXPECT_THROW(OutputLock(d / "out"), Error);
  EXPECT_EQ(test::slurp(d / "target"), "keep\n");
  std::filesystem::remove(d / "out" / OutputLock::kFileName);
  ASSERT_EQ(::mkfifo((d / "out" / OutputLock::kFileName).c_str(), 0644), 0);
  try {
    OutputLock l(d / "out");
    ADD_FAILURE() << "a FIFO was taken for the lock";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file (a FIFO)"), std::string::npos) << e.what();
  }
}
