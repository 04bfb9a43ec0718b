// The installed program's shared directories, relative to /proc/self/exe.
#include "vsing/io/install_dir.h"

#include <system_error>

namespace vsing {

std::filesystem::path installed_dir(const std::filesystem::path& relative) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  const std::filesystem::path d = (exe.parent_path() / relative).lexically_normal();
  return std::filesystem::is_directory(d, ec) ? d : std::filesystem::path();
}

}  // namespace vsing
