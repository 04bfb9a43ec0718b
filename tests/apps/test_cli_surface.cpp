// The shared command-line vocabulary, checked on every command's --help: `vsing <command> [SCENARIO]
// [options]`, -o for every command that writes, --threads where work runs, one --no-figures, defaults
// shown, and only files that exist referred to.
#include <gtest/gtest.h>

#include <fstream>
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
                                          "singular-set", "schema", "scenarios", "p3p"};
  ASSERT_EQ(std::set<std::string>(cmds.begin(), cmds.end()), expected);
  // Which commands write a directory, write one file, draw figures, take a scenario first.
  const std::set<std::string> writes_dir = {"run", "sweep", "merge", "cylinder", "servo", "temporal", "validate",
                                            "singular-set"};
  const std::set<std::string> writes_file = {"eval", "temporal-trajectory", "p3p"};
  const std::set<std::string> figures = {"run", "sweep", "merge", "cylinder", "servo", "temporal", "validate"};
  const std::set<std::string> scenario_first = {"run", "sweep", "servo", "temporal", "temporal-trajectory", "validate",
                                                "singular-set"};
  const std::set<std::string> no_threads = {"compare", "temporal-trajectory", "report", "schema", "scenarios", "p3p"};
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

// Bundled scenarios by name: `vsing scenarios` lists every file of the data directory's scenarios/ with the
// description its YAML gives (read here with a regex, not with vsing's parser), `--path` names the directory,
// a bare name runs the bundled file from any working directory, and an unknown name is refused with the list
// before anything is written.
TEST(CliSurface, BundledScenariosByName) {
  const fs::path dir = fs::path(VSING_TEST_DATA_DIR) / "scenarios";
  const auto list = run_vsing("scenarios");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find(dir.string()), std::string::npos) << list.out;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    std::ifstream in(e.path());
    std::string line, description;
    const std::regex key(R"(^description:\s*(.*\S)\s*$)");
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_match(line, m, key)) description = m[1];
    SCOPED_TRACE(e.path().string());
    ASSERT_FALSE(description.empty());
    EXPECT_TRUE(std::regex_search(list.out, std::regex("\n  " + e.path().stem().string() + " +" +
                                                        std::regex_replace(description, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + "\n")))
        << list.out;
  }
  EXPECT_GE(files, 7);
  const auto path = run_vsing("scenarios --path");
  ASSERT_EQ(path.exit_code, 0) << path.err;
  EXPECT_TRUE(fs::equivalent(path.out.substr(0, path.out.find('\n')), dir)) << path.out;

  // By name from an empty working directory: the bundled file, recorded as such in the manifest.
  vsing::test::TempDir t;
  const auto ss = vsing::test::run_shell("cd '" + t.path.string() + "' && '" + VSING_BINARY + "' singular-set four_points -o out");
  ASSERT_EQ(ss.exit_code, 0) << ss.err;
  const std::string sj = vsing::test::slurp(t / "out" / "singular_set.json");
  EXPECT_NE(sj.find("\"certified\": true"), std::string::npos) << sj.substr(0, 400);
  const auto sv = vsing::test::run_shell("cd '" + t.path.string() + "' && '" + VSING_BINARY +
                                         "' servo four_points --no-figures --no-variants --no-clouds -o servo");
  ASSERT_EQ(sv.exit_code, 0) << sv.err;
  const std::string manifest = vsing::test::slurp(t / "servo" / "manifest.json");
  EXPECT_NE(manifest.find("four_points.yaml"), std::string::npos) << manifest.substr(0, 600);

  // An unknown name: one error line listing the bundled names, exit 1, no output directory.
  const auto bad = vsing::test::run_shell("cd '" + t.path.string() + "' && '" + VSING_BINARY + "' run paper_sevro -o bad");
  EXPECT_EQ(bad.exit_code, 1) << bad.err;
  EXPECT_NE(bad.err.find("'SCENARIO': no file 'paper_sevro' and no bundled scenario of that name in "), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("default, four_points, frontier_wF, ijcv2021_scene1, ijcv2021_scene2, paper_claim, paper_servo"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(t / "bad"));
  // A path is a path: a missing file is named as such, not looked up among the bundled scenarios.
  const auto missing = vsing::test::run_shell("cd '" + t.path.string() + "' && '" + VSING_BINARY + "' run paper_servo.yaml -o bad");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("paper_servo.yaml: no such file"), std::string::npos) << missing.err;
}
