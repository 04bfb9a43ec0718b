// Files that appear whole or not at all: written to a temporary beside the target, renamed on commit().
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace vsing {

/// Writes to "<path>.tmp-<pid>" and renames it over `path` in commit(); the destructor removes an
/// uncommitted temporary, so an interrupted or failed writer leaves no half-written file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path, std::ios::openmode mode = std::ios::out);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return tmp_; }
  /// Flushes, checks the stream, renames. Throws vsing::Error on any I/O failure.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// Creates `dir` (and parents) and checks that a file can be created in it; throws vsing::Error naming
/// the directory otherwise.
void ensure_writable_dir(const std::filesystem::path& dir);

}  // namespace vsing
