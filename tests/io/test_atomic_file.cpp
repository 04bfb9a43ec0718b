// Tests of vsing/io/atomic_file: nothing half-written, clear errors for unwritable places.
#include "vsing/io/atomic_file.h"

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "vsing/core/types.h"

using namespace vsing;

TEST(AtomicFile, AppearsOnlyOnCommit) {
  test::TempDir d;
  {
    AtomicFile f(d / "a.txt");
    f.stream() << "half";
    EXPECT_FALSE(std::filesystem::exists(d / "a.txt"));
    EXPECT_TRUE(std::filesystem::exists(f.temp_path()));
  }  // destroyed without commit: an interrupted writer
  EXPECT_FALSE(std::filesystem::exists(d / "a.txt"));
  EXPECT_TRUE(std::filesystem::is_empty(d.path));
  write_file_atomic(d / "b.txt", "whole\n");
  EXPECT_EQ(test::slurp(d / "b.txt"), "whole\n");
}

TEST(AtomicFile, UnwritableDirectoryIsAClearError) {
  EXPECT_THROW(AtomicFile("/nonexistent-dir/x.txt"), Error);
  test::TempDir d;
  test::write_text(d / "file", "x");
  EXPECT_THROW(ensure_writable_dir(d / "file" / "sub"), Error);
  EXPECT_NO_THROW(ensure_writable_dir(d / "new" / "sub"));
}
