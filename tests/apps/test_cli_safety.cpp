// End-to-end tests of the output-safety rules and the exit-code contract (docs/commands.md): every request
// is validated before the first write, nothing but a regular file (or a new name) is replaced, an input is
// never overwritten, a refused rerun leaves the previous results alone, stale temporaries are cleaned up,
// and every failure exits 1 with one "vsing: error: ..." line. Each case asserts the exit code, the
// message and the exact set of files before and after.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <map>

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
const std::string kPoses = "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,0.5,0,1,0,0\n";
const std::string kTiny = "name: tiny\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Every entry under `root`: its type, and the bytes of a regular file (the exact state of a directory).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    struct stat st {};
    ::lstat(it->path().c_str(), &st);
    std::string v;
    if (S_ISREG(st.st_mode)) v = "file:" + slurp(it->path());
    else if (S_ISDIR(st.st_mode)) v = "dir";
    else if (S_ISLNK(st.st_mode)) v = "link:" + fs::read_symlink(it->path()).string();
    else if (S_ISFIFO(st.st_mode)) v = "fifo";
    else if (S_ISCHR(st.st_mode)) v = "chr:" + std::to_string(major(st.st_rdev)) + "," + std::to_string(minor(st.st_rdev));
    else v = "other";
    s[fs::relative(it->path(), root).string()] = v;
    if (S_ISLNK(st.st_mode)) it.disable_recursion_pending();
  }
  return s;
}

// One line on stderr: "vsing: error: ...".
void expect_one_error_line(const vsing::test::CommandResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("vsing: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("17976931348623157"), std::string::npos) << r.err;
}

struct Scene {
  TempDir d;
  Scene() {
    write_text(d / "P.csv", kPts);
    write_text(d / "Q.csv", kPoses);
  }
  std::string eval_to(const fs::path& out) const {
    return "eval --points " + q(d / "P.csv") + " --poses " + q(d / "Q.csv") + " -o " + q(out);
  }
};

}  // namespace

TEST(CliSafety, AFifoAtTheOutputPathIsRefusedAndLeftAlone) {
  Scene s;
  ASSERT_EQ(::mkfifo((s.d / "fifo").c_str(), 0644), 0);
  const auto before = snapshot(s.d.path);
  const auto r = run_vsing(s.eval_to(s.d / "fifo"));
  expect_one_error_line(r, "fifo: the output path is a FIFO, expected a regular file or a new name");
  EXPECT_EQ(snapshot(s.d.path), before);
}

// A character device with /dev/null's numbers, made in a temporary directory (never /dev itself).
TEST(CliSafety, ADeviceNodeAtTheOutputPathIsRefusedAndLeftAlone) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod of a character device needs root";
  Scene s;
  ASSERT_EQ(::mknod((s.d / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  const auto before = snapshot(s.d.path);
  ASSERT_EQ(before.at("null"), "chr:1,3");
  const auto r = run_vsing(s.eval_to(s.d / "null"));
  expect_one_error_line(r, "null: the output path is a character device, expected a regular file");
  EXPECT_EQ(snapshot(s.d.path), before);
  // The same for a file inside a command's output directory: temporal-trajectory's -o FILE.
  const auto r2 = run_vsing("temporal-trajectory --points " + q(s.d / "P.csv") + " -o " + q(s.d / "null"));
  expect_one_error_line(r2, "character device");
  EXPECT_EQ(snapshot(s.d.path), before);
}

TEST(CliSafety, ASymbolicLinkAtTheOutputPathIsRefused) {
  Scene s;
  write_text(s.d / "target.csv", "precious\n");
  fs::create_symlink(s.d / "target.csv", s.d / "link.csv");
  const auto before = snapshot(s.d.path);
  const auto r = run_vsing(s.eval_to(s.d / "link.csv"));
  expect_one_error_line(r, "link.csv: the output path is a symbolic link, expected a regular file or a new name");
  EXPECT_EQ(snapshot(s.d.path), before);
}

TEST(CliSafety, ADirectoryGivenAsTheOutputFileIsRefused) {
  Scene s;
  fs::create_directory(s.d / "dir.csv");
  const auto before = snapshot(s.d.path);
  expect_one_error_line(run_vsing(s.eval_to(s.d / "dir.csv")), "dir.csv: the output path is a directory, expected a regular file");
  EXPECT_EQ(snapshot(s.d.path), before);
}

TEST(CliSafety, AFileGivenAsTheOutputDirectoryIsRefused) {
  Scene s;
  write_text(s.d / "notadir", "x\n");
  const auto before = snapshot(s.d.path);
  const auto r = run_vsing("sweep --points " + q(s.d / "P.csv") + " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --resolution 5 --no-figures -o " +
                           q(s.d / "notadir"));
  expect_one_error_line(r, "notadir: the output directory exists as a regular file, expected a directory or a new name");
  EXPECT_EQ(snapshot(s.d.path), before);
}

TEST(CliSafety, AnOutputThatIsAnInputIsRefused) {
  Scene s;
  fs::create_directory(s.d / "sub");
  const auto before = snapshot(s.d.path);
  // The pose file itself, and the same file under another name (a hard link: same inode).
  expect_one_error_line(run_vsing(s.eval_to(s.d / "Q.csv")), "Q.csv: the output path is one of the command's inputs, expected a different file");
  expect_one_error_line(run_vsing(s.eval_to(s.d / "sub" / ".." / "P.csv")), "the output path is one of the command's inputs");
  EXPECT_EQ(snapshot(s.d.path), before);
  fs::create_hard_link(s.d / "P.csv", s.d / "hard.csv");
  const auto before2 = snapshot(s.d.path);
  expect_one_error_line(run_vsing(s.eval_to(s.d / "hard.csv")), "one of the command's inputs");
  expect_one_error_line(run_vsing("temporal-trajectory --points " + q(s.d / "P.csv") + " -o " + q(s.d / "P.csv")),
                        "P.csv: the output path is one of the command's inputs");
  EXPECT_EQ(snapshot(s.d.path), before2);
}

TEST(CliSafety, ATrajectoryInsideTheOutputDirectoryIsNotOverwritten) {
  Scene s;
  fs::create_directory(s.d / "out");
  ASSERT_EQ(run_vsing("temporal-trajectory --points " + q(s.d / "P.csv") + " --n 20 -o " + q(s.d / "out" / "trajectory.tum")).exit_code, 0);
  const auto before = snapshot(s.d.path);
  const auto r = run_vsing("temporal --points " + q(s.d / "P.csv") + " --trajectory " + q(s.d / "out" / "trajectory.tum") +
                           " --no-figures -o " + q(s.d / "out"));
  expect_one_error_line(r, "trajectory.tum: the output path is one of the command's inputs");
  EXPECT_EQ(snapshot(s.d.path), before);
}

// Options checked by the parser: exit 1, one line naming the option and a readable range, nothing written.
TEST(CliSafety, BadOptionsAreRefusedBeforeAnyWrite) {
  Scene s;
  write_text(s.d / "s.yaml", kTiny);
  const std::string sweep = "sweep --points " + q(s.d / "P.csv") + " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --resolution 5 -o " + q(s.d / "out") + " ";
  const std::string cyl = "cylinder --points " + q(s.d / "P.csv") + " -o " + q(s.d / "out") + " ";
  const std::string val = "validate " + q(s.d / "s.yaml") + " -o " + q(s.d / "out") + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run " + q(s.d / "s.yaml") + " --only nonsense -o " + q(s.d / "out"),
       "'--only': no stage named 'nonsense', expected some of eval, sweep, cylinder, servo, temporal, validate"},
      {val + "--count 0", "validate --count: found '0', expected an integer >= 1"},
      {val + "--count=-5", "validate --count: found '-5', expected an integer >= 1"},
      {val + "--count many", "validate --count: found 'many', expected an integer >= 1"},
      {sweep + "--chunk-size=-1", "sweep --chunk-size: found '-1', expected an integer in [1, 4194304]"},
      {sweep + "--max-chunks=-5", "sweep --max-chunks: found '-5', expected an integer >= 1"},
      {sweep + "--singular-threshold nan", "sweep --singular-threshold: found 'nan', expected a finite number"},
      {sweep + "--resolution 0", "sweep --resolution: found '0', expected an integer >= 1"},
      {sweep + "--extent=-0.2,inf,-0.2,0.2", "sweep --extent: found 'inf', expected a finite number"},
      {sweep + "--threads=-2", "sweep --threads: found '-2', expected an integer >= 0"},
      {cyl + "--h-max inf", "cylinder --h-max: found 'inf', expected a finite number"},
      {cyl + "--cells 3", "cylinder --cells: found '3', expected an integer in [4, 2000]"},
      {cyl + "--h-min 1 --h-max 0.5", "'--h-max': found 0.5, expected a number > --h-min (1)"},
      {cyl + "--box-frame up", "cylinder --box-frame: found 'up', expected one of plane, world"},
      {s.eval_to(s.d / "out.csv") + " --sigma 0", "eval --sigma: found '0', expected a number in [1e-20, 1e+20]"},
      {"temporal --points " + q(s.d / "P.csv") + " --trajectory x.tum --window 0 -o " + q(s.d / "out"),
       "temporal --window: found '0', expected an integer in [1, 1000000]"},
      {"compare a b --rtol=-1", "compare --rtol: found '-1', expected a number >= 0"},
      {"eval --points " + q(s.d / "P.csv") + " -o " + q(s.d / "out.csv"), "eval: --poses is required, expected what `vsing eval --help` lists"},
      {"sweep --bogus -o " + q(s.d / "out"), "sweep: The following argument was not expected: --bogus, expected what `vsing sweep --help` lists"},
      // The old spellings of --no-figures, and temporal's old --scenario.
      {sweep + "--no-pictures", "'--no-pictures': renamed, expected --no-figures"},
      {cyl + "--no-plots", "'--no-plots': renamed, expected --no-figures"},
      {"temporal --trajectory x.tum --no-plot -o " + q(s.d / "out"), "'--no-plot': renamed, expected --no-figures"},
      {"temporal --scenario " + q(s.d / "s.yaml") + " --trajectory x.tum -o " + q(s.d / "out"),
       "'--scenario': renamed, expected the scenario as the first argument"},
  };
  const auto before = snapshot(s.d.path);
  for (const auto& [args, msg] : cases) {
    SCOPED_TRACE(args);
    expect_one_error_line(run_vsing(args), msg);
    EXPECT_EQ(snapshot(s.d.path), before);
  }
}

// Sizes a user chooses are refused up front with an estimate, not ended by std::bad_alloc (exit 3).
TEST(CliSafety, SizesThatDoNotFitInMemoryAreRefusedWithAnEstimate) {
  Scene s;
  const auto before = snapshot(s.d.path);
  // 2000 cells along 4 circumradii, 1.8 high: 2001 x 2001 x 901 nodes of 8 bytes = 28.9 GB.
  const auto r = run_shell("VSING_MEMORY_LIMIT=2G '" + std::string(VSING_BINARY) + "' cylinder --points " + q(s.d / "P.csv") +
                           " --cells 2000 -o " + q(s.d / "out"));
  expect_one_error_line(r, "'--cells': needs about 28.9 GB of memory (3.61e+09 grid nodes of 2001 x 2001 x 901) but 2.0 GB are available, expected --cells <= ");
  ASSERT_EQ(run_vsing("temporal-trajectory --points " + q(s.d / "P.csv") + " --n 50 -o " + q(s.d / "t.tum")).exit_code, 0);
  const auto before2 = snapshot(s.d.path);
  // 2e9 runs x 50 steps x 48 bytes (+64 per run) = 4.928e12 bytes, more than any machine here.
  const auto r2 = run_vsing("temporal --points " + q(s.d / "P.csv") + " --trajectory " + q(s.d / "t.tum") +
                            " --monte-carlo 2000000000 --no-figures -o " + q(s.d / "out"));
  expect_one_error_line(r2, "'--monte-carlo': needs about 4.9 TB of memory (2000000000 runs x 50 steps)");
  EXPECT_EQ(snapshot(s.d.path), before2);
  (void)before;
}

TEST(CliSafety, RunChecksEveryStageBeforeWritingAnything) {
  TempDir d;
  // The servo section is bad (1.5e10 steps), eval/sweep/cylinder come first and are fine.
  write_text(d / "s.yaml", kTiny + "servo:\n  dt: 1.0e-9\n  duration: 15.0\n"
                                   "  start: {centre: [0.30, 0.04, 0.50], look_at: centroid}\n"
                                   "  desired: {centre: [-0.28, -0.04, 0.50], look_at: centroid}\n"
                                   "  experiments:\n    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}}}\n");
  const auto before = snapshot(d.path);
  const auto r = run_vsing("run " + q(d / "s.yaml") + " -o " + q(d / "out"));
  // The experiment inherits dt and duration from the section: refused at the experiment, as the scenario's.
  expect_one_error_line(r, "'servo.experiments[0].duration': duration / dt = 1.5e+10 steps, expected at most 1e7");
  EXPECT_EQ(snapshot(d.path), before);
  expect_one_error_line(run_vsing("servo " + q(d / "s.yaml") + " --no-figures -o " + q(d / "out")), "servo.experiments[0]");
  EXPECT_EQ(snapshot(d.path), before);
  // The cylinder stage's section too.
  write_text(d / "c.yaml", kTiny + "reconstruct: {cells: 3}\n");
  const auto before2 = snapshot(d.path);
  expect_one_error_line(run_vsing("run " + q(d / "c.yaml") + " -o " + q(d / "out")), "'reconstruct.cells': expected an integer in [4, 2000]");
  EXPECT_EQ(snapshot(d.path), before2);
}

// A rerun refused because the directory holds another sweep's chunks leaves the previous map as it was.
TEST(CliSafety, ARefusedSweepRerunLeavesThePreviousMapUntouched) {
  Scene s;
  const std::string base = "sweep --points " + q(s.d / "P.csv") + " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --no-figures --keep-parts -o " +
                           q(s.d / "out") + " --resolution ";
  const auto first = run_vsing(base + "9");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(s.d / "out" / "slice.pcd"));
  ASSERT_TRUE(fs::exists(s.d / "out" / "slice.parts" / "spec.json"));
  const auto before = snapshot(s.d.path);
  const auto r = run_vsing(base + "11");
  expect_one_error_line(r, "slice.parts' holds chunks of a different sweep of map 'slice'");
  EXPECT_EQ(snapshot(s.d.path), before);
}

// Issue 33: a chunk of another sweep of the same grid (another σ) was trusted (its stats carried no spec
// fingerprint), and a damaged chunk with --keep-parts was refused only after the map's outputs were removed.
// Both are refused now, naming the chunk, before anything is touched.
TEST(CliSafety, AForeignOrDamagedChunkIsRefusedBeforeTheMapIsTouched) {
  Scene s;
  const std::string common = "sweep --points " + q(s.d / "P.csv") +
                             " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --no-figures --keep-parts --resolution 9 ";
  ASSERT_EQ(run_vsing(common + "-o " + q(s.d / "out")).exit_code, 0);
  ASSERT_EQ(run_vsing(common + "--sigma 2 -o " + q(s.d / "other")).exit_code, 0);
  const fs::path parts = s.d / "out" / "slice.parts", bin = parts / "chunk-00000000.bin",
                 stats = parts / "chunk-00000000.stats.json";
  ASSERT_TRUE(fs::exists(bin) && fs::exists(stats));
  const std::string good_bin = slurp(bin), good_stats = slurp(stats);
  // The other sweep's chunk, bytes and stats together (its own checksum matches).
  fs::copy_file(s.d / "other" / "slice.parts" / "chunk-00000000.bin", bin, fs::copy_options::overwrite_existing);
  fs::copy_file(s.d / "other" / "slice.parts" / "chunk-00000000.stats.json", stats, fs::copy_options::overwrite_existing);
  auto before = snapshot(s.d.path);
  expect_one_error_line(run_vsing(common + "-o " + q(s.d / "out")), "made by another sweep");
  EXPECT_EQ(snapshot(s.d.path), before);
  // One flipped byte in the chunk itself.
  std::string damaged = good_bin;
  damaged[damaged.size() / 2] ^= 0x10;
  write_text(bin, damaged);
  write_text(stats, good_stats);
  before = snapshot(s.d.path);
  expect_one_error_line(run_vsing(common + "-o " + q(s.d / "out")), "does not match its checksum");
  EXPECT_EQ(snapshot(s.d.path), before);
  // Repaired: the same map as the first run.
  write_text(bin, good_bin);
  const std::string csv = slurp(s.d / "out" / "slice.csv");
  ASSERT_EQ(run_vsing(common + "-o " + q(s.d / "out")).exit_code, 0);
  EXPECT_EQ(slurp(s.d / "out" / "slice.csv"), csv);
}

// Temporaries of a killed run (their process is gone) are removed by the next run; a live writer's stays.
TEST(CliSafety, StaleTemporariesOfTheCommandsOwnOutputsAreRemoved) {
  Scene s;
  const std::string args = "sweep --points " + q(s.d / "P.csv") + " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --resolution 9 --chunk-size 20 --no-figures -o " +
                           q(s.d / "out");
  const auto stop = run_vsing(args + " --max-chunks 1");
  ASSERT_EQ(stop.exit_code, 2) << stop.err;  // resumable, not finished
  EXPECT_NE(stop.err.find("rerun the same command to continue"), std::string::npos) << stop.err;
  // pid 99999999 exceeds any pid_max (2^22): no such process. vsing's temporaries: .vsing-tmp-<target>-<pid>-<nonce>.
  const std::string nonce = "-0123456789abcdef";
  write_text(s.d / "out" / (".vsing-tmp-slice.pcd-99999999" + nonce), std::string(1000, 'x'));
  write_text(s.d / "out" / "slice.parts" / (".vsing-tmp-chunk_000001.bin-99999999" + nonce), "x");
  const std::string live = ".vsing-tmp-slice.csv-" + std::to_string(::getpid()) + nonce;  // this test is alive
  write_text(s.d / "out" / live, "x");
  const auto r = run_vsing(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(s.d / "out" / (".vsing-tmp-slice.pcd-99999999" + nonce)));
  EXPECT_FALSE(fs::exists(s.d / "out" / "slice.parts" / (".vsing-tmp-chunk_000001.bin-99999999" + nonce)));
  EXPECT_TRUE(fs::exists(s.d / "out" / live));
  EXPECT_TRUE(fs::exists(s.d / "out" / "slice.pcd"));
  // validate's blocks/.
  write_text(s.d / "v.yaml", kTiny + "validate:\n  seed: 2\n  count: 2\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
                                     "  desired: {centre: [-0.28, -0.04, 0.5]}\n  duration: 0.2\n  block_size: 1\n  cloud_stride: 25\n"
                                     "  bootstrap: 10\n  pose_check: {runs: 1, samples: 10, stride: 50}\n"
                                     "  controllers:\n    - {name: classical, controller: {kind: classical}}\n");
  fs::create_directories(s.d / "v" / "blocks");
  write_text(s.d / "v" / "blocks" / (".vsing-tmp-block_000000.csv-99999999" + nonce), "x");
  const auto v = run_vsing("validate " + q(s.d / "v.yaml") + " --no-figures --no-pose-check -o " + q(s.d / "v"));
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_FALSE(fs::exists(s.d / "v" / "blocks" / (".vsing-tmp-block_000000.csv-99999999" + nonce)));
}

// A failed write names the system's reason and leaves neither the output nor a temporary.
TEST(CliSafety, WriteFailuresCarryTheSystemsReason) {
  Scene s;
  std::string poses = "id,cx,cy,cz,qw,qx,qy,qz\n";
  for (int i = 0; i < 40; ++i) poses += "p" + std::to_string(i) + ",0,0,0.5,0,1,0,0\n";
  write_text(s.d / "Q.csv", poses);
  const auto before = snapshot(s.d.path);
  // A file-size limit of 1 block: the write of the ~20 KB CSV fails with EFBIG (SIGXFSZ ignored).
  const auto r = run_shell("trap '' XFSZ; ulimit -f 1; '" + std::string(VSING_BINARY) + "' " + s.eval_to(s.d / "out.csv"));
  expect_one_error_line(r, "failed: File too large");
  EXPECT_EQ(snapshot(s.d.path), before);
}

// Exit codes of every command: 0 done, 1 user error (one line), 2 resumable and not finished.
TEST(CliSafety, EveryCommandFollowsTheExitCodeContract) {
  Scene s;
  write_text(s.d / "s.yaml", kTiny);
  const std::vector<std::string> bad = {
      "run " + q(s.d / "none.yaml"),
      "eval --points " + q(s.d / "none.csv") + " --poses " + q(s.d / "Q.csv") + " -o " + q(s.d / "o.csv"),
      "sweep " + q(s.d / "s.yaml") + " -o " + q(s.d / "o"),  // no sweep section
      "merge " + q(s.d / "none") + " -o " + q(s.d / "o"),
      "compare " + q(s.d / "none.csv") + " " + q(s.d / "P.csv"),
      "cylinder --points " + q(s.d / "Q.csv") + " -o " + q(s.d / "o"),
      "servo " + q(s.d / "s.yaml") + " -o " + q(s.d / "o"),  // no servo section
      "temporal " + q(s.d / "s.yaml") + " --trajectory " + q(s.d / "none.tum") + " -o " + q(s.d / "o"),
      "temporal-trajectory " + q(s.d / "none.yaml") + " -o " + q(s.d / "o.tum"),
      "validate " + q(s.d / "s.yaml") + " -o " + q(s.d / "o"),  // no validate section
      "nonsense",
  };
  const auto before = snapshot(s.d.path);
  for (const auto& args : bad) {
    SCOPED_TRACE(args);
    const auto r = run_vsing(args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("vsing: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(snapshot(s.d.path), before);
  }
  EXPECT_EQ(run_vsing("--help").exit_code, 0);
  EXPECT_EQ(run_vsing("--version").exit_code, 0);
  EXPECT_EQ(run_vsing("eval " + std::string("--points ") + q(s.d / "P.csv") + " --poses " + q(s.d / "Q.csv") + " -o " + q(s.d / "e.csv")).exit_code, 0);
}
