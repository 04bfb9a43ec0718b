// Tests of vsing/io/atomic_file: nothing half-written, clear errors for unwritable places.
#include "vsing/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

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

// Only a regular file (or a new name) may be replaced: never a link, a directory, a FIFO, or an input.
TEST(AtomicFile, RefusesToReplaceWhatIsNotARegularFile) {
  test::TempDir d;
  test::write_text(d / "target", "keep\n");
  std::filesystem::create_symlink(d / "target", d / "link");
  std::filesystem::create_directory(d / "dir");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
  for (const char* name : {"link", "dir", "fifo"}) {
    SCOPED_TRACE(name);
    EXPECT_THROW(write_file_atomic(d / name, "x"), Error);
  }
  EXPECT_EQ(std::filesystem::read_symlink(d / "link"), d / "target");
  EXPECT_EQ(test::slurp(d / "target"), "keep\n");
  EXPECT_TRUE(std::filesystem::is_fifo(d / "fifo"));
  EXPECT_NO_THROW(check_output_file(d / "target"));
  EXPECT_NO_THROW(check_output_file(d / "new"));
  // An input, under another name (a hard link has the same inode).
  test::write_text(d / "input", "in\n");
  std::filesystem::create_hard_link(d / "input", d / "alias");
  protect_input(d / "input");
  try {
    write_file_atomic(d / "alias", "x");
    ADD_FAILURE() << "an input was replaced";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("one of the command's inputs"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::slurp(d / "input"), "in\n");
}

TEST(AtomicFile, OutputDirectoryMustBeADirectory) {
  test::TempDir d;
  test::write_text(d / "file", "x");
  EXPECT_THROW(check_output_dir(d / "file"), Error);
  EXPECT_THROW(ensure_writable_dir(d / "file"), Error);
  EXPECT_EQ(test::slurp(d / "file"), "x");
  std::filesystem::create_directory(d / "real");
  std::filesystem::create_directory_symlink(d / "real", d / "dirlink");
  EXPECT_NO_THROW(check_output_dir(d / "dirlink"));  // a link to a directory is a directory to write into
  EXPECT_NO_THROW(check_output_dir(d / "absent"));
  EXPECT_FALSE(std::filesystem::exists(d / "absent"));
}

// Temporaries of processes that no longer exist go; those of a live process (this one) and other files stay.
TEST(AtomicFile, RemovesOnlyStaleTemporaries) {
  test::TempDir d;
  const std::string live = "a.csv.tmp-" + std::to_string(::getppid());
  for (const std::string f : {"a.csv.tmp-99999999", "b.pcd.tmp-99999998", "keep.csv", "notes.tmp-x", "c.tmp-123abc"})
    test::write_text(d / f, "x");
  test::write_text(d / live, "x");
  EXPECT_EQ(remove_stale_temporaries(d.path), 2);
  EXPECT_FALSE(std::filesystem::exists(d / "a.csv.tmp-99999999"));
  EXPECT_FALSE(std::filesystem::exists(d / "b.pcd.tmp-99999998"));
  for (const std::string& f : {live, std::string("keep.csv"), std::string("notes.tmp-x"), std::string("c.tmp-123abc")})
    EXPECT_TRUE(std::filesystem::exists(d / f)) << f;
}
