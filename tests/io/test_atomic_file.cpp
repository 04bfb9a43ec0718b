// Tests of vsing/io/atomic_file: nothing half-written, clear errors for unwritable places.
#include "vsing/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "support/run_command.h"
#include <functional>

#include "vsing/core/types.h"
#include "vsing/io/input_error.h"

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

// Issue 33: `vsing schema --docs f.md` and `vsing eval -o f` over an existing 0600 file left it 0644 (every
// command writes through AtomicFile). The replaced file keeps its mode (and owner where permitted); another
// hard link to it keeps the old content (documented: the rename gives the name a new inode).
TEST(AtomicFile, AReplacedFileKeepsItsModeAndHardLinksKeepTheOldContent) {
  vsing::test::TempDir d;
  const auto f = d.path / "f.md", link = d.path / "g.md";
  vsing::test::write_text(f, "old\n");
  ASSERT_EQ(::chmod(f.c_str(), 0600), 0);
  ASSERT_EQ(::link(f.c_str(), link.c_str()), 0);
  vsing::write_file_atomic(f, "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(st.st_uid, ::getuid());
  EXPECT_EQ(vsing::test::slurp(f), "new\n");
  EXPECT_EQ(vsing::test::slurp(link), "old\n");
  ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
  vsing::write_file_atomic(f, "newer\n");
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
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

// Temporaries vsing named (".vsing-tmp-<name>-<pid>-<nonce>") of processes that no longer exist go; those
// of a live process (the parent of this one), a user's own "*.tmp-<N>" files and other files stay.
TEST(AtomicFile, RemovesOnlyItsOwnStaleTemporaries) {
  test::TempDir d;
  const std::string nonce = "0123456789abcdef";
  const std::string live = ".vsing-tmp-a.csv-" + std::to_string(::getppid()) + "-" + nonce;
  const std::vector<std::string> stale = {".vsing-tmp-a.csv-99999999-" + nonce, ".vsing-tmp-b-c.pcd-99999998-fedcba9876543210"};
  const std::vector<std::string> keep = {
      "keep.csv", "notes.tmp-x", "c.tmp-123abc",
      "thesis.tex.tmp-4242",                        // the old pattern: a user's file, whatever its number
      "a.csv.tmp-99999999",                         // the old pattern with a pid that runs nowhere
      ".vsing-tmp-a.csv-99999999-0123456789ABCDEF",  // not our nonce's digits
      ".vsing-tmp-a.csv-99999999-0123",             // nonce too short
      ".vsing-tmp--99999999-" + nonce,              // no target name
      ".vsing-tmp-a.csv-x99-" + nonce};
  for (const auto& f : stale) test::write_text(d / f, "x");
  for (const auto& f : keep) test::write_text(d / f, "x");
  test::write_text(d / live, "x");
  test::write_text(d / "target", "t");
  std::filesystem::create_symlink(d / "target", d / (".vsing-tmp-l-99999997-" + nonce));  // a link: not ours
  EXPECT_EQ(remove_stale_temporaries(d.path), 2);
  for (const auto& f : stale) EXPECT_FALSE(std::filesystem::exists(d / f)) << f;
  for (const auto& f : keep) EXPECT_TRUE(std::filesystem::exists(d / f)) << f;
  EXPECT_TRUE(std::filesystem::exists(d / live));
  EXPECT_TRUE(std::filesystem::is_symlink(d / (".vsing-tmp-l-99999997-" + nonce)));
}

// The temporary of a write sits beside the target, carries its name and this pid, is fresh per call, and
// stays within NAME_MAX (255 bytes) however long the target's name.
TEST(AtomicFile, TemporaryNamesAreVsingsOwnAndFitNameMax) {
  test::TempDir d;
  const auto a = temporary_path_for(d / "slice.csv"), b = temporary_path_for(d / "slice.csv");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.parent_path(), d.path);
  const std::string pid = std::to_string(::getpid());
  EXPECT_EQ(a.filename().string().rfind(".vsing-tmp-slice.csv-" + pid + "-", 0), 0u) << a;
  EXPECT_EQ(a.filename().string().size(), std::string(".vsing-tmp-slice.csv-").size() + pid.size() + 1 + 16) << a;
  const std::string longest(255, 'n');
  EXPECT_EQ(temporary_path_for(d / longest).filename().string().size(), 255u);
  write_file_atomic(d / longest, "x\n");
  EXPECT_EQ(test::slurp(d / longest), "x\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(d.path), std::filesystem::directory_iterator()), 1);
}

// A name over NAME_MAX is an InputError naming the path and the limit, not a raw filesystem_error.
TEST(AtomicFile, OverlongNamesAreInputErrorsWithTheLimit) {
  test::TempDir d;
  const std::string name(256, 'n');
  for (const auto& f : {std::function<void()>([&] { write_file_atomic(d / name, "x"); }),
                        std::function<void()>([&] { check_output_dir(d / name); }),
                        std::function<void()>([&] { ensure_writable_dir(d / name / "sub"); })}) {
    try {
      f();
      ADD_FAILURE() << "an overlong name was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("256 bytes"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("at most 255 bytes per name (NAME_MAX)"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(check_path_lengths(std::string(5000, 'p')), InputError);  // PATH_MAX - 1 = 4095
  EXPECT_NO_THROW(check_path_lengths(d / std::string(255, 'n')));
  EXPECT_TRUE(std::filesystem::is_empty(d.path));
}

// "-o /" would make vsing replace and clean up files in the root directory.
TEST(AtomicFile, TheRootDirectoryIsNoOutputDirectory) {
  for (const char* dir : {"/", "//", "/.", "/tmp/.."}) {
    SCOPED_TRACE(dir);
    try {
      check_output_dir(dir);
      ADD_FAILURE() << "'/' accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("the root directory"), std::string::npos) << e.what();
    }
  }
}

// A stale output is removed only when it is a regular file: a link planted at its name (pointing at a file
// elsewhere) is refused and kept, as are directories and FIFOs.
TEST(AtomicFile, RemovesOnlyRegularStaleOutputs) {
  test::TempDir d;
  test::write_text(d / "old.csv", "old");
  EXPECT_TRUE(remove_output_file(d / "old.csv"));
  EXPECT_FALSE(std::filesystem::exists(d / "old.csv"));
  EXPECT_FALSE(remove_output_file(d / "absent.csv"));
  test::write_text(d / "elsewhere", "keep\n");
  std::filesystem::create_symlink(d / "elsewhere", d / "link.csv");
  ASSERT_EQ(::mkfifo((d / "fifo.csv").c_str(), 0644), 0);
  for (const char* f : {"link.csv", "fifo.csv"}) {
    SCOPED_TRACE(f);
    EXPECT_THROW(remove_output_file(d / f), Error);
  }
  EXPECT_TRUE(std::filesystem::is_symlink(d / "link.csv"));
  EXPECT_EQ(test::slurp(d / "elsewhere"), "keep\n");
}

// A directory vsing names below the output directory (<map>.parts, blocks/) must not be a link: files
// written there would land, and stay, elsewhere.
TEST(AtomicFile, SubdirectoriesOfItsOwnMustNotBeLinks) {
  test::TempDir d;
  std::filesystem::create_directory(d / "other");
  std::filesystem::create_directory_symlink(d / "other", d / "slice.parts");
  try {
    ensure_writable_subdir(d / "slice.parts");
    ADD_FAILURE() << "a linked subdirectory was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ensure_writable_subdir(d / "blocks"));
  EXPECT_TRUE(std::filesystem::is_directory(d / "blocks"));
  EXPECT_TRUE(std::filesystem::is_empty(d / "other"));
}
