// Command and stage registries.
#include "command.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "vsing/runtime/thread_count.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_error.h"
#include "vsing/runtime/mpi_world.h"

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

RunStageRegistrar::RunStageRegistrar(int order, std::string name, std::function<void(RunContext&)> run,
                                     RunStageCheck check) {
  stages().push_back({order, std::move(name), std::move(run), std::move(check)});
}

std::vector<RunStage> run_stages() {
  auto s = stages();
  std::stable_sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  return s;
}

void add_threads_option(CLI::App* sub, int& threads, bool serial) {
  // Beyond the machine's hardware threads the count is clamped with a note (oneTBB crashed on 65537).
  sub->add_option_function<long>(
         "--threads", [&threads](long n) { threads = clamp_threads(n, &std::cerr); },
         serial ? "worker threads (accepted for a uniform command line: this command runs on one thread)"
                : "worker threads (0: all cores; the results do not depend on it)")
      ->check(integer_at_least(0))
      ->default_str("0");
}

void reject_option(CLI::App* sub, const std::string& old_name, const std::string& use_instead, bool takes_value) {
  auto fail = [old_name, use_instead] {
    throw InputError("command line", 0, old_name, "renamed, expected " + use_instead);
  };
  CLI::Option* o = takes_value ? sub->add_option(old_name, [fail](const CLI::results_t&) { fail(); return true; })
                               : sub->add_flag_callback(old_name, fail);
  o->group("");  // hidden from --help
}

void add_no_figures_flag(CLI::App* sub, bool& no_figures, const std::string& what) {
  sub->add_flag("--no-figures", no_figures, what);
  for (const char* old : {"--no-pictures", "--no-plots", "--no-plot"}) reject_option(sub, old, "--no-figures", false);
}

namespace {

// The text of a number option as a finite double (nullopt when it is not one).
std::optional<double> as_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> as_integer(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return v;
}

std::string num_text(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

CLI::Validator number_check(std::function<bool(double)> ok, const std::string& expected, const std::string& desc) {
  return CLI::Validator(
      [ok, expected](std::string& s) -> std::string {
        const auto v = as_number(s);
        if (v && ok(*v)) return "";
        return "found '" + s + "', expected " + expected;
      },
      desc);
}

CLI::Validator integer_check(long long lo, long long hi, const std::string& expected, const std::string& desc) {
  return CLI::Validator(
      [lo, hi, expected](std::string& s) -> std::string {
        const auto v = as_integer(s);
        if (v && *v >= lo && *v <= hi) return "";
        return "found '" + s + "', expected " + expected;
      },
      desc);
}

}  // namespace

CLI::Validator positive_number() { return number_check([](double v) { return v > 0; }, "a number > 0", "NUMBER > 0"); }
CLI::Validator non_negative_number() {
  return number_check([](double v) { return v >= 0; }, "a number >= 0", "NUMBER >= 0");
}
CLI::Validator finite_number() { return number_check([](double) { return true; }, "a finite number", "NUMBER"); }
CLI::Validator number_in(double lo, double hi) {
  const std::string r = "[" + num_text(lo) + ", " + num_text(hi) + "]";
  return number_check([lo, hi](double v) { return v >= lo && v <= hi; }, "a number in " + r, "NUMBER in " + r);
}
CLI::Validator fraction() {
  return number_check([](double v) { return v > 0 && v <= 1; }, "a number in (0, 1]", "NUMBER in (0, 1]");
}
CLI::Validator integer_at_least(long long lo) {
  return integer_check(lo, std::numeric_limits<long long>::max(), "an integer >= " + std::to_string(lo),
                       "INTEGER >= " + std::to_string(lo));
}
CLI::Validator integer_in(long long lo, long long hi) {
  const std::string r = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return integer_check(lo, hi, "an integer in " + r, "INTEGER in " + r);
}

CLI::Validator schema_check(const config::FieldInfo& field) {
  const bool integer = field.kind == config::FieldKind::Integer;
  const config::Bounds b = field.bounds;
  const std::string range = field.allowed.empty() ? "" : " " + field.allowed;
  const std::string expected = field.allowed.empty() && !integer ? "a finite number" : (integer ? "an integer" : "a number") + range;
  const std::string desc = (integer ? "INTEGER" : "NUMBER") + range;
  if (!integer) return number_check([b](double v) { return b.contains(v); }, expected, desc);
  return CLI::Validator(
      [b, expected](std::string& s) -> std::string {
        const auto v = as_integer(s);
        if (v && b.contains(static_cast<double>(*v))) return "";
        return "found '" + s + "', expected " + expected;
      },
      desc);
}

CLI::Validator one_of(std::vector<std::string> names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return CLI::Validator(
      [names, list](std::string& s) -> std::string {
        if (std::find(names.begin(), names.end(), s) != names.end()) return "";
        return "found '" + s + "', expected one of " + list;
      },
      "{" + list + "}");
}

std::string default_text(double v) {
  for (int prec = 1; prec <= 17; ++prec) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    if (std::strtod(b, nullptr) == v) return b;
  }
  return std::to_string(v);
}

nlohmann::json options_json(const CLI::App& sub) {
  nlohmann::json j = nlohmann::json::object();
  for (const CLI::Option* o : sub.get_options()) {
    const std::string name = o->get_name();  // the long name, or the positional's
    if (name == "--help" || o->get_group().empty()) continue;
    const std::string key = name.substr(name.find_first_not_of('-'));
    if (o->count() > 0) {
      const auto& r = o->results();
      if (r.size() == 1 && o->get_expected_max() <= 1) j[key] = r.front();
      else j[key] = r;
    } else if (o->get_expected_max() == 0) {
      j[key] = "false";  // a flag not given
    } else {
      j[key] = o->get_default_str();
    }
  }
  return j;
}

Shard parse_shard(const std::string& text) {
  const auto bad = [&] { return InputError("command line", 0, "--shard", "found '" + text + "', expected i/N with 0 <= i < N"); };
  const auto slash = text.find('/');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 9 && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1))) throw bad();
  Shard s{std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
  if (s.count < 1 || s.index >= s.count) throw bad();
  return s;
}

bool use_mpi(bool mpi_flag) {
  int ranks = 0;
  bool launched = false;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (const char* e = std::getenv(v)) {
      launched = true;
      if (std::string(v) != "PMIX_RANK") ranks = std::max(ranks, std::atoi(e));
    }
  const bool available = MpiWorld::available();
  if (available) return mpi_flag || launched;
  if (mpi_flag) throw InputError("command line", 0, "--mpi", "this vsing was built without MPI, expected a build configured with -DVSING_WITH_MPI=ON");
  if (launched && ranks != 1)
    throw InputError("command line", 0, "mpirun", "this vsing was built without MPI and would run every rank as the whole job, "
                                                  "expected a single process or a build configured with -DVSING_WITH_MPI=ON");
  return false;
}

void clean_stale_temporaries(const std::filesystem::path& dir) {
  if (std::filesystem::is_directory(dir)) remove_stale_temporaries(dir);
}

std::unique_ptr<OutputLock> claim_output_dir(const std::filesystem::path& dir, const std::string& command) {
  ensure_writable_dir(dir);
  auto lock = std::make_unique<OutputLock>(dir);
  retire_previous_outputs(dir, command);
  return lock;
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
