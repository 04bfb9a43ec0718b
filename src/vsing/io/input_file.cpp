// Regular-file checks and whole-file reads for user inputs.
#include "vsing/io/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "vsing/io/input_error.h"

namespace vsing {

std::uintmax_t check_regular_input(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    throw InputError(path.string(), 0, "",
                     err == ENOENT ? std::string("no such file") : std::string("cannot access the file: ") + std::strerror(err));
  }
  const char* kind = nullptr;
  if (S_ISDIR(st.st_mode)) kind = "is a directory";
  else if (S_ISFIFO(st.st_mode)) kind = "is a FIFO (named pipe)";
  else if (S_ISCHR(st.st_mode)) kind = "is a character device";
  else if (S_ISBLK(st.st_mode)) kind = "is a block device";
  else if (S_ISSOCK(st.st_mode)) kind = "is a socket";
  else if (!S_ISREG(st.st_mode)) kind = "is not a regular file";
  if (kind) throw InputError(path.string(), 0, "", std::string(kind) + ", expected a regular file");
  return static_cast<std::uintmax_t>(st.st_size);
}

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  const std::uintmax_t size = check_regular_input(path);
  if (size > max_bytes)
    throw InputError(path.string(), 0, "",
                     "the file has " + std::to_string(size) + " bytes, expected at most " + std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", std::string("cannot read the file: ") + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  // A file that shrank while being read is reported as read; one that grew is cut at the size stat saw.
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(path.string(), 0, "", std::string("cannot read the file: ") + std::strerror(errno));
  return bytes;
}

}  // namespace vsing
