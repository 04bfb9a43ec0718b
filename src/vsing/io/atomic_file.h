// Files that appear whole or not at all: written to a temporary beside the target, renamed on commit();
// and the output-safety rules every writer goes through (never replace what is not ours).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace vsing {

/// Writes to temporary_path_for(path) and renames it over `path` in commit(); the destructor removes an
/// uncommitted temporary, so an interrupted or failed writer leaves no half-written file.
/// The constructor refuses (vsing::Error) a target that check_output_file() refuses.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path, std::ios::openmode mode = std::ios::out);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return tmp_; }
  /// Flushes, checks the stream, renames. Throws vsing::Error (with the system's reason) on any failure.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// The temporary an atomic write of `target` uses, beside it: ".vsing-tmp-<target name>-<pid>-<nonce>"
/// (the name cut to keep the whole within NAME_MAX; the nonce is 16 hex digits, fresh for each call). Only
/// names of this form are ever removed as stale (remove_stale_temporaries).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

/// Throws InputError naming `path` when one of its names is longer than NAME_MAX (255 bytes) or the whole
/// longer than PATH_MAX - 1 (4095): the system would refuse it with "File name too long".
void check_path_lengths(const std::filesystem::path& path);

/// Removes an output vsing is about to replace or that is stale (absent: nothing to do, returns false).
/// Throws vsing::Error, removing nothing, unless it is a regular file check_output_file() accepts: a
/// symbolic link, a directory, a FIFO or an input is never removed.
bool remove_output_file(const std::filesystem::path& path);

/// ensure_writable_dir() for a directory vsing names itself below the output directory (<map>.parts,
/// blocks/, a stage's directory): it must also not be a symbolic link, so that no chunk, block or stage
/// output is written into (and left in) a directory elsewhere.
void ensure_writable_subdir(const std::filesystem::path& dir);
/// The check of ensure_writable_subdir() without creating anything: `dir` is absent or a directory that is
/// not a symbolic link.
void check_output_subdir(const std::filesystem::path& dir);

/// Throws vsing::Error unless `path` may be replaced by an output: it must be absent or a regular file
/// (not a symbolic link, directory, FIFO, device or socket), and not a file registered with
/// protect_input(). The rename of an atomic write would otherwise replace a device node or a link, or
/// destroy one of the command's own inputs.
void check_output_file(const std::filesystem::path& path);

/// Registers an input file of the running command: check_output_file() (hence every AtomicFile) refuses
/// to replace it, whatever name reaches it (same device and inode). Absent paths are ignored.
void protect_input(const std::filesystem::path& path);

/// Creates `dir` (and parents) and checks that a file can be created in it; throws vsing::Error naming
/// the directory and the system's reason otherwise (an existing non-directory is refused, not replaced).
void ensure_writable_dir(const std::filesystem::path& dir);

/// Throws vsing::Error unless `dir` is absent or a directory (a symbolic link to one counts as one), and
/// not the root directory "/": the check of an output directory before any work, without creating it.
void check_output_dir(const std::filesystem::path& dir);

/// Removes the temporaries that an interrupted vsing writer (a killed process) left in `dir`: only regular
/// files named by temporary_path_for() (".vsing-tmp-<name>-<pid>-<16 hex digits>"), owned by this user,
/// whose process no longer runs on this machine. Nothing else is touched (a user's "notes.tmp-4242" stays).
/// Returns how many were removed. Not for directories that processes on other machines write to (MPI ranks).
int remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace vsing
