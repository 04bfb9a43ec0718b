// The installed program's shared directories, relative to /proc/self/exe.
#include "vsing/runtime/install_dir.h"

#include <system_error>

namespace vsing {

std::filesystem::path installed_dir(const std::filesystem::path& relative) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  std::filesystem::path d = (exe.parent_path() / relative).lexically_normal();
  if (!d.has_filename()) d = d.parent_path();  // "bin/." normalizes to "bin/": no trailing separator
  return std::filesystem::is_directory(d, ec) ? d : std::filesystem::path();
}

}  // namespace vsing
