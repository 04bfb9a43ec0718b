// A progress bar on a terminal; silent when stderr is not a terminal, when CI is set, or when asked.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace vsing {

/// True when stderr is a terminal and neither CI nor VSING_NO_PROGRESS is set in the environment.
bool progress_enabled();

/// Thread-safe: add() may be called from worker threads; redraws at most ten times a second.
class Progress {
 public:
  Progress(std::string label, std::uint64_t total, bool enabled = progress_enabled());
  ~Progress();
  void add(std::uint64_t n = 1);
  void finish();

 private:
  void draw(std::uint64_t done);
  std::string label_;
  std::uint64_t total_;
  bool enabled_, finished_ = false;
  std::atomic<std::uint64_t> done_{0};
  std::mutex mu_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace vsing
