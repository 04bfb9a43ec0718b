// The shared command-line vocabulary, checked on every command's --help: `vsing <command> [SCENARIO]
// [options]`, -o for every command that writes, --threads where work runs, one --no-figures, defaults
// shown, and only files that exist referred to.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace fs = std::filesystem;
using vsing::test::run_vsing;

namespace {

// The subcommands listed by `vsing --help` (CLI11: a "Subcommands:" block, one "  name  description" a line).
std::vector<std::string> commands() {
  const auto r = run_vsing("--help");
  std::vector<std::string> c;
  const auto at = r.out.find("Subcommands:");
  if (at == std::string::npos) return c;
  std::istringstream in(r.out.substr(at));
  std::string line;
  std::getline(in, line);
  const std::regex row(R"(^  ([a-z][a-z0-9-]*)\s)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, row)) c.push_back(m[1]);
  }
  return c;
}

bool has(const std::string& help, const std::string& flag) {
  return std::regex_search(help, std::regex("(^|[ ,])" + flag + "([ ,=]|$)", std::regex::multiline));
}

}  // namespace

TEST(CliSurface, EveryCommandsHelpHasTheSharedFlags) {
  const auto cmds = commands();
  const std::set<std::string> expected = {"run", "eval", "sweep", "compare", "merge", "cylinder",
                                          "servo", "temporal", "temporal-trajectory", "validate", "report",
                                          "singular-set", "schema", "p3p"};
  ASSERT_EQ(std::set<std::string>(cmds.begin(), cmds.end()), expected);
  // Which commands write a directory, write one file, draw figures, take a scenario first.
  const std::set<std::string> writes_dir = {"run", "sweep", "merge", "cylinder", "servo", "temporal", "validate",
                                            "singular-set"};
  const std::set<std::string> writes_file = {"eval", "temporal-trajectory", "p3p"};
  const std::set<std::string> figures = {"run", "sweep", "merge", "cylinder", "servo", "temporal", "validate"};
  const std::set<std::string> scenario_first = {"run", "sweep", "servo", "temporal", "temporal-trajectory", "validate",
                                                "singular-set"};
  const std::set<std::string> no_threads = {"compare", "temporal-trajectory", "report", "schema", "p3p"};
  for (const auto& c : cmds) {
    SCOPED_TRACE(c);
    const auto r = run_vsing(c + " --help");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string& h = r.out;
    if (writes_dir.count(c)) {
      EXPECT_TRUE(has(h, "-o")) << h;
      EXPECT_NE(h.find("output DIRECTORY"), std::string::npos) << h;
    }
    if (writes_file.count(c)) {
      EXPECT_NE(h.find("FILE (a file, not a directory)"), std::string::npos) << h;
    }
    EXPECT_EQ(has(h, "--no-figures"), figures.count(c) > 0) << h;
    EXPECT_EQ(has(h, "--threads"), no_threads.count(c) == 0) << h;
    for (const char* old : {"--no-pictures", "--no-plots", "--no-plot", "--scenario"}) EXPECT_FALSE(has(h, old)) << old;
    if (scenario_first.count(c)) {
      // The first positional is the scenario: "Positionals:\n  scenario TEXT ...".
      EXPECT_NE(h.find("Positionals:\n  scenario"), std::string::npos) << h;
    }
    EXPECT_EQ(has(h, "--mpi"), c == "sweep" || c == "validate") << h;
    // Every file the help refers to exists in the source tree.
    const std::regex file(R"(([A-Za-z0-9_./-]+\.(md|yaml|py)))");
    for (auto it = std::sregex_iterator(h.begin(), h.end(), file); it != std::sregex_iterator(); ++it) {
      const fs::path p = fs::path(VSING_TEST_DATA_DIR).parent_path() / (*it)[1].str();
      EXPECT_TRUE(fs::exists(p)) << (*it)[1].str() << " named in `vsing " << c << " --help` does not exist";
    }
  }
}

// Defaults come from the code: --help prints them ("[default: value]" after the description).
TEST(CliSurface, HelpShowsTheDefaults) {
  const std::string eval = run_vsing("eval --help").out;
  EXPECT_NE(eval.find("image noise σx = σy in normalized units [default: 1]"), std::string::npos) << eval;
  const std::string sweep = run_vsing("sweep --help").out;
  EXPECT_NE(sweep.find("[default: 16384]"), std::string::npos) << sweep;  // map::MapSpec::chunk_size
  EXPECT_NE(sweep.find("[default: 0.001]"), std::string::npos) << sweep;  // map::MapSpec::singular_threshold
  EXPECT_EQ(sweep.find("=[]"), std::string::npos) << sweep;
  const std::string cyl = run_vsing("cylinder --help").out;
  EXPECT_NE(cyl.find("[default: 48]"), std::string::npos) << cyl;  // reconstruct::AutoBoxOptions::cells
  EXPECT_NE(run_vsing("compare --help").out.find("relative tolerance [default: 1e-09]"), std::string::npos);
}
