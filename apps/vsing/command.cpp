// Command and stage registries, and the bridge to the Python analysis scripts.
#include "command.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace vsing::app {

namespace {
std::vector<std::pair<int, std::function<void(CLI::App&)>>>& commands() {
  static std::vector<std::pair<int, std::function<void(CLI::App&)>>> c;
  return c;
}
std::vector<RunStage>& stages() {
  static std::vector<RunStage> s;
  return s;
}
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

CommandRegistrar::CommandRegistrar(int order, std::function<void(CLI::App&)> setup) {
  commands().emplace_back(order, std::move(setup));
}

void setup_commands(CLI::App& root) {
  auto& c = commands();
  std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : c) setup(root);
}

RunStageRegistrar::RunStageRegistrar(int order, std::string name, std::function<void(RunContext&)> run) {
  stages().push_back({order, std::move(name), std::move(run)});
}

std::vector<RunStage> run_stages() {
  auto s = stages();
  std::stable_sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  return s;
}

std::filesystem::path analysis_dir() {
  if (const char* d = std::getenv("VSING_ANALYSIS_DIR")) return d;
  return VSING_ANALYSIS_DIR;
}

bool run_analysis_script(const std::string& script, const std::vector<std::string>& args) {
  static int have = -1;
  static std::string python;
  if (have < 0) {
    have = 0;
    for (std::string cand : {std::string(VSING_PYTHON), std::string("/usr/bin/python3"), std::string("python3")}) {
      if (cand.empty()) continue;
      const std::string probe = shell_quote(cand) + " -c 'import matplotlib, numpy' >/dev/null 2>&1";
      if (std::system(probe.c_str()) == 0) {
        python = cand;
        have = 1;
        break;
      }
    }
    if (!have) std::cerr << "vsing: no python3 with matplotlib and numpy found: pictures are skipped\n";
  }
  if (!have) return false;
  std::string cmd = shell_quote(python) + " " + shell_quote((analysis_dir() / script).string());
  for (const auto& a : args) cmd += " " + shell_quote(a);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw Error("analysis script " + script + " failed (exit " + std::to_string(WEXITSTATUS(rc)) + ")");
  return true;
}

void add_threads_option(CLI::App* sub, int& threads) {
  sub->add_option("--threads", threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
}

void validate_flags(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    if (!e.file().empty() || e.field().empty()) throw;
    std::string flag = "--" + e.field();
    for (char& c : flag) c = c == '_' ? '-' : c;
    throw InputError("command line", 0, flag, e.message());
  }
}

}  // namespace vsing::app
