// Atomic file writes and the checks that keep them from replacing what is not an output.
#include "vsing/io/atomic_file.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <system_error>
#include <utility>

#include "vsing/core/types.h"
#include "vsing/io/input_error.h"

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

constexpr const char* kTmpPrefix = ".vsing-tmp-";
constexpr std::size_t kNonceDigits = 16;

// A per-call nonce: the process's start, a counter and the address space's layout, mixed (splitmix64).
std::string nonce() {
  static std::atomic<std::uint64_t> counter{0};
  static const std::uint64_t base =
      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
      (static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(&counter)) << 1) ^
      (static_cast<std::uint64_t>(::getpid()) << 40);
  std::uint64_t z = base + 0x9e3779b97f4a7c15ULL * (counter.fetch_add(1) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(z));
  return b;
}

bool all_of(const std::string& s, const char* set) { return !s.empty() && s.find_first_not_of(set) == std::string::npos; }

// The pid of a name temporary_path_for() made, or -1 for any other name.
long temporary_pid(const std::string& fn) {
  const std::size_t p = std::strlen(kTmpPrefix);
  if (fn.size() < p + 1 + 1 + 1 + kNonceDigits || fn.compare(0, p, kTmpPrefix) != 0) return -1;
  const std::string nonce_part = fn.substr(fn.size() - kNonceDigits);
  if (!all_of(nonce_part, "0123456789abcdef") || fn[fn.size() - kNonceDigits - 1] != '-') return -1;
  const std::string rest = fn.substr(p, fn.size() - kNonceDigits - 1 - p);  // "<target>-<pid>"
  const auto dash = rest.rfind('-');
  if (dash == std::string::npos || dash == 0) return -1;  // a target name of at least one byte
  const std::string pid = rest.substr(dash + 1);
  if (!all_of(pid, "0123456789") || pid.size() > 9) return -1;
  return std::stol(pid);
}

}  // namespace

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  const std::string suffix = "-" + std::to_string(::getpid()) + "-" + nonce();
  std::string name = target.filename().string();
  const std::size_t room = NAME_MAX - std::strlen(kTmpPrefix) - suffix.size();
  if (name.size() > room) name.resize(room);
  return target.parent_path() / (kTmpPrefix + name + suffix);
}

void check_path_lengths(const std::filesystem::path& path) {
  const std::string s = path.string();
  if (s.size() > PATH_MAX - 1)
    throw InputError(s.substr(0, 60) + "...", 0, "",
                     "the path has " + std::to_string(s.size()) + " bytes, expected at most " + std::to_string(PATH_MAX - 1) +
                         " (PATH_MAX)");
  for (const auto& part : path) {
    const std::string n = part.string();
    if (n.size() > NAME_MAX)
      throw InputError(s.size() > 200 ? s.substr(0, 60) + "..." + s.substr(s.size() - 20) : s, 0, "",
                       "a name in the path has " + std::to_string(n.size()) + " bytes ('" + n.substr(0, 24) +
                           "...'), expected at most " + std::to_string(NAME_MAX) + " bytes per name (NAME_MAX)");
  }
}

void check_output_file(const std::filesystem::path& path) {
  check_path_lengths(path);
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
    : path_(std::move(path)), tmp_(temporary_path_for(path_)) {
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
  // A file replaced keeps its permission bits and, where the process may set it, its owner and group (a
  // 0600 file does not become 0644 root). Its other hard links, if any, keep the old content: the rename
  // gives this name a new inode (docs/robustness.md).
  struct stat old {};
  if (::lstat(path_.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
    if (::chmod(tmp_.c_str(), old.st_mode & 07777) != 0)
      throw Error("cannot give '" + tmp_.string() + "' the mode of '" + path_.string() + "': " + reason(errno));
    if (::lchown(tmp_.c_str(), old.st_uid, old.st_gid) != 0) {
      // not permitted for another owner: the mode still holds
    }
  }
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

bool remove_output_file(const std::filesystem::path& path) {
  check_output_file(path);  // absent, or a regular file that is no input
  if (::unlink(path.c_str()) == 0) return true;
  if (errno == ENOENT) return false;
  throw Error(path.string() + ": cannot remove the stale output (" + reason(errno) + ")");
}

void check_output_dir(const std::filesystem::path& dir) {
  check_path_lengths(dir);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw Error(dir.string() + ": cannot use it as the output directory (" + reason(errno) + ")");
  }
  struct stat root {};
  if (::stat("/", &root) == 0 && root.st_dev == st.st_dev && root.st_ino == st.st_ino)
    throw Error(dir.string() + ": the output directory is the root directory '/', expected a directory of its own "
                               "(vsing writes, replaces and cleans up files in it)");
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

void check_output_subdir(const std::filesystem::path& dir) {
  check_path_lengths(dir);
  struct stat st {};
  if (::lstat(dir.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
    throw Error(dir.string() + ": is a symbolic link, expected a directory of vsing's own below the output directory "
                               "(vsing does not write through links there: remove the link)");
  check_output_dir(dir);
}

void ensure_writable_subdir(const std::filesystem::path& dir) {
  check_output_subdir(dir);
  ensure_writable_dir(dir);
}

int remove_stale_temporaries(const std::filesystem::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string fn = e.path().filename().string();
    const long p = temporary_pid(fn);
    if (p <= 0 || p == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(p), 0) == 0 || errno != ESRCH) continue;  // its writer may still run
    struct stat st {};
    if (::lstat(e.path().c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid()) continue;
    if (::unlink(e.path().c_str()) == 0) ++removed;
  }
  return removed;
}

}  // namespace vsing
