// Where an installed program finds its shared files (the bundled data, the analysis scripts): relative to
// its own location, so /usr/bin/vsing finds /usr/share/vsing and a copy unpacked under any root finds its own.
#pragma once

#include <filesystem>

namespace vsing {

/// `relative` resolved against the directory of the running program (/proc/self/exe) and normalized, when
/// that directory exists; an empty path otherwise (no such directory, or /proc unavailable). With
/// relative = "../share/vsing/data", /usr/bin/vsing gets /usr/share/vsing/data; a build tree's program, with
/// no share/ beside it, gets an empty path and falls back to the source tree.
std::filesystem::path installed_dir(const std::filesystem::path& relative);

}  // namespace vsing
