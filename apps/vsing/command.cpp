// Command and stage registries.
#include "command.h"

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

void add_threads_option(CLI::App* sub, int& threads) {
  sub->add_option("--threads", threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
}

}  // namespace vsing::app
