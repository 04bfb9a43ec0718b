// Advisory output-directory locks.
#include "vsing/runtime/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vsing/core/types.h"

namespace vsing {

OutputLock::OutputLock(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path file = dir / kFileName;
  // O_NOFOLLOW: a link planted at the lock's name is refused, never followed (a dangling one would create
  // its target anywhere); O_NONBLOCK: a FIFO there cannot block the open. What opened must be a regular file.
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (fd_ < 0) {
    const int err = errno;
    if (err == ELOOP)
      throw Error("'" + file.string() + "': the lock file is a symbolic link, expected a regular file vsing creates "
                  "(remove the link)");
    throw Error("cannot create the lock file '" + file.string() + "': " + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw Error("'" + file.string() + "': the lock file is not a regular file (" +
                (S_ISFIFO(st.st_mode) ? std::string("a FIFO") : S_ISDIR(st.st_mode) ? std::string("a directory") : std::string("a special file")) +
                "), expected a regular file vsing creates (remove it)");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw Error("'" + dir.string() + "': another vsing run is writing into this directory (it holds '" + file.string() +
                  "'), expected one run per output directory: wait for it to finish or choose another -o");
    throw Error("cannot lock '" + file.string() + "': " + std::strerror(err));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace vsing
