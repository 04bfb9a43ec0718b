// Shared pieces of the fuzz targets: the input as text, a scratch file for readers that take a path, and
// the rule that a vsing::Error (a message for the user) is a correct answer while anything else is a bug.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace vsing::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A per-process scratch file (in /dev/shm when it exists: no disk traffic per execution) holding `bytes`.
inline std::filesystem::path scratch_file(const std::string& bytes, const std::string& ext) {
  static const std::filesystem::path dir =
      std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  const std::filesystem::path p = dir / ("vsing-fuzz-" + std::to_string(::getpid()) + ext);
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

}  // namespace vsing::fuzz
