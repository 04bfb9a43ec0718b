// Opening user input files safely: only regular files are read (a FIFO would block for ever, /dev/zero
// never ends, a directory is no file), and the size is known before the bytes are trusted.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace vsing {

/// Throws InputError (naming the file) unless `path` names an existing regular file (symlinks followed):
/// "no such file", "is a directory", "is a FIFO (named pipe)", "is a character device", ... Returns its size
/// in bytes.
std::uintmax_t check_regular_input(const std::filesystem::path& path);

/// The whole file as bytes, after check_regular_input; refuses files larger than `max_bytes` with a message
/// giving both sizes.
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes = std::uintmax_t(1) << 32);

}  // namespace vsing
