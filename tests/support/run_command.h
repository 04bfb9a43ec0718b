// Runs the vsing binary (or any command) for end-to-end tests: exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "support/test_paths.h"

namespace vsing::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh empty directory under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("vsing-test-" + std::to_string(rd()) + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& s) const { return path / s; }
};

/// Runs `command_line` with sh, stdout and stderr captured to files in a temp dir.
inline CommandResult run_shell(const std::string& command_line) {
  TempDir tmp;
  const auto o = tmp / "out", e = tmp / "err";
  const std::string cmd = command_line + " >'" + o.string() + "' 2>'" + e.string() + "'";
  const int rc = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

/// Runs the vsing binary with `args` (already shell-quoted where needed).
inline CommandResult run_vsing(const std::string& args) {
  return run_shell(std::string("'") + VSING_BINARY + "' " + args);
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

}  // namespace vsing::test
