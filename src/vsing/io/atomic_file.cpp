// Atomic file writes and the checks that keep them from replacing what is not an output.
#include "vsing/io/atomic_file.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <system_error>
#include <utility>

#include "vsing/core/types.h"

namespace vsing {

namespace {

std::string reason(int err) { return err ? std::strerror(err) : std::string("I/O error"); }

std::mutex& inputs_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::pair<dev_t, ino_t>>& inputs() {
  static std::set<std::pair<dev_t, ino_t>> s;
  return s;
}

const char* kind_of(mode_t m) {
  if (S_ISLNK(m)) return "a symbolic link";
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

void check_output_file(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw Error(path.string() + ": cannot inspect the output path (" + reason(errno) + ")");
  }
  if (!S_ISREG(st.st_mode))
    throw Error(path.string() + ": the output path is " + kind_of(st.st_mode) +
                ", expected a regular file or a new name (vsing replaces only regular files)");
  std::lock_guard<std::mutex> lock(inputs_mutex());
  if (inputs().count({st.st_dev, st.st_ino}))
    throw Error(path.string() + ": the output path is one of the command's inputs, expected a different file");
}

void protect_input(const std::filesystem::path& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return;
  std::lock_guard<std::mutex> lock(inputs_mutex());
  inputs().insert({st.st_dev, st.st_ino});
}

AtomicFile::AtomicFile(std::filesystem::path path, std::ios::openmode mode)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp-" + std::to_string(::getpid())) {
  check_output_file(path_);
  errno = 0;
  out_.open(tmp_, mode | std::ios::out | std::ios::trunc);
  if (!out_) throw Error("cannot create '" + tmp_.string() + "': " + reason(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  // A write that failed earlier (the stream's buffer overflowed into a failing write(2)) left its errno:
  // nothing since has made a system call on this stream.
  if (!out_) throw Error("write to '" + tmp_.string() + "' failed: " + reason(errno));
  errno = 0;
  out_.flush();
  if (!out_) throw Error("write to '" + tmp_.string() + "' failed: " + reason(errno));
  out_.close();
  if (out_.fail()) throw Error("write to '" + tmp_.string() + "' failed: " + reason(errno));
  check_output_file(path_);  // something may have appeared there meanwhile
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw Error("cannot rename '" + tmp_.string() + "' to '" + path_.string() + "': " + ec.message());
  committed_ = true;
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

void check_output_dir(const std::filesystem::path& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw Error(dir.string() + ": cannot use it as the output directory (" + reason(errno) + ")");
  }
  if (!S_ISDIR(st.st_mode))
    throw Error(dir.string() + ": the output directory exists as " +
                (S_ISREG(st.st_mode) ? std::string("a regular file") : std::string(kind_of(st.st_mode))) +
                ", expected a directory or a new name");
}

void ensure_writable_dir(const std::filesystem::path& dir) {
  check_output_dir(dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error("cannot create output directory '" + dir.string() + "'" + (ec ? ": " + ec.message() : ""));
  if (::access(dir.c_str(), W_OK) != 0) throw Error("output directory '" + dir.string() + "' is not writable: " + reason(errno));
}

int remove_stale_temporaries(const std::filesystem::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string fn = e.path().filename().string();
    const auto at = fn.rfind(".tmp-");
    if (at == std::string::npos || at == 0) continue;
    const std::string pid = fn.substr(at + 5);
    if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long p = std::stol(pid);
    if (p == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(p), 0) == 0 || errno != ESRCH) continue;  // its writer may still run
    std::error_code rc;
    if (e.symlink_status(rc).type() != std::filesystem::file_type::regular) continue;
    if (std::filesystem::remove(e.path(), rc)) ++removed;
  }
  return removed;
}

}  // namespace vsing
