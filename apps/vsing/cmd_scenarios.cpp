// `vsing scenarios`: the scenarios bundled with vsing (data_dir()/scenarios/*.yaml), one line each: the name
// that `vsing run NAME`, `vsing servo NAME`, ... and vsing.Scenario.load("NAME") take, and its description.
// `--path` prints the directory they live in.
#include <iostream>

#include "command.h"

namespace vsing::app {
namespace {

struct ScenariosCli {
  bool path = false;
};

void run_scenarios(const ScenariosCli& o) {
  const std::filesystem::path dir = data_dir() / "scenarios";
  if (o.path) {
    std::cout << dir.string() << "\n";
    return;
  }
  const auto all = bundled_scenarios();
  if (all.empty())
    throw Error("no bundled scenarios in " + dir.string() + " (set VSING_DATA_DIR to vsing's data directory)");
  std::size_t width = 0;
  for (const auto& b : all) width = std::max(width, b.name.size());
  std::cout << "bundled scenarios in " << dir.string() << " (vsing run NAME; vsing.Scenario.load(\"NAME\")):\n";
  for (const auto& b : all)
    std::cout << "  " << b.name << std::string(width - b.name.size() + 2, ' ')
              << (b.description.empty() ? std::string("(no description)") : b.description) << "\n";
}

CommandRegistrar reg(85, [](CLI::App& root) {
  auto o = std::make_shared<ScenariosCli>();
  auto* sub = root.add_subcommand("scenarios", "list the bundled scenarios (names for run, servo, validate, ...) with their descriptions");
  sub->add_flag("--path", o->path, "print the directory of the bundled scenarios instead");
  sub->callback([o] { run_scenarios(*o); });
});

}  // namespace
}  // namespace vsing::app
