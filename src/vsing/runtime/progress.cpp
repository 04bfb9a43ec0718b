// Terminal progress bars.
#include "vsing/runtime/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace vsing {

bool progress_enabled() {
  const char* ci = std::getenv("CI");
  if (ci && *ci && std::string(ci) != "false" && std::string(ci) != "0") return false;
  if (std::getenv("VSING_NO_PROGRESS")) return false;
  return ::isatty(STDERR_FILENO) != 0;
}

Progress::Progress(std::string label, std::uint64_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::add(std::uint64_t n) {
  const std::uint64_t done = done_.fetch_add(n) + n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mu_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  draw(done);
}

void Progress::draw(std::uint64_t done) {
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int width = 30, filled = static_cast<int>(frac * width);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = frac > 0 ? secs * (1 - frac) / frac : 0;
  std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%%  %llu/%llu  %.1fs left ", label_.c_str(), filled,
               "##############################", width - filled, "", 100 * frac, static_cast<unsigned long long>(done),
               static_cast<unsigned long long>(total_), eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  draw(done_.load());
  std::fprintf(stderr, "\n");
}

}  // namespace vsing
