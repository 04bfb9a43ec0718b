// End-to-end tests of what vsing touches (issue 22, round 3): only regular files it may replace, never
// through a link (outputs, the lock, its own subdirectories, report.html); only its own stale temporaries;
// only regular input files (a FIFO never blocks `vsing report`); no stale output presented as current;
// shard chunks checked before a merge trusts them; no success for nothing. Each case asserts the exit code,
// the one-line message and the files before and after.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace fs = std::filesystem;
using vsing::test::run_shell;
using vsing::test::run_vsing;
using vsing::test::slurp;
using vsing::test::TempDir;
using vsing::test::write_text;

namespace {

const std::string kPts = "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Every entry under `root` (links not followed): its type, a link's target, a regular file's bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    struct stat st {};
    ::lstat(it->path().c_str(), &st);
    std::string v = S_ISREG(st.st_mode) ? "file:" + slurp(it->path()) : S_ISDIR(st.st_mode) ? "dir"
                    : S_ISLNK(st.st_mode) ? "link:" + fs::read_symlink(it->path()).string() : S_ISFIFO(st.st_mode) ? "fifo" : "other";
    s[fs::relative(it->path(), root).string()] = v;
    if (S_ISLNK(st.st_mode)) it.disable_recursion_pending();
  }
  return s;
}

// Exit 1 and exactly one line "vsing: error: ..." containing `part` (no traceback, no second line).
void expect_one_error_line(const vsing::test::CommandResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("vsing: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
}

struct Scene {
  TempDir d;
  Scene() { write_text(d / "P.csv", kPts); }
  // A 9 x 9 horizontal slice in chunks of 20 samples (5 chunks).
  std::string sweep(const fs::path& out, const std::string& extra = "") const {
    return "sweep --points " + q(d / "P.csv") + " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --resolution 9 --chunk-size 20 --no-figures " +
           extra + " -o " + q(out);
  }
};

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

std::vector<std::string> manifest_paths(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : read_json(dir / "manifest.json").at("outputs")) v.push_back(e.at("path"));
  return v;
}

// The tiny campaign of test_cli_safety (2 starts, one controller), with or without its pose check.
const std::string kCampaign =
    "name: tiny\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "validate:\n  seed: 2\n  count: 2\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  duration: 0.2\n  block_size: 1\n  cloud_stride: 25\n"
    "  bootstrap: 10\n  pose_check: {runs: 1, samples: 10, stride: 50}\n"
    "  controllers:\n    - {name: classical, controller: {kind: classical}}\n";

}  // namespace

// D1: a link at one of sweep's outputs inside -o (slice.csv -> a file elsewhere) is refused before anything
// is removed or written: the link, its target and the directory stay as they were (before: the link was
// replaced by a regular file, exit 0).
TEST(CliOwnership, ALinkAtAnOutputInsideTheDirectoryIsRefusedBeforeAnyWrite) {
  Scene s;
  fs::create_directories(s.d / "out");
  write_text(s.d / "elsewhere.csv", "precious\n");
  fs::create_symlink(s.d / "elsewhere.csv", s.d / "out" / "slice.csv");
  const auto before = snapshot(s.d.path);
  expect_one_error_line(run_vsing(s.sweep(s.d / "out")), "slice.csv: the output path is a symbolic link");
  EXPECT_EQ(snapshot(s.d.path), before);
  // The same for a heat map's name (removed as stale before the map is drawn) and for merge.
  fs::remove(s.d / "out" / "slice.csv");
  fs::create_symlink(s.d / "elsewhere.csv", s.d / "out" / "slice.heat_log10_sigma_min.png");
  const auto before2 = snapshot(s.d.path);
  expect_one_error_line(run_vsing(s.sweep(s.d / "out")), "slice.heat_log10_sigma_min.png: the output path is a symbolic link");
  EXPECT_EQ(snapshot(s.d.path), before2);
}

// D1 for `vsing report`: a link at report.html is refused (before: replaced by the page), and the page
// is not written through it.
TEST(CliOwnership, ReportRefusesALinkAtReportHtml) {
  Scene s;
  ASSERT_EQ(run_vsing(s.sweep(s.d / "out")).exit_code, 0);
  write_text(s.d / "elsewhere.html", "precious\n");
  fs::create_symlink(s.d / "elsewhere.html", s.d / "out" / "report.html");
  const auto before = snapshot(s.d.path);
  expect_one_error_line(run_vsing("report " + q(s.d / "out")), "report.html: the output path is a symbolic link");
  EXPECT_EQ(snapshot(s.d.path), before);
}

// D2: the lock file is opened with O_NOFOLLOW: a dangling link at .vsing.lock neither creates its target
// nor is taken for the lock (before: the target was created wherever the link pointed).
TEST(CliOwnership, ALinkAtTheLockFileIsRefusedAndItsTargetNotCreated) {
  Scene s;
  fs::create_directories(s.d / "out");
  fs::create_symlink(s.d / "created-by-vsing", s.d / "out" / ".vsing.lock");
  expect_one_error_line(run_vsing(s.sweep(s.d / "out")), ".vsing.lock': the lock file is a symbolic link");
  EXPECT_FALSE(fs::exists(fs::symlink_status(s.d / "created-by-vsing")));
  EXPECT_EQ(snapshot(s.d / "out").size(), 1u);  // the link alone
}

// D3: the stale-temporary cleanup removes only temporaries vsing named (".vsing-tmp-<name>-<pid>-<nonce>"
// of a dead process): a user's "thesis.tex.tmp-4242" stays (before: deleted, 4242 being no live pid).
// "-o /" is refused.
TEST(CliOwnership, OnlyItsOwnStaleTemporariesAreRemovedAndRootIsRefused) {
  Scene s;
  fs::create_directories(s.d / "out");
  write_text(s.d / "out" / "thesis.tex.tmp-4242", "chapter 1\n");
  write_text(s.d / "out" / "slice.csv.tmp-99999999", "old pattern\n");
  const std::string ours = ".vsing-tmp-slice.csv-99999999-0123456789abcdef";  // pid 99999999 > pid_max: dead
  write_text(s.d / "out" / ours, "x");
  const auto r = run_vsing(s.sweep(s.d / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(s.d / "out" / "thesis.tex.tmp-4242"), "chapter 1\n");
  EXPECT_TRUE(fs::exists(s.d / "out" / "slice.csv.tmp-99999999"));
  EXPECT_FALSE(fs::exists(s.d / "out" / ours));
  for (const auto& e : fs::directory_iterator(s.d / "out"))
    EXPECT_EQ(e.path().filename().string().rfind(".vsing-tmp-", 0), std::string::npos) << "left behind: " << e.path();
  // The root directory as the output directory of report (the command that reads a directory first).
  expect_one_error_line(run_vsing("report /"), "the output directory is the root directory '/'");
}

// D4: <map>.parts as a link to another directory is refused: no chunk is written into (and left in) it
// (before: 5 chunk files appeared in OTHER and stayed).
TEST(CliOwnership, ALinkedPartsDirectoryIsRefused) {
  Scene s;
  fs::create_directories(s.d / "out");
  fs::create_directories(s.d / "other");
  fs::create_directory_symlink(s.d / "other", s.d / "out" / "slice.parts");
  const auto before = snapshot(s.d.path);
  expect_one_error_line(run_vsing(s.sweep(s.d / "out")), "slice.parts: is a symbolic link");
  EXPECT_EQ(snapshot(s.d.path), before);
  EXPECT_TRUE(fs::is_empty(s.d / "other"));
}

// W4: merge checks every chunk against the spec and its checksum. A flipped byte in a chunk (before: NaN in
// the merged map, exit 0) and "valid": 99999 in a chunk's stats (before: 101580 valid of 81 samples) are
// refused naming the file; nothing is written into -o.
TEST(CliOwnership, MergeRefusesDamagedOrInconsistentChunks) {
  Scene s;
  for (int k = 0; k < 2; ++k) {
    const auto r = run_vsing(s.sweep(s.d / ("s" + std::to_string(k)), "--shard " + std::to_string(k) + "/2"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto merge = "merge " + q(s.d / "s0") + " " + q(s.d / "s1") + " --no-figures -o " + q(s.d / "m");
  {  // the untouched shards merge: 81 samples, the count of the 9 x 9 grid
    const auto r = run_vsing(merge);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_json(s.d / "m" / "slice.summary.json").at("samples"), 81);
    EXPECT_LE(read_json(s.d / "m" / "slice.summary.json").at("valid").get<int>(), 81);
    fs::remove_all(s.d / "m");
  }
  const fs::path bin = s.d / "s0" / "slice.parts" / "chunk-00000000.bin";
  std::string bytes = slurp(bin);
  const std::string good = bytes;
  bytes[17] ^= 0x40;  // one bit of sample 1's record
  write_text(bin, bytes);
  expect_one_error_line(run_vsing(merge), "chunk-00000000.bin' does not match its checksum");
  EXPECT_FALSE(fs::exists(s.d / "m" / "slice.csv"));
  write_text(bin, good);
  const fs::path stats = s.d / "s1" / "slice.parts" / "chunk-00000004.stats.json";
  const std::string stats_text = slurp(stats);
  nlohmann::json j = read_json(stats);
  j["valid"] = 99999;
  write_text(stats, j.dump());
  expect_one_error_line(run_vsing(merge), "'valid' is 99999, expected at most the chunk's 1 samples");
  EXPECT_FALSE(fs::exists(s.d / "m" / "slice.csv"));
  // A chunk one record short (a truncated copy) is refused with both sizes.
  write_text(stats, stats_text);
  write_text(bin, good.substr(0, good.size() - 4));
  expect_one_error_line(run_vsing(merge), "chunk-00000000.bin' has " + std::to_string(good.size() - 4) + " bytes, expected " +
                                              std::to_string(good.size()));
}

// W5: an unfinished sweep (exit 2) into a directory of a finished one leaves no manifest listing the files
// it removed (before: manifest.json still listed slice.csv, deleted).
TEST(CliOwnership, AnUnfinishedSweepLeavesNoManifestOfDeletedFiles) {
  Scene s;
  ASSERT_EQ(run_vsing(s.sweep(s.d / "out")).exit_code, 0);
  ASSERT_TRUE(fs::exists(s.d / "out" / "manifest.json"));
  const auto stop = run_vsing(s.sweep(s.d / "out", "--max-chunks 1"));
  ASSERT_EQ(stop.exit_code, 2) << stop.err;
  EXPECT_FALSE(fs::exists(s.d / "out" / "slice.csv"));
  EXPECT_FALSE(fs::exists(s.d / "out" / "manifest.json")) << "a manifest lists files the unfinished run removed";
  const auto done = run_vsing(s.sweep(s.d / "out"));
  ASSERT_EQ(done.exit_code, 0) << done.err;
  for (const auto& p : manifest_paths(s.d / "out")) EXPECT_TRUE(fs::exists(s.d / "out" / p)) << p;
}

// W5: validate --no-pose-check into an earlier run's directory removes the pose_check.* that run wrote
// (before: kept, and `vsing report` plotted them as this run's).
TEST(CliOwnership, OutputsTheRunDidNotWriteAreRemoved) {
  Scene s;
  write_text(s.d / "v.yaml", kCampaign);
  const auto with = run_vsing("validate " + q(s.d / "v.yaml") + " --no-figures -o " + q(s.d / "v"));
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_TRUE(fs::exists(s.d / "v" / "pose_check.csv"));
  write_text(s.d / "v" / "notes.txt", "mine\n");  // not vsing's: stays
  const auto without = run_vsing("validate " + q(s.d / "v.yaml") + " --no-figures --no-pose-check -o " + q(s.d / "v"));
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_FALSE(fs::exists(s.d / "v" / "pose_check.csv"));
  EXPECT_FALSE(fs::exists(s.d / "v" / "pose_check.json"));
  EXPECT_EQ(slurp(s.d / "v" / "notes.txt"), "mine\n");
  for (const auto& p : manifest_paths(s.d / "v")) {
    EXPECT_TRUE(fs::exists(s.d / "v" / p)) << p;
    EXPECT_EQ(p.find("pose_check"), std::string::npos) << p;
  }
}

// Another command's results in the directory are not its stale outputs: `cylinder --samples DIR -o DIR`
// after a sweep into DIR reads the map and leaves it (the sweep's files stay, only the manifest is the
// cylinder's).
TEST(CliOwnership, AnotherCommandsOutputsStay) {
  Scene s;
  const auto sw = run_vsing("sweep --points " + q(s.d / "P.csv") + " --box --extent=-0.3,0.3,-0.3,0.3,0.2,0.6 --resolution 11 "
                            "--no-figures --name box -o " + q(s.d / "out"));
  ASSERT_EQ(sw.exit_code, 0) << sw.err;
  const std::string map = slurp(s.d / "out" / "box.csv");
  const auto cy = run_vsing("cylinder --points " + q(s.d / "P.csv") + " --samples " + q(s.d / "out") + " --no-figures -o " + q(s.d / "out"));
  ASSERT_EQ(cy.exit_code, 0) << cy.err;
  EXPECT_EQ(slurp(s.d / "out" / "box.csv"), map);
  EXPECT_TRUE(fs::exists(s.d / "out" / "box.pcd"));
  EXPECT_EQ(read_json(s.d / "out" / "manifest.json").at("command"), "cylinder");
}

// W5: `vsing run` takes the output directory's lock: a second writer into the same -o is refused (before:
// two runs mixed their outputs). The first writer is a process holding the flock on .vsing.lock.
TEST(CliOwnership, RunTakesTheOutputLock) {
  Scene s;
  write_text(s.d / "r.yaml", "name: tiny\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
                             "eval:\n  poses:\n    - {name: a, centre: [0, 0, 0.5], look_at: centroid}\n");
  fs::create_directories(s.d / "out");
  const std::string holder = "/usr/bin/python3 -c \"import fcntl,subprocess,sys; f=open(sys.argv[1],'a'); fcntl.flock(f, fcntl.LOCK_EX); "
                             "sys.exit(subprocess.call(sys.argv[2:]))\" " + q(s.d / "out" / ".vsing.lock") + " '" + VSING_BINARY + "' ";
  // singular-set took no lock before issue 33 (two runs into one directory interleaved).
  write_text(s.d / "p4.csv", "X,Y,Z\n0,0,0\n1,0,0\n0.6,0.4,0\n0.3,0.9,0.3\n");
  for (const std::string cmd : {"run " + q(s.d / "r.yaml") + " --only eval --no-figures -o " + q(s.d / "out"),
                                "validate " + q(s.d / "v.yaml") + " --no-figures -o " + q(s.d / "out"),
                                "singular-set --points " + q(s.d / "p4.csv") + " -o " + q(s.d / "out"),
                                std::string("singular-set --random 3 -o ") + q(s.d / "out")}) {
    write_text(s.d / "v.yaml", kCampaign);
    const auto r = run_shell(holder + cmd);
    expect_one_error_line(r, "another vsing run is writing into this directory");
  }
  EXPECT_EQ(snapshot(s.d / "out").size(), 1u);  // the lock file alone
}

// W8: requests for nothing are refused, not reported as success.
TEST(CliOwnership, RequestsForNothingAreRefused) {
  Scene s;
  expect_one_error_line(run_vsing(s.sweep(s.d / "out", "--formats ''")), "--formats': found '', expected at least one of pcd, ply, csv");
  expect_one_error_line(run_vsing(s.sweep(s.d / "out", "--formats pcd,,csv")), "with an empty item");
  expect_one_error_line(run_vsing(s.sweep(s.d / "out", "--max-chunks 0")), "--max-chunks: found '0', expected an integer >= 1");
  expect_one_error_line(run_vsing("merge " + q(s.d.path) + " --formats '' -o " + q(s.d / "m")), "expected at least one of pcd, ply, csv");
  EXPECT_FALSE(fs::exists(s.d / "out"));
  EXPECT_FALSE(fs::exists(s.d / "m"));
}

// H1: every file `vsing report` reads (C++ and report_html.py) must be a regular file: a FIFO at any of
// them is refused at once (before: blocked for ever). `timeout 60` turns a hang into exit 124.
TEST(CliOwnership, ReportRefusesAFifoAtEveryInput) {
  Scene s;
  ASSERT_EQ(run_vsing(s.sweep(s.d / "out")).exit_code, 0);
  write_text(s.d / "v.yaml", kCampaign);
  ASSERT_EQ(run_vsing("validate " + q(s.d / "v.yaml") + " --no-figures -o " + q(s.d / "out" / "v")).exit_code, 0);
  write_text(s.d / "out" / "summary.json", "{\"scenario\": \"tiny\"}\n");  // makes it a run directory
  for (const std::string f : {"manifest.json", "summary.json", "slice.summary.json", "slice.pcd", "v/runs.csv", "v/campaign.json",
                              "v/pose_check.csv"}) {
    SCOPED_TRACE(f);
    const fs::path p = s.d / "out" / f;
    const std::string keep = slurp(p);
    fs::remove(p);
    ASSERT_EQ(::mkfifo(p.c_str(), 0644), 0);
    const auto r = run_shell("timeout 60 '" + std::string(VSING_BINARY) + "' report " + q(s.d / "out"));
    EXPECT_NE(r.exit_code, 124) << "vsing report blocked on the FIFO " << f;
    expect_one_error_line(r, f.substr(f.find('/') + 1) + ": is a FIFO (named pipe), expected a regular file");
    fs::remove(p);
    write_text(p, keep);
  }
}

// I2 and the report's messages: a manifest whose "outputs" is a string (before: a JSON type error, exit 3)
// and a tampered steps / runs file (before: a Python traceback, then the error) are one line naming the file.
TEST(CliOwnership, ReportNamesTheTamperedFileInOneLine) {
  Scene s;
  ASSERT_EQ(run_vsing(s.sweep(s.d / "out")).exit_code, 0);
  const std::string manifest = slurp(s.d / "out" / "manifest.json");
  write_text(s.d / "out" / "manifest.json", "{\"command\": \"sweep\", \"outputs\": \"x\"}\n");
  expect_one_error_line(run_vsing("report " + q(s.d / "out")), "manifest.json: 'outputs': found a string, expected a list of {path, kind, description}");
  write_text(s.d / "out" / "manifest.json", "{\"outputs\": [{\"path\": \"../../etc/passwd\"}]}\n");
  expect_one_error_line(run_vsing("report " + q(s.d / "out")), "'outputs[0].path': found '../../etc/passwd', expected a relative path inside the directory");
  write_text(s.d / "out" / "manifest.json", manifest);
  write_text(s.d / "out" / "summary.json", "{\"servo\": {\"eq7\": 3}}\n");
  expect_one_error_line(run_vsing("report " + q(s.d / "out")), "summary.json: a member has an unexpected type");
  fs::remove(s.d / "out" / "summary.json");
  // A map summary whose grid is a number: report_html.py refuses it in one line naming the file.
  const std::string summary = slurp(s.d / "out" / "slice.summary.json");
  nlohmann::json sj = read_json(s.d / "out" / "slice.summary.json");
  sj["grid"] = 5;
  write_text(s.d / "out" / "slice.summary.json", sj.dump());
  expect_one_error_line(run_vsing("report " + q(s.d / "out")), "slice.summary.json: expected the map summary vsing writes");
  write_text(s.d / "out" / "slice.summary.json", summary);
  // A campaign's runs.csv without its columns: one line naming it (the KeyError of the missing 'cx').
  write_text(s.d / "v.yaml", kCampaign);
  ASSERT_EQ(run_vsing("validate " + q(s.d / "v.yaml") + " --no-figures -o " + q(s.d / "out" / "v")).exit_code, 0);
  write_text(s.d / "out" / "v" / "runs.csv", "run,controller,outcome\n0,classical,desired\n");
  expect_one_error_line(run_vsing("report " + q(s.d / "out")), "runs.csv: unexpected content (KeyError: 'cx')");
}

// A name over NAME_MAX (255 bytes) is an error naming the path and the limit (before: a raw
// "filesystem error: ... File name too long").
TEST(CliOwnership, OverlongNamesNameTheLimit) {
  Scene s;
  const std::string name(300, 'n');
  expect_one_error_line(run_vsing(s.sweep(s.d / name)), "expected at most 255 bytes per name (NAME_MAX)");
  expect_one_error_line(run_vsing(s.sweep(s.d / "out", "--name " + name)), "expected at most 255 bytes per name (NAME_MAX)");
  EXPECT_FALSE(fs::exists(s.d / "out" / "manifest.json"));
}

// `sweep -o D` with neither a scenario nor --points uses the bundled scenario, as docs/commands.md says of
// SCENARIO (before: "give a scenario YAML or --points P.csv"). --map picks one of its maps: 'horizontal'.
TEST(CliOwnership, SweepWithoutAScenarioUsesTheBundledOne) {
  TempDir d;
  const auto r = run_vsing("sweep --map horizontal --no-figures --formats csv -o " + q(d / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "out" / "horizontal.csv"));
  const auto m = read_json(d / "out" / "manifest.json");
  EXPECT_NE(m.at("scenario").get<std::string>().find("default.yaml"), std::string::npos) << m.dump();
}
