// The bridge to the Python analysis scripts: one long-lived `analysis/figure_server.py` process (or a
// small pool) imports matplotlib once and draws every figure, fed jobs over a pipe while C++ goes on.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vsing::app {

/// Runs analysis/SCRIPT's `main(args)` in the figure server.
///
/// Outside a FigureBatch it waits for the job: returns true once the pictures are written (after calling
/// `on_done`), false when figures are disabled or no python3 imports matplotlib and numpy (said once on
/// stderr), and throws vsing::Error naming the script when the script fails.
/// Inside a FigureBatch it queues the job and returns at once (true unless figures are disabled);
/// `on_done` then runs in FigureBatch::wait(), on the thread that waits, only if the job succeeded.
bool run_analysis_script(const std::string& script, const std::vector<std::string>& args,
                         std::function<void()> on_done = {});

/// While one exists, run_analysis_script() queues instead of waiting: the stages of `vsing run` keep
/// computing while the pictures are drawn. Not nestable; the destructor waits without throwing.
class FigureBatch {
 public:
  FigureBatch();
  ~FigureBatch();
  FigureBatch(const FigureBatch&) = delete;
  FigureBatch& operator=(const FigureBatch&) = delete;
  /// Waits for every queued job, runs the callbacks of those that succeeded in submission order, and
  /// throws vsing::Error naming every failed script. Returns the number of jobs that ran.
  int wait();
  /// After wait(): each job that ran ("script args..."), the wall and CPU seconds the server spent on it.
  struct Timing {
    std::string job;
    double seconds = 0, cpu_seconds = 0;
  };
  const std::vector<Timing>& timings() const { return timings_; }

 private:
  std::vector<Timing> timings_;
};

/// Turns every picture off (`--no-figures`): run_analysis_script() then does nothing and returns false.
void set_figures_enabled(bool on);
bool figures_enabled();

/// Whether a python3 with matplotlib and numpy was found (starts the server to find out).
bool figures_available();

/// Directory of the analysis scripts: $VSING_ANALYSIS_DIR, else the installed <prefix>/share/vsing/analysis
/// beside an installed program, else the source tree's.
std::filesystem::path analysis_dir();

}  // namespace vsing::app
