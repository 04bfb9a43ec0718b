// Tests of vsing/io/output_lock: one holder per directory, released when the holder goes.
#include "vsing/io/output_lock.h"

#include <gtest/gtest.h>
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
