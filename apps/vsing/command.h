// Subcommand and `vsing run` stage registries: each cmd_*.cpp registers itself, so adding a command or a
// stage of the main job touches no other file.
#pragma once

#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "figures.h"  // run_analysis_script(), the bridge to analysis/
#include "vsing/io/manifest.h"
#include "vsing/io/memory_budget.h"
#include "vsing/runtime/output_lock.h"  // check_memory(), human_bytes() for the commands
#include "vsing/config/scenario.h"
#include "vsing/config/schema.h"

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
  bool figures = true;      ///< false: --no-figures
};

/// Checks everything a stage needs from the scenario (its section, sizes, ...) and throws vsing::Error
/// (InputError naming the field) on bad input; `vsing run` calls every selected stage's check before it
/// writes anything.
using RunStageCheck = std::function<void(const Scenario&)>;

/// Registers a stage of `vsing run`; stages run in ascending order.
struct RunStageRegistrar {
  RunStageRegistrar(int order, std::string name, std::function<void(RunContext&)> run, RunStageCheck check = {});
};
struct RunStage {
  int order;
  std::string name;
  std::function<void(RunContext&)> run;
  RunStageCheck check;  ///< may be empty: nothing to check beyond the scenario itself
};
std::vector<RunStage> run_stages();

/// Thread count option shared by the commands ("--threads N", 0 = all cores). `serial`: the command's work
/// runs on one thread; the option is accepted so that every command takes the same flags, and says so.
void add_threads_option(CLI::App* sub, int& threads, bool serial = false);

/// The shared "--no-figures" flag; the old spellings (--no-pictures, --no-plots, --no-plot) are refused
/// with a message naming it.
void add_no_figures_flag(CLI::App* sub, bool& no_figures, const std::string& what = "skip the PNG figures");

/// A hidden option `old_name` that is refused with "renamed, expected <use_instead>".
void reject_option(CLI::App* sub, const std::string& old_name, const std::string& use_instead, bool takes_value);

/// Limits TBB's parallelism to `threads` (0: all cores) while alive.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) {
    if (threads > 0) c_.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  }

 private:
  std::optional<tbb::global_control> c_;
};

// Validators with readable messages: "found 'X', expected a number > 0" (CLI11 prefixes the option name).
CLI::Validator positive_number();      ///< finite and > 0
CLI::Validator non_negative_number();  ///< finite and >= 0
CLI::Validator finite_number();        ///< any finite number
CLI::Validator number_in(double lo, double hi);      ///< finite, lo <= x <= hi
CLI::Validator fraction();                           ///< 0 < x <= 1
CLI::Validator integer_at_least(long long lo);      ///< an integer >= lo
CLI::Validator integer_in(long long lo, long long hi);  ///< an integer in [lo, hi]
CLI::Validator one_of(std::vector<std::string> names);  ///< one of these words
/// An options field's bounds as its schema declares them (config::fields_of), in the schema's words: "found '3',
/// expected an integer in [4, 2000]" (an integer field), "found '-1', expected a number > 0".
CLI::Validator schema_check(const config::FieldInfo& field);
/// schema_check of T's field at the dotted `path` (vsing::Error when T has none: a programming error).
template <class T>
CLI::Validator schema_check(const std::string& path) {
  const auto f = config::find_field<T>(path);
  if (!f) throw Error("no option '" + path + "' in the schema");
  return schema_check(*f);
}

/// A default for --help: the shortest text that reads back as `v` ("1e-3", "0.5").
std::string default_text(double v);

/// The options of a parsed subcommand, given or defaulted, as JSON (saved in each output's manifest).
nlohmann::json options_json(const CLI::App& sub);

/// MPI: a command runs as MPI ranks when an MPI launcher started it (mpirun/mpiexec/srun) or --mpi is
/// given; --mpi on a build without MPI, or a launch of several ranks of such a build, is refused.
/// Returns true for MPI mode (the build has MPI).
bool use_mpi(bool mpi_flag);

/// `--shard i/N` of sweep and validate: shard i (0-based) of N, both written as decimal digits only;
/// anything else is an InputError naming --shard.
struct Shard {
  int index = 0, count = 1;
};
Shard parse_shard(const std::string& text);

/// Paths of an output directory's own temporaries left by a killed run: removed before writing (not under
/// MPI, whose ranks may run on other machines).
void clean_stale_temporaries(const std::filesystem::path& dir);

/// One writer per output directory, and nothing of an earlier run left looking current: takes DIR's
/// OutputLock (creating DIR), then removes the previous manifest of `command` and the outputs it listed
/// (retire_previous_outputs). Call after every check and before the first write into DIR; keep the result
/// alive until the command is done.
std::unique_ptr<OutputLock> claim_output_dir(const std::filesystem::path& dir, const std::string& command);

/// Runs a library's check() on options filled from flags and re-throws its InputError under the flag's
/// name: field "h_max" becomes "--h-max" (the flags are the scenario keys with '-' for '_').
void validate_flags(const std::function<void()>& validate);

}  // namespace vsing::app
