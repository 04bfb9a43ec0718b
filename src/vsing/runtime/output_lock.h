// One writer per output directory: an advisory lock (flock) on "<dir>/.vsing.lock", held for the whole
// command, so a second run started into the same directory refuses instead of interleaving its files.
#pragma once

#include <filesystem>

namespace vsing {

class OutputLock {
 public:
  /// Creates `dir` when missing and takes the lock without waiting; throws vsing::Error ("another vsing run
  /// is writing into 'dir'") when another process holds it. The lock file stays (removing a locked file
  /// would let a third run lock a different inode); the kernel releases the lock when the process ends,
  /// however it ends.
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static constexpr const char* kFileName = ".vsing.lock";

 private:
  int fd_ = -1;
};

}  // namespace vsing
