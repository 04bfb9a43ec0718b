// Subcommand and `vsing run` stage registries: each cmd_*.cpp registers itself, so adding a command or a
// stage of the main job touches no other file.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsing/io/manifest.h"
#include "vsing/io/scenario.h"

namespace vsing::app {

/// Registers a subcommand: `setup` adds it to the root app (order sorts `vsing --help`).
struct CommandRegistrar {
  CommandRegistrar(int order, std::function<void(CLI::App&)> setup);
};
void setup_commands(CLI::App& root);

/// What a stage of `vsing run` sees.
struct RunContext {
  const Scenario& scenario;
  std::filesystem::path out_dir;
  Manifest& manifest;
  nlohmann::json& summary;  ///< key numbers of the run, one object per stage
  int threads = 0;          ///< 0: all cores
  std::ostream& log;        ///< the terminal summary
};

/// Registers a stage of `vsing run`; stages run in ascending order.
struct RunStageRegistrar {
  RunStageRegistrar(int order, std::string name, std::function<void(RunContext&)> run);
};
struct RunStage {
  int order;
  std::string name;
  std::function<void(RunContext&)> run;
};
std::vector<RunStage> run_stages();

/// Runs an analysis script (analysis/NAME) with an interpreter that imports matplotlib.
/// Returns false (and explains on stderr) when no such interpreter exists; throws on a failing script.
bool run_analysis_script(const std::string& script, const std::vector<std::string>& args);

/// Directory of the analysis scripts ($VSING_ANALYSIS_DIR, else the source tree's).
std::filesystem::path analysis_dir();

/// Thread count option shared by the commands ("--threads N", 0 = all cores).
void add_threads_option(CLI::App* sub, int& threads);

/// Runs a library's validate() on options filled from flags and re-throws its InputError under the flag's
/// name: field "h_max" becomes "--h-max" (the flags are the scenario keys with '-' for '_').
void validate_flags(const std::function<void()>& validate);

}  // namespace vsing::app
